// A run whose derivatives are not finite, or so large that no step resolves them, fails with
// the cause in its reason (it said "step size collapsed to -nan s" before).
#include <gtest/gtest.h>

#include <string>

#include "support/run_deck.h"

namespace decel {
namespace {

// A 0.1 m^2, CD 0.5 point mass flying level at 10 m/s at 1000 m in the US 1976 atmosphere
// (density 1.1117 kg/m^3): drag 0.5 * 1.1117 * 10^2 * 0.05 = 2.779 N, on a mass of MASS.
std::string Deck(const std::string& mass) {
  return R"yaml(name: tiny
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: us1976}
bodies:
  - name: ball
    type: point_mass
    mass: )yaml" +
         mass + R"yaml(
    reference: {area: 0.1 m^2}
    aero: {CD: 0.5}
    initial: {altitude: 1000 m, speed: 10 m/s, flight_path_angle: 0 deg}
end_time: 10 s
)yaml";
}

TEST(NonFinite, AnInfiniteDerivativeIsNamed) {
  // 2.779 N / 1e-320 kg overflows: the x velocity's derivative is -inf (drag opposes +x).
  const auto o = test_support::RunDeckText(Deck("1e-320 kg"));
  EXPECT_EQ(o.r.status, sim::RunStatus::kFailed);
  EXPECT_EQ(o.r.reason, "the derivative of state 3 (a velocity state) is -inf at t = 0 s");
}

TEST(NonFinite, AnUnresolvableStepNamesTheLargestDerivative) {
  // 2.779e100 m/s^2: the first step is far below the smallest allowed.
  const auto o = test_support::RunDeckText(Deck("1e-100 kg"));
  EXPECT_EQ(o.r.status, sim::RunStatus::kFailed);
  EXPECT_NE(o.r.reason.find("step size collapsed to "), std::string::npos) << o.r.reason;
  EXPECT_NE(o.r.reason.find(" s at t = 0 s (largest derivative 2.78e+100)"), std::string::npos)
      << o.r.reason;
  EXPECT_EQ(o.r.reason.find("nan"), std::string::npos) << o.r.reason;
}

}  // namespace
}  // namespace decel
