// CVODE BDF with Decel's split Newton Jacobian (docs/integrators.md "BDF"): a stiff spring whose
// axis turns, the case of a bridle on a spinning canopy. The split re-differences only the stiff
// part at each Newton-matrix update, so it needs far fewer full quotients than a held Jacobian,
// and both solve the problem to their tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "decel/sim/cvode_integrator.h"
#include "decel/sim/integrator.h"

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

Solution Integrate(Integrator& integ, const Rhs& f, bool self_stepping, double h_fixed) {
  Solution out;
  double y[2] = {1.0, 0.0}, f0[2], y1[2], f1[2];
  double t = 0.0;
  f.Eval(t, y, f0);
  integ.Reset(t, y);
  while (t < kEnd) {
    const double h = self_stepping ? kEnd - t : std::min(h_fixed, kEnd - t);
    StepOutcome o = integ.Step(f, t, y, f0, h, y1, f1);
    if (!o.accepted && !self_stepping) {
      // DOPRI5 rejected: retry with its proposal.
      h_fixed = o.h_next;
      continue;
    }
    EXPECT_TRUE(o.accepted) << (o.failure ? o.failure : "");
    if (!o.accepted) break;
    t += self_stepping ? o.h_taken : h;
    y[0] = y1[0];
    y[1] = y1[1];
    if (!self_stepping) {
      f0[0] = f1[0];
      f0[1] = f1[1];
      h_fixed = o.h_next;
    }
    ++out.steps;
  }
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
  const Solution ref = Integrate(ref_integ, plain, false, 1e-5);

  CvodeSettings s;
  s.rtol = 1e-7;
  s.atol = 1e-9;
  auto held = MakeCvode(2, s);
  auto splitting = MakeCvode(2, s);
  const Solution a = Integrate(*held, plain, true, 0.0);
  const Solution b = Integrate(*splitting, split, true, 0.0);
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

}  // namespace
}  // namespace decel::sim
