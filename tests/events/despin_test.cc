// The despin controller (Dragonfly POST2 paper §IV.A): deadbands, the analytic decay rate T/I,
// and the limit cycle under a constant external spin torque.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "decel/core/diagnostics.h"
#include "decel/events/periodic_task.h"
#include "decel/io/deck.h"
#include "support/run_deck.h"

namespace decel {
namespace {

using test_support::EventTime;
using test_support::RunDeckText;

// A rigid body at rest (no gravity, no aerodynamics) spinning at p0 about x; I_xx = 100 kg m²;
// despin torque T = I·(1 deg/s²) = 1.745329 N m, so ṗ = −1 deg/s² while on.
std::string Spinner(const std::string& p0, const std::string& period,
                    const std::string& extra = "") {
  return R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 0 m/s^2}}
atmosphere: {model: exponential, surface_density: 1.0 kg/m^3, scale_height: 1e9 m}
bodies:
  - name: lander
    mass: 500 kg
    inertia: {xx: 100 kg*m^2, yy: 150 kg*m^2, zz: 150 kg*m^2}
    initial: {altitude: 1000 m, rates: {p: )yaml" +
         p0 + R"yaml(, q: 0 deg/s, r: 0 deg/s}}
despin:
  - name: despin
    body: lander
    period: )yaml" +
         period + R"yaml(
    on_above: 3 deg/s
    off_below: 2 deg/s
    torque: 1.7453292519943295 N*m
integrator: {method: dopri5, rtol: 1e-12, atol: 1e-12, max_step: 0.5 s}
output: {interval: 0.5 s}
end_time: 14 s
)yaml" + extra;
}

TEST(Despin, SwitchesOnAtOnceDecaysAtTOverIAndOffInsideTheInnerBand) {
  const std::string ev = R"yaml(
events:
  - {name: quiet, when: {time_since_despin_above: 2 s}}
  - {name: slow, when: {spin_rate_below: 6 deg/s}}
)yaml";
  auto o = RunDeckText(Spinner("10 deg/s", "0.03 s", ev));
  ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  const auto& h = o.h;
  // On at the first tick (t = 0; the row at t = 0 is the state before it), torque opposing
  // the positive spin.
  EXPECT_EQ(h.at(0, "despin.on"), 0.0);
  EXPECT_EQ(h.at(1, "despin.on"), 1.0);
  EXPECT_NEAR(h.at(1, "despin.torque_N_m"), -1.7453292519943295, 1e-12);
  EXPECT_NEAR(h.at(1, "lander.p_deg_s"), 9.5, 1e-9);
  // p(t) = 10 − t deg/s while on: 6 deg/s at 4 s.
  EXPECT_NEAR(EventTime(o.r, "slow"), 4.0, 1e-7);
  // |p| < 2 deg/s first at a tick k·0.03 s > 8 s: k = 267, t = 8.01 s, p = 1.99 deg/s; then
  // the spin stays there.
  const double t_off = 267 * 0.03;
  EXPECT_NEAR(h.at(h.rows() - 1, "lander.p_deg_s"), 10.0 - t_off, 1e-6);
  EXPECT_EQ(h.at(h.rows() - 1, "despin.on"), 0.0);
  EXPECT_EQ(h.at(h.rows() - 1, "despin.activations"), 1.0);
  // "At least 2 s since the last despin event": 2 s after the switch-off (and not at t = 0,
  // when the controller had just switched on).
  EXPECT_NEAR(EventTime(o.r, "quiet"), t_off + 2.0, 1e-7);
}

TEST(Despin, InsideTheOuterBandItStaysOff) {
  auto o = RunDeckText(Spinner("2.5 deg/s", "0.1 s"));
  EXPECT_EQ(o.h.at(o.h.rows() - 1, "despin.activations"), 0.0);
  EXPECT_NEAR(o.h.at(o.h.rows() - 1, "lander.p_deg_s"), 2.5, 1e-9);
}

TEST(Despin, ConstantSpinTorqueMakesItCycleBetweenTheDeadbands) {
  // The body moves at 10 m/s along its x axis in air of 1 kg/m³ (q̄ = 50 Pa, S = b = 1 m):
  // Cl = 0.017453 gives the spin-up torque L = 0.87266 N m, L/I = 0.5 deg/s². The despin
  // torque is T = 2.618 N m: ṗ = (L − T)/I = −1 deg/s² while on. From p = 0 the spin reaches
  // 3 deg/s at 6 s, then cycles: 3 → 2 deg/s in 1 s (on), 2 → 3 deg/s in 2 s (off); period
  // P = Δp·I·(1/L + 1/(T − L)) = 3 s.
  const std::string deck = R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 0 m/s^2}}
atmosphere: {model: exponential, surface_density: 1.0 kg/m^3, scale_height: 1e9 m}
bodies:
  - name: lander
    mass: 500 kg
    inertia: {xx: 100 kg*m^2, yy: 150 kg*m^2, zz: 150 kg*m^2}
    reference: {area: 1 m^2, length: 1 m}
    aero: {Cl: 0.017453292519943295}
    initial: {altitude: 1000 m, velocity_ned: [10 m/s, 0 m/s, 0 m/s]}
