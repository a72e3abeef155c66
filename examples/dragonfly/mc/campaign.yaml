# The Dragonfly Monte Carlo (paper §IV.B), shared by the four scenario campaigns
# (mc/<scenario>.yaml include their scenario deck and this file). Dispersion groups are the
# paper's that the model has (initial state, mass properties, atmosphere, aerodynamics, drogue,
# main, pressure sensor); every sigma is ASSUMED (the paper gives none; docs/dragonfly.md).
# Means omitted = the scenario deck's value. Requirements: the paper's Table 1.
output: {interval: 0.5 s}
wind: {scale: 1.0}               # the DWE wind of ../titan.yaml times the dispersed factor
monte_carlo:
  runs: 200
  seed: 2028
  bootstrap: 200
  dispersions:
    # Initial state and attitude at the 1270 km interface (delivery errors).
    - {path: "bodies[0].initial.speed", normal: {sigma: 3 m/s}, group: initial_state}
    - {path: "bodies[0].initial.flight_path_angle", normal: {sigma: 0.15 deg}, group: initial_state}
    - {path: "bodies[0].initial.heading", normal: {sigma: 0.1 deg}, group: initial_state}
    - {path: "bodies[0].initial.attitude.pitch", normal: {sigma: 2 deg}, group: initial_state}
    - {path: "bodies[0].initial.attitude.yaw", normal: {sigma: 2 deg}, group: initial_state}
    - {path: "bodies[0].initial.rates.p", normal: {sigma: 0.3 deg/s}, group: initial_state}
    - {path: "bodies[0].initial.rates.q", normal: {sigma: 0.3 deg/s}, group: initial_state}
    - {path: "bodies[0].initial.rates.r", normal: {sigma: 0.3 deg/s}, group: initial_state}
    # Entry-vehicle mass properties.
    - {path: "bodies[0].mass", normal: {sigma: 10 kg}, group: mass_properties}
    - path: bodies[0].inertia
      multiply: {normal: {mean: 1, sigma: 0.03}, truncate: {min: 0.9, max: 1.1}}
      group: mass_properties
    # Atmosphere: one density factor (pressure follows by Van der Waals) and a factor on the
    # DWE zonal wind (the Dragonfly wind model, paper §III.D, Fig. 6, is not public: only the
    # measured profile's magnitude is dispersed, ASSUMED sigma 30 %, truncated at 0 and 2).
    - path: atmosphere.scale.density
      normal: {mean: 1.0, sigma: 0.02}
      truncate: {min: 0.94, max: 1.06}
      group: atmosphere
    - {path: wind.scale, normal: {mean: 1.0, sigma: 0.3}, truncate: {min: 0, max: 2}, group: atmosphere}
    # Entry-vehicle aerodynamics: static coefficients (through the reference area), damping,
    # and the post-jettison axial force and spin torque.
    - path: bodies[0].reference.area
      multiply: {normal: {mean: 1, sigma: 0.03}, truncate: {min: 0.9, max: 1.1}}
      group: aerodynamics
    - path: bodies[0].aero.Cmq
      multiply: {normal: {mean: 1, sigma: 0.5}, truncate: {min: 0, max: 2}}
      group: aerodynamics
    - path: bodies[0].configurations[0].aero.CA
      multiply: {normal: {mean: 1, sigma: 0.1}, truncate: {min: 0.7, max: 1.3}}
      group: aerodynamics
    - path: bodies[0].configurations[0].aero.Cl
      multiply: {normal: {mean: 1, sigma: 0.5}}
      group: aerodynamics
    # Drogue and main: drag area and inflation time.
    - path: parachutes[0].stages[0].drag_area
      multiply: {normal: {mean: 1, sigma: 0.05}, truncate: {min: 0.85, max: 1.15}}
      group: drogue
    - path: parachutes[0].stages[0].inflation.fill_constant
      multiply: {normal: {mean: 1, sigma: 0.1}, truncate: {min: 0.7, max: 1.3}}
      group: drogue
    - path: parachutes[1].stages[0].drag_area
      multiply: {normal: {mean: 1, sigma: 0.05}, truncate: {min: 0.85, max: 1.15}}
      group: main
    - path: parachutes[1].stages[0].inflation.fill_constant
      multiply: {normal: {mean: 1, sigma: 0.1}, truncate: {min: 0.7, max: 1.3}}
      group: main
    # Pressure transducer: one Gaussian bias per case (the paper's "simple Gaussian noise").
    - {path: "events[4].when.bias", normal: {mean: 0 Pa, sigma: 500 Pa}, group: pressure_sensor}
  metrics:
    - {name: peak_entry_load, peak: vehicle.sensed_accel_m_s2}
    - {name: peak_heat_rate, peak: vehicle.heat_rate_W_m2}
    - {name: drogue_opening_load, peak: drogue_riser.force_N}
    - {name: aoa_at_drogue_deploy, at_event: {event: drogue_deploy, quantity: vehicle.alpha_total_deg}}
    - {name: mach_at_drogue_deploy, at_event: {event: drogue_deploy, quantity: vehicle.mach}}
    - {name: time_to_mach_1p4, time_between: [drogue_deploy, mach_1p4]}
    - {name: main_deploy_altitude, at_event: {event: main_deploy, quantity: vehicle.altitude_m}}
    - {name: release_altitude, at_event: {event: lander_release, quantity: vehicle.altitude_m}}
    - {name: release_down_velocity, at_event: {event: lander_release, quantity: vehicle.v_down_m_s}}
    - {name: release_spin_rate, at_event: {event: lander_release, quantity: vehicle.p_deg_s}}
    - {name: descent_time, event_time: lander_release}
    - {name: despin_activations, final: despin.activations}
    - {name: release_lat, at_event: {event: lander_release, quantity: vehicle.latitude_deg}}
    - {name: release_lon, at_event: {event: lander_release, quantity: vehicle.longitude_deg}}
  requirements:                  # paper Table 1
    - {metric: peak_entry_load, below: 12 gee, percentile: 100}
    - {metric: peak_heat_rate, below: 310 W/cm^2, percentile: 100}
    - {metric: drogue_opening_load, below: 32 kN, percentile: 99}
    - {metric: aoa_at_drogue_deploy, below: 15 deg, percentile: 99}
    - {metric: time_to_mach_1p4, below: 10 s, percentile: 99}
    - {metric: main_deploy_altitude, at_least: 4000 m, percentile: 1}
    - {metric: main_deploy_altitude, at_most: 6000 m, percentile: 99}
    - {metric: release_altitude, above: 800 m, percentile: 1}
    - {metric: release_down_velocity, below: 2.9 m/s, percentile: 99}
    - {metric: descent_time, below: 150 min, percentile: 99}
  # The lander-release footprint (paper Fig. 18): the 95 % ellipse of the release points about
  # their mean. The paper's release box is not public, so no box or percent inside is given.
  # Through time (paper Figs. 19-20): the vehicle's position every 500 s after the interface,
  # its ellipse and each group's share of the major and minor axes.
  footprint:
    latitude: release_lat
    longitude: release_lon
    through_time: {from: 0 s, to: 8500 s, step: 500 s}
