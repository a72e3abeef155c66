// Bodies of the simulated system and their state layout.
// 6-DOF rigid body state (13): p_IB_I [m], v_IB_I [m/s] (inertial, planet-centred),
//   q_IB [w x y z] (Hamilton, scalar first, maps body to inertial), w_IB_B [rad/s].
// 3-DOF point mass state (6): p_IB_I, v_IB_I.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "decel/aero/aero_model.h"
#include "decel/aero/sutton_graves.h"
#include "decel/dynamics/mass_properties.h"

namespace decel::dynamics {

enum class BodyKind { kRigid6Dof, kPointMass3Dof };

inline constexpr size_t kRigidStateSize = 13;
inline constexpr size_t kPointStateSize = 6;

/// Offsets inside one body's block of the state vector.
namespace slot {
inline constexpr size_t kPosition = 0;
inline constexpr size_t kVelocity = 3;
inline constexpr size_t kQuaternion = 6;
inline constexpr size_t kRate = 10;
}  // namespace slot

/// An alternative aerodynamic configuration of a body (e.g. after a heat-shield jettison).
struct AeroConfiguration {
  std::string name;
  aero::AeroReference reference;
  std::shared_ptr<const aero::AeroModel> aero;  ///< never null
};

struct Body {
  std::string name;
  BodyKind kind = BodyKind::kRigid6Dof;
  MassProperties mass;  ///< at t = 0; events may change it (DiscreteState::mass)
  aero::AeroReference reference;
  std::shared_ptr<const aero::AeroModel> aero;  ///< never null
  /// Further configurations an event can switch to (DiscreteState::aero_config).
  std::vector<AeroConfiguration> configurations;
  /// Starts inactive (appears at an event, e.g. a jettisoned shield).
  bool starts_inactive = false;
  /// Stagnation-point heating indicator (history column heat_rate_W_m2), or none.
  aero::StagnationHeating heating;

  size_t state_size() const {
    return kind == BodyKind::kRigid6Dof ? kRigidStateSize : kPointStateSize;
  }
};

}  // namespace decel::dynamics
