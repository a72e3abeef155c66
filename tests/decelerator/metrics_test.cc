// The parachute metrics of docs/outputs.md "Parachute metrics" on decks whose answers are known
// in closed form: a reefed canopy's per-stage opening loads, a canopy that starts open in
// equilibrium (no line stretch, no snatch, no opening, steady descent at once), and the keys a
// simple canopy that starts open does not need. Every expected value is derived here.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/run_deck.h"

namespace decel {
namespace {

using test_support::Metric;
using test_support::MetricNullReason;
using test_support::RunDeckText;

constexpr double kG0 = 9.80665;

constexpr auto* S = &test_support::DeckNumber;

// A horizontal drag-only flight without gravity at constant density keeps its altitude, and
// its speed obeys m·dV/dt = −½ρ·A(t)·V², so 1/V(t) = 1/V0 + (ρ/2m)·∫A dt exactly. A simple
// canopy that starts open (its drag is the connector force) with two growth stages,
// A(t) = A0·t/t0 to t0, then A0 to the disreef at t_d, then A0 + (A1 − A0)·(t − t_d)/t1: its
// largest force in each stage's opening window is at that stage's full open, where the area
// stops growing and the speed keeps falling: F_k = ½ρ·V(t_fo,k)²·A_k. (The force rises while
// Ȧ > ρ·A²·V/m, true throughout for this mass: the Pflanz peak before full open of a light
// vehicle is loads_test's.)
TEST(MetricDefinitions, ReefedStagesOpeningLoadsAreAtFullOpen) {
  const double m = 5e4, v0 = 80.0, a0 = 4.0, a1 = 20.0, t0 = 2.0, td = 3.0, t1 = 1.0;
  const double h = 1000.0, scale = 1e9;
  const double rho = std::exp(-h / scale);  // exponential air, 1 kg/m³ at the surface
  const std::string deck = R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 0 m/s^2}}
atmosphere: {model: exponential, surface_density: 1 kg/m^3, scale_height: )yaml" +
                           S(scale) + R"yaml( m}
bodies:
  - name: veh
    type: point_mass
    mass: )yaml" + S(m) + R"yaml( kg
    initial: {altitude: )yaml" +
                           S(h) + R"yaml( m, velocity_ned: [)yaml" + S(v0) +
                           R"yaml( m/s, 0 m/s, 0 m/s]}
parachutes:
  - name: chute
    model: simple
    vehicle: veh
    deployed_at_start: true
    stages:
      - {drag_area: )yaml" +
                           S(a0) + R"yaml( m^2, inflation: {model: growth, fill_time: )yaml" +
                           S(t0) + R"yaml( s}, disreef_after: )yaml" + S(td) + R"yaml( s}
      - {drag_area: )yaml" +
                           S(a1) + R"yaml( m^2, inflation: {model: growth, fill_time: )yaml" +
                           S(t1) +
                           R"yaml( s}}
integrator: {method: dopri5, rtol: 1e-11, atol: 1e-10, max_step: 0.05 s}
output: {interval: 0.1 s}
end_time: 8 s
)yaml";
  const auto o = RunDeckText(deck);
  ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  auto speed = [&](double integral_of_area) {
    return 1.0 / (1.0 / v0 + rho / (2.0 * m) * integral_of_area);
  };
  const double v_fo0 = speed(a0 * t0 / 2.0);
  const double v_fo1 = speed(a0 * t0 / 2.0 + a0 * (td - t0) + a0 * t1 + 0.5 * (a1 - a0) * t1);
  const double f0 = 0.5 * rho * v_fo0 * v_fo0 * a0, f1 = 0.5 * rho * v_fo1 * v_fo1 * a1;
  EXPECT_NEAR(Metric(o.r, "chute.stage0_opening_force_N"), f0, 1e-7 * f0);
  EXPECT_NEAR(Metric(o.r, "chute.stage0_opening_time_s"), t0, 1e-7);
  EXPECT_NEAR(Metric(o.r, "chute.stage1_opening_force_N"), f1, 1e-7 * f1);
  EXPECT_NEAR(Metric(o.r, "chute.stage1_opening_time_s"), td + t1, 1e-7);
  // The peak opening load is the larger stage's; the stage peaks span the whole stage (the
  // same here, the force falling after each full open).
  const double fmax = std::max(f0, f1);
  EXPECT_NEAR(Metric(o.r, "chute.peak_opening_force_N"), fmax, 1e-7 * fmax);
  EXPECT_NEAR(Metric(o.r, "chute.stage0_peak_force_N"), f0, 1e-7 * f0);
  EXPECT_NEAR(Metric(o.r, "chute.full_open_time_s"), td + t1, 1e-9);
  // Started open: no line stretch, so no snatch; no gravity, so no steady descent.
  EXPECT_TRUE(std::isnan(Metric(o.r, "chute.snatch_force_N")));
  EXPECT_NE(MetricNullReason(o.r, "chute.snatch_force_N").find("deployed_at_start"),
            std::string::npos);
  EXPECT_TRUE(std::isnan(Metric(o.r, "chute.steady_descent_rate_m_s")));
  EXPECT_FALSE(MetricNullReason(o.r, "chute.steady_descent_rate_m_s").empty());
}

