// Events located in time against analytic solutions; mass steps; failure statuses.
#include <gtest/gtest.h>

#include <cmath>

#include "decel/io/deck.h"
#include "decel/sim/memory_history.h"
#include "decel/sim/run.h"
#include "support/run_deck.h"

namespace decel {
namespace {

// A point mass in vacuum over a flat planet (test_support::VacuumDropDeck).
std::string VacuumDrop(const std::string& integrator, const std::string& extra = "") {
  return test_support::VacuumDropDeck(integrator, extra);
}

using Out = decel::test_support::DeckRun;

Out RunText(const std::string& text) { return decel::test_support::RunDeckText(text); }

const char* kRk4 = "{method: rk4, step: 0.1 s}";
const char* kDopri = "{method: dopri5, rtol: 1e-12, atol: 1e-9}";

TEST(Events, GroundImpactLocatedAtTheAnalyticTime) {
  // h(t) = 1000 + 20 t − g t²/2 = 0.
  const double g = 9.80665;
  const double t_impact = (20.0 + std::sqrt(400.0 + 2.0 * g * 1000.0)) / g;
  for (const char* integ : {kRk4, kDopri}) {
    Out o = RunText(VacuumDrop(integ));
    ASSERT_EQ(o.r.status, sim::RunStatus::kTerminated) << o.r.reason;
    ASSERT_EQ(o.r.events.size(), 1u);
    EXPECT_EQ(o.r.events[0].name, "ball.ground_impact");
    EXPECT_NEAR(o.r.events[0].time, t_impact, 1e-8) << integ;
    // The event time appears exactly in the history, as its last row.
    EXPECT_EQ(o.h.at(o.h.rows() - 1, 0), o.r.events[0].time);
    EXPECT_NEAR(o.h.at(o.h.rows() - 1, "ball.altitude_m"), 0.0, 1e-6);
    // Horizontal motion is uniform: 3 m/s north.
    EXPECT_NEAR(o.h.at(o.h.rows() - 1, "ball.v_north_m_s"), 3.0, 1e-9);
  }
}

TEST(Events, AltitudeAndTimeTriggersInOrder) {
  const double g = 9.80665;
  // Apex at t = 20/g ≈ 2.04 s, 1020.4 m; passing 1010 m upward, then downward after the apex.
  const double t_1010_up = (20.0 - std::sqrt(400.0 - 2.0 * g * 10.0)) / g;
  const double t_1010_down = (20.0 + std::sqrt(400.0 - 2.0 * g * 10.0)) / g;
  const std::string extra = R"yaml(
events:
  - name: timer
    when: {time: 1.23456789 s}
  - name: above_1010
    when: {altitude_above: 1010 m}
    body: ball
  - name: below_1010
    when: {altitude_below: 1010 m}
    body: ball
    after: above_1010
  - name: later
    when: {after_event: below_1010, delay: 2.5 s}
  - name: stop
    when: {time: 15 s}
    actions: [terminate]
)yaml";
  for (const char* integ : {kRk4, kDopri}) {
    Out o = RunText(VacuumDrop(integ, extra));
    ASSERT_EQ(o.r.events.size(), 5u) << integ;
    EXPECT_EQ(o.r.events[0].name, "above_1010");
    EXPECT_NEAR(o.r.events[0].time, t_1010_up, 1e-8);
    EXPECT_EQ(o.r.events[1].name, "timer");
    EXPECT_EQ(o.r.events[1].time, 1.23456789);  // time triggers land exactly
    EXPECT_EQ(o.r.events[2].name, "below_1010");
    EXPECT_NEAR(o.r.events[2].time, t_1010_down, 1e-8);
    EXPECT_EQ(o.r.events[3].name, "later");
    EXPECT_EQ(o.r.events[3].time, o.r.events[2].time + 2.5);
    EXPECT_EQ(o.r.events[4].name, "stop");
    EXPECT_EQ(o.r.status, sim::RunStatus::kTerminated);
    EXPECT_NEAR(o.r.time, 15.0, 1e-12);
  }
}

TEST(Events, ConditionAlreadyTrueWhenArmedFiresAtOnce) {
  Out o = RunText(VacuumDrop(kDopri, R"yaml(
events:
  - name: low
    when: {altitude_below: 5000 m}
    body: ball
)yaml"));
  ASSERT_GE(o.r.events.size(), 1u);
  EXPECT_EQ(o.r.events[0].name, "low");
  EXPECT_EQ(o.r.events[0].time, 0.0);
}

TEST(Events, MassStepChangesTheTerminalVelocity) {
  // Constant density (scale height 1e9 m), drag only: v_t = sqrt(2 m g / (rho CD S)).
  const std::string deck = R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: exponential, surface_density: 1.2 kg/m^3, scale_height: 1e9 m}
bodies:
  - name: canister
    type: point_mass
    mass: 100 kg
    reference: {area: 10 m^2}
    aero: {CD: 0.8}
    initial: {altitude: 5000 m, velocity_ned: [0 m/s, 0 m/s, 0 m/s]}
events:
  - name: jettison
    when: {time: 60 s}
    actions:
      - set_mass_properties: {body: canister, mass: 25 kg}
integrator: {method: dopri5, rtol: 1e-11, atol: 1e-9}
output: {interval: 1 s}
end_time: 120 s
)yaml";
  Out o = RunText(deck);
  ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  const double g = 9.80665, rho = 1.2 * std::exp(-5000.0 / 1e9);
  const double vt100 = std::sqrt(2 * 100 * g / (rho * 0.8 * 10));
  const double vt25 = std::sqrt(2 * 25 * g / (rho * 0.8 * 10));
  EXPECT_NEAR(o.h.at(o.h.RowAt(59.0), "canister.v_down_m_s"), vt100, vt100 * 1e-3);
  EXPECT_NEAR(o.h.at(o.h.RowAt(120.0), "canister.v_down_m_s"), vt25, vt25 * 1e-3);
  EXPECT_DOUBLE_EQ(o.h.at(o.h.RowAt(61.0), "canister.mass_kg"), 25.0);
}

TEST(Failures, NonFiniteStateEndsTheRunWithAReason) {
  // A violently unstable explicit integration: a 1 g body with a huge drag area and a 1 s step.
  const std::string deck = R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: exponential, surface_density: 1.2 kg/m^3, scale_height: 1e9 m}
bodies:
  - name: leaf
    type: point_mass
    mass: 1 g
    reference: {area: 100 m^2}
    aero: {CD: 1}
    initial: {altitude: 1e6 m, velocity_ned: [0 m/s, 0 m/s, 100 m/s]}
integrator: {method: rk4, step: 1 s}
output: {interval: 1 s}
end_time: 1000 s
)yaml";
  Out o = RunText(deck);
  EXPECT_EQ(o.r.status, sim::RunStatus::kFailed);
  EXPECT_NE(o.r.reason.find("non-finite"), std::string::npos) << o.r.reason;
  for (double v : o.r.state) EXPECT_TRUE(std::isfinite(v));  // the last good state
}

TEST(Failures, StepLimitIsAFailureWithAReason) {
  Out o = RunText(VacuumDrop("{method: dopri5, max_steps: 3}"));
  EXPECT_EQ(o.r.status, sim::RunStatus::kFailed);
  EXPECT_NE(o.r.reason.find("step limit"), std::string::npos) << o.r.reason;
}

}  // namespace
}  // namespace decel
