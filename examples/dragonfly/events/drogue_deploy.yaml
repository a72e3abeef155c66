# Drogue mortar: the first instant in the window with Mach < 1.5 and total angle of attack
# below 10 deg, else the backup timer at the window's end (paper §III.H). A threshold
# trigger, not the flight software's minimiser (docs/events.md#composite-triggers).
name: drogue_deploy
after: drogue_window
when:
  any:
    - all: [{mach_below: 1.5}, {total_aoa_below: 10 deg}]
    - {after_event: drogue_window, delay: 5 s}
actions: [{deploy: drogue}]
