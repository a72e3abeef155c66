// Adaptive Dormand–Prince 8(5,3) ("DOP853"; Hairer, Nørsett & Wanner, Solving Ordinary
// Differential Equations I, 2nd ed. 1993, §II.10, and Hairer's DOP853 code): 12 stages with
// FSAL, an 8th-order solution, the error estimate blended from an embedded 5th- and 3rd-order
// pair, and the 7th-order continuous extension (3 more stages, evaluated only when the dense
// output of a step is asked for). docs/integrators.md "DOP853".
// All scratch is allocated at construction; Step and Dense never allocate.
#pragma once

#include <cstddef>
#include <vector>

#include "decel/sim/integrator.h"

namespace decel::sim {

struct Dop853Settings {
  double rtol = 1e-9;
  double atol = 1e-9;
  /// Absolute tolerance of each state (size n), replacing `atol` when not empty.
  std::vector<double> atol_state = {};
  double safety = 0.9;
  double fac_min = 1.0 / 3.0;  ///< smallest step factor (Hairer's FAC1)
  double fac_max = 6.0;        ///< largest step factor (Hairer's FAC2)
};

class Dop853 final : public Integrator {
 public:
  Dop853(size_t n, Dop853Settings s);
  StepOutcome Step(const Rhs& f, double t, const double* x, const double* f0, double h, double* x1,
                   double* f1, bool force_accept = false) override;
  /// The 7th-order continuous extension. Its first call after an accepted step evaluates the
  /// three extra stages with the Rhs given to that Step, which must still be alive and give
  /// the same f (the run loop asks for dense output only before it changes the discrete
  /// state); later calls on the same step only evaluate the polynomial.
  void Dense(double theta, double* out) const override;
  int order() const override { return 8; }
  /// Hairer's starting step (Solving ODEs I, §II.4) for an 8th-order method.
  double InitialStep(const Rhs& f, double t, const double* x, const double* f0,
                     double h_max) override;

 private:
  void PrepareDense() const;

  Dop853Settings s_;
  std::vector<double> atol_;  // per state: s_.atol_state, or s_.atol for all
  // Stages k_1 … k_16 (k_13 = f at the step end), 16·n each: `work_` for the step being
  // tried, `accepted_` for the last accepted one (swapped on acceptance, so that a rejected
  // trial leaves the dense output of the accepted step intact).
  std::vector<double> work_;
  mutable std::vector<double> accepted_;
  mutable std::vector<double> tmp_;
  // Dense-output coefficients of the last accepted step (Hairer's CONTD8: r1 = x0,
  // r2 = Δx, r3 = h·f0 − Δx, r4 = Δx − h·f1 − r3, r5…r8 from the extra stages).
  mutable std::vector<double> r_;  // 8·n
  mutable bool dense_ready_ = true;
  const Rhs* dense_rhs_ = nullptr;
  bool last_rejected_ = false;
};

}  // namespace decel::sim
