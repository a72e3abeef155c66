# Dragonfly scenario: CBE mass (2309 kg), primary entry (the base deck as it is).
include: dragonfly.yaml
name: cbe_primary
