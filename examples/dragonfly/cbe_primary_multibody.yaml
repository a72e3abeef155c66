# Dragonfly scenario CBE primary (cbe_primary.yaml) with both parachutes as multi-body canopies
# on triple bridles (parachutes/*_multibody.yaml) instead of the simple model. CVODE BDF: the
# bridle legs are stiff (DOPRI5 needed 4.9 million steps, 41 s); BDF takes ≈ 0.6 s, its loads
# within 0.05 % of BDF at rtol 1e-8 (docs/dragonfly.md "Multi-body parachutes").
include: cbe_primary.yaml
name: cbe_primary_multibody
parachutes:
  - include: parachutes/drogue_multibody.yaml
  - include: parachutes/main_multibody.yaml
integrator: {method: bdf, rtol: 1e-6, atol: 1e-6, max_step: 2 s}
