// Flight-software style triggers (docs/events.md): the new signals against analytic
// solutions, and the composite all/any semantics (AND = min, OR = max of "holds" witnesses).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "decel/core/diagnostics.h"
#include "decel/io/deck.h"
#include "support/run_deck.h"

namespace decel {
namespace {

using test_support::EventTime;
using test_support::RunDeckText;

constexpr double kG = 9.80665;

// A point mass without aerodynamics falling from rest at 1000 m over a flat planet with
// constant g: h(t) = 1000 − g t²/2, v_down = g t. The atmosphere is isothermal exponential,
// p(h) = ρ0·(R T/M)·exp(−h/H), and exerts no force (no aero section).
std::string FreeFall(const std::string& events) {
  return R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: exponential, surface_density: 1.2 kg/m^3, scale_height: 8000 m,
             temperature: 280 K, molar_mass: 0.028 kg/mol}
bodies:
  - name: ball
    type: point_mass
    mass: 2 kg
    initial: {altitude: 1000 m}
integrator: {method: dopri5, rtol: 1e-12, atol: 1e-9}
output: {interval: 0.5 s}
end_time: 13 s
events:
)yaml" + events;
}

double FallTime(double drop) { return std::sqrt(2.0 * drop / kG); }

TEST(FswTriggers, DownVelocityAbove) {
  auto o = RunDeckText(FreeFall("  - {name: fast, when: {down_velocity_above: 20 m/s}}\n"));
  EXPECT_NEAR(EventTime(o.r, "fast"), 20.0 / kG, 1e-8);
}

TEST(FswTriggers, PressureAboveWithAndWithoutBias) {
  // p0 = ρ0 R T / M; the event fires where p + bias = threshold.
  const double p0 = 1.2 * 8.314462618 * 280.0 / 0.028;
  const double thr = p0 * std::exp(-900.0 / 8000.0);  // true pressure at 900 m
  const std::string ev =
      "  - {name: p_true, when: {pressure_above: " + std::to_string(thr) +
      " Pa}}\n  - {name: p_biased, when: {pressure_above: " + std::to_string(thr) +
      " Pa, bias: 50 Pa}}\n";
  auto o = RunDeckText(FreeFall(ev));
  // Without bias: at 900 m (a 100 m drop); R may differ in the last digits from the library's
  // constant, so compare through the altitude at the event rather than exact time.
  const double t_true = EventTime(o.r, "p_true");
  EXPECT_NEAR(1000.0 - 0.5 * kG * t_true * t_true, 900.0, 0.01);
  // With a +50 Pa bias the transducer reads high, so it fires earlier, where the true
  // pressure is thr − 50 Pa: h = −H ln((thr − 50)/p0) = 900 m + H ln(thr/(thr − 50)).
  const double h_b = 900.0 + 8000.0 * std::log(thr / (thr - 50.0));
  const double t_b = EventTime(o.r, "p_biased");
  EXPECT_NEAR(1000.0 - 0.5 * kG * t_b * t_b, h_b, 0.01);
  EXPECT_LT(t_b, t_true);
}

TEST(FswTriggers, SensedAccelerationOfADraggedBody) {
  // Constant density (scale height 1e9 m), drag D = ½ρV²·CdS: the sensed acceleration is
  // D/m, so "above g/2" fires at V = V_t/√2 with V_t² = 2 m g/(ρ CdS).
  const std::string deck = R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: exponential, surface_density: 1.0 kg/m^3, scale_height: 1e9 m,
             reference_altitude: 5000 m}
bodies:
  - name: ball
    type: point_mass
    mass: 10 kg
    reference: {area: 1 m^2}
    aero: {CD: 1.0}
    initial: {altitude: 5000 m}
integrator: {method: dopri5, rtol: 1e-12, atol: 1e-9}
output: {interval: 0.5 s}
end_time: 30 s
events:
  - {name: half_g, when: {sensed_acceleration_above: 0.5 gee}}
  - {name: half_g_biased, when: {sensed_acceleration_above: 0.5 gee, bias: 0.1 gee}}
)yaml";
  auto o = RunDeckText(deck);
  const double vt = std::sqrt(2.0 * 10.0 * kG / 1.0);
  // Analytic: v(t) = V_t tanh(g t / V_t) → t = (V_t/g) atanh(1/√2).
  EXPECT_NEAR(EventTime(o.r, "half_g"), vt / kG * std::atanh(1.0 / std::sqrt(2.0)), 1e-7);
  // An accelerometer reading 0.1 g high fires where the true D/m = 0.4 g: V = V_t·√0.4.
  EXPECT_NEAR(EventTime(o.r, "half_g_biased"), vt / kG * std::atanh(std::sqrt(0.4)), 1e-7);
}

// A torque-free rigid body pitching at a constant 10 deg/s while it moves north at 100 m/s
// without gravity or aerodynamics: α_t = θ = 10 deg/s · t.
TEST(FswTriggers, TotalAngleOfAttackAndSpinRate) {
  const std::string deck = R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 0 m/s^2}}
atmosphere: {model: exponential, surface_density: 1.0 kg/m^3, scale_height: 1e9 m}
bodies:
  - name: cap
    mass: 10 kg
    inertia: {xx: 2 kg*m^2, yy: 3 kg*m^2, zz: 3 kg*m^2}
    initial: {altitude: 1000 m, velocity_ned: [100 m/s, 0 m/s, 0 m/s],
              rates: {p: 0 deg/s, q: 10 deg/s, r: 0 deg/s}}
