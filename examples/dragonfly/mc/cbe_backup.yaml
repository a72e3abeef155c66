# Monte Carlo of the Dragonfly scenario cbe_backup (../cbe_backup.yaml) with the shared campaign.
include: [../cbe_backup.yaml, campaign.yaml]
name: cbe_backup_mc
