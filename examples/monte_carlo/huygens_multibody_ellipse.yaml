# The Huygens landing ellipse of huygens_ellipse.yaml (the same dispersed HASI density, metrics,
# requirements and footprint) with the multi-body parachutes of examples/huygens/huygens.yaml:
# each canopy its own 6-DOF body on its triple bridle, CVODE BDF (~0.8 s a case on one core).
# Run: build/release/decel mc examples/monte_carlo/huygens_multibody_ellipse.yaml
#   -o out/huygens_multibody_ellipse   (100 cases: about 45 s on 2 cores; bench/README.md)
include: huygens_ellipse.yaml
name: huygens_multibody_ellipse
parachutes:
  - {include: ../huygens/parachutes/pilot.yaml}
  - {include: ../huygens/parachutes/main.yaml}
  - {include: ../huygens/parachutes/stabiliser.yaml}
integrator: {method: bdf, rtol: 1e-6, atol: 1e-6, atol_rate: 1e-5 rad/s, max_step: 5 s}
