# Backup (2029) entry state at the 1270 km interface: ASSUMED stand-in with a faster, slightly
# shallower entry than the primary (the paper says only that the entry velocity differs).
initial:
  latitude: 5 deg
  longitude: 150 deg
  altitude: 1270 km
  speed: 7.3 km/s
  flight_path_angle: -48 deg
  heading: 90 deg
  attitude: {yaw: 90 deg, pitch: -48 deg, roll: 0 deg}
  rates: {p: 2 rpm, q: 0 deg/s, r: 0 deg/s}
