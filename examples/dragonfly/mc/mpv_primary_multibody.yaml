# Monte Carlo of mpv_primary_multibody.yaml (multi-body drogue and main) with the shared campaign.
include: [../mpv_primary_multibody.yaml, campaign.yaml]
name: mpv_primary_multibody_mc
