// Additive Runge–Kutta IMEX integration: SUNDIALS ARKODE's ARKStep (Reynolds, Gardner,
// Woodward, Chinomona, "ARKODE: a flexible IVP solver infrastructure for one-step methods",
// ACM TOMS 49(2), 2023) with the additive Runge–Kutta pairs of Kennedy & Carpenter, "Additive
// Runge–Kutta schemes for convection–diffusion–reaction equations" (Appl. Numer. Math. 44,
// 2003) and "Higher-order additive Runge–Kutta schemes for ordinary differential equations"
// (Appl. Numer. Math. 136, 2019). The stiff part of f (Rhs::EvalStiff: kinematics and
// connector loads such as bridle legs) is implicit, with its Jacobian (Rhs::StiffJacobian) in
// a dense Newton solve; the rest (f − f_stiff: aerodynamics, gravity, gyroscopic terms) is
// explicit (docs/integrators.md). Built when SUNDIALS' ARKODE is found
// (DECEL_HAVE_ARKODE); the deck selects it with `integrator: {method: ark_imex}`.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "decel/sim/integrator.h"

namespace decel::sim {

struct ArkodeSettings {
  double rtol = 1e-8;
  double atol = 1e-8;
  /// Absolute tolerance of each state (size n), replacing `atol` when not empty.
  std::vector<double> atol_state = {};
  /// Order of the ARK pair: 3 (ARK3(2)4L[2]SA), 4 (ARK4(3)6L[2]SA) or 5 (ARK5(4)8L[2]SA).
  int order = 4;
  long max_internal_steps = 100000;
};

/// True when this build has ARKODE.
bool HaveArkode();

/// Creates the ARKStep IMEX integrator for n states; null when this build has no ARKODE.
std::unique_ptr<Integrator> MakeArkode(size_t n, const ArkodeSettings& s);

}  // namespace decel::sim
