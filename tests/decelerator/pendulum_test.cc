// Issue 4's pendulum check of the POST2 multi-body parachute (Huygens paper §III.A; docs/huygens.md
// "Further checks"): a rigid payload hanging on a triple bridle below a canopy in steady
// descent, released off-vertical, swings with the small-angle period of a physical pendulum
// about the confluence point,
//   T = 2π·√((I + m·d²)/(m·g·d))
// (the compound pendulum: (I + m·d²)·θ̈ = −m·g·d·sin θ, the parallel-axis theorem for the
// moment of inertia about the pivot),
// with m the payload mass, d the distance from the confluence point to its CG and I its moment
// of inertia about the swing axis through the CG; with I → 0 it is the simple pendulum 2π√(d/g).
//
// Set-up and assumptions (each neglected effect with its size for these numbers):
// - Pivot. The canopy (M = 1e7 kg = 1e5·m, inertia 1e9 kg·m², drag only: CD = 1 in wind axes
//   on the reference area, so its force is along its own air-relative velocity whatever its
//   attitude; no lift, no moment, no damping) starts at its steady descent speed for the whole
//   weight, (M + m)·g = ½ρV²·CD·S, so the confluence point descends at constant velocity: an
//   unaccelerated pivot, and the pendulum sees g exactly. The swing pulls the confluence point
//   sideways with ≈ m·g·θ ≈ 50 N; the canopy's lateral speed is then ≈ m·g·θ/(M·ω) ≈ 3e-6 m/s
//   (checked below 1e-5 m/s; the payload's swing speed is ≈ 0.2–0.3 m/s), its rotation about
//   its CG (lever ℓ = 10 m, J = 1e9 kg·m²) moves the confluence point by ≈ ℓ²·m·g·θ/(J·ω²)
//   ≈ 1e-6 m: the pendulum's correction to T from the moving pivot is O(m/M) = 1e-5.
// - Environment. Flat planet, constant g = 9.80665 m/s², no rotation, no wind; exponential air
//   with a 1e12 m scale height: ρ changes by 1e-9 relative over the ≈ 400 m of descent (the drag
//   balance holds to that). The payload has no aerodynamics.
// - Rigid bridle. Three spring-damper legs (k = 1e6 N/m, c = 1e4 N·s/m each) from 0.5 m off
//   the payload's axis to the confluence point d above the CG; taut, they fix the confluence
//   point in the payload's axes, which is then a frictionless spherical joint (the legs meet
//   at one point, so they exert no moment about it). The legs start at their rest lengths and
//   stretch statically by m·g/(3k·cos²β) ≈ 0.35 mm, i.e. d grows by 0.7–1.8e-4 relative and T
//   by 0.3–0.8e-4; the start-up bounce (axial mode ≈ 165 rad/s, damping ratio ≈ 0.8) dies out
//   within 0.1 s and the first 2 s are skipped. The leg dampers act only on leg stretch rates,
//   which a rigid swing does not produce: the swing's own damping is second order (the
//   amplitude loss over the run, measured ≈ 1e-4, is checked below 1 %; a damping ratio
//   ζ ≈ 1e-4/(2π·10) shifts T by ζ²/2 ≈ 1e-12). The lateral compliance of the tripod under the
//   swing's small lateral pivot reaction (≈ m·g·θ·I/(I + m·d²)) is ≈ 1e-5 m.
// - Amplitude. θ0 = 3°: the finite-amplitude correction T(θ0)/T − 1 ≈ θ0²/16 = 1.7e-4.
// - Measurement. The swing angle is the payload's pitch (the payload hangs with body z down and
//   swings about body y, so the 3-2-1 pitch is the swing angle, far from the Euler
//   singularity); zero crossings are interpolated linearly in the 0.01 s history (error
//   ≪ 1e-4 s per crossing near θ = 0, where θ is nearly linear); the period is twice the mean
//   spacing of the crossings after 2 s, over ≥ 8 periods.
// The tests ask for the issue's 1 % against the small-angle formula, and, with the two known
// corrections (amplitude θ0²/16; d lengthened by the static leg stretch m·g/(3k·cos²β)), for
// 1e-4: the remaining neglected effects (moving pivot, tripod compliance, dampers, history
// interpolation, integrator) are each ≲ 2e-5.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "decel/io/deck.h"
#include "decel/sim/memory_history.h"
#include "decel/sim/run.h"
#include "support/run_deck.h"

