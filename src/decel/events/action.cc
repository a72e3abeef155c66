#include "decel/events/action.h"

#include <fmt/format.h>

namespace decel::events {

std::string SetMassPropertiesAction::Describe() const {
  return fmt::format("set mass of {} to {} kg", body_name_, mp_.mass);
}

void JettisonMassAction::Apply(const dynamics::System& sys, double, double*,
                               dynamics::DiscreteState& d, ActionEffect*) const {
  dynamics::MassProperties& mp = d.mass[body_];
  const double m1 = mp.mass - mass_;
  if (!(m1 > 0.0)) return;
  dynamics::MassProperties out;
  std::string err;
  // Same radii of gyration: I' = I·m'/m.
  const bool point = sys.body(body_).kind == dynamics::BodyKind::kPointMass3Dof;
  if (dynamics::MassProperties::Make(m1, mp.inertia * (m1 / mp.mass), point, &out, &err)) {
    mp = out;
  }
}

std::string JettisonMassAction::Describe() const {
  return fmt::format("jettison {} kg from {}", mass_, body_name_);
}

}  // namespace decel::events
