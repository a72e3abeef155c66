# Monte Carlo of the Dragonfly scenario mpv_backup (../mpv_backup.yaml) with the shared campaign.
include: [../mpv_backup.yaml, campaign.yaml]
name: mpv_backup_mc
