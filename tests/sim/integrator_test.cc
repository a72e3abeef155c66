// Integrators on problems with exact solutions: order of convergence, error control, dense
// output.
#include "decel/sim/integrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "decel/sim/cvode_integrator.h"
#include "support/integrate.h"

namespace decel::sim {
namespace {

// Harmonic oscillator x'' = −x: x = cos t, v = −sin t.
class Oscillator final : public Rhs {
 public:
  void Eval(double, const double* x, double* f) const override {
    f[0] = x[1];
    f[1] = -x[0];
  }
};

double Rk4Error(double h, double t_end) {
  Oscillator f;
  Rk4 rk(2);
  double x[2] = {1.0, 0.0}, f0[2], x1[2], f1[2];
  f.Eval(0.0, x, f0);
  const long n = std::lround(t_end / h);
  for (long i = 0; i < n; ++i) {
    rk.Step(f, static_cast<double>(i) * h, x, f0, h, x1, f1);
    x[0] = x1[0];
    x[1] = x1[1];
    f0[0] = f1[0];
    f0[1] = f1[1];
  }
  return std::hypot(x[0] - std::cos(t_end), x[1] + std::sin(t_end));
}

TEST(Rk4, FourthOrderConvergence) {
  const double e1 = Rk4Error(0.02, 10.0), e2 = Rk4Error(0.01, 10.0);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.1);
}

TEST(Rk4, HermiteDenseOutputIsThirdOrderAccurate) {
  Oscillator f;
  Rk4 rk(2);
  const double h = 0.1;
  double x[2] = {1.0, 0.0}, f0[2], x1[2], f1[2], xd[2];
  f.Eval(0.0, x, f0);
  rk.Step(f, 0.0, x, f0, h, x1, f1);
  rk.Dense(0.5, xd);
  EXPECT_NEAR(xd[0], std::cos(0.05), 1e-5);
  rk.Dense(1.0, xd);
  EXPECT_EQ(xd[0], x1[0]);
}

TEST(Dopri5, MeetsToleranceOverManyPeriods) {
  Oscillator f;
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    Dopri5 dp(2, Dopri5Settings{tol, tol});
    double t = 0.0, x[2] = {1.0, 0.0}, f0[2], x1[2], f1[2];
    f.Eval(t, x, f0);
    double h = dp.InitialStep(f, t, x, f0, 1.0);
    const double t_end = 20.0 * M_PI;
    double max_dense_err = 0.0;
    int steps = 0;
    while (t < t_end) {
      h = std::min(h, t_end - t);
      const StepOutcome o = dp.Step(f, t, x, f0, h, x1, f1);
      if (!o.accepted) {
        h = o.h_next;
        continue;
      }
      double xd[2];
      dp.Dense(0.37, xd);
      max_dense_err = std::max(max_dense_err, std::abs(xd[0] - std::cos(t + 0.37 * h)));
      t += h;
      x[0] = x1[0];
      x[1] = x1[1];
      f0[0] = f1[0];
      f0[1] = f1[1];
      h = o.h_next;
      ++steps;
    }
    const double err = std::hypot(x[0] - 1.0, x[1]);
    // Global error grows roughly linearly with the number of periods: allow 100x the local
    // tolerance over 10 periods, and require it to shrink with the tolerance.
    EXPECT_LT(err, 100.0 * tol * 10.0) << "tol " << tol << " steps " << steps;
    EXPECT_LT(max_dense_err, 100.0 * tol * 10.0 + 1e-13) << "tol " << tol;
  }
}

TEST(Dopri5, FifthOrderOnFixedSteps) {
  // Force fixed steps (huge tolerance) to see the order of the propagated solution.
  auto err = [](double h) {
    Oscillator f;
    Dopri5 dp(2, Dopri5Settings{1.0, 1.0});
    double x[2] = {1.0, 0.0}, f0[2], x1[2], f1[2];
    f.Eval(0.0, x, f0);
    const long n = std::lround(10.0 / h);
    for (long i = 0; i < n; ++i) {
      dp.Step(f, static_cast<double>(i) * h, x, f0, h, x1, f1, true);
      x[0] = x1[0];
      x[1] = x1[1];
      f0[0] = f1[0];
      f0[1] = f1[1];
    }
    return std::hypot(x[0] - std::cos(10.0), x[1] + std::sin(10.0));
  };
  EXPECT_NEAR(std::log2(err(0.1) / err(0.05)), 5.0, 0.3);
}

