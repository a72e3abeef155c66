# Huygens landing ellipse with only the atmosphere dispersed (the Huygens paper's Fig. 16):
# the simple parachute model (examples/huygens/huygens_simple.yaml; ~0.4 s a case), the HASI
# density scaled by one normal factor per case (σ = 5 %, truncated at ±15 %, ASSUMED — the
# papers give the dispersion only as figures). Run: build/release/decel mc examples/monte_carlo/huygens_ellipse.yaml
#   -o out/huygens_ellipse   (100 cases: about 25 s on 2 cores; 10,000: 45 min, bench/README.md)
include: ../huygens/huygens_simple.yaml
name: huygens_ellipse
atmosphere:
  scale: {density: 1.0}
output: {interval: 10 s}
monte_carlo:
  runs: 100
  seed: 2005
  sampling: latin_hypercube
  dispersions:
    - path: atmosphere.scale.density
      normal: {mean: 1.0, sigma: 0.05}
      truncate: {min: 0.85, max: 1.15}
      group: atmosphere
  metrics:
    - {name: touchdown_time, event_time: probe.ground_impact}
    - {name: impact_speed, at_event: {event: probe.ground_impact, quantity: probe.speed_m_s}}
    - {name: landing_lat, at_event: {event: probe.ground_impact, quantity: probe.latitude_deg}}
    - {name: landing_lon, at_event: {event: probe.ground_impact, quantity: probe.longitude_deg}}
    - {name: peak_main_force, peak: main_riser.force_N}
  requirements:
    - {metric: touchdown_time, below: 150 min, percentile: 99}
    - {metric: impact_speed, below: 6 m/s, percentile: 99}
  footprint:
    latitude: landing_lat
    longitude: landing_lon
    box: {east: [-20 km, 20 km], north: [-10 km, 10 km]}
    within_percent: 95
