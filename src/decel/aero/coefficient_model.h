// Body aerodynamics from static coefficients and damping derivatives: force and moment about
// the CG in body axes. Sign conventions, frames and deck keys: docs/aerodynamics.md.
//
// Sources: body and wind axes and the drag/lift resolution are the standard flight-mechanics
// definitions (e.g. Stevens & Lewis, "Aircraft Control and Simulation", ch. 2); the damping
// terms are those of the NESC check cases (NASA/TM-2015-218675, brick: C_l = C_lp·p·b/2V,
// C_m = C_mq·q·c̄/2V, C_n = C_nr·r·b/2V with V clamped at ≥ 0.5 ft/s).
#pragma once

#include <string>

#include "decel/aero/aero_model.h"
#include "decel/aero/coefficient.h"
#include "decel/core/rotation.h"

namespace decel::aero {

/// Which force coefficients the set holds.
enum class ForceAxes {
  kBody,  ///< CA, CY, CN along body axes
  kWind,  ///< CD, CY, CL along wind axes
};

/// How the force and pitching moment are oriented around the body x axis.
enum class Symmetry {
  kNone,          ///< general body: α for pitch (x–z plane), β for sideslip
  kAxisymmetric,  ///< body of revolution about x_B: coefficients act in the α_t plane
};

/// Coefficients of one body. Every member defaults to the constant 0.
///
/// symmetry kNone, body axes (F in body axes):
///   F_x = −q̄·S·CA,  F_y = q̄·S·CY,  F_z = −q̄·S·CN.
/// symmetry kNone, wind axes, with α = atan2(w, u), β = asin(v/V) from v_air_B:
///   x_W = v_air/V, z_W = (−sin α, 0, cos α), y_W = z_W × x_W;
///   F = q̄·S·(−CD·x_W + CY·y_W − CL·z_W)   (lift ⟂ v_air in the body x–z plane, toward −z_B
///   for α = 0; the equivalent body set is CA = CD cos α − CL sin α, CN = CD sin α + CL cos α
///   at β = 0).
/// symmetry kAxisymmetric, with crossflow direction e_c = (0, v, w)/√(v²+w²) (e_c = +z_B when
/// the crossflow vanishes) and α_t = acos(u/V):
///   body axes:  F = q̄·S·(−CA·x_B − CN·e_c)   (normal force opposes the crossflow);
///   wind axes:  F = q̄·S·(−CD·v_air/V + CL·(sin α_t·x_B − cos α_t·e_c));
///   pitching:   M += q̄·S·c̄·Cm·(e_c × x_B)   (Cm < 0 for α_t > 0 restores α_t → 0);
///   CY and Cn must be zero, and tables may depend only on mach and alpha_total.
/// Moments (either symmetry) in body axes, about the moment reference point:
///   L = q̄·S·b·(Cl + Clp·p·b/2V'),
///   M = q̄·S·c̄·(Cm + Cmq·q·c̄/2V'),
///   N = q̄·S·b·(Cn + Cnr·r·b/2V')
///   (for kAxisymmetric the static Cm term is the α_t-plane term above, Cm_q still uses q),
///   with (p, q, r) = AeroInput::w_air_B and V' = max(AeroInput::speed, min_speed).
/// Moment about the CG: M_CG = M_ref + r_ref × F, r_ref = moment_reference_B.
struct CoefficientSet {
  ForceAxes axes = ForceAxes::kWind;
  Symmetry symmetry = Symmetry::kNone;
  Coefficient axial;          ///< CA [-], body axes only
  Coefficient normal;         ///< CN [-], body axes only
  Coefficient drag;           ///< CD [-], wind axes only
  Coefficient lift;           ///< CL [-], wind axes only
  Coefficient side;           ///< CY [-], along +y_B (body axes) or +y_W (wind axes)
  Coefficient roll;           ///< Cl [-], rolling moment about +x_B, reference length b
  Coefficient pitch;          ///< Cm [-], pitching moment about +y_B (or e_c × x_B), length c̄
  Coefficient yaw;            ///< Cn [-], yawing moment about +z_B, reference length b
  Coefficient roll_damping;   ///< Clp [1/rad]
  Coefficient pitch_damping;  ///< Cmq [1/rad]
  Coefficient yaw_damping;    ///< Cnr [1/rad]
  double min_speed = 0.1524;  ///< V floor of the damping terms [m/s] (0.5 ft/s, NESC brick)
  Vec3 moment_reference_B = Vec3::Zero();  ///< point the moments refer to, from the CG [m]
};

/// AeroModel over a CoefficientSet. Immutable and thread-safe; Evaluate never allocates.
class CoefficientAeroModel final : public AeroModel {
 public:
  /// Throws std::invalid_argument if the set mixes body and wind force coefficients, if
  /// min_speed is not positive, or if an axisymmetric set has CY, Cn, or a table over α or β.
  explicit CoefficientAeroModel(CoefficientSet set);

  /// Fills force_B, moment_B (about the CG) and out_of_range (true when any table was
  /// evaluated outside its breakpoints). `in` must be consistent: speed, alpha, beta and
  /// alpha_total as ComputeAirAngles gives them from v_air_B.
  void Evaluate(const AeroInput& in, const AeroReference& ref, AeroOutput* out) const override;
  std::string name() const override { return "coefficients"; }

  const CoefficientSet& coefficients() const { return set_; }

 private:
  CoefficientSet set_;
  /// Wind axes, no symmetry, and every coefficient but CD the constant +0 with the moments
  /// referred to the CG: a point mass's usual set. Evaluate then takes a shortcut for a flow
  /// along +x_B (a point mass's) that gives the general path's bits.
  bool drag_only_ = false;
};

}  // namespace decel::aero
