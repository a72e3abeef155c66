# The main of main.yaml as a POST2 multi-body canopy, with the stand-ins of drogue_multibody.yaml
# (ASSUMED: legs, inertia of a thin shell of the pack mass, ringslot-like coefficients, CA at Cd0).
include: main.yaml
model: multibody
bridle:
  law: {law: spring_damper, k: 2.0e5 N/m, damping: 2000 N*s/m}
  legs: [[-1.8 m, 0.8 m, 0 m], [-1.8 m, -0.4 m, 0.69282 m], [-1.8 m, -0.4 m, -0.69282 m]]
canopy:
  inertia: {xx: 2000 kg*m^2, yy: 1400 kg*m^2, zz: 1400 kg*m^2}
  reference: {area: 219.0 m^2, length: 16.7 m}
  aero:
    symmetry: axisymmetric
    CA: {table: {alpha_total: [0 deg, 10 deg, 20 deg, 40 deg, 90 deg], values: [0.60, 0.59, 0.55, 0.45, 0.10]}}
    CN: {table: {alpha_total: [0 deg, 10 deg, 20 deg, 40 deg, 90 deg], values: [0.0, 0.02, 0.04, 0.06, 0.05]}}
    Cm: {table: {alpha_total: [0 deg, 10 deg, 20 deg, 40 deg, 90 deg], values: [0.0, -0.02, -0.04, -0.06, -0.05]}}
    Cmq: -0.3 1/rad
    Cnr: -0.3 1/rad