namespace decel {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.80665;          // m/s²
constexpr double kRho0 = 1.2;           // kg/m³
constexpr double kScaleHeight = 1e12;   // m
constexpr double kPayloadMass = 100.0;  // kg
constexpr double kCanopyMass = 1e7;     // kg (1e5 × the payload)
constexpr double kCanopyArea = 1.0e6;   // m², CA = 1
constexpr double kLineLength = 10.0;    // m, confluence point to the canopy CG
constexpr double kAltitude = 10000.0;   // m, payload CG at t = 0
constexpr double kLegStiffness = 1e6;   // N/m, each bridle leg (written in the deck)

struct Pendulum {
  double d;         // confluence point to payload CG [m]
  double inertia;   // payload moment of inertia about every body axis through the CG [kg·m²]
  double theta0;    // initial swing angle [deg]
  double end_time;  // s
};

// The deck of one pendulum: payload (no aerodynamics) hanging body-z-down from the confluence
// point (0, 0, −d), tilted by θ0 about body y; canopy deployed at the start, fully open.
std::string PendulumDeck(const Pendulum& p) {
  const double th = p.theta0 * kPi / 180.0;
  // The canopy CG starts ℓ above the confluence point, which is d·cos θ0 above the payload.
  const double h_canopy = kAltitude + p.d * std::cos(th) + kLineLength;
  const double rho = kRho0 * std::exp(-h_canopy / kScaleHeight);
  const double v0 = std::sqrt(2.0 * (kCanopyMass + kPayloadMass) * kG / (rho * kCanopyArea));
  return fmt::format(R"yaml(
planet: {{shape: flat, gravity: {{model: constant, g: 9.80665 m/s^2}}}}
atmosphere: {{model: exponential, surface_density: 1.2 kg/m^3, scale_height: 1e12 m}}
bodies:
  - name: payload
    mass: {mass:.17g} kg                  # the deck mass includes the pack
    inertia: {{xx: {i:.17g} kg*m^2, yy: {i:.17g} kg*m^2, zz: {i:.17g} kg*m^2}}
    initial:
      altitude: {alt} m
      velocity_ned: [0 m/s, 0 m/s, {v0:.17g} m/s]
      attitude: {{yaw: 0 deg, pitch: {th0:.17g} deg, roll: 0 deg}}
parachutes:
  - name: chute
    model: multibody
    vehicle: payload
    deployed_at_start: true
    attach: [0 m, 0 m, {neg_d:.17g} m]
    pack_mass: {pack:.17g} kg
    diameter: 1100 m
    line_length: {ell} m
    connector: {{law: linear, k: 1e6 N/m}}
    bridle:
      law: {{law: spring_damper, k: {k:.17g} N/m, damping: 1e4 N*s/m}}
      legs: [[0.5 m, 0 m, -0.5 m], [-0.25 m, 0.43301270189221935 m, -0.5 m],
             [-0.25 m, -0.43301270189221935 m, -0.5 m]]
    stages:
      - {{drag_area: {area:.17g} m^2, inflation: {{model: instant}}}}
    canopy:
      inertia: {{xx: 1e9 kg*m^2, yy: 1e9 kg*m^2, zz: 1e9 kg*m^2}}
      reference: {{area: {area:.17g} m^2, length: 1100 m}}
      aero: {{axes: wind, CD: 1.0}}
integrator: {{method: dopri5, rtol: 1e-10, atol: 1e-9, max_step: 0.05 s}}
output: {{interval: 0.01 s}}
end_time: {end} s
)yaml",
                     fmt::arg("mass", kCanopyMass + kPayloadMass), fmt::arg("i", p.inertia),
                     fmt::arg("alt", kAltitude), fmt::arg("v0", v0), fmt::arg("th0", p.theta0),
                     fmt::arg("neg_d", -p.d), fmt::arg("pack", kCanopyMass),
                     fmt::arg("ell", kLineLength), fmt::arg("area", kCanopyArea),
                     fmt::arg("end", p.end_time), fmt::arg("k", kLegStiffness));
}

struct Swing {
  double period = std::nan("");          // s
  double periods = 0.0;                  // number of periods measured
  double amplitude_first = 0.0;          // largest |θ| in the first measured period [deg]
  double amplitude_last = 0.0;           // largest |θ| in the last measured period [deg]
  double canopy_horizontal_speed = 0.0;  // largest over the run [m/s]
  double max_leg_force = 0.0;            // N
};

