# Overlay for a Dragonfly scenario deck: both parachutes as multi-body canopies on triple
# bridles (parachutes/*_multibody.yaml) instead of the simple model, on CVODE BDF (the bridle
# legs are stiff: DOPRI5 needed 4.9 million steps, 41 s, for CBE primary; BDF ≈ 0.6 s, its
# loads within 0.05 % of BDF at rtol 1e-8). Use: include: [<scenario>.yaml, multibody.yaml].
# docs/dragonfly.md "Multi-body parachutes".
parachutes:
  - include: parachutes/drogue_multibody.yaml
  - include: parachutes/main_multibody.yaml
integrator: {method: bdf, rtol: 1e-6, atol: 1e-6, max_step: 2 s}
