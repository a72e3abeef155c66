#include "decel/aero/coefficient_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace decel::aero {
namespace {

void CheckAxisymmetricTable(const Coefficient& c, const char* symbol) {
  for (size_t i = 0; i < c.num_variables(); ++i) {
    const FlowVariable v = c.variable(i);
    if (v == FlowVariable::kAlpha || v == FlowVariable::kBeta) {
      throw std::invalid_argument(fmt::format(
          "{}: a table over '{}' is not allowed with axisymmetric symmetry (use mach and "
          "alpha_total)",
          symbol, FlowVariableName(v)));
    }
  }
}

}  // namespace

CoefficientAeroModel::CoefficientAeroModel(CoefficientSet set) : set_(std::move(set)) {
  if (!(set_.min_speed > 0.0) || !std::isfinite(set_.min_speed)) {
    throw std::invalid_argument(
        fmt::format("min_speed must be positive and finite, got {} m/s", set_.min_speed));
  }
  if (set_.axes == ForceAxes::kBody && !(set_.drag.is_zero() && set_.lift.is_zero())) {
    throw std::invalid_argument("body-axis coefficients (CA, CN) cannot be mixed with CD or CL");
  }
  if (set_.axes == ForceAxes::kWind && !(set_.axial.is_zero() && set_.normal.is_zero())) {
    throw std::invalid_argument("wind-axis coefficients (CD, CL) cannot be mixed with CA or CN");
  }
  if (set_.symmetry == Symmetry::kAxisymmetric) {
    if (!set_.side.is_zero() || !set_.yaw.is_zero()) {
      throw std::invalid_argument(
          "an axisymmetric set takes no CY or Cn: the normal force and Cm act in the plane of "
          "the total angle of attack");
    }
    const std::pair<const Coefficient*, const char*> all[] = {
        {&set_.axial, "CA"},         {&set_.normal, "CN"},         {&set_.drag, "CD"},
        {&set_.lift, "CL"},          {&set_.roll, "Cl"},           {&set_.pitch, "Cm"},
        {&set_.roll_damping, "Clp"}, {&set_.pitch_damping, "Cmq"}, {&set_.yaw_damping, "Cnr"}};
    for (const auto& [c, symbol] : all) CheckAxisymmetricTable(*c, symbol);
  }
  // +0 exactly: a −0 constant would change the sign of a zero component below.
  auto plus_zero = [](const Coefficient& c) { return c.is_zero() && !std::signbit(c.constant()); };
  drag_only_ =
      set_.axes == ForceAxes::kWind && set_.symmetry == Symmetry::kNone && plus_zero(set_.lift) &&
      plus_zero(set_.side) && plus_zero(set_.roll) && plus_zero(set_.pitch) &&
      plus_zero(set_.yaw) && plus_zero(set_.roll_damping) && plus_zero(set_.pitch_damping) &&
      plus_zero(set_.yaw_damping) && set_.moment_reference_B == Vec3::Zero() &&
      !std::signbit(set_.moment_reference_B.x()) && !std::signbit(set_.moment_reference_B.y()) &&
      !std::signbit(set_.moment_reference_B.z());
}

