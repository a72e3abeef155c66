# 8.25 m disk-gap-band drogue (paper §III.F), mortar-deployed by the smart trigger. Simple model:
# its drag acts at the confluence point on the vehicle's aft axis. ASSUMED (not published):
# pack mass, line length, Cd0 = 0.55 on S0 = 53.46 m^2, fill constant, mortar speed.
name: drogue
model: simple
vehicle: vehicle
attach: [-2.0 m, 0 m, 0 m]
pack_mass: 40 kg
diameter: 8.25 m
line_length: 20 m
connector: {law: linear, k: 2.0e5 N/m, damping: 2000 N*s/m}
snatch_fraction: 1.0
deployment: {ejection_speed: 40 m/s, direction: [-1, 0, 0]}
stages:
  - {drag_area: 29.4 m^2, inflation: {model: growth, fill_constant: 8, exponent: 2}}
