// CVODE BDF with Decel's split Newton Jacobian (docs/integrators.md "BDF"): a stiff spring whose
// axis turns, the case of a bridle on a spinning canopy. The split re-differences only the stiff
// part at each Newton-matrix update, so it needs far fewer full quotients than a held Jacobian,
// and both solve the problem to their tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "decel/sim/cvode_integrator.h"
#include "decel/sim/integrator.h"
#include "support/integrate.h"

namespace decel::sim {
namespace {

constexpr double kStiffness = 1e4;  // 1/s: the stiff axis relaxes in 0.1 ms
constexpr double kTurnRate = 2.0;   // rad/s: the axis turns at this rate
constexpr double kEnd = 5.0;        // s

// y' = −K·u(t)(u(t)·y) − y + b(t), u = (cos ωt, sin ωt), b = (sin t, cos t): along u the
// solution is pinned (stiff), across it it follows b slowly. The stiff part is −K·u(u·y).
class TurningSpring final : public Rhs {
 public:
  explicit TurningSpring(bool split) : split_(split) {}
  void Eval(double t, const double* y, double* f) const override {
    Stiff(t, y, f);
    f[0] += -y[0] + std::sin(t);
    f[1] += -y[1] + std::cos(t);
  }
  bool EvalStiff(double t, const double* y, double* f) const override {
    if (!split_) return false;
    Stiff(t, y, f);
    return true;
  }

 private:
  static void Stiff(double t, const double* y, double* f) {
    const double c = std::cos(kTurnRate * t), s = std::sin(kTurnRate * t);
    const double along = c * y[0] + s * y[1];
    f[0] = -kStiffness * c * along;
    f[1] = -kStiffness * s * along;
  }
  bool split_;
};

struct Solution {
  double y[2] = {0.0, 0.0};
  SolverStats stats;
  long steps = 0;
};

Solution Integrate(Integrator& integ, const Rhs& f, double h0) {
  Solution out;
  std::vector<double> y = {1.0, 0.0};
  out.steps = test_support::IntegrateTo(integ, f, kEnd, h0, &y);
  out.y[0] = y[0];
  out.y[1] = y[1];
  out.stats = integ.stats();
  return out;
}

TEST(Cvode, SplitJacobianFollowsATurningStiffAxis) {
  if (!HaveCvode()) GTEST_SKIP() << "built without SUNDIALS";
  // Reference: DOPRI5 at a tight tolerance (stability-limited at h ≈ 3.3/K, ≈ 5e3 steps).
  const TurningSpring plain(false), split(true);
  Dopri5 ref_integ(2, Dopri5Settings{1e-12, 1e-12});
  const Solution ref = Integrate(ref_integ, plain, 1e-5);

  CvodeSettings s;
  s.rtol = 1e-7;
  s.atol = 1e-9;
  auto held = MakeCvode(2, s);
  auto splitting = MakeCvode(2, s);
  const Solution a = Integrate(*held, plain, 0.0);
  const Solution b = Integrate(*splitting, split, 0.0);
  // Both to their tolerance (the slow component is O(1): ≈ 1000 steps of local error ≤ 1e-7).
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(a.y[k], ref.y[k], 1e-6);
    EXPECT_NEAR(b.y[k], ref.y[k], 1e-6);
  }
  // The held Jacobian goes stale as the axis turns: CVODE asks for new ones. The split one
  // updates the stiff part cheaply and needs full quotients only at its floor (one per ≤ 200
  // steps) or after a failed cheap update.
  EXPECT_EQ(a.stats.stiff_jacobians, 0);
  EXPECT_GT(b.stats.stiff_jacobians, 0);
  EXPECT_LE(b.stats.full_jacobians, 1 + b.steps / 200 + b.stats.newton_failures);
  EXPECT_LT(3 * b.stats.full_jacobians, a.stats.full_jacobians);
  // Counters: every step takes at least one Newton iteration.
  EXPECT_GE(a.stats.newton_iterations, a.steps);
  EXPECT_GE(b.stats.newton_iterations, b.steps);
}

// Two unit masses on soft springs, coupled by a stiff spring-damper, in first-order form
// (x1, x2, u1, u2) with u = s·v. With s = 1, ẋ = u are kinematic rows, which the Newton solve
// eliminates before its LU (docs/integrators.md "Kinematic rows"); with s = 2, ẋ = u/2 is not
// one, and the full matrix is factored. With the absolute tolerances of u scaled by s too, the
// two are the same integration in exact arithmetic: the elimination must change the cost only,
// not the steps, and both solutions match DOPRI5 at 1e-12.
class CoupledMasses final : public Rhs {
 public:
  explicit CoupledMasses(double scale) : s_(scale) {}
  void Eval(double, const double* y, double* f) const override {
    const double v1 = y[2] / s_, v2 = y[3] / s_;
    const double tension = kStiffness * (y[0] - y[1]) + 100.0 * (v1 - v2);
    f[0] = v1;
    f[1] = v2;
    f[2] = s_ * (-tension - y[0]);
    f[3] = s_ * (tension - y[1]);
  }

