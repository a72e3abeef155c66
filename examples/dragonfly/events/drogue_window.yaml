# Sensed-acceleration gateway (paper §III.H): after the deceleration peak the sensed
# acceleration falls below the gateway and opens the 5 s drogue window. Tuned per entry state
# so that the window opens near Mach 1.57 on the nominal trajectory (docs/dragonfly.md); the
# deck that includes this file sets the value.
name: drogue_window
after: entry_detect
when: {sensed_acceleration_below: 0.55 gee}
