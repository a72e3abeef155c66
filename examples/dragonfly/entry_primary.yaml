# Primary (2028) entry state at the 1270 km interface. The paper gives no numbers: ASSUMED
# stand-in (docs/dragonfly.md): planet-relative 7.0 km/s at -50 deg, heading east, near the
# Selk crater landing region; heat shield along the velocity, spun up to 2 rpm (paper §II).
initial:
  latitude: 5 deg
  longitude: 150 deg
  altitude: 1270 km
  speed: 7.0 km/s
  flight_path_angle: -50 deg
  heading: 90 deg
  attitude: {yaw: 90 deg, pitch: -50 deg, roll: 0 deg}
  rates: {p: 2 rpm, q: 0 deg/s, r: 0 deg/s}
