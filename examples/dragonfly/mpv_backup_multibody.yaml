# Dragonfly scenario MPV backup (mpv_backup.yaml) with multi-body parachutes (multibody.yaml).
include: [mpv_backup.yaml, multibody.yaml]
name: mpv_backup_multibody
