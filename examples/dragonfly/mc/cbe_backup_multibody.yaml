# Monte Carlo of cbe_backup_multibody.yaml (multi-body drogue and main) with the shared campaign.
include: [../cbe_backup_multibody.yaml, campaign.yaml]
name: cbe_backup_multibody_mc