Swing Measure(const Pendulum& p) {
  const auto o = test_support::RunDeckText(PendulumDeck(p), "pendulum.yaml");
  Swing s;
  EXPECT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  const sim::MemoryHistory& h = o.h;
  const size_t col = h.Column("payload.pitch_deg");
  std::vector<double> crossings;
  constexpr double kSkip = 2.0;  // s: the start-up transient of the legs
  for (size_t r = 1; r < h.rows(); ++r) {
    const double t0 = h.at(r - 1, 0), t1 = h.at(r, 0);
    const double a0 = h.at(r - 1, col), a1 = h.at(r, col);
    const double vn = std::hypot(h.at(r, "chute.v_north_m_s"), h.at(r, "chute.v_east_m_s"));
    s.canopy_horizontal_speed = std::max(s.canopy_horizontal_speed, vn);
    for (int i = 1; i <= 3; ++i) {
      s.max_leg_force = std::max(s.max_leg_force, h.at(r, fmt::format("chute_leg{}.force_N", i)));
    }
    if (t0 < kSkip) continue;
    if ((a0 < 0.0) != (a1 < 0.0)) crossings.push_back(t0 + (t1 - t0) * a0 / (a0 - a1));
  }
  if (crossings.size() < 3) {
    ADD_FAILURE() << "only " << crossings.size() << " zero crossings";
    return s;
  }
  const double n = static_cast<double>(crossings.size() - 1);
  s.period = 2.0 * (crossings.back() - crossings.front()) / n;
  s.periods = n / 2.0;
  const double first_end = crossings.front() + s.period;
  const double last_start = crossings.back() - s.period;
  for (size_t r = 0; r < h.rows(); ++r) {
    const double t = h.at(r, 0), a = std::abs(h.at(r, col));
    if (t >= crossings.front() && t <= first_end)
      s.amplitude_first = std::max(s.amplitude_first, a);
    if (t >= last_start && t <= crossings.back()) s.amplitude_last = std::max(s.amplitude_last, a);
  }
  return s;
}

double PhysicalPendulumPeriod(double d, double inertia) {
  return 2.0 * kPi * std::sqrt((inertia + kPayloadMass * d * d) / (kPayloadMass * kG * d));
}

// The same with the finite-amplitude term (T(θ0) = T·(2/π)·K(sin(θ0/2)) = T·(1 + θ0²/16 +
// 11·θ0⁴/3072 + ...), K the complete elliptic integral of the first kind) and d lengthened by the
// legs' static stretch: each of the three legs (from 0.5 m off the axis at z = −0.5 m to the
// confluence point, angle β to the axis) carries m·g/(3·cos β) and stretches by that over k, which
// lowers the CG by m·g/(3k·cos²β).
double CorrectedPeriod(const Pendulum& p) {
  const double leg = std::hypot(p.d - 0.5, 0.5);
  const double cos_beta = (p.d - 0.5) / leg;
  const double d = p.d + kPayloadMass * kG / (3.0 * kLegStiffness * cos_beta * cos_beta);
  const double th = p.theta0 * kPi / 180.0;
  return PhysicalPendulumPeriod(d, p.inertia) * (1.0 + th * th / 16.0);
}

void ExpectPivotAndSwing(const Swing& s) {
  EXPECT_GE(s.periods, 8.0);
  // The pivot: the canopy's horizontal speed is of order (m/M) × the payload's ≈ 0.2 m/s.
  EXPECT_LT(s.canopy_horizontal_speed, 1e-5);
  // The legs carry the payload's weight, shared by three (m·g/3 ≈ 327 N), plus the swing.
  EXPECT_GT(s.max_leg_force, kPayloadMass * kG / 3.0);
  // A rigid swing is not damped by the legs' dampers: the amplitude stays within 1 %.
  EXPECT_NEAR(s.amplitude_last / s.amplitude_first, 1.0, 1e-2);
  EXPECT_NEAR(s.amplitude_first, 3.0, 0.05);
}

