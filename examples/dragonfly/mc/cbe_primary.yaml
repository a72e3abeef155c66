# Monte Carlo of the Dragonfly scenario cbe_primary (../cbe_primary.yaml) with the shared campaign.
include: [../cbe_primary.yaml, campaign.yaml]
name: cbe_primary_mc
