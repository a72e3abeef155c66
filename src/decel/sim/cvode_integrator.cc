#include "decel/sim/cvode_integrator.h"

#ifdef DECEL_HAVE_SUNDIALS
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>
#endif

namespace decel::sim {

#ifdef DECEL_HAVE_SUNDIALS
namespace {

class Cvode final : public Integrator {
 public:
  Cvode(size_t n, const CvodeSettings& s) : Integrator(n), s_(s) {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create");
    y_ = N_VNew_Serial(static_cast<sunindextype>(n), ctx_);
    dky_ = N_VNew_Serial(static_cast<sunindextype>(n), ctx_);
    A_ = SUNDenseMatrix(static_cast<sunindextype>(n), static_cast<sunindextype>(n), ctx_);
    // The Newton matrix M = I − γJ is solved by Decel's own dense LU on the states that are
    // not inert (see Factor): CVODE still forms M in A_.
    ls_ = SUNLinSolNewEmpty(ctx_);
    if (ls_) {
      ls_->content = this;
      ls_->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
      ls_->ops->setup = [](SUNLinearSolver S, SUNMatrix A) {
        return static_cast<Cvode*>(S->content)->Factor(A);
      };
      ls_->ops->solve = [](SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
        static_cast<Cvode*>(S->content)
            ->SolveFactored(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
        return 0;
      };
      ls_->ops->free = [](SUNLinearSolver S) {
        SUNLinSolFreeEmpty(S);
        return 0;
      };
    }
    active_.reserve(n);
    mem_ = CVodeCreate(CV_BDF, ctx_);
    if (!y_ || !dky_ || !A_ || !ls_ || !mem_) throw std::runtime_error("CVODE set-up failed");
  }
  ~Cvode() override {
    CVodeFree(&mem_);
    SUNLinSolFree(ls_);
    SUNMatDestroy(A_);
    N_VDestroy(dky_);
    N_VDestroy(y_);
    SUNContext_Free(&ctx_);
  }
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;

  bool self_stepping() const override { return true; }
  int order() const override { return 5; }

  void Reset(double t, const double* x) override {
    std::copy(x, x + n_, N_VGetArrayPointer(y_));
    if (!initialised_) {
      CVodeInit(mem_, &Cvode::Rhs, t, y_);
      CVodeSStolerances(mem_, s_.rtol, s_.atol);
      CVodeSetLinearSolver(mem_, ls_, A_);
      CVodeSetJacFn(mem_, &Cvode::Jacobian);
      CVodeSetMaxNumSteps(mem_, s_.max_internal_steps);
      CVodeSetMaxOrd(mem_, s_.max_order);
      initialised_ = true;
    } else {
      // ReInit zeroes CVODE's counters: keep what was counted before it.
      long nfe = 0, nfe_ls = 0;
      CVodeGetNumRhsEvals(mem_, &nfe);
      CVodeGetNumLinRhsEvals(mem_, &nfe_ls);
      counted_before_reinit_ += nfe + nfe_ls;
      CVodeReInit(mem_, t, y_);
    }
    t_ = t;
  }

  StepOutcome Step(const decel::sim::Rhs& f, double t, const double* x0, const double*, double h,
                   double* x1, double*, bool) override {
    rhs_ = &f;
    std::copy(x0, x0 + n_, x0_.begin());
    CVodeSetUserData(mem_, this);
    CVodeSetStopTime(mem_, t + h);
    double t_reached = t;
    const int flag = CVode(mem_, t + h, y_, &t_reached, CV_ONE_STEP);
    StepOutcome out;
    if (flag < 0) {
      out.accepted = false;
      out.failure = CVodeGetReturnFlagName(flag);
      return out;
    }
    std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_, x1);
    long nfe = 0, nfe_ls = 0;
    CVodeGetNumRhsEvals(mem_, &nfe);
    CVodeGetNumLinRhsEvals(mem_, &nfe_ls);
    evaluations_ = counted_before_reinit_ + nfe + nfe_ls + jacobian_evaluations_;
    out.h_taken = t_reached - t;
    out.h_next = h;
    last_t_ = t;
    last_h_ = out.h_taken;
    t_ = t_reached;
    return out;
  }

  void Dense(double theta, double* out) const override {
    // The step's ends are states CVODE holds exactly: no interpolation (CVodeGetDky).
    if (theta >= 1.0) {
      std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_, out);
      return;
    }
    if (theta <= 0.0) {
      std::copy(x0_.begin(), x0_.end(), out);
      return;
    }
    const double t = last_t_ + theta * last_h_;
    if (CVodeGetDky(mem_, t, 0, dky_) == CV_SUCCESS) {
      std::copy(N_VGetArrayPointer(dky_), N_VGetArrayPointer(dky_) + n_, out);
    } else {
      std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_, out);
    }
  }

