# Dragonfly entry vehicle (aeroshell + lander) without its mass properties and entry state,
# which come from mass_*.yaml and entry_*.yaml. Stand-ins (the aerodatabase and the mass
# properties are not public; docs/dragonfly.md): a 4.5 m 60-degree sphere-cone with modified
# Newtonian static coefficients (aero.csv, make_aero.py), constant pitch/yaw damping.
name: vehicle
reference: {area: 15.904313 m^2, length: 4.5 m}          # pi (2.25 m)^2, D = 4.5 m
aero:
  symmetry: axisymmetric
  CA: {file: aero.csv, axes: [mach, alpha_total]}
  CN: {file: aero.csv, axes: [mach, alpha_total]}
  Cm: {file: aero.csv, axes: [mach, alpha_total]}       # about the CG, 1.0 m behind the nose
  Cmq: -0.1 1/rad                                        # ASSUMED (GSRC-like shapes are near neutral)
  Cnr: -0.1 1/rad
heating: {model: sutton_graves, nose_radius: 1.125 m, k: 1.7415e-4}  # k: Earth air (N2 stand-in)
configurations:
  - name: stowed                 # after heat-shield jettison: backshell + stowed lander
    reference: {area: 15.904313 m^2, length: 4.5 m}
    aero:
      symmetry: axisymmetric
      CA: 0.8                    # ASSUMED blunt body
      Cl: 8.8e-4                 # ASSUMED one-sided aerodynamic spin torque (paper Fig. 13)
      Cmq: -0.1 1/rad
      Cnr: -0.1 1/rad
