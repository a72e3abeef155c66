// Whole-run checks of the DCLDYN decelerator model (docs/decelerator.md) against closed forms:
// the snatch of a mass on a linear spring, the Pflanz opening-load factor (docs/references.md) and
// the steady descent rate. Each expectation is computed by hand in the test, never taken from
// the code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "decel/io/deck.h"
#include "decel/sim/memory_history.h"
#include "decel/sim/run.h"
#include "support/run_deck.h"

namespace decel {
namespace {

constexpr double kG0 = 9.80665;

using Out = decel::test_support::DeckRun;
using decel::test_support::Metric;

Out RunText(const std::string& text) { return decel::test_support::RunDeckText(text); }

constexpr auto* S = &test_support::DeckNumber;

// ---------------------------------------------------------------------------------------------
// Snatch (derived; docs/decelerator.md): in vacuum without gravity, a pack ejected at speed u_e
// relative to its vehicle from the vehicle's CG, with no extraction force (F_min = 0) and no
// components, reaches line stretch at relative speed Δv = u_e·(1 + m_pack/m_v) — the vehicle
// (mass m_v after the pack left) recoils by u_e·m_pack/m_v. With snatch fraction 0 the two
// masses then meet the linear spring k: F_peak = Δv·√(k·μ), μ = m_v·m_pack/(m_v + m_pack).
std::string SnatchDeck(double m_total, double pack, double k, double u_e) {
  return R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 0 m/s^2}}
atmosphere: {model: exponential, surface_density: 1e-30 kg/m^3, scale_height: 7000 m}
bodies:
  - name: veh
    type: point_mass
    mass: )yaml" +
         S(m_total) + R"yaml( kg
    initial: {altitude: 1000 m, velocity_ned: [50 m/s, 0 m/s, 0 m/s]}
parachutes:
  - name: chute
    vehicle: veh
    pack_mass: )yaml" +
         S(pack) + R"yaml( kg
    diameter: 5 m
    line_length: 10 m
    connector: {law: linear, k: )yaml" +
         S(k) + R"yaml( N/m}
    deployment: {ejection_speed: )yaml" +
         S(u_e) + R"yaml( m/s}
    stages: [{drag_area: 10 m^2}]
events:
  - {name: go, when: {time: 0.1 s}, body: veh, actions: [{deploy: chute}]}
integrator: {method: dopri5, rtol: 1e-11, atol: 1e-10, max_step: 0.01 s}
output: {interval: 0.01 s}
end_time: 1.5 s
)yaml";
}

TEST(Snatch, PeakForceIsDvTimesSqrtKMu) {
  struct Case {
    double m_total, pack, k, u_e;
  };
  for (const Case& c :
       {Case{1e7, 10.0, 2e4, 20.0}, Case{110.0, 10.0, 2e4, 20.0}, Case{60.0, 20.0, 5e5, 12.0}}) {
    Out o = RunText(SnatchDeck(c.m_total, c.pack, c.k, c.u_e));
    ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
    const double mv = c.m_total - c.pack;
    const double dv = c.u_e * (1.0 + c.pack / mv);
    const double mu = mv * c.pack / (mv + c.pack);
    const double expected = dv * std::sqrt(c.k * mu);
    const double f = Metric(o.r, "chute.snatch_force_N");
    EXPECT_NEAR(f, expected, 0.005 * expected) << "m = " << c.m_total;
    // The same relative speed sets the line-stretch time: 10 m / Δv after the deployment.
    // Tolerance 1e-4 relative, not 1e-9: during payout the engine keeps a small spurious spring
    // force k·δe, δe the elongation the first integration step leaves (at zero separation the
    // payout rate is evaluated as 0; docs/decelerator.md, known limitations).
    EXPECT_NEAR(Metric(o.r, "chute.bag_strip_time_s"), 10.0 / dv, 1e-4 * 10.0 / dv);
    // Quarter period of the spring–mass pair from line stretch to the peak.
    EXPECT_NEAR(Metric(o.r, "chute.snatch_time_s") - Metric(o.r, "chute.line_stretch_time_s"),
                0.5 * std::numbers::pi * std::sqrt(mu / c.k), 1e-4 * std::sqrt(mu / c.k));
  }
}

// ---------------------------------------------------------------------------------------------
// Pflanz (derived; docs/references.md): gravity off, horizontal flight, constant density, drag area
// (CdS)_p·(t/t_f)^j with t_f = n·D0/v_s: X1 = F_peak/((CdS)_p·q_s) in closed form with
// A = 2m/(ρ·(CdS)_p·v_s·t_f) = 2m/(ρ·(CdS)_p·n·D0).
double PflanzX1(double j, double a) {
  if (a <= (j + 2.0) / (j * (j + 1.0))) {
    const double c = (j + 2.0) / (2.0 * (j + 1.0));
    return c * c * std::pow(a * j * (j + 1.0) / (j + 2.0), j / (j + 1.0));
  }
  const double c = 1.0 + 1.0 / (a * (j + 1.0));
  return 1.0 / (c * c);
}

TEST(Pflanz, ClosedFormExampleOfPhysicsMd) {
  // j = 1, A = 1 → 0.4593 (a check of the reference formula itself).
  EXPECT_NEAR(PflanzX1(1.0, 1.0), 0.4593, 5e-5);
}