despin:
  - {name: despin, body: lander, period: 0.001 s, on_above: 3 deg/s, off_below: 2 deg/s,
     torque: 2.6179938779914944 N*m}
integrator: {method: dopri5, rtol: 1e-10, atol: 1e-12, max_step: 0.5 s}
output: {interval: 0.25 s}
end_time: 36.5 s
)yaml";
  auto o = RunDeckText(deck);
  ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  const auto& h = o.h;
  // Switch-ons at 6 + 3k s (k = 0..10 by 36.5 s), switch-offs at 7 + 3k s; each switch is late
  // by at most one tick (1 ms), which shifts the cycle by < 0.5 % of its period.
  EXPECT_EQ(h.at(h.rows() - 1, "despin.activations"), 11.0);
  auto row = [&](double t) { return static_cast<size_t>(std::lround(t / 0.25)); };
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(h.at(row(6.5 + 3 * k), "despin.on"), 1.0) << k;
    EXPECT_EQ(h.at(row(7.5 + 3 * k), "despin.on"), 0.0) << k;
    EXPECT_EQ(h.at(row(8.5 + 3 * k), "despin.on"), 0.0) << k;
    // The spin stays within the deadbands (plus one tick of overshoot) once cycling.
    EXPECT_GT(h.at(row(7.5 + 3 * k), "lander.p_deg_s"), 2.0 - 0.01) << k;
    EXPECT_LT(h.at(row(6.5 + 3 * k), "lander.p_deg_s"), 3.0 + 0.01) << k;
  }
  // Mid-way through a spin-up from 2 deg/s at 7 s: p(8 s) = 2.5 deg/s.
  EXPECT_NEAR(h.at(row(8.0), "lander.p_deg_s"), 2.5, 0.005);
}

TEST(Despin, EnabledByAnEventAndBadInputReported) {
  const std::string ev = R"yaml(
events:
  - {name: go, when: {time: 5 s}}
)yaml";
  std::string deck = Spinner("10 deg/s", "0.03 s", ev);
  deck.replace(deck.find("torque:"), 0, "after: go\n    ");
  auto o = RunDeckText(deck);
  auto row = [&](double t) { return static_cast<size_t>(std::lround(t / 0.5)); };
  EXPECT_EQ(o.h.at(row(4.5), "despin.on"), 0.0);
  EXPECT_NEAR(o.h.at(row(4.5), "lander.p_deg_s"), 10.0, 1e-9);
  EXPECT_EQ(o.h.at(row(5.5), "despin.on"), 1.0);
  EXPECT_NEAR(o.h.at(row(5.5), "lander.p_deg_s"), 9.5, 1e-7);  // on from 5 s exactly
  std::string bad = Spinner("1 deg/s", "0 s");
  bad.replace(bad.find("off_below: 2 deg/s"), 18, "off_below: 4 deg/s");
  const std::string m = test_support::DeckErrors(bad, "bad.yaml");
  EXPECT_NE(m.find("despin[0].period"), std::string::npos) << m;
  EXPECT_NE(m.find("must not exceed on_above"), std::string::npos) << m;
  // Two controllers on one body would overwrite each other's torque.
  std::string twice = Spinner("1 deg/s", "0.1 s");
  const size_t at = twice.find("  - name: despin");
  const std::string block = twice.substr(at, twice.find("integrator:") - at);
  std::string second = block;
  second.replace(second.find("name: despin"), 12, "name: despin2");
  twice.insert(twice.find("integrator:"), second);
  const std::string m2 = test_support::DeckErrors(twice, "twice.yaml");
  EXPECT_NE(m2.find("despin[1].body"), std::string::npos) << m2;
  EXPECT_NE(m2.find("already has despin controller 'despin'"), std::string::npos) << m2;
}

// A period finer than the run's clock: NextTick looped forever at 1e-18 s (k + 1 == k past
// 2^53) and the deck ran no more; now the deck refuses it (at least 1e-12 of the end time)
// and NextTick still ends.
class Grid final : public events::PeriodicTask {
 public:
  explicit Grid(double p) : p_(p) {}
  double period() const override { return p_; }
  bool ShouldRun(const dynamics::DiscreteState&) const override { return true; }
  bool Tick(const dynamics::System&, double, const double*,
            dynamics::DiscreteState&) const override {
    return false;
  }

 private:
  double p_;
};

TEST(Despin, APeriodTheClockCannotResolveIsRefused) {
  EXPECT_EQ(Grid(0.25).NextTick(0.5), 0.75);
  EXPECT_EQ(Grid(1e-18).NextTick(500.0), std::nextafter(500.0, 1e300));
  const std::string m = test_support::DeckErrors(Spinner("10 deg/s", "1e-18 s"), "fine.yaml");
  // end_time 14 s: at least 1.4e-11 s.
  EXPECT_NE(m.find("fine.yaml:12:13: error: despin[0].period: 1e-18 s is finer than the run's "
                   "clock resolves: at least 1.4e-11 s"),
            std::string::npos)
      << m;
  EXPECT_EQ(test_support::DeckErrors(Spinner("10 deg/s", "1.5e-11 s"), "fine.yaml"), "");
}

}  // namespace
}  // namespace decel
