// DOP853 (docs/integrators.md "DOP853") on problems with exact solutions: 8th-order
// convergence, the 7th-order dense output, error control, event location, and issue 18's
// simple descent against its SciPy reference (bench/simple_descent/README.md).
#include "decel/sim/dop853.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "decel/io/deck.h"
#include "decel/sim/memory_history.h"
#include "decel/sim/run.h"
#include "support/run_deck.h"

namespace decel::sim {
namespace {

// y' = y·cos t, y(0) = 1: y = exp(sin t). Not linear in t, so no stage is exact by accident.
class ExpSin final : public Rhs {
 public:
  void Eval(double t, const double* x, double* f) const override { f[0] = x[0] * std::cos(t); }
};

// Harmonic oscillator x'' = −x: x = cos t, v = −sin t.
class Oscillator final : public Rhs {
 public:
  void Eval(double, const double* x, double* f) const override {
    f[0] = x[1];
    f[1] = -x[0];
  }
};

// y' = 1 + y², y(0) = 0: y = tan t, strongly non-linear towards π/2.
class Tangent final : public Rhs {
 public:
  void Eval(double, const double* x, double* f) const override { f[0] = 1.0 + x[0] * x[0]; }
};

// Global error at t_end of fixed steps h (every step forced accepted) on y = tan t.
double FixedStepError(double h, double t_end) {
  Tangent f;
  Dop853 dp(1, Dop853Settings{1e-6, 1e-6});
  double x = 0.0, f0, x1, f1;
  f.Eval(0.0, &x, &f0);
  const long n = std::lround(t_end / h);
  for (long i = 0; i < n; ++i) {
    dp.Step(f, static_cast<double>(i) * h, &x, &f0, h, &x1, &f1, true);
    x = x1;
    f0 = f1;
  }
  return std::abs(x - std::tan(t_end));
}

TEST(Dop853, EighthOrderConvergence) {
  const double e1 = FixedStepError(0.1, 1.4), e2 = FixedStepError(0.05, 1.4),
               e3 = FixedStepError(0.025, 1.4);
  // Errors far above round-off (tan 1.4 ≈ 5.8, its ulp ≈ 1e-15) so that the slope is the
  // method's.
  ASSERT_GT(e3, 1e-13);
  std::printf("DOP853 global errors at h = 0.1, 0.05, 0.025: %.3e %.3e %.3e\n", e1, e2, e3);
  // The slope tends to 8 as h → 0 (7.4, then 7.8 on this machine).
  EXPECT_GT(std::log2(e1 / e2), 7.0);
  EXPECT_NEAR(std::log2(e2 / e3), 8.0, 0.3);
  EXPECT_GT(std::log2(e2 / e3), std::log2(e1 / e2));
}

TEST(Dop853, TwelveEvaluationsPerStepAndThreeMoreForDenseOutput) {
  ExpSin f;
  Dop853 dp(1, Dop853Settings{1e-6, 1e-6});
  double x = 1.0, f0, x1, f1, xd;
  f.Eval(0.0, &x, &f0);
  dp.Step(f, 0.0, &x, &f0, 0.1, &x1, &f1, true);
  EXPECT_EQ(dp.evaluations(), 12);
  dp.Dense(0.5, &xd);
  dp.Dense(0.7, &xd);
  EXPECT_EQ(dp.evaluations(), 15);
  // A rejected trial after it leaves the accepted step's dense output as it was.
  double before;
  dp.Dense(0.3, &before);
  const StepOutcome o = dp.Step(f, 0.1, &x1, &f1, 50.0, &x, &f0);
  ASSERT_FALSE(o.accepted);
  double after;
  dp.Dense(0.3, &after);
  EXPECT_EQ(before, after);
}

// The dense output's error at θ inside one step of size h: a 7th-order interpolant has a
// local error O(h⁸).
double DenseError(double h, double theta) {
  ExpSin f;
  Dop853 dp(1, Dop853Settings{1e-6, 1e-6});
  const double t0 = 0.3;
  double x = std::exp(std::sin(t0)), f0, x1, f1, xd;
  f.Eval(t0, &x, &f0);
  dp.Step(f, t0, &x, &f0, h, &x1, &f1, true);
  dp.Dense(theta, &xd);
  return std::abs(xd - std::exp(std::sin(t0 + theta * h)));
}

TEST(Dop853, DenseOutputIsSeventhOrder) {
  for (double theta : {0.25, 0.5, 0.8}) {
    const double e1 = DenseError(0.8, theta), e2 = DenseError(0.4, theta);
    ASSERT_GT(e2, 1e-14) << theta;
    EXPECT_NEAR(std::log2(e1 / e2), 8.0, 0.6) << theta;
  }
  // The ends reproduce the step's end points.
  ExpSin f;
  Dop853 dp(1, Dop853Settings{1e-6, 1e-6});
  double x = 1.0, f0, x1, f1, xd;
  f.Eval(0.0, &x, &f0);
  dp.Step(f, 0.0, &x, &f0, 0.5, &x1, &f1, true);
  dp.Dense(0.0, &xd);
  EXPECT_EQ(xd, 1.0);
  dp.Dense(1.0, &xd);
  EXPECT_NEAR(xd, x1, 1e-15);
}

TEST(Dop853, MeetsToleranceOverManyPeriodsInFewerStepsThanDopri5) {
  Oscillator f;
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    int steps[2] = {0, 0};
    for (int which = 0; which < 2; ++which) {
      std::unique_ptr<Integrator> integ;
      if (which == 0) {
        integ = std::make_unique<Dop853>(2, Dop853Settings{tol, tol});
      } else {
        integ = std::make_unique<Dopri5>(2, Dopri5Settings{tol, tol});
      }
      double t = 0.0, x[2] = {1.0, 0.0}, f0[2], x1[2], f1[2];
      f.Eval(t, x, f0);
      double h = integ->InitialStep(f, t, x, f0, 10.0);
      const double t_end = 20.0 * M_PI;
      double max_dense_err = 0.0;
      while (t < t_end) {
        h = std::min(h, t_end - t);
        const StepOutcome o = integ->Step(f, t, x, f0, h, x1, f1);
        if (!o.accepted) {
          h = o.h_next;
          continue;
        }
        double xd[2];
        integ->Dense(0.37, xd);
        max_dense_err = std::max(max_dense_err, std::abs(xd[0] - std::cos(t + 0.37 * h)));
        t += h;
        std::copy(x1, x1 + 2, x);
        std::copy(f1, f1 + 2, f0);
        h = o.h_next;
        ++steps[which];
      }
      // 10 periods: the global error stays within a few hundred times the local tolerance.
      const double err = std::hypot(x[0] - std::cos(t_end), x[1] + std::sin(t_end));
      EXPECT_LT(err, 300.0 * tol) << which << " " << tol;
      EXPECT_LT(max_dense_err, 300.0 * tol) << which << " " << tol;
    }
    EXPECT_LT(steps[0], steps[1]) << tol;
    if (tol <= 1e-9) {
      EXPECT_LT(3 * steps[0], steps[1]) << tol;
    }
  }
}

// A point mass in vacuum over a flat planet (test_support::VacuumDropDeck, as
// tests/sim/events_test.cc): the ground impact at the closed-form time, in the history as its
// last row.
TEST(Dop853, GroundImpactLocatedAtTheAnalyticTime) {
  const std::string deck =
      test_support::VacuumDropDeck("{method: dop853, rtol: 1e-12, atol: 1e-9, max_step: 100 s}");
  const double g = 9.80665;
  const double t_impact = (20.0 + std::sqrt(400.0 + 2.0 * g * 1000.0)) / g;
  const auto o = test_support::RunDeckText(deck);
  ASSERT_EQ(o.r.status, RunStatus::kTerminated) << o.r.reason;
  ASSERT_EQ(o.r.events.size(), 1u);
  EXPECT_NEAR(o.r.events[0].time, t_impact, 1e-9);
  EXPECT_EQ(o.h.at(o.h.rows() - 1, 0), o.r.events[0].time);
  EXPECT_NEAR(o.h.at(o.h.rows() - 1, "ball.altitude_m"), 0.0, 1e-7);
  // Rows between steps come from the dense output: the altitude on the parabola.
  for (size_t k = 0; k + 1 < o.h.rows(); k += 7) {
    const double t = o.h.at(k, 0);
    EXPECT_NEAR(o.h.at(k, "ball.altitude_m"), 1000.0 + 20.0 * t - 0.5 * g * t * t, 1e-8) << t;
    EXPECT_NEAR(o.h.at(k, "ball.north_m"), 3.0 * t, 1e-9) << t;
  }
  // A quadratic is integrated exactly: a few steps, limited only by the error control's
  // growth factor.
  EXPECT_LT(o.r.steps, 10);
}

// Issue 18's simple descent with DOP853 (bench/simple_descent/*_dop853.yaml) against the
// SciPy DOP853 solution at rtol 1e-13 (bench/simple_descent/README.md): impact 312.796488 s,
// 8.949063 m/s, drift 30.446673 m (printed to 1e-6 s, 1e-6 m/s, 1e-6 m).
TEST(Dop853, SimpleDescentMatchesTheReference) {
  for (const char* name : {"point_mass_cd_dop853.yaml", "point_mass_cd_sparse_dop853.yaml",
                           "simple_chute_dop853.yaml"}) {
    const auto deck = io::LoadDeck(std::string(DECEL_SOURCE_DIR) + "/bench/simple_descent/" + name);
    ASSERT_EQ(deck.model->integrator.method, Method::kDop853) << name;
    MemoryHistory h;
    const RunResult r = sim::Run(*deck.model, &h);
    ASSERT_EQ(r.status, RunStatus::kTerminated) << name << ": " << r.reason;
    EXPECT_NEAR(r.time, 312.796488, 1.5e-6) << name;
    const std::string b = "payload.";
    const size_t last = h.rows() - 1;
    const double speed = std::sqrt(std::pow(h.at(last, b + "v_north_m_s"), 2) +
                                   std::pow(h.at(last, b + "v_east_m_s"), 2) +
                                   std::pow(h.at(last, b + "v_down_m_s"), 2));
    EXPECT_NEAR(speed, 8.949063, 1.5e-6) << name;
    EXPECT_NEAR(std::hypot(h.at(last, b + "north_m"), h.at(last, b + "east_m")), 30.446673, 1.5e-6)
        << name;
  }
}

}  // namespace
}  // namespace decel::sim