// The issue's case: 100 kg under (CdS) = 20 m² from the start, here at its equilibrium speed
// v = √(2mg/(ρ·CdS)) in constant density. The canopy that starts open needs no pack, lines or
// connector; it has no snatch and no opening, and it is in steady descent at once.
TEST(MetricDefinitions, OpenAtStartInEquilibriumIsSteadyAtOnce) {
  const double m = 100.0, cds = 20.0, rho = 1.2;
  const double v = std::sqrt(2.0 * m * kG0 / (rho * cds));
  const std::string deck = R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: exponential, surface_density: )yaml" +
                           S(rho) + R"yaml( kg/m^3, scale_height: 1e12 m}
bodies:
  - name: payload
    type: point_mass
    mass: )yaml" + S(m) + R"yaml( kg
    initial: {altitude: 0.5 m, velocity_ned: [0 m/s, 0 m/s, )yaml" +
                           S(v) + R"yaml( m/s]}
parachutes:
  - name: main
    model: simple
    vehicle: payload
    deployed_at_start: true
    stages: [{drag_area: )yaml" +
                           S(cds) +
                           R"yaml( m^2, inflation: {model: instant}}]
end_time: 60 s
)yaml";
  const auto o = RunDeckText(deck);
  ASSERT_NE(o.r.status, sim::RunStatus::kFailed) << o.r.reason;
  for (const char* k : {"main.line_stretch_time_s", "main.bag_strip_time_s", "main.snatch_force_N",
                        "main.snatch_energy_J", "main.altitude_lost_to_steady_descent_m"}) {
    EXPECT_TRUE(std::isnan(Metric(o.r, k))) << k;
    EXPECT_NE(MetricNullReason(o.r, k).find("deployed_at_start"), std::string::npos) << k;
  }
  for (const char* k : {"main.stage0_opening_force_N", "main.peak_opening_force_N"}) {
    EXPECT_TRUE(std::isnan(Metric(o.r, k))) << k;
    EXPECT_NE(MetricNullReason(o.r, k).find("no opening"), std::string::npos) << k;
  }
  // The weight it hangs from (the only force it ever carries) is its peak.
  EXPECT_NEAR(Metric(o.r, "main.peak_force_N"), m * kG0, 1e-6 * m * kG0);
  // Steady at once: on the first step, at the equilibrium speed.
  const double ts = Metric(o.r, "main.steady_descent_time_s");
  EXPECT_GT(ts, 0.0);
  EXPECT_LE(ts, o.r.time / static_cast<double>(o.r.steps) * 2.0 + 1e-12);
  EXPECT_NEAR(Metric(o.r, "main.steady_descent_rate_m_s"), v, 1e-9 * v);
}

// The opening window ends one inflation duration (at least 1 s) after full open: a canopy opened
// at rest in thin air (30 km) whose load only later grows to the weight in the denser air below
// (the Huygens stabiliser's case) reports its opening load inside the window, at its end here
// (t_fo + max(t_fo, 1 s) = 2 s), while the peak force of the whole run comes long after, as the
// canopy brakes the payload's fall in the denser air below, above m·g.
TEST(MetricDefinitions, OpeningIsInsideItsWindowNotTheLaterSteadyLoad) {
  const double m = 100.0;
  const std::string deck = R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: us1976}
bodies:
  - name: payload
    type: point_mass
    mass: 100 kg
    initial: {altitude: 30 km, velocity_ned: [0 m/s, 0 m/s, 0 m/s]}
parachutes:
  - name: main
    model: simple
    vehicle: payload
    deployed_at_start: true
    stages: [{drag_area: 20 m^2, inflation: {model: growth, fill_time: 1 s}}]
end_time: 2 h
)yaml";
  const auto o = RunDeckText(deck);
  ASSERT_NE(o.r.status, sim::RunStatus::kFailed) << o.r.reason;
  EXPECT_NEAR(Metric(o.r, "main.stage0_opening_time_s"), 2.0, 1e-9);
  const double opening = Metric(o.r, "main.stage0_opening_force_N");
  // At most the drag at free-fall speed g·t after 2 s, with the largest drag area, at 30 km
  // (ρ = 0.01841 kg/m³, US 1976).
  const double bound = 0.5 * 0.01841 * std::pow(kG0 * 2.0, 2) * 20.0;
  EXPECT_GT(opening, 0.0);
  EXPECT_LT(opening, bound);
  EXPECT_GT(Metric(o.r, "main.peak_force_N"), m * kG0);
  EXPECT_GT(Metric(o.r, "main.peak_force_time_s"), 10.0);
}

