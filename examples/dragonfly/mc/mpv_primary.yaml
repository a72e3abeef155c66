# Monte Carlo of the Dragonfly scenario mpv_primary (../mpv_primary.yaml) with the shared campaign.
include: [../mpv_primary.yaml, campaign.yaml]
name: mpv_primary_mc
