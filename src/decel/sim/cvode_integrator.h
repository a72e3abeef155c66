// Variable-order BDF with Newton iterations and a dense finite-difference Jacobian: SUNDIALS
// CVODE (Hindmarsh et al., ACM TOMS 31(3), 2005), for stiff systems such as parachutes on
// stiff, heavily damped bridle legs (docs/integrators.md). Built when SUNDIALS is found
// (DECEL_HAVE_SUNDIALS); the deck selects it with `integrator: {method: bdf}`.
#pragma once

#include <memory>
#include <vector>

#include "decel/sim/integrator.h"

namespace decel::sim {

struct CvodeSettings {
  double rtol = 1e-8;
  double atol = 1e-8;
  /// Absolute tolerance of each state (size n), replacing `atol` when not empty.
  std::vector<double> atol_state;
  long max_internal_steps = 100000;
  int max_order = 5;
  /// CVODE's Newton convergence coefficient (its default 0.1): the iteration stops when its
  /// estimated error is below this fraction of the local error test's. On the Huygens
  /// multi-body descent 0.1 leaves iteration errors that fail the error test in 5.5 % of the
  /// steps (227 k steps); 0.03 takes 168 k steps at 2/3 of the time, 0.01 143 k steps but
  /// more Newton failures (bench/README.md).
  double newton_coefficient = 0.03;
  /// Steps between Newton-matrix updates when the Rhs has a stiff part (CVODE's default, used
  /// otherwise, is 20). Such an update is cheap (the stiff part's Jacobian, analytic for
  /// multi-body bridles, and an LU), and the bridle's directions turn with the bodies' spin:
  /// on the Huygens descent every 20 steps left 13.7 k Newton failures in 147 k steps, every 5
  /// 9.3 k in 140 k, 7 % faster (bench/README.md).
  int split_setup_interval = 5;
};

/// True when this build has CVODE.
bool HaveCvode();

/// Creates the CVODE integrator for n states; null when this build has no SUNDIALS.
std::unique_ptr<Integrator> MakeCvode(size_t n, const CvodeSettings& s);

}  // namespace decel::sim