 private:
  // LU with partial pivoting of M restricted to the states that are not inert (an inactive
  // body's rows and columns of M are those of the identity: its J rows and columns are zero).
  // Under the Huygens stabiliser that is 41 of 67 states, and the dense LU and its solves,
  // which were half of the multi-body run's time at full size, cost (41/67)³ and (41/67)².
  // Buffers are sized at construction: no allocation here. Returns 1 (recoverable: CVODE
  // retries with a smaller step) for a singular matrix.
  int Factor(SUNMatrix A) {
    active_.clear();
    for (size_t j = 0; j < n_; ++j) {
      if (!rhs_ || !rhs_->Inert(j)) active_.push_back(j);
    }
    const size_t k = active_.size();
    for (size_t c = 0; c < k; ++c) {
      const double* col = SUNDenseMatrix_Column(A, static_cast<sunindextype>(active_[c]));
      for (size_t r = 0; r < k; ++r) lu_[c * k + r] = col[active_[r]];
    }
    for (size_t p = 0; p < k; ++p) {
      size_t piv = p;
      for (size_t r = p + 1; r < k; ++r) {
        if (std::abs(lu_[p * k + r]) > std::abs(lu_[p * k + piv])) piv = r;
      }
      pivots_[p] = piv;
      if (lu_[p * k + piv] == 0.0) return 1;
      if (piv != p) {
        for (size_t c = 0; c < k; ++c) std::swap(lu_[c * k + p], lu_[c * k + piv]);
      }
      const double inv = 1.0 / lu_[p * k + p];
      for (size_t r = p + 1; r < k; ++r) lu_[p * k + r] *= inv;
      for (size_t c = p + 1; c < k; ++c) {
        const double f = lu_[c * k + p];
        if (f == 0.0) continue;
        for (size_t r = p + 1; r < k; ++r) lu_[c * k + r] -= lu_[p * k + r] * f;
      }
    }
    return 0;
  }
  // x = M⁻¹ b with the factors of Factor (x and b may be the same array).
  void SolveFactored(const double* b, double* x) {
    const size_t k = active_.size();
    for (size_t r = 0; r < k; ++r) work_[r] = b[active_[r]];
    if (x != b) std::copy(b, b + n_, x);  // inert states: M is the identity there
    for (size_t p = 0; p < k; ++p) std::swap(work_[p], work_[pivots_[p]]);
    for (size_t c = 0; c < k; ++c) {
      const double w = work_[c];
      for (size_t r = c + 1; r < k; ++r) work_[r] -= lu_[c * k + r] * w;
    }
    for (size_t c = k; c-- > 0;) {
      work_[c] /= lu_[c * k + c];
      const double w = work_[c];
      for (size_t r = 0; r < c; ++r) work_[r] -= lu_[c * k + r] * w;
    }
    for (size_t r = 0; r < k; ++r) x[active_[r]] = work_[r];
  }

  // Dense Jacobian by forward differences, CVODE's increment with one change: the magnitude
  // |y_j| in δ_j = √ε·max(|y_j|, 1/w_j) (w the error weight) is capped at 1e3 (SI units).
  // Positions are measured from the planet's centre: on Titan |p| ≈ 2.6e6 m gives CVODE's
  // δ ≈ 4 cm, more than the static stretch of a bridle leg under a Huygens canopy (≈ 0.5 mm),
  // so the quotient saw legs go slack and the Newton iteration kept failing (Huygens
  // multi-body to T0 + 1100 s: 120 k steps with CVODE's quotient, 59 k with this one). With
  // the cap δ ≤ 15 µm for positions, still 3e4 ulps of p; other states are unchanged.
  static int Jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* user,
                      N_Vector tmp1, N_Vector tmp2, N_Vector) {
    auto* self = static_cast<Cvode*>(user);
    double* yd = N_VGetArrayPointer(y);
    const double* f0 = N_VGetArrayPointer(fy);
    double* f1 = N_VGetArrayPointer(tmp1);
    CVodeGetErrWeights(self->mem_, tmp2);
    const double* w = N_VGetArrayPointer(tmp2);
    const double srur = std::sqrt(std::numeric_limits<double>::epsilon());
    const size_t n = self->n_;
    for (size_t j = 0; j < n; ++j) {
      double* col = SUNDenseMatrix_Column(J, static_cast<sunindextype>(j));
      if (self->rhs_->Inert(j)) {
        // A body not simulated now (a released canopy): a zero column, no evaluation.
        std::fill(col, col + n, 0.0);
        continue;
      }
      const double yj = yd[j];
      const double inc = srur * std::max(std::min(std::abs(yj), 1e3), 1.0 / w[j]);
      yd[j] = yj + inc;
      const double dy = yd[j] - yj;  // the increment actually represented
      self->rhs_->Eval(t, yd, f1);
      yd[j] = yj;
      for (size_t i = 0; i < n; ++i) col[i] = (f1[i] - f0[i]) / dy;
      ++self->jacobian_evaluations_;
    }
    return 0;
  }

  static int Rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Cvode*>(user);
    self->rhs_->Eval(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  }

  CvodeSettings s_;
  std::vector<size_t> active_;                             // states solved by the LU
  std::vector<double> lu_ = std::vector<double>(n_ * n_);  // factors, column-major k×k
  std::vector<size_t> pivots_ = std::vector<size_t>(n_);   // row swapped with row p
  std::vector<double> work_ = std::vector<double>(n_);
  std::vector<double> x0_ = std::vector<double>(n_);  // start of the last step
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr, dky_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  void* mem_ = nullptr;
  const decel::sim::Rhs* rhs_ = nullptr;
  bool initialised_ = false;
  long counted_before_reinit_ = 0;  // CVODE's derivative calls before the last ReInit
  long jacobian_evaluations_ = 0;   // derivative calls of Jacobian (all runs of this object)
  double t_ = 0.0;
};

}  // namespace

bool HaveCvode() { return true; }
std::unique_ptr<Integrator> MakeCvode(size_t n, const CvodeSettings& s) {
  return std::make_unique<Cvode>(n, s);
}
#else
bool HaveCvode() { return false; }
std::unique_ptr<Integrator> MakeCvode(size_t, const CvodeSettings&) { return nullptr; }
#endif

}  // namespace decel::sim
