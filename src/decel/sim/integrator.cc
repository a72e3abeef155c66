#include "decel/sim/integrator.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace decel::sim {

// ---- RK4 ------------------------------------------------------------------------------------

Rk4::Rk4(size_t n)
    : Integrator(n), k2_(n), k3_(n), k4_(n), tmp_(n), x0_(n), x1_(n), f0_(n), f1_(n) {}

StepOutcome Rk4::Step(const Rhs& f, double t, const double* x, const double* f0, double h,
                      double* x1, double* f1, bool) {
  const size_t n = n_;
  for (size_t i = 0; i < n; ++i) tmp_[i] = x[i] + 0.5 * h * f0[i];
  f.Eval(t + 0.5 * h, tmp_.data(), k2_.data());
  for (size_t i = 0; i < n; ++i) tmp_[i] = x[i] + 0.5 * h * k2_[i];
  f.Eval(t + 0.5 * h, tmp_.data(), k3_.data());
  for (size_t i = 0; i < n; ++i) tmp_[i] = x[i] + h * k3_[i];
  f.Eval(t + h, tmp_.data(), k4_.data());
  for (size_t i = 0; i < n; ++i) {
    x1[i] = x[i] + h / 6.0 * (f0[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
  }
  f.Eval(t + h, x1, f1);
  evaluations_ += 4;
  std::copy(x, x + n, x0_.begin());
  std::copy(x1, x1 + n, x1_.begin());
  std::copy(f0, f0 + n, f0_.begin());
  std::copy(f1, f1 + n, f1_.begin());
  h_ = h;
  last_t_ = t;
  last_h_ = h;
  return StepOutcome{true, 0.0, h, h, nullptr};
}

void Rk4::Dense(double th, double* out) const {
  // Cubic Hermite interpolation between (x0, f0) and (x1, f1).
  const double h00 = (1 + 2 * th) * (1 - th) * (1 - th);
  const double h10 = th * (1 - th) * (1 - th);
  const double h01 = th * th * (3 - 2 * th);
  const double h11 = th * th * (th - 1);
  for (size_t i = 0; i < n_; ++i) {
    out[i] = h00 * x0_[i] + h10 * h_ * f0_[i] + h01 * x1_[i] + h11 * h_ * f1_[i];
  }
}

// ---- Dormand–Prince 5(4) --------------------------------------------------------------------

namespace {
// Butcher tableau (Dormand & Prince 1980; Hairer et al. Table 5.2).
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                 a76 = 11.0 / 84;
// Error estimate: b5 − b4.
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
// Continuous extension (Hairer's DOPRI5 code, contd5).
constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                 d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                 d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
}  // namespace

Dopri5::Dopri5(size_t n, Dopri5Settings s)
    : Integrator(n),
      s_(std::move(s)),
      atol_(s_.atol_state.size() == n ? s_.atol_state : std::vector<double>(n, s_.atol)),
      k2_(n),
      k3_(n),
      k4_(n),
      k5_(n),
      k6_(n),
      tmp_(n),
      r1_(n),
      r2_(n),
      r3_(n),
      r4_(n),
      r5_(n) {}

StepOutcome Dopri5::Step(const Rhs& f, double t, const double* x, const double* k1, double h,
                         double* x1, double* k7, bool force_accept) {
  const size_t n = n_;
  for (size_t i = 0; i < n; ++i) tmp_[i] = x[i] + h * a21 * k1[i];
  f.Eval(t + c2 * h, tmp_.data(), k2_.data());
  for (size_t i = 0; i < n; ++i) tmp_[i] = x[i] + h * (a31 * k1[i] + a32 * k2_[i]);
  f.Eval(t + c3 * h, tmp_.data(), k3_.data());
  for (size_t i = 0; i < n; ++i) {
    tmp_[i] = x[i] + h * (a41 * k1[i] + a42 * k2_[i] + a43 * k3_[i]);
  }
  f.Eval(t + c4 * h, tmp_.data(), k4_.data());
  for (size_t i = 0; i < n; ++i) {
    tmp_[i] = x[i] + h * (a51 * k1[i] + a52 * k2_[i] + a53 * k3_[i] + a54 * k4_[i]);
  }
  f.Eval(t + c5 * h, tmp_.data(), k5_.data());
  for (size_t i = 0; i < n; ++i) {
    tmp_[i] = x[i] + h * (a61 * k1[i] + a62 * k2_[i] + a63 * k3_[i] + a64 * k4_[i] + a65 * k5_[i]);
  }
  f.Eval(t + h, tmp_.data(), k6_.data());
  for (size_t i = 0; i < n; ++i) {
    x1[i] = x[i] + h * (a71 * k1[i] + a73 * k3_[i] + a74 * k4_[i] + a75 * k5_[i] + a76 * k6_[i]);
  }
  f.Eval(t + h, x1, k7);
  evaluations_ += 6;

  // Scaled RMS error norm.
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double e =
        h * (e1 * k1[i] + e3 * k3_[i] + e4 * k4_[i] + e5 * k5_[i] + e6 * k6_[i] + e7 * k7[i]);
    const double sc = atol_[i] + s_.rtol * std::max(std::abs(x[i]), std::abs(x1[i]));
    sum += (e / sc) * (e / sc);
  }
  const double err = std::sqrt(sum / static_cast<double>(n));
  StepOutcome out;
  out.error = err;
  out.h_taken = h;
  if (!std::isfinite(err)) {
    out.accepted = false;
    out.h_next = h * s_.fac_min;
    return out;
  }
  const double fac = ErrorStepFactor(err, -0.2, s_.safety, s_.fac_min, s_.fac_max);
  out.accepted = err <= 1.0 || force_accept;
  out.h_next = h * (out.accepted ? fac : std::min(1.0, fac));
  if (out.accepted) {
    last_t_ = t;
    last_h_ = h;
    DenseHermiteTerms(n, h, x, x1, k1, k7, r1_.data(), r2_.data(), r3_.data(), r4_.data());
    for (size_t i = 0; i < n; ++i) {
      r5_[i] =
          h * (d1 * k1[i] + d3 * k3_[i] + d4 * k4_[i] + d5 * k5_[i] + d6 * k6_[i] + d7 * k7[i]);
    }
  }
  return out;
}

void Dopri5::Dense(double th, double* out) const {
  const double th1 = 1.0 - th;
  for (size_t i = 0; i < n_; ++i) {
    out[i] = r1_[i] + th * (r2_[i] + th1 * (r3_[i] + th * (r4_[i] + th1 * r5_[i])));
  }
}

void DenseHermiteTerms(size_t n, double h, const double* x, const double* x1, const double* f0,
                       const double* f1, double* r1, double* r2, double* r3, double* r4) {
  for (size_t i = 0; i < n; ++i) {
    const double dy = x1[i] - x[i];
    const double bspl = h * f0[i] - dy;
    r1[i] = x[i];
    r2[i] = dy;
    r3[i] = bspl;
    r4[i] = dy - h * f1[i] - bspl;
  }
}

double HairerInitialStep(const Rhs& f, double t, const double* x, const double* f0, size_t n,
                         const double* atol, double rtol, double h_max, int order, double* tmp,
                         double* k2, long* evaluations) {
  double dnf = 0.0, dny = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double sk = atol[i] + rtol * std::abs(x[i]);
    dnf += (f0[i] / sk) * (f0[i] / sk);
    dny += (x[i] / sk) * (x[i] / sk);
  }
  double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : std::sqrt(dny / dnf) * 0.01;
  h = std::min(h, h_max);
  for (size_t i = 0; i < n; ++i) tmp[i] = x[i] + h * f0[i];
  f.Eval(t + h, tmp, k2);
  ++*evaluations;
  double der2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double sk = atol[i] + rtol * std::abs(x[i]);
    const double d = (k2[i] - f0[i]) / sk;
    der2 += d * d;
  }
  der2 = std::sqrt(der2) / h;
  const double der12 = std::max(std::abs(der2), std::sqrt(dnf));
  const double h1 = der12 <= 1e-15 ? std::max(1e-6, std::abs(h) * 1e-3)
                                   : std::pow(0.01 / der12, 1.0 / static_cast<double>(order));
  return std::min({100.0 * h, h1, h_max});
}

double Dopri5::InitialStep(const Rhs& f, double t, const double* x, const double* f0,
                           double h_max) {
  return HairerInitialStep(f, t, x, f0, n_, atol_.data(), s_.rtol, h_max, order(), tmp_.data(),
                           k2_.data(), &evaluations_);
}

}  // namespace decel::sim