// Two configurations far apart (T = 2.908 s and 4.662 s): a period that did not depend on the
// length and the inertia as the formula says could not pass both.
TEST(Pendulum, PhysicalPendulumPeriodAboutTheConfluencePoint) {
  const Pendulum a{2.0, 20.0, 3.0, 34.0};
  const Pendulum b{5.0, 200.0, 3.0, 45.0};
  const double ta = PhysicalPendulumPeriod(a.d, a.inertia);
  const double tb = PhysicalPendulumPeriod(b.d, b.inertia);
  ASSERT_GT(tb / ta, 1.5);
  const Swing sa = Measure(a);
  const Swing sb = Measure(b);
  EXPECT_NEAR(sa.period / ta, 1.0, 1e-2) << "measured " << sa.period << " s, analytic " << ta;
  EXPECT_NEAR(sb.period / tb, 1.0, 1e-2) << "measured " << sb.period << " s, analytic " << tb;
  EXPECT_NEAR(sa.period / CorrectedPeriod(a), 1.0, 1e-4);
  EXPECT_NEAR(sb.period / CorrectedPeriod(b), 1.0, 1e-4);
  ExpectPivotAndSwing(sa);
  ExpectPivotAndSwing(sb);
  // The inertia matters: the same 5 m pendulum as a point mass would swing at 4.486 s, 3.9 %
  // faster than the measured period.
  EXPECT_GT(sb.period / (2.0 * kPi * std::sqrt(b.d / kG)), 1.02);
}

// The point-mass limit: I = 1e-3·m·d² (T is then 5e-4 above 2π√(d/g)).
TEST(Pendulum, PointMassLimitIsTheSimplePendulum) {
  const Pendulum p{3.0, 1e-3 * kPayloadMass * 3.0 * 3.0, 3.0, 36.0};
  const double t_simple = 2.0 * kPi * std::sqrt(p.d / kG);
  const Swing s = Measure(p);
  EXPECT_NEAR(s.period / t_simple, 1.0, 1e-2)
      << "measured " << s.period << " s, 2π√(d/g) " << t_simple;
  EXPECT_NEAR(s.period / CorrectedPeriod(p), 1.0, 1e-4);
  ExpectPivotAndSwing(s);
}

// `deployed_at_start`: at t = 0 the canopy is at line stretch behind the vehicle, the legs at
// their rest lengths (zero force), the canopy moving with the vehicle, its mass off the
// vehicle's, fully open (instant inflation) from t = 0.
TEST(Pendulum, DeployedAtStartPlacesTheCanopyAtLineStretch) {
  Pendulum p{2.0, 20.0, 3.0, 0.5};
  const auto o = test_support::RunDeckText(PendulumDeck(p), "pendulum.yaml");
  ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  const sim::MemoryHistory& h = o.h;
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(h.at(0, fmt::format("chute_leg{}.force_N", i)), 0.0);
  }
  EXPECT_DOUBLE_EQ(h.at(0, "payload.mass_kg"), kPayloadMass);
  EXPECT_DOUBLE_EQ(h.at(0, "chute.mass_kg"), kCanopyMass);
  EXPECT_DOUBLE_EQ(h.at(0, "chute.drag_area_m2"), kCanopyArea);
  EXPECT_DOUBLE_EQ(h.at(0, "chute.v_down_m_s"), h.at(0, "payload.v_down_m_s"));
  // Canopy CG ℓ above the confluence point, which is d·cos θ0 above the payload's CG.
  EXPECT_NEAR(h.at(0, "chute.altitude_m") - h.at(0, "payload.altitude_m"),
              kLineLength + p.d * std::cos(p.theta0 * kPi / 180.0), 1e-9);
  // Deployed at t = 0 without a line stretch: the line-stretch and snatch metrics are null,
  // each with its reason (docs/outputs.md "Parachute metrics").
  EXPECT_EQ(test_support::Metric(o.r, "chute.deploy_time_s"), 0.0);
  for (const char* m : {"chute.line_stretch_time_s", "chute.line_stretch_speed_m_s",
                        "chute.snatch_force_N", "chute.snatch_energy_J"}) {
    EXPECT_TRUE(std::isnan(test_support::Metric(o.r, m))) << m;
    EXPECT_NE(test_support::MetricNullReason(o.r, m).find("deployed_at_start"), std::string::npos)
        << m;
  }
}

TEST(Pendulum, DeployedAtStartNeedsAFillTimer) {
  std::string text = PendulumDeck({2.0, 20.0, 3.0, 1.0});
  const std::string instant = "inflation: {model: instant}";
  text.replace(text.find(instant), instant.size(), "inflation: {model: growth, fill_constant: 8}");
  const std::string msg = test_support::DeckErrors(text, "pendulum.yaml");
  EXPECT_NE(msg.find("pendulum.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("deployed_at_start"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fill_time"), std::string::npos) << msg;
}

}  // namespace
}  // namespace decel