TEST(Pflanz, PeakForceFactorMatchesClosedForm) {
  // ρ = 1 kg/m³ (scale height 1e9 m: constant to 1e-6 over the run), CdS = 10 m², n = 10,
  // D0 = 4 m: ρ·CdS·n·D0 = 400 kg, so m = 200·A (vehicle + canopy). The canopy (m·1e-4) rides
  // on a stiff, critically damped connector: its lag behind the vehicle, ė = Ḟ/k, changes its
  // dynamic pressure by 2ė/V < 2e-5. The lines are 0.1 mm long so that payout ends within the
  // first step after deployment (see SnatchDeck's note on the payout drift).
  const double rho = 1.0, cds = 10.0, n = 10.0, d0 = 4.0;
  for (double j : {1.0, 2.0, 6.0}) {
    for (double a : {0.1, 1.0, 10.0}) {
      const double m = a * rho * cds * n * d0 / 2.0;
      const double pack = 1e-4 * m;
      const double k = 1e8;
      const double c = 2.0 * std::sqrt(k * pack);
      const std::string deck = R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 0 m/s^2}}
atmosphere: {model: exponential, surface_density: )yaml" +
                               S(rho) + R"yaml( kg/m^3, scale_height: 1e9 m}
bodies:
  - name: veh
    type: point_mass
    mass: )yaml" + S(m) + R"yaml( kg
    initial: {altitude: 1000 m, velocity_ned: [100 m/s, 0 m/s, 0 m/s]}
parachutes:
  - name: chute
    vehicle: veh
    pack_mass: )yaml" + S(pack) +
                               R"yaml( kg
    diameter: )yaml" + S(d0) + R"yaml( m
    line_length: 1e-4 m
    connector: {law: linear, k: )yaml" +
                               S(k) + R"yaml( N/m, damping: )yaml" + S(c) + R"yaml( N*s/m}
    deployment: {ejection_speed: 1 m/s}
    stages:
      - drag_area: )yaml" + S(cds) +
                               R"yaml( m^2
        inflation: {model: growth, fill_constant: )yaml" +
                               S(n) + R"yaml(, exponent: )yaml" + S(j) + R"yaml(}
events:
  - {name: go, when: {time: 0.01 s}, body: veh, actions: [{deploy: chute}]}
integrator: {method: dopri5, rtol: 1e-10, atol: 1e-10, max_step: 1e-3 s}
output: {interval: 1e-4 s}
end_time: 0.7 s
)yaml";
      Out o = RunText(deck);
      ASSERT_NE(o.r.status, sim::RunStatus::kFailed) << o.r.reason;
      const double vs = Metric(o.r, "chute.line_stretch_speed_m_s");
      const auto drag = o.h.Series("chute.drag_N");
      double peak = 0.0;
      for (double f : drag) {
        if (std::isfinite(f)) peak = std::max(peak, f);
      }
      const double x1 = peak / (cds * 0.5 * rho * vs * vs);
      EXPECT_NEAR(x1, PflanzX1(j, a), 1e-3) << "j = " << j << ", A = " << a;
      // The opening-load metric (connector force in stage 0's opening window, docs/outputs.md)
      // is the same peak: the stiff, critically damped riser carries the drag.
      const double xm = Metric(o.r, "chute.peak_opening_force_N") / (cds * 0.5 * rho * vs * vs);
      EXPECT_NEAR(xm, PflanzX1(j, a), 2e-3) << "j = " << j << ", A = " << a;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Steady descent: with the canopy open the system (vehicle + canopy, mass m) falls at
// v = √(2mg/(ρ·CdS)) in constant density; the vehicle has no drag of its own.
TEST(SteadyDescent, RateIsSqrtTwoMgOverRhoCds) {
  const double m = 120.0, rho = 1.1, cds = 40.0;
  const std::string deck = R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: exponential, surface_density: )yaml" +
                           S(rho) + R"yaml( kg/m^3, scale_height: 1e9 m}
bodies:
  - name: veh
    type: point_mass
    mass: )yaml" + S(m) + R"yaml( kg
    initial: {altitude: 3000 m, velocity_ned: [40 m/s, 0 m/s, 0 m/s]}
parachutes:
  - name: chute
    vehicle: veh
    pack_mass: 8 kg
    diameter: 8 m
    line_length: 8 m
    connector: {law: linear, k: 2e5 N/m, damping: 2000 N*s/m}
    deployment: {ejection_speed: 10 m/s}
    stages: [{drag_area: )yaml" +
                           S(cds) + R"yaml( m^2}]
events:
  - {name: go, when: {time: 0.5 s}, body: veh, actions: [{deploy: chute}]}
output: {interval: 0.5 s}
end_time: 120 s
)yaml";
  Out o = RunText(deck);
  ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  const double expected = std::sqrt(2.0 * m * kG0 / (rho * cds));
  const size_t last = o.h.rows() - 1;
  EXPECT_NEAR(o.h.at(last, "veh.v_down_m_s"), expected, 1e-3 * expected);
  EXPECT_NEAR(o.h.at(last, "chute.v_down_m_s"), expected, 1e-3 * expected);
  EXPECT_NEAR(std::abs(o.h.at(last, "veh.v_north_m_s")), 0.0, 1e-3 * expected);
}

}  // namespace
}  // namespace decel
