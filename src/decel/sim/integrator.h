// Integrators for x' = f(t, x) on a flat state array (docs/integrators.md):
//  - fixed-step classical Runge–Kutta 4 with a cubic Hermite dense output;
//  - adaptive Dormand–Prince 5(4) (Dormand & Prince 1980; Hairer, Nørsett & Wanner, Solving
//    ODEs I, §II.4–II.6) with FSAL, error control and its 4th-order continuous extension.
// All scratch is allocated at construction; Step and Dense never allocate.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace decel::sim {

using std::size_t;

/// The right-hand side. Pure: same (t, x), same xdot.
class Rhs {
 public:
  virtual ~Rhs() = default;
  virtual void Eval(double t, const double* x, double* xdot) const = 0;
  /// True if state component j is inert under the current discrete state: its derivative is
  /// zero whatever the state (a body not simulated now, a parachute state with no rate in its
  /// phase), so it keeps its value and its Newton correction is zero. An implicit integrator
  /// may hold it out of its system; false is always safe.
  virtual bool Inert(size_t j) const {
    (void)j;
    return false;
  }
  /// A cheap part of f that carries its stiff, fast-turning terms (connectors, kinematics), for
  /// the Newton matrix of an implicit integrator: J ≈ J_rest + ∂f_stiff/∂x, with J_rest held from
  /// the last full Jacobian. Returns false if there is none (then nothing is written).
  virtual bool EvalStiff(double t, const double* x, double* xdot) const {
    (void)t;
    (void)x;
    (void)xdot;
    return false;
  }
  /// ∂f_stiff/∂x analytic, into the column-major k×k `jac` (overwritten), for the states with
  /// compact[j] >= 0 (their row and column). Returns false (nothing written) if it is not
  /// available here: the integrator then differences EvalStiff.
  virtual bool StiffJacobian(double t, const double* x, const int* compact, size_t k,
                             double* jac) const {
    (void)t;
    (void)x;
    (void)compact;
    (void)k;
    (void)jac;
    return false;
  }
};

/// An implicit integrator's own counters over a whole run (zero for the explicit ones).
struct SolverStats {
  long newton_iterations = 0;
  long newton_failures = 0;           ///< Newton convergence failures (step retried)
  long error_test_failures = 0;       ///< local error test failures (step retried smaller)
  long matrix_updates = 0;            ///< Newton-matrix set-ups (each factors the matrix)
  long full_jacobians = 0;            ///< difference quotients of the whole f
  long stiff_jacobians = 0;           ///< Jacobians of the stiff part only (Rhs::EvalStiff)
  long analytic_stiff_jacobians = 0;  ///< ... of them analytic (Rhs::StiffJacobian)
};

struct StepOutcome {
  bool accepted = true;
  double error = 0.0;    ///< scaled error norm (DOPRI5), 0 for RK4
  double h_next = 0.0;   ///< proposed next step
  double h_taken = 0.0;  ///< the step actually taken (self-stepping integrators may stop short)
  const char* failure = nullptr;  ///< set when the integrator cannot go on (the run fails)
};

class Integrator {
 public:
  explicit Integrator(size_t n) : n_(n) {}
  virtual ~Integrator() = default;
  size_t size() const { return n_; }
  /// Tries a step of size h from (t, x) where f0 = f(t, x). Writes x1 and f1 = f(t + h, x1);
  /// on acceptance (always with `force_accept`, used to land on an event time inside an
  /// accepted step) prepares the dense output of this step.
  virtual StepOutcome Step(const Rhs& f, double t, const double* x, const double* f0, double h,
                           double* x1, double* f1, bool force_accept = false) = 0;
  /// State at t + θ·h of the last accepted step, θ ∈ [0, 1].
  virtual void Dense(double theta, double* out) const = 0;
  /// State at time t inside the last accepted step.
  void DenseAt(double t, double* out) const {
    Dense(last_h_ > 0.0 ? std::clamp((t - last_t_) / last_h_, 0.0, 1.0) : 1.0, out);
  }
  /// Self-stepping integrators (CVODE) choose their own steps up to the requested one and
  /// keep their own copy of the state: the run loop calls Reset after changing it.
  virtual bool self_stepping() const { return false; }
  virtual void Reset(double t, const double* x) {
    (void)t;
    (void)x;
  }
  /// Order of the method (for step-size heuristics).
  virtual int order() const = 0;
  /// A first step [s] from (t, x), where f0 = f(t, x), of at most h_max, for an integrator that
  /// chooses its steps from an error estimate; h_max for the others.
  virtual double InitialStep(const Rhs& f, double t, const double* x, const double* f0,
                             double h_max) {
    (void)f;
    (void)t;
    (void)x;
    (void)f0;
    return h_max;
  }
  /// Right-hand-side evaluations so far.
  long evaluations() const { return evaluations_; }
  /// The solver's own counters so far (implicit integrators).
  virtual SolverStats stats() const { return {}; }
  /// Continues the counters of a run restarted from a checkpoint (sim/checkpoint.h): a fresh
  /// integrator counts on from `evaluations` and `stats`.
  virtual void ContinueCounters(long evaluations, const SolverStats& stats) {
    (void)stats;
    evaluations_ = evaluations;
  }

