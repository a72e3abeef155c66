# The drogue of drogue.yaml as a POST2 multi-body canopy (Huygens paper §III.A; docs/huygens.md):
# its own 6-DOF body on a triple bridle of tension-only spring-dampers to the vehicle. ASSUMED
# (not published): the legs (the riser's 2e5 N/m and 2000 N*s/m each, attached 0.8 m off the
# axis 0.2 m ahead of the riser point), the canopy's inertia (a thin shell of the pack mass) and
# its disk-gap-band-like axisymmetric coefficients (the Huygens canopies' shape, CA at Cd0).
include: drogue.yaml
model: multibody
bridle:
  law: {law: spring_damper, k: 2.0e5 N/m, damping: 2000 N*s/m}
  legs: [[-1.8 m, 0.8 m, 0 m], [-1.8 m, -0.4 m, 0.69282 m], [-1.8 m, -0.4 m, -0.69282 m]]
canopy:
  inertia: {xx: 300 kg*m^2, yy: 200 kg*m^2, zz: 200 kg*m^2}
  reference: {area: 53.46 m^2, length: 8.25 m}
  aero:
    symmetry: axisymmetric
    CA: {table: {alpha_total: [0 deg, 10 deg, 20 deg, 40 deg, 90 deg], values: [0.55, 0.54, 0.50, 0.40, 0.10]}}
    CN: {table: {alpha_total: [0 deg, 10 deg, 20 deg, 40 deg, 90 deg], values: [0.0, 0.02, 0.04, 0.06, 0.05]}}
    Cm: {table: {alpha_total: [0 deg, 10 deg, 20 deg, 40 deg, 90 deg], values: [0.0, -0.02, -0.04, -0.06, -0.05]}}
    Cmq: -0.3 1/rad
    Cnr: -0.3 1/rad
