// Wind models: velocity of the air relative to the planet-fixed frame, in local NED.
// Implementations: wind_models.h (none, constant, altitude table, linear shear, power law,
// ground taper), gust_model.h (a seeded gust field on any of them).
#pragma once

#include <string>

#include "decel/core/rotation.h"

namespace decel::env {

class Wind {
 public:
  virtual ~Wind() = default;
  /// Wind velocity [m/s] in local north-east-down axes at geometric height `altitude` [m] and
  /// time `time` [s]. Sets *out_of_range if a table was left.
  virtual Vec3 VelocityNed(double altitude, double time, bool* out_of_range = nullptr) const = 0;
  virtual std::string name() const = 0;
};

}  // namespace decel::env