// A parachute that is never deployed has every metric null, each saying so.
TEST(MetricDefinitions, NeverDeployedIsNullWithReason) {
  const std::string deck = R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: us1976}
bodies:
  - name: veh
    type: point_mass
    mass: 50 kg
    initial: {altitude: 100 m, velocity_ned: [0 m/s, 0 m/s, 0 m/s]}
parachutes:
  - name: chute
    vehicle: veh
    pack_mass: 2 kg
    line_length: 5 m
    connector: {k: 1e4 N/m}
    stages: [{drag_area: 10 m^2}]
end_time: 2 s
)yaml";
  const auto o = RunDeckText(deck);
  ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  ASSERT_FALSE(o.r.metrics.empty());
  for (const auto& mt : o.r.metrics) {
    EXPECT_TRUE(std::isnan(mt.value)) << mt.name;
    EXPECT_EQ(mt.null_reason, "not deployed before the run ended") << mt.name;
  }
}

// The keys a model does not use are not asked for; the ones it uses are, located.
TEST(MetricDefinitions, KeysOnlyWhereTheModelUsesThem) {
  const std::string head = R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: us1976}
bodies:
  - name: veh
    type: point_mass
    mass: 50 kg
    initial: {altitude: 100 m, velocity_ned: [0 m/s, 0 m/s, 10 m/s]}
parachutes:
  - name: chute
)yaml";
  // Two-body, deployed by an event: the pack, lines and connector are physics.
  const std::string two_body = head + R"yaml(    vehicle: veh
    stages: [{drag_area: 10 m^2}]
end_time: 2 s
)yaml";
  const std::string e = test_support::DeckErrors(two_body);
  for (const char* k : {"chute.pack_mass", "chute.line_length", "chute.connector"}) {
    EXPECT_NE(e.find(std::string("test.yaml:10:5: error: parachutes[0].") + (k + 6) +
                     ": missing required key"),
              std::string::npos)
        << k << "\n"
        << e;
  }
  // No follow-on error from inside the missing connector, and no unlocated message.
  EXPECT_EQ(e.find("<input>"), std::string::npos) << e;
  EXPECT_EQ(e.find(".k:"), std::string::npos) << e;
  // The diameter only where a model uses it: t_f = n·D0/V.
  EXPECT_EQ(e.find("diameter"), std::string::npos) << e;
  const std::string fill = head + R"yaml(    vehicle: veh
    pack_mass: 2 kg
    line_length: 5 m
    connector: {k: 1e4 N/m}
    stages: [{drag_area: 10 m^2, inflation: {model: growth, fill_constant: 8}}]
end_time: 2 s
)yaml";
  const std::string ef = test_support::DeckErrors(fill);
  EXPECT_NE(ef.find("parachutes[0].diameter: missing required key: the nominal diameter D0 is "
                    "used by stage 0's fill_constant"),
            std::string::npos)
      << ef;
  // Simple and open at the start: the stages are all it needs.
  const std::string simple = head + R"yaml(    model: simple
    vehicle: veh
    deployed_at_start: true
    stages: [{drag_area: 10 m^2}]
end_time: 2 s
)yaml";
  EXPECT_EQ(test_support::DeckErrors(simple), "");
}

}  // namespace
}  // namespace decel
