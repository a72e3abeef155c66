# The install test's deck (install_consumer.cmake): a point mass released from rest at 1000 m
# over a flat planet with constant gravity g = 9.80665 m/s^2 and no drag (CD 0) falls
# h(t) = h0 - g t^2 / 2: after 10 s, 509.6675 m.
name: installed_drop
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: us1976}
bodies:
  - name: ball
    type: point_mass
    mass: 10 kg
    reference: {area: 0.01 m^2, length: 0.1 m}
    aero: {CD: 0}
    initial:
      latitude: 0 deg
      longitude: 0 deg
      altitude: 1000 m
      velocity_ned: [0 m/s, 0 m/s, 0 m/s]
integrator: {method: dopri5, rtol: 1e-12, atol: 1e-9}
output: {interval: 1 s}
end_time: 10 s
