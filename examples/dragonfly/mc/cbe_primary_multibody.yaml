# Monte Carlo of cbe_primary_multibody.yaml (multi-body drogue and main) with the shared campaign.
include: [../cbe_primary_multibody.yaml, campaign.yaml]
name: cbe_primary_multibody_mc
