# Dragonfly scenario CBE primary (cbe_primary.yaml) with multi-body parachutes (multibody.yaml).
include: [cbe_primary.yaml, multibody.yaml]
name: cbe_primary_multibody
