# DCLDYN-style airdrop campaign: the heavy-cargo drop of examples/dcldyn/heavy_cargo.yaml flown
# through 1,000 wind profiles, one drawn per case, giving the landing scatter (DCLDYN §III.A:
# "our customer delivers sample wind profiles, usually 500 – 1500 ... Monte Carlo analysis ...
# provided a prediction of possible cargo locations"; its Fig. 3 meat-ball plot). No customer
# soundings are public, so each case makes a synthetic profile (docs/atmosphere.md, "Winds"):
# a power-law mean wind (1/7 exponent, speed ~ N(6, 2) m/s at 1 km truncated at 0.5 m/s,
# toward a uniformly random direction) plus a 1 m/s first-order Gauss-Markov turbulence with a
# 300 m correlation length, its seed drawn per case, both brought linearly to zero over the
# lowest 100 m (a sounding's zero surface row below its 100 m row). Run (about 3 min, 1 core):
#   build/release/decel mc examples/monte_carlo/airdrop_winds.yaml -o out/airdrop_winds
include: ../dcldyn/heavy_cargo.yaml
name: airdrop_winds
wind:
  model: power_law
  speed_at_reference: 6 m/s
  reference_altitude: 1000 m
  exponent: 0.14285714285714285      # 1/7
  direction_to: 0 deg
  gust: {seed: 0, sigma: 1 m/s, correlation_length: 300 m, top: 1500 m}
  ground_taper: 100 m                # mean and gust fall linearly to zero at the ground
output: {interval: 1 s}
monte_carlo:
  runs: 1000
  seed: 1945
  dispersions:
    - path: wind.speed_at_reference
      normal: {mean: 6 m/s, sigma: 2 m/s}
      truncate: {min: 0.5 m/s}
      group: wind
    - {path: wind.direction_to, uniform: {min: 0 deg, max: 360 deg}, group: wind}
    - {path: wind.gust.seed, uniform: {min: 0, max: 1e9}, group: wind}   # integer part keys it
  metrics:
    - {name: landing_lat, at_event: {event: platform.ground_impact, quantity: platform.latitude_deg}}
    - {name: landing_lon, at_event: {event: platform.ground_impact, quantity: platform.longitude_deg}}
    - {name: impact_speed, at_event: {event: platform.ground_impact, quantity: platform.speed_m_s}}
    - {name: main_opening_force, peak: main_riser.force_N}
  requirements:
    - {metric: impact_speed, below: 10 m/s, percentile: 99}
  footprint:
    latitude: landing_lat
    longitude: landing_lon
    box: {east: [-500 m, 500 m], north: [-500 m, 500 m]}
    within_percent: 95
