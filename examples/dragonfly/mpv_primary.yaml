# Dragonfly scenario: MPV mass (2600 kg), primary entry.
include: dragonfly.yaml
name: mpv_primary
bodies:
  - include: [vehicle.yaml, mass_mpv.yaml, entry_primary.yaml]