// Two independent oscillators, a slow one (states 0, 1: ω = 1) and a fast one (states 2, 3:
// ω = 10), both started at x = 1, v = 0: x = cos ωt.
class TwoOscillators final : public Rhs {
 public:
  void Eval(double, const double* x, double* f) const override {
    f[0] = x[1];
    f[1] = -x[0];
    f[2] = x[3];
    f[3] = -kFast * kFast * x[2];
  }
  static constexpr double kFast = 10.0;  // rad/s
};

struct TwoOscillatorRun {
  double slow_error = 0.0;  // |x − cos t| of the slow oscillator at the end
  double fast_error = 0.0;
  long steps = 0;
};

// DOPRI5 or CVODE BDF to t = 10 s with absolute tolerance `slow` on the slow oscillator's
// states and `fast` on the fast one's (rtol negligible).
TwoOscillatorRun RunTwoOscillators(bool bdf, double slow, double fast) {
  constexpr double kEnd = 10.0;
  const std::vector<double> atol = {slow, slow, fast, fast};
  std::unique_ptr<Integrator> integ;
  if (bdf) {
    CvodeSettings s;
    s.rtol = 1e-14;
    s.atol_state = atol;
    integ = MakeCvode(4, s);
  } else {
    Dopri5Settings s{1e-14, 0.0};
    s.atol_state = atol;
    integ = std::make_unique<Dopri5>(4, s);
  }
  const TwoOscillators f;
  std::vector<double> x = {1.0, 0.0, 1.0, 0.0};
  TwoOscillatorRun out;
  out.steps = test_support::IntegrateTo(*integ, f, kEnd, 1e-3, &x);
  out.slow_error = std::abs(x[0] - std::cos(kEnd));
  out.fast_error = std::abs(x[2] - std::cos(TwoOscillators::kFast * kEnd));
  return out;
}

// Absolute tolerances by state (IntegratorSettings::atol_position ... atol_rate give them by
// kind of state): each state is held to its own. With a loose tolerance on the fast
// oscillator only, the tight slow one sets the steps and keeps its accuracy, the fast one is
// no longer held to 1e-10 (far fewer steps, a larger error), and loosening the slow one too
// costs it its accuracy: the step size follows whichever state is held tightest for its
// dynamics, as an error norm weighted state by state must.
TEST(AbsoluteTolerance, EachStateIsHeldToItsOwn) {
  for (const bool bdf : {false, true}) {
    if (bdf && !HaveCvode()) continue;
    const TwoOscillatorRun tight = RunTwoOscillators(bdf, 1e-10, 1e-10);
    const TwoOscillatorRun mixed = RunTwoOscillators(bdf, 1e-10, 1e-2);
    const TwoOscillatorRun loose = RunTwoOscillators(bdf, 1e-2, 1e-2);
    const char* which = bdf ? "BDF" : "DOPRI5";
    // Global error over 10 s at a local tolerance of 1e-10: well under 1e-6.
    EXPECT_LT(tight.slow_error, 1e-6) << which;
    EXPECT_LT(tight.fast_error, 1e-6) << which;
    EXPECT_LT(mixed.slow_error, 1e-6) << which;
    EXPECT_GT(mixed.fast_error, 100.0 * tight.fast_error) << which;
    EXPECT_GT(tight.steps, 3 * mixed.steps) << which;
    EXPECT_GT(mixed.steps, loose.steps) << which;  // the slow one now sets them
    EXPECT_GT(loose.slow_error, 100.0 * mixed.slow_error) << which;
  }
}

}  // namespace
}  // namespace decel::sim