integrator: {method: dopri5, rtol: 1e-12, atol: 1e-10}
output: {interval: 0.5 s}
end_time: 5 s
events:
  - {name: aoa20, when: {total_aoa_above: 20 deg}}
  - {name: spin_low, when: {spin_rate_below: 1 deg/s}}
)yaml";
  auto o = RunDeckText(deck);
  EXPECT_NEAR(EventTime(o.r, "aoa20"), 2.0, 1e-7);
  // p = 0 < 1 deg/s already holds at the start.
  EXPECT_EQ(EventTime(o.r, "spin_low"), 0.0);
}

TEST(FswTriggers, AllIsTheLaterAndAnyTheEarlierCondition) {
  const double t900 = FallTime(100.0);  // 4.516 s
  const double t_v20 = 20.0 / kG;       // 2.039 s
  const std::string ev = R"yaml(
  - {name: both, when: {all: [{altitude_below: 900 m}, {down_velocity_above: 20 m/s}]}}
  - {name: either, when: {any: [{altitude_below: 900 m}, {time: 3 s}]}}
  - {name: either2, when: {any: [{altitude_below: 900 m}, {time: 6 s}]}}
  - {name: nested, when: {any: [{all: [{altitude_below: 800 m}, {time: 1 s}]}, {time: 10 s}]}}
  - {name: never, when: {all: [{altitude_below: 900 m}, {altitude_above: 950 m}]}}
  - {name: at_start, when: {all: [{altitude_below: 2000 m}, {down_velocity_below: 1 m/s}]}}
  - {name: mark, when: {time: 2 s}}
  - {name: timer_and_alt, when: {all: [{after_event: mark, delay: 1 s}, {altitude_below: 990 m}]}}
  - {name: timer_or_alt, when: {any: [{after_event: mark, delay: 5 s}, {altitude_below: 900 m}]}}
)yaml";
  auto o = RunDeckText(FreeFall(ev));
  EXPECT_NEAR(EventTime(o.r, "both"), std::max(t900, t_v20), 1e-8);
  EXPECT_NEAR(EventTime(o.r, "either"), 3.0, 1e-8);
  EXPECT_NEAR(EventTime(o.r, "either2"), t900, 1e-8);
  EXPECT_NEAR(EventTime(o.r, "nested"), FallTime(200.0), 1e-8);
  for (const auto& e : o.r.events) EXPECT_NE(e.name, "never");
  EXPECT_EQ(EventTime(o.r, "at_start"), 0.0);
  EXPECT_NEAR(EventTime(o.r, "timer_and_alt"), 3.0, 1e-8);  // alt < 990 m since 1.43 s
  EXPECT_NEAR(EventTime(o.r, "timer_or_alt"), t900, 1e-8);  // before mark + 5 s = 7 s
}

TEST(FswTriggers, CompositeArmedByAnotherEventFiresWhenItAlreadyHolds) {
  const std::string ev = R"yaml(
  - {name: mark, when: {time: 5 s}}
  - name: late
    after: mark
    when: {all: [{altitude_below: 900 m}, {down_velocity_above: 1 m/s}]}
)yaml";
  auto o = RunDeckText(FreeFall(ev));
  EXPECT_NEAR(EventTime(o.r, "late"), 5.0, 1e-8);  // h(5 s) = 877 m
}

std::string DeckErrors(const std::string& text) {
  return test_support::DeckErrors(text, "bad.yaml");
}

TEST(FswTriggers, BadCompositesAreReportedWithTheirLocation) {
  const std::string e1 = DeckErrors(FreeFall("  - {name: a, when: {all: []}}\n"));
  EXPECT_NE(e1.find("'all' needs a non-empty list of conditions"), std::string::npos) << e1;
  const std::string e2 =
      DeckErrors(FreeFall("  - {name: a, when: {any: [{altitude_below: 9 m, time: 1 s}]}}\n"));
  EXPECT_NE(e2.find("expected exactly one trigger in a condition"), std::string::npos) << e2;
  EXPECT_NE(e2.find("bad.yaml:"), std::string::npos) << e2;
  // bias belongs to the sensed signals (pressure, sensed acceleration) only: elsewhere it is
  // an unknown key.
  const std::string e3 =
      DeckErrors(FreeFall("  - {name: a, when: {altitude_below: 9 m, bias: 3 Pa}}\n"));
  EXPECT_NE(e3.find("unknown key 'bias'"), std::string::npos) << e3;
  const std::string e4 =
      DeckErrors(FreeFall("  - {name: a, when: {all: [{after_event: nope}, {time: 1 s}]}}\n"));
  EXPECT_NE(e4.find("no other event named 'nope'"), std::string::npos) << e4;
  const std::string e5 =
      DeckErrors(FreeFall("  - {name: a, when: {time_since_despin_above: 2 s}}\n"));
  EXPECT_NE(e5.find("no despin controller"), std::string::npos) << e5;
  const std::string e6 = DeckErrors(FreeFall("  - {name: a, when: {total_aoa_below: 5 deg}}\n"));
  EXPECT_NE(e6.find("is a point mass"), std::string::npos) << e6;
  const std::string e7 = DeckErrors(FreeFall("  - {name: a, when: {pressure_above: 9 m}}\n"));
  EXPECT_NE(e7.find("incompatible unit"), std::string::npos) << e7;
}

}  // namespace
}  // namespace decel
