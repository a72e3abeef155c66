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
  std::vector<double> atol_state = {};
  long max_internal_steps = 100000;
  int max_order = 5;
  /// CVODE's Newton convergence coefficient (its default): the iteration stops when its
  /// estimated error is below this fraction of the local error test's. Session 3 used 0.03,
  /// when the stiff part's quotient was inaccurate and stale matrices left iteration errors
  /// that failed the error test; with the analytic stiff Jacobian refreshed every 3 steps the
  /// default is faster on the Huygens descent (0.03: 0.86 s, 0.1: 0.79 s; bench/README.md).
  double newton_coefficient = 0.1;
  /// Steps between Newton-matrix updates when the Rhs has a stiff part (CVODE's default, used
  /// otherwise, is 20). Such an update is cheap (the stiff part's Jacobian, analytic for
  /// multi-body bridles, and a 24×24 LU), and the bridle's directions turn with the bodies'
  /// spin: on the Huygens descent every 10 steps left 11.7 k Newton failures in 135 k steps,
  /// every 5 steps 5.9 k in 122 k, every 3 steps 1.5 k in 113 k (bench/README.md "session 4").
  int split_setup_interval = 3;
};

/// True when this build has CVODE.
bool HaveCvode();

/// Creates the CVODE integrator for n states; null when this build has no SUNDIALS.
std::unique_ptr<Integrator> MakeCvode(size_t n, const CvodeSettings& s);

}  // namespace decel::sim
