# point_mass_cd.yaml integrated with DOP853 (docs/integrators.md "DOP853") at the default tolerances
# (rtol 1e-10, atol 1e-8); max_step lifted from the default 1 s, which would otherwise set
# the step count (313 steps for the 313 s descent).
include: point_mass_cd.yaml
name: simple_descent_point_mass_cd_dop853
integrator: {method: dop853, max_step: 1000 s}
