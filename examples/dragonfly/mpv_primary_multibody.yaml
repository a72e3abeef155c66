# Dragonfly scenario MPV primary (mpv_primary.yaml) with multi-body parachutes (multibody.yaml).
include: [mpv_primary.yaml, multibody.yaml]
name: mpv_primary_multibody