void CoefficientAeroModel::Evaluate(const AeroInput& in, const AeroReference& ref,
                                    AeroOutput* out) const {
  bool oor = false;
  const double qs = in.qbar * ref.area;
  const Vec3& v = in.v_air_B;
  // Drag only, flow along +x_B (u > 0, v = w = +0) and a finite q̄S ≥ 0: the general path's
  // frame is x_W = (1, +0, +0), y_W = (+0, 1, −0), z_W = (−0, +0, 1) (|v| = sqrt(u²) = u
  // exactly while u² is a normal number), and its moments are all +0 (each term is +0, and
  // +0 + ±0 = +0). The same operations on the same operands, without the square roots,
  // divisions and cross products.
  if (drag_only_ && v.x() > 0.0 && v.y() == 0.0 && v.z() == 0.0 && !std::signbit(v.y()) &&
      !std::signbit(v.z()) && v.x() * v.x() >= std::numeric_limits<double>::min() &&
      v.x() * v.x() <= std::numeric_limits<double>::max() && qs >= 0.0 &&
      qs <= std::numeric_limits<double>::max() && std::isfinite(ref.span) &&
      std::isfinite(ref.length) && ref.span >= 0.0 && ref.length >= 0.0 && in.w_air_B.allFinite()) {
    const double mcd = -set_.drag.Evaluate(in, &oor);
    const double cy = 0.0, cl = 0.0;
    const Vec3 force((mcd * 1.0 + cy * 0.0) - cl * -0.0, (mcd * 0.0 + cy * 1.0) - cl * 0.0,
                     (mcd * 0.0 + cy * -0.0) - cl * 1.0);
    if (std::isfinite(mcd * qs)) {  // else the general path (NaN moments from 0 × ∞)
      out->force_B = force * qs;
      out->moment_B = Vec3::Zero();
      out->out_of_range = oor;
      return;
    }
    oor = false;
  }
  const double speed = v.norm();
  Vec3 force;
  Vec3 moment;

  if (set_.symmetry == Symmetry::kNone) {
    if (set_.axes == ForceAxes::kBody) {
      // Body-axis force coefficients: F = q̄S(−CA, CY, −CN).
      force = Vec3(-set_.axial.Evaluate(in, &oor), set_.side.Evaluate(in, &oor),
                   -set_.normal.Evaluate(in, &oor));
    } else {
      // Wind axes (Stevens & Lewis ch. 2): x_W along v_air, z_W = (−sin α, 0, cos α) in the body
      // x–z plane, y_W = z_W × x_W; F = q̄S(−CD x_W + CY y_W − CL z_W).
      const Vec3 x_w = speed > 0.0 ? Vec3(v / speed) : Vec3::UnitX();
      const double uw = std::sqrt(v.x() * v.x() + v.z() * v.z());
      const double cos_a = uw > 0.0 ? v.x() / uw : 1.0;
      const double sin_a = uw > 0.0 ? v.z() / uw : 0.0;
      const Vec3 z_w(-sin_a, 0.0, cos_a);
      const Vec3 y_w = z_w.cross(x_w);
      force = -set_.drag.Evaluate(in, &oor) * x_w + set_.side.Evaluate(in, &oor) * y_w -
              set_.lift.Evaluate(in, &oor) * z_w;
    }
    moment =
        Vec3(ref.span * set_.roll.Evaluate(in, &oor), ref.length * set_.pitch.Evaluate(in, &oor),
             ref.span * set_.yaw.Evaluate(in, &oor));
  } else {
    // Body of revolution: the force lies in the plane of x_B and v_air (total angle of attack
    // plane); e_c is the unit crossflow direction, +z_B when there is no crossflow.
    const double vc = std::sqrt(v.y() * v.y() + v.z() * v.z());
    const Vec3 e_c = vc > 0.0 ? Vec3(0.0, v.y() / vc, v.z() / vc) : Vec3::UnitZ();
    if (set_.axes == ForceAxes::kBody) {
      force = -set_.axial.Evaluate(in, &oor) * Vec3::UnitX() - set_.normal.Evaluate(in, &oor) * e_c;
    } else {
      const Vec3 x_w = speed > 0.0 ? Vec3(v / speed) : Vec3::UnitX();
      const double cos_t = speed > 0.0 ? v.x() / speed : 1.0;
      const double sin_t = speed > 0.0 ? vc / speed : 0.0;
      const Vec3 lift_dir = sin_t * Vec3::UnitX() - cos_t * e_c;
      force = -set_.drag.Evaluate(in, &oor) * x_w + set_.lift.Evaluate(in, &oor) * lift_dir;
    }
    // Cm about e_c × x_B = (0, e_c.z, −e_c.y): +y_B for a pure positive α.
    const double cm = ref.length * set_.pitch.Evaluate(in, &oor);
    moment = Vec3(ref.span * set_.roll.Evaluate(in, &oor), cm * e_c.z(), -cm * e_c.y());
  }

  // Damping derivatives (NASA/TM-2015-218675 brick): C_l += C_lp·p·b/2V' etc., V' ≥ min_speed.
  const Vec3& w = in.w_air_B;
  const double inv_2v = 0.5 / std::max(in.speed, set_.min_speed);
  moment.x() += ref.span * set_.roll_damping.Evaluate(in, &oor) * w.x() * ref.span * inv_2v;
  moment.y() += ref.length * set_.pitch_damping.Evaluate(in, &oor) * w.y() * ref.length * inv_2v;
  moment.z() += ref.span * set_.yaw_damping.Evaluate(in, &oor) * w.z() * ref.span * inv_2v;

  force *= qs;
  moment *= qs;
  // Transfer from the moment reference point to the CG: M_CG = M_ref + r_ref × F.
  moment += set_.moment_reference_B.cross(force);

  out->force_B = force;
  out->moment_B = moment;
  out->out_of_range = oor;
}

}  // namespace decel::aero
