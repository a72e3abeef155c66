# Lander release logic (paper §II): enabled at 1000 m with the down velocity below 2.9 m/s and
# at least 2 s since the last despin event; below 800 m altitude wins. Ends the run.
name: lander_release
after: despin_start
when:
  any:
    - all: [{altitude_below: 1000 m}, {down_velocity_below: 2.9 m/s},
            {time_since_despin_above: 2 s}]
    - {altitude_below: 800 m}
actions: [terminate]
