#include "decel/mc/optimizer.h"

#include <nlopt.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace decel::mc {
namespace {

nlopt_algorithm NloptAlgorithm(Algorithm a) {
  switch (a) {
    case Algorithm::kCobyla:
      return NLOPT_LN_COBYLA;
    case Algorithm::kBobyqa:
      return NLOPT_LN_BOBYQA;
    case Algorithm::kDirectL:
      return NLOPT_GN_DIRECT_L;
    case Algorithm::kCrs2:
      return NLOPT_GN_CRS2_LM;
    case Algorithm::kIsres:
      return NLOPT_GN_ISRES;
  }
  return NLOPT_LN_COBYLA;
}

bool TakesConstraints(Algorithm a) { return a == Algorithm::kCobyla || a == Algorithm::kIsres; }

const char* ResultText(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "success";
    case NLOPT_STOPVAL_REACHED:
      return "objective target reached";
    case NLOPT_FTOL_REACHED:
      return "objective tolerance reached";
    case NLOPT_XTOL_REACHED:
      return "input tolerance reached";
    case NLOPT_MAXEVAL_REACHED:
      return "maximum number of evaluations reached";
    case NLOPT_MAXTIME_REACHED:
      return "maximum time reached";
    case NLOPT_FAILURE:
      return "NLopt failure";
    case NLOPT_INVALID_ARGS:
      return "invalid arguments";
    case NLOPT_OUT_OF_MEMORY:
      return "out of memory";
    case NLOPT_ROUNDOFF_LIMITED:
      return "roundoff limited progress (the result is typically still useful)";
    case NLOPT_FORCED_STOP:
      return "stopped by an error in an evaluation";
    default:
      return "unknown NLopt result";
  }
}

// The state the NLopt callbacks share: the last point evaluated (NLopt asks for the objective
// and the constraints at the same point in separate calls), the running penalties and the best.
struct Problem {
  const OptimizerSettings* s = nullptr;
  const Evaluate* evaluate = nullptr;
  size_t m = 0;
  std::vector<double> last_u;  ///< unit-cube point of `last`
  Evaluation last;
  bool have_last = false;
  double sign = 1.0;
  // Penalties for failed points.
  double worst = -std::numeric_limits<double>::infinity();
  double best_seen = std::numeric_limits<double>::infinity();
  double max_violation = 0.0;
  // The answer.
  OptimizerResult result;
  double best_violation = std::numeric_limits<double>::infinity();
  std::string error;
  nlopt_opt opt = nullptr;  ///< the outer optimiser (stopped when the budget is spent)
  bool budget_spent = false;

  std::vector<double> Natural(const double* u) const {
    std::vector<double> x(s->lower.size());
    for (size_t i = 0; i < x.size(); ++i) x[i] = s->lower[i] + u[i] * (s->upper[i] - s->lower[i]);
    return x;
  }

  bool Same(const double* u) const {
    if (!have_last) return false;
    for (size_t i = 0; i < last_u.size(); ++i) {
      if (std::bit_cast<uint64_t>(u[i]) != std::bit_cast<uint64_t>(last_u[i])) return false;
    }
    return true;
  }

  // Evaluates the point if it is not the last one; the values the optimiser sees (minimised,
  // failed points penalised) are in `last`.
  void At(const double* u) {
    if (Same(u)) return;
    last_u.assign(u, u + s->lower.size());
    have_last = true;
    if (result.evaluations >= s->max_evaluations) {
      // An augmented Lagrangian's subsidiary search may ask for one more: the budget is the
      // number of points evaluated, so stop instead.
      budget_spent = true;
      nlopt_force_stop(opt);
      last.objective = std::isfinite(worst) ? worst : 0.0;
      last.constraints.assign(m, max_violation + 1.0);
      return;
    }
    const std::vector<double> x = Natural(u);
    Evaluation e;
    try {
      e = (*evaluate)(x);
    } catch (const std::exception& ex) {
      error = ex.what();
      e.ok = false;
    }
    const int index = result.evaluations++;
    if (e.ok && e.constraints.size() != m) e.ok = false;
    if (e.ok) {
      for (double c : e.constraints) e.ok = e.ok && std::isfinite(c);
      e.ok = e.ok && std::isfinite(e.objective);
    }
    Evaluation seen;
    if (e.ok) {
      const double f = sign * e.objective;
      worst = std::max(worst, f);
      best_seen = std::min(best_seen, f);
      double violation = 0.0;
      for (double c : e.constraints) violation = std::max(violation, c);
      max_violation = std::max(max_violation, violation);
      seen.ok = true;
      seen.objective = f;
      seen.constraints = e.constraints;
      // The best point: feasible with the lowest objective, else the least violation.
      const bool feasible = violation <= s->constraint_tolerance;
      const double f_best = sign * result.objective;
      const bool better = result.best_evaluation < 0 ||
                          (feasible && (!result.feasible || f < f_best)) ||
                          (!feasible && !result.feasible && violation < best_violation);
      if (better) {
        result.x = x;
        result.objective = e.objective;
        result.constraints = e.constraints;
        result.feasible = feasible;
        result.best_evaluation = index;
        best_violation = violation;
      }
    } else {
      // Infeasible: worse than every successful point so far, every constraint violated.
      const double spread = std::isfinite(worst) ? std::max(worst - best_seen, 1.0) : 1.0;
      seen.objective = std::isfinite(worst) ? worst + spread : 1.0;
      seen.constraints.assign(m, max_violation + 1.0);
    }
    last = std::move(seen);
  }
};

