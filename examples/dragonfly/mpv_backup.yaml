# Dragonfly scenario: MPV mass (2600 kg), backup entry; the drogue gateway is re-tuned for the
# backup entry (paper §III.H: "tuned for each entry opportunity"), the rest of the sequence is
# the base deck's.
include: dragonfly.yaml
name: mpv_backup
bodies:
  - include: [vehicle.yaml, mass_mpv.yaml, entry_backup.yaml]
events:
  - include: events/entry_detect.yaml
  - {include: events/drogue_window.yaml, when: {sensed_acceleration_below: 0.47 gee}}
  - include: events/drogue_deploy.yaml
  - include: events/mach_1p4.yaml
  - include: events/main_deploy.yaml
  - include: events/heatshield_jettison.yaml
  - include: events/despin_start.yaml
  - include: events/lander_release.yaml
