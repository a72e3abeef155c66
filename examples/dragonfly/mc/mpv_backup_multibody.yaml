# Monte Carlo of mpv_backup_multibody.yaml (multi-body drogue and main) with the shared campaign.
include: [../mpv_backup_multibody.yaml, campaign.yaml]
name: mpv_backup_multibody_mc