 protected:
  size_t n_;
  long evaluations_ = 0;
  double last_t_ = 0.0;  ///< start of the last accepted step
  double last_h_ = 0.0;  ///< its length
};

class Rk4 final : public Integrator {
 public:
  explicit Rk4(size_t n);
  StepOutcome Step(const Rhs& f, double t, const double* x, const double* f0, double h, double* x1,
                   double* f1, bool force_accept = false) override;
  void Dense(double theta, double* out) const override;
  int order() const override { return 4; }

 private:
  std::vector<double> k2_, k3_, k4_, tmp_;
  // Hermite data of the last step
  std::vector<double> x0_, x1_, f0_, f1_;
  double h_ = 0.0;
};

/// The first four coefficients of the dense output shared by DOPRI5 and DOP853 (Hairer et al.,
/// §II.6 and §II.10, the CONT arrays of dopri5.f and dop853.f) over an accepted step of length
/// h from x (derivative f0) to x1 (derivative f1): r1 = x, r2 = x1 − x, r3 = h·f0 − r2,
/// r4 = r2 − h·f1 − r3.
void DenseHermiteTerms(size_t n, double h, const double* x, const double* x1, const double* f0,
                       const double* f1, double* r1, double* r2, double* r3, double* r4);

/// Hairer's starting step for an explicit method of order `order` with an error estimate
/// (Hairer, Nørsett & Wanner, Solving ODEs I, 2nd ed., §II.4, "Starting step size"; the HINIT
/// of dopri5.f and dop853.f): from the weighted norms of x, f0 = f(t, x) and of the change of f
/// over an explicit Euler step, at most 100·h0 and h_max. `atol` per state, `tmp` and `k2`
/// scratch of n values; one evaluation of f, counted in *evaluations.
double HairerInitialStep(const Rhs& f, double t, const double* x, const double* f0, size_t n,
                         const double* atol, double rtol, double h_max, int order, double* tmp,
                         double* k2, long* evaluations);

/// The next step's factor from a step's scaled error norm `err`, shared by DOPRI5 and DOP853
/// (Hairer et al., §II.4, "Automatic step size control"): safety·err^power (power −1/(q+1), q the
/// error estimate's order) kept within [fac_min, fac_max]; fac_max for a zero error.
inline double ErrorStepFactor(double err, double power, double safety, double fac_min,
                              double fac_max) {
  return err == 0.0 ? fac_max : std::clamp(safety * std::pow(err, power), fac_min, fac_max);
}

struct Dopri5Settings {
  double rtol = 1e-9;
  double atol = 1e-9;
  /// Absolute tolerance of each state (size n), replacing `atol` when not empty.
  std::vector<double> atol_state = {};
  double safety = 0.9;
  double fac_min = 0.2;
  double fac_max = 5.0;
};

class Dopri5 final : public Integrator {
 public:
  Dopri5(size_t n, Dopri5Settings s);
  StepOutcome Step(const Rhs& f, double t, const double* x, const double* f0, double h, double* x1,
                   double* f1, bool force_accept = false) override;
  void Dense(double theta, double* out) const override;
  int order() const override { return 5; }
  /// Hairer's starting step (Solving ODEs I, §II.4, "starting step size").
  double InitialStep(const Rhs& f, double t, const double* x, const double* f0,
                     double h_max) override;

 private:
  Dopri5Settings s_;
  std::vector<double> atol_;  // per state: s_.atol_state, or s_.atol for all
  std::vector<double> k2_, k3_, k4_, k5_, k6_, tmp_;
  std::vector<double> r1_, r2_, r3_, r4_, r5_;  // dense-output coefficients
};

}  // namespace decel::sim
