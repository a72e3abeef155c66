// Helper shared by the integrator tests: step an integrator from t = 0 to an end time the way
// the run loop does, without events or output.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "decel/sim/integrator.h"

namespace decel::test_support {

/// Integrates ẋ = f from (0, x) to t_end in place and returns the accepted steps. A
/// self-stepping integrator (CVODE) is asked for the whole remaining interval at each step and
/// takes its own; an adaptive one starts at h0 and follows its proposals, retrying a rejected
/// step (a fixed-step one keeps h0). A failure is a test failure and ends the integration.
inline long IntegrateTo(sim::Integrator& integ, const sim::Rhs& f, double t_end, double h0,
                        std::vector<double>* x) {
  const size_t n = x->size();
  std::vector<double> f0(n), x1(n), f1(n);
  const bool self = integ.self_stepping();
  double t = 0.0, h = h0;
  f.Eval(t, x->data(), f0.data());
  integ.Reset(t, x->data());
  long steps = 0;
  while (t < t_end) {
    const double step = self ? t_end - t : std::min(h, t_end - t);
    const sim::StepOutcome o = integ.Step(f, t, x->data(), f0.data(), step, x1.data(), f1.data());
    if (o.failure) {
      ADD_FAILURE() << o.failure;
      break;
    }
    if (!self && o.h_next > 0.0) h = o.h_next;
    if (!o.accepted) continue;
    t += self ? o.h_taken : step;
    *x = x1;
    f0 = f1;
    ++steps;
  }
  return steps;
}

}  // namespace decel::test_support
