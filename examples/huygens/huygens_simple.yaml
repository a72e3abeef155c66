# The Huygens descent with the simple parachute model of the same deck: each canopy's drag
# applied at the probe's triple-bridle confluence point, no separate body (the model of the
# authors' earlier paper, compared with the multi-body one in the Huygens paper).
include: huygens.yaml
name: huygens_simple
parachutes:
  - {include: parachutes/pilot.yaml, model: simple}
  - {include: parachutes/main.yaml, model: simple}
  - {include: parachutes/stabiliser.yaml, model: simple}
# Without legs there is no stiff bridle: explicit DOPRI5 takes 0.29 s here, BDF 0.40 s. Its steps
# are held by stability on the probe's pitch and yaw rates, which the canopy's drag at the
# confluence point damps (docs/integrators.md, "the simple Huygens descent"). The map is merged
# with huygens.yaml's: the body rates keep its atol_rate (1e-5 rad/s), 39 k steps instead of
# 44 k at 1e-6, touchdown and impact within 1e-8, loads within 1.4e-5.
integrator: {method: dopri5, rtol: 1e-7, atol: 1e-6, max_step: 2 s}