double Objective(unsigned, const double* u, double* grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  (void)grad;  // derivative-free algorithms only
  p->At(u);
  return p->last.objective;
}

void Constraints(unsigned m, double* out, unsigned, const double* u, double* grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  (void)grad;
  p->At(u);
  for (unsigned j = 0; j < m; ++j) out[j] = p->last.constraints[j];
}

void Stop(nlopt_opt o, const OptimizerSettings& s, size_t n, int max_evaluations) {
  nlopt_set_xtol_abs1(o, s.x_tolerance);
  if (s.f_tolerance > 0.0) nlopt_set_ftol_rel(o, s.f_tolerance);
  if (max_evaluations > 0) nlopt_set_maxeval(o, max_evaluations);
  std::vector<double> step(n, s.initial_step);
  nlopt_set_initial_step(o, step.data());
}

}  // namespace

OptimizerResult Optimize(const OptimizerSettings& s, size_t m, const Evaluate& evaluate) {
  const size_t n = s.lower.size();
  if (n == 0 || s.upper.size() != n || (!s.start.empty() && s.start.size() != n))
    throw std::invalid_argument("optimiser: bounds and start must have one value per input");
  for (size_t i = 0; i < n; ++i) {
    if (!(s.lower[i] < s.upper[i])) throw std::invalid_argument("optimiser: lower >= upper");
  }
  Problem p;
  p.s = &s;
  p.evaluate = &evaluate;
  p.m = m;
  p.sign = s.minimize ? 1.0 : -1.0;
  p.result.objective = std::numeric_limits<double>::quiet_NaN();

  const auto dim = static_cast<unsigned>(n);
  const bool wrap = m > 0 && !TakesConstraints(s.algorithm);
  nlopt_opt o = nlopt_create(wrap ? NLOPT_AUGLAG : NloptAlgorithm(s.algorithm), dim);
  nlopt_opt sub = nullptr;
  if (!o) throw std::runtime_error("optimiser: NLopt cannot create the algorithm");
  const std::vector<double> lo(n, 0.0), hi(n, 1.0);
  nlopt_set_lower_bounds(o, lo.data());
  nlopt_set_upper_bounds(o, hi.data());
  nlopt_set_min_objective(o, Objective, &p);
  if (m > 0) {
    const std::vector<double> tol(m, s.constraint_tolerance);
    nlopt_add_inequality_mconstraint(o, static_cast<unsigned>(m), Constraints, &p, tol.data());
  }
  Stop(o, s, n, s.max_evaluations);
  if (wrap) {
    sub = nlopt_create(NloptAlgorithm(s.algorithm), dim);
    // Each augmented-Lagrangian iteration a subsidiary search: a local one ends at its
    // tolerance, a global one at a fifth of the budget (so the multipliers are updated a few
    // times); the outer budget limits them all.
    Stop(sub, s, n,
         IsGlobal(s.algorithm) ? std::max(20 * static_cast<int>(n + 1), s.max_evaluations / 5) : 0);
    nlopt_set_local_optimizer(o, sub);
  }
  p.opt = o;
  nlopt_srand(static_cast<unsigned long>(s.seed));
  std::vector<double> u(n, 0.5);
  if (!s.start.empty()) {
    for (size_t i = 0; i < n; ++i)
      u[i] = std::clamp((s.start[i] - s.lower[i]) / (s.upper[i] - s.lower[i]), 0.0, 1.0);
  }
  double f = 0.0;
  const nlopt_result r = nlopt_optimize(o, u.data(), &f);
  if (sub) nlopt_destroy(sub);
  nlopt_destroy(o);

  OptimizerResult out = std::move(p.result);
  out.message = ResultText(r);
  if (!p.error.empty()) out.message += ": " + p.error;
  if (r == NLOPT_MAXEVAL_REACHED || r == NLOPT_MAXTIME_REACHED || p.budget_spent) {
    out.status = "max_evaluations";
    if (p.budget_spent) out.message = ResultText(NLOPT_MAXEVAL_REACHED);
  } else if (r > 0 || r == NLOPT_ROUNDOFF_LIMITED) {
    out.status = "converged";
  } else {
    out.status = "failed";
  }
  if (out.best_evaluation < 0) {
    out.status = "failed";
    out.message += "; no evaluation succeeded";
  } else if (!out.feasible) {
    out.status = "failed";
    out.message += "; no feasible point was found";
  }
  return out;
}

}  // namespace decel::mc
