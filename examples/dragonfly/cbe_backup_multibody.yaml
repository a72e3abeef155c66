# Dragonfly scenario CBE backup (cbe_backup.yaml) with multi-body parachutes (multibody.yaml).
include: [cbe_backup.yaml, multibody.yaml]
name: cbe_backup_multibody
