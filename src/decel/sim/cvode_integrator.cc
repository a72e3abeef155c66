#include "decel/sim/cvode_integrator.h"

#ifdef DECEL_HAVE_SUNDIALS
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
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
    ls_ = SUNLinSol_Dense(y_, A_, ctx_);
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
  std::vector<double> x0_ = std::vector<double>(n_);  // start of the last step
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr, dky_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  void* mem_ = nullptr;
  const decel::sim::Rhs* rhs_ = nullptr;
  bool initialised_ = false;
  long counted_before_reinit_ = 0;  // CVODE's derivative calls before the last ReInit
  long jacobian_evaluations_ = 0;  // derivative calls of Jacobian (all runs of this object)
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
