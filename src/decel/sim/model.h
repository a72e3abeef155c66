// The compiled, immutable description of one run (docs/architecture.md, "A single run"): SI units,
// every reference resolved. One Model may be shared read-only by many threads.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "decel/dynamics/system.h"
#include "decel/events/action.h"
#include "decel/events/despin_controller.h"
#include "decel/events/flight_software.h"
#include "decel/events/sensors.h"

namespace decel::sim {

enum class Method { kRk4, kDopri5, kBdf, kDop853 };

struct IntegratorSettings {
  Method method = Method::kDopri5;
  double step = 0.01;   ///< RK4 step [s]
  double rtol = 1e-10;  ///< DOPRI5 relative tolerance
  double atol = 1e-8;   ///< DOPRI5 absolute tolerance (state units, SI)
  /// Absolute tolerances by kind of state (dynamics::StateKind), each overriding `atol` where
  /// it is set (NaN: `atol`): body positions and parachute lengths [m], velocities [m/s],
  /// attitude quaternion components [1], body rates [rad/s]. DOPRI5 and BDF.
  double atol_position = std::numeric_limits<double>::quiet_NaN();
  double atol_velocity = std::numeric_limits<double>::quiet_NaN();
  double atol_attitude = std::numeric_limits<double>::quiet_NaN();
  double atol_rate = std::numeric_limits<double>::quiet_NaN();
  double max_step = 1.0;      ///< DOPRI5 largest step [s]
  double initial_step = 0.0;  ///< DOPRI5 first step [s]; 0 = automatic
  double min_step = 1e-12;    ///< a smaller DOPRI5 step is a failure ("step size collapsed")
  long max_steps = 50'000'000;
  /// BDF's highest order, 1–5 (CVODE's maxord). Orders 3–5 are not A-stable: near a lightly
  /// damped mode they can be held to small steps that order 2 need not take at loose
  /// tolerances (docs/integrators.md "BDF").
  int max_order = 5;
  double event_tolerance = 1e-9;  ///< event location tolerance [s]
};

struct OutputSettings {
  double interval = 0.1;  ///< history sample interval [s] (plus a row at every event)
  /// Origin of the local position columns (north/east, downrange/crossrange): the ground
  /// point below the first body's start unless given [rad].
  bool origin_given = false;
  double origin_latitude = 0.0, origin_longitude = 0.0;
};

struct Model {
  std::string name;  ///< deck name (output folder default)
  dynamics::System system;
  std::vector<events::EventDefinition> events;
  /// events[0, user_events) are the deck's own (`events:`); the rest are implicit: the
  /// elements' (a parachute's line stretch, full open, disreef) and the ground impacts.
  size_t user_events = 0;
  /// Flight-software despin controllers, ticked by the run loop at their own rates
  /// (DiscreteState::spin_control[k] is controller k's state).
  std::vector<events::DespinController> despin;
  /// Sensors and the flight-software functions that read them (docs/events.md#sensors,
  /// #flight-software); the functions tick at their own rates after the despin controllers.
  /// Each has a block of DiscreteState::fsw (its state_offset), fsw_state_size in all.
  std::vector<std::shared_ptr<const events::Sensor>> sensors;
  std::vector<std::shared_ptr<const events::FlightFunction>> flight_software;
  size_t fsw_state_size = 0;
  /// The seed of the sensors' noise in a single run (the deck's `noise_seed`; case 0). A
  /// campaign case draws from the campaign's seed and its case index instead (RunOptions).
  uint64_t noise_seed = 0;
  std::vector<double> initial_state;  ///< x(start_time), layout of system
  double start_time = 0.0;            ///< s
  double end_time = 0.0;              ///< s
  IntegratorSettings integrator;
  OutputSettings output;
};

}  // namespace decel::sim