 private:
  double s_;
};

struct CoupledRun {
  std::vector<double> x;  // positions and velocities at the end
  long steps = 0;
  SolverStats stats;
};

CoupledRun RunCoupled(double scale, bool bdf) {
  const CoupledMasses f(scale);
  std::vector<double> y = {1.0, 0.0, 0.0, 0.0};
  std::unique_ptr<Integrator> integ;
  if (bdf) {
    CvodeSettings s;
    s.rtol = 1e-8;
    s.atol_state = {1e-10, 1e-10, 1e-10 * scale, 1e-10 * scale};
    integ = MakeCvode(4, s);
  } else {
    integ = std::make_unique<Dopri5>(4, Dopri5Settings{1e-12, 1e-12});
  }
  CoupledRun out;
  out.steps = test_support::IntegrateTo(*integ, f, kEnd, 1e-5, &y);
  out.x = {y[0], y[1], y[2] / scale, y[3] / scale};
  out.stats = integ->stats();
  return out;
}

TEST(Cvode, KinematicRowEliminationChangesOnlyTheCost) {
  if (!HaveCvode()) GTEST_SKIP() << "built without SUNDIALS";
  const CoupledRun ref = RunCoupled(1.0, false);
  const CoupledRun kinematic = RunCoupled(1.0, true), full = RunCoupled(2.0, true);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(kinematic.x[i], ref.x[i], 1e-6) << "state " << i;
    EXPECT_NEAR(full.x[i], ref.x[i], 1e-6) << "state " << i;
  }
  // The same steps and Newton iterations (rounding aside: within 2 %).
  EXPECT_NEAR(static_cast<double>(kinematic.steps), static_cast<double>(full.steps),
              0.02 * static_cast<double>(full.steps));
  EXPECT_NEAR(static_cast<double>(kinematic.stats.newton_iterations),
              static_cast<double>(full.stats.newton_iterations),
              0.02 * static_cast<double>(full.stats.newton_iterations));
  EXPECT_EQ(kinematic.stats.newton_failures, full.stats.newton_failures);
}

// y' = −y: the highest order CvodeSettings::max_order allows is the one CVODE uses. At order 1
// (backward Euler, local error ∝ h²) the step to a local error of 1e-8 is ≈ 1e-4 s, at order 5
// (∝ h⁶) ≈ 0.05 s: hundreds of times fewer steps (31 k against 91 here; the test asks for 20×),
// both solutions near e^(−5).
class Decay final : public Rhs {
 public:
  void Eval(double, const double* y, double* f) const override { f[0] = -y[0]; }
};

TEST(Cvode, HighestOrderIsHeld) {
  if (!HaveCvode()) GTEST_SKIP() << "built without SUNDIALS";
  const Decay f;
  long steps[2] = {0, 0};
  const int orders[2] = {1, 5};
  for (int i = 0; i < 2; ++i) {
    CvodeSettings s;
    s.rtol = 1e-8;
    s.atol = 1e-8;
    s.max_order = orders[i];
    auto integ = MakeCvode(1, s);
    std::vector<double> y = {1.0};
    steps[i] = test_support::IntegrateTo(*integ, f, kEnd, 0.0, &y);
    EXPECT_NEAR(y[0], std::exp(-kEnd), 1e-5) << "max_order " << orders[i];
  }
  EXPECT_GT(steps[0], 20 * steps[1]) << steps[0] << " steps at order 1, " << steps[1] << " at 5";
}

}  // namespace
}  // namespace decel::sim
