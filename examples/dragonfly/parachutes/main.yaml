# 16.7 m ringslot main (paper §III.F), pulled out by the released drogue. Simple model. ASSUMED:
# pack mass, line length, Cd0 = 0.60 on S0 = 219.0 m^2, fill constant, extraction speed.
name: main
model: simple
vehicle: vehicle
attach: [-2.0 m, 0 m, 0 m]
pack_mass: 80 kg
diameter: 16.7 m
line_length: 30 m
connector: {law: linear, k: 2.0e5 N/m, damping: 2000 N*s/m}
snatch_fraction: 1.0
deployment: {ejection_speed: 20 m/s, direction: [-1, 0, 0]}
stages:
  - {drag_area: 131.4 m^2, inflation: {model: growth, fill_constant: 10, exponent: 2}}
