#include "decel/sim/arkode_integrator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#ifdef DECEL_HAVE_ARKODE
#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <vector>

#include "decel/sim/cvode_integrator.h"  // cvode_kernels: Decel's LU, norm and linear sum
#endif

namespace decel::sim {

#ifdef DECEL_HAVE_ARKODE
namespace {

// As the CVODE wrapper (cvode_integrator.cc): ARKStep integrates only the states that are not
// inert (Rhs::Inert), the others are held in full_, and its memory is re-made when the number
// of active states changes at an event. The explicit part is f − f_stiff, the implicit part
// f_stiff (Rhs::EvalStiff); a Rhs without a stiff part is integrated by the explicit table
// alone. The Newton matrix I − γ·∂f_stiff/∂y is formed at each of ARKStep's set-ups from the
// analytic stiff Jacobian (or a quotient of f_stiff) with its kinematic rows eliminated, and
// factored by cvode_kernels' LU. Nothing is allocated in a step.
class Arkode final : public Integrator {
 public:
  Arkode(size_t n, const ArkodeSettings& s) : Integrator(n), s_(s) {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create");
    active_.reserve(n);
  }
  ~Arkode() override {
    if (mem_ && std::getenv("DECEL_ARK_STATS"))
      ARKStepPrintAllStats(mem_, stderr, SUN_OUTPUTFORMAT_TABLE);
    Destroy();
    SUNContext_Free(&ctx_);
  }
  Arkode(const Arkode&) = delete;
  Arkode& operator=(const Arkode&) = delete;

  bool self_stepping() const override { return true; }
  int order() const override { return s_.order; }

  void Reset(double t, const double* x) override {
    std::copy(x, x + n_, full_.begin());
    std::copy(x, x + n_, scratch_.begin());
    t_ = t;
    pending_ = true;  // the active set is taken at the next step, when the Rhs is known
  }

  StepOutcome Step(const Rhs& f, double t, const double* x0, const double*, double h, double* x1,
                   double*, bool) override {
    rhs_ = &f;
    std::copy(x0, x0 + n_, x0_.begin());
    StepOutcome out;
    if (pending_ && !Start()) {
      out.accepted = false;
      out.failure = "ARKStep set-up failed";
      return out;
    }
    ARKStepSetStopTime(mem_, t + h);
    double t_reached = t;
    const int flag = ARKStepEvolve(mem_, t + h, y_, &t_reached, ARK_ONE_STEP);
    if (flag < 0) {
      out.accepted = false;
      out.failure = ARKStepGetReturnFlagName(flag);
      return out;
    }
    if (const char* e = std::getenv("DECEL_ARK_EIG");
        e && !eig_done_ && t_reached >= std::atof(e)) {
      eig_done_ = true;
      Eigs(t_reached, N_VGetArrayPointer(y_));
    }
    Scatter(N_VGetArrayPointer(y_), x1);
    evaluations_ = counted_before_ + CountedNow();
    out.h_taken = t_reached - t;
    out.h_next = h;
    last_t_ = t;
    last_h_ = out.h_taken;
    t_ = t_reached;
    return out;
  }

  void Dense(double theta, double* out) const override {
    if (theta <= 0.0) {
      std::copy(x0_.begin(), x0_.end(), out);
      return;
    }
    if (theta < 1.0 && ARKStepGetDky(mem_, last_t_ + theta * last_h_, 0, dky_) == ARK_SUCCESS) {
      Scatter(N_VGetArrayPointer(dky_), out);
    } else {
      Scatter(N_VGetArrayPointer(y_), out);
    }
  }

  void ContinueCounters(long evaluations, const SolverStats& s) override {
    counted_before_ = evaluations;
    evaluations_ = evaluations;
    stats_before_ = s;
    stats_before_.stiff_jacobians = stats_before_.analytic_stiff_jacobians = 0;
    stiff_jacobians_ = s.stiff_jacobians;
    analytic_jacobians_ = s.analytic_stiff_jacobians;
  }

  SolverStats stats() const override {
    SolverStats s = stats_before_;
    AddArkodeStats(&s);
    s.stiff_jacobians = stiff_jacobians_;
    s.analytic_stiff_jacobians = analytic_jacobians_;
    return s;
  }

 private:
  bool Start() {
    active_.clear();
    for (size_t j = 0; j < n_; ++j) {
      compact_of_[j] = -1;
      if (!rhs_->Inert(j)) {
        compact_of_[j] = static_cast<int>(active_.size());
        active_.push_back(j);
      }
    }
    const size_t k = active_.size();
    const bool split = rhs_->EvalStiff(t_, scratch_.data(), fscratch_.data());
    if (mem_ && (k != k_ || split != split_)) {
      counted_before_ += CountedNow();
      AddArkodeStats(&stats_before_);
      Destroy();
    }
    split_ = split;
    k_ = k;
    if (!mem_) {
      const auto kk = static_cast<sunindextype>(k);
      y_ = N_VNew_Serial(kk, ctx_);
      if (y_) {  // ARKStep's clones of y_ take its operations
        y_->ops->nvwrmsnorm = &WrmsNorm;
        y_->ops->nvlinearsum = &LinearSum;
      }
      dky_ = N_VNew_Serial(kk, ctx_);
      abstol_ = N_VNew_Serial(kk, ctx_);
      if (!y_ || !dky_ || !abstol_) return false;
      Gather(full_.data(), N_VGetArrayPointer(y_));
      if (std::getenv("DECEL_ARK_DIRK")) {
        mem_ = ARKStepCreate(nullptr, &Arkode::Full, t_, y_, ctx_);
      } else {
        mem_ = split_ ? ARKStepCreate(&Arkode::Explicit, &Arkode::Implicit, t_, y_, ctx_)
                      : ARKStepCreate(&Arkode::Full, nullptr, t_, y_, ctx_);
      }
      if (!mem_) return false;
      ARKStepSetUserData(mem_, this);
      if (!SetTables()) return false;
      if (split_) {
        A_ = SUNDenseMatrix(kk, kk, ctx_);
        ls_ = MakeLinearSolver();
        if (!A_ || !ls_) return false;
        if (ARKStepSetLinearSolver(mem_, ls_, A_) != ARK_SUCCESS) return false;
        ARKStepSetLinSysFn(mem_, &Arkode::LinearSystem);
      }
      ARKStepSetMaxNumSteps(mem_, s_.max_internal_steps);
      if (const char* e = std::getenv("DECEL_ARK_PRED"))
        ARKStepSetPredictorMethod(mem_, std::atoi(e));
      if (const char* e = std::getenv("DECEL_ARK_MAXNLI"))
        ARKStepSetMaxNonlinIters(mem_, std::atoi(e));
      if (const char* e = std::getenv("DECEL_ARK_NLCOEF"))
        ARKStepSetNonlinConvCoef(mem_, std::atof(e));
      if (const char* e = std::getenv("DECEL_ARK_LSETUP"))
        ARKStepSetLSetupFrequency(mem_, std::atoi(e));
      if (const char* e = std::getenv("DECEL_ARK_LINEAR")) {
        if (std::atoi(e)) ARKStepSetLinear(mem_, 1);
      }
      if (const char* e = std::getenv("DECEL_ARK_INTERP"))
        ARKStepSetInterpolantType(mem_, std::atoi(e));
      if (const char* e = std::getenv("DECEL_ARK_ADAPT"))
        ARKStepSetAdaptivityMethod(mem_, std::atoi(e), 1, 0, nullptr);
      if (s_.atol_state.empty()) ARKStepSStolerances(mem_, s_.rtol, s_.atol);
    } else {
      // ReInit keeps the settings, forgets the step history (a restarted run starts from
      // exactly what a checkpoint saved: docs/restart.md) and zeroes ARKStep's counters: keep
      // what was counted before it.
      counted_before_ += CountedNow();
      AddArkodeStats(&stats_before_);
      Gather(full_.data(), N_VGetArrayPointer(y_));
      const bool dirk = std::getenv("DECEL_ARK_DIRK") != nullptr;
      if (ARKStepReInit(mem_,
                        dirk     ? nullptr
                        : split_ ? &Arkode::Explicit
                                 : &Arkode::Full,
                        dirk     ? &Arkode::Full
                        : split_ ? &Arkode::Implicit
                                 : nullptr,
                        t_, y_) != ARK_SUCCESS) {
        return false;
      }
      ARKStepSetInitStep(mem_, 0.0);
    }
    if (!s_.atol_state.empty()) {
      Gather(s_.atol_state.data(), N_VGetArrayPointer(abstol_));
      if (ARKStepSVtolerances(mem_, s_.rtol, abstol_) != ARK_SUCCESS) return false;
    }
    pending_ = false;
    have_rest_ = false;
    return true;
  }

  bool SetTables() {
    ARKODE_DIRKTableID dirk = ARKODE_ARK436L2SA_DIRK_6_3_4;
    ARKODE_ERKTableID erk = ARKODE_ARK436L2SA_ERK_6_3_4;
    if (s_.order == 3) {
      dirk = ARKODE_ARK324L2SA_DIRK_4_2_3;
      erk = ARKODE_ARK324L2SA_ERK_4_2_3;
    } else if (s_.order == 5) {
      dirk = ARKODE_ARK548L2SAb_DIRK_8_4_5;
      erk = ARKODE_ARK548L2SAb_ERK_8_4_5;
    }
    if (!split_) dirk = ARKODE_DIRK_NONE;
    if (std::getenv("DECEL_ARK_DIRK")) erk = ARKODE_ERK_NONE;
    return ARKStepSetTableNum(mem_, dirk, erk) == ARK_SUCCESS;
  }

  void Destroy() {
    if (mem_) ARKStepFree(&mem_);
    if (ls_) SUNLinSolFree(ls_);
    if (A_) SUNMatDestroy(A_);
    if (dky_) N_VDestroy(dky_);
    if (abstol_) N_VDestroy(abstol_);
    if (y_) N_VDestroy(y_);
    mem_ = nullptr, ls_ = nullptr, A_ = nullptr, dky_ = nullptr, y_ = nullptr;
    abstol_ = nullptr;
  }

  void AddArkodeStats(SolverStats* s) const {
    if (!mem_) return;
    long v = 0;
    ARKStepGetNumNonlinSolvIters(mem_, &v);
    s->newton_iterations += v;
    ARKStepGetNumNonlinSolvConvFails(mem_, &v);
    s->newton_failures += v;
    ARKStepGetNumErrTestFails(mem_, &v);
    s->error_test_failures += v;
    ARKStepGetNumLinSolvSetups(mem_, &v);
    s->matrix_updates += v;
  }

  // Calls of the whole f (each explicit-part call makes one).
  long CountedNow() const {
    long nfe = 0, nfi = 0;
    if (mem_) ARKStepGetNumRhsEvals(mem_, &nfe, &nfi);
    return nfe;
  }

  void Gather(const double* full, double* compact) const {
    for (size_t r = 0; r < k_; ++r) compact[r] = full[active_[r]];
  }
  void Scatter(const double* compact, double* full) const {
    std::copy(full_.begin(), full_.end(), full);
    for (size_t r = 0; r < k_; ++r) full[active_[r]] = compact[r];
  }

  enum class Part { kFull, kStiff, kRest };

  // f, its stiff part or the rest f − f_stiff on the compact state.
  void EvalCompact(double t, const double* y, double* ydot, Part part) {
    for (size_t r = 0; r < k_; ++r) scratch_[active_[r]] = y[r];
    if (part == Part::kStiff) {
      rhs_->EvalStiff(t, scratch_.data(), fscratch_.data());
    } else {
      rhs_->Eval(t, scratch_.data(), fscratch_.data());
    }
    for (size_t r = 0; r < k_; ++r) ydot[r] = fscratch_[active_[r]];
    if (part == Part::kRest) {
      rhs_->EvalStiff(t, scratch_.data(), fscratch_.data());
      for (size_t r = 0; r < k_; ++r) ydot[r] -= fscratch_[active_[r]];
    }
  }

  static int Explicit(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    static_cast<Arkode*>(user)->EvalCompact(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot),
                                            Part::kRest);
    return 0;
  }
  static int Implicit(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    static_cast<Arkode*>(user)->EvalCompact(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot),
                                            Part::kStiff);
    return 0;
  }
  static int Full(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    static_cast<Arkode*>(user)->EvalCompact(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot),
                                            Part::kFull);
    return 0;
  }

  SUNLinearSolver MakeLinearSolver() {
    SUNLinearSolver ls = SUNLinSolNewEmpty(ctx_);
    if (!ls) return nullptr;
    ls->content = this;
    ls->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
    ls->ops->setup = [](SUNLinearSolver S, SUNMatrix) {
      return static_cast<Arkode*>(S->content)->Factor();
    };
    ls->ops->solve = [](SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
      static_cast<Arkode*>(S->content)->SolveFactored(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
      return 0;
    };
    ls->ops->free = [](SUNLinearSolver S) {
      SUNLinSolFreeEmpty(S);
      return 0;
    };
    return ls;
  }

  // The Newton matrix M = I − γ·J_stiff at each of ARKStep's set-ups: J_stiff analytic
  // (Rhs::StiffJacobian) or a forward-difference quotient of f_stiff, always current (jcur).
  static int LinearSystem(sunrealtype t, N_Vector y, N_Vector, SUNMatrix, SUNMatrix,
                          sunbooleantype jok, sunbooleantype* jcur, sunrealtype gamma, void* user,
                          N_Vector tmp1, N_Vector tmp2, N_Vector) {
    auto* self = static_cast<Arkode*>(user);
    double* yd = N_VGetArrayPointer(y);
    double* jac = self->jacobian_.data();
    ++self->stiff_jacobians_;
    if (!self->AnalyticStiff(t, yd, jac)) {
      ARKStepGetErrWeights(self->mem_, tmp2);
      self->StiffQuotient(t, yd, N_VGetArrayPointer(tmp2), N_VGetArrayPointer(tmp1), jac);
    }
    *jcur = SUNTRUE;
    if (std::getenv("DECEL_ARK_DIRK")) {
      long steps = 0;
      ARKStepGetNumSteps(self->mem_, &steps);
      const bool full =
          !self->have_rest_ || (!jok && steps == self->update_step_) ||
          steps - self->full_step_ >=
              (std::getenv("DECEL_ARK_REST") ? std::atol(std::getenv("DECEL_ARK_REST")) : 200);
      self->update_step_ = steps;
      double* rest = self->rest_.data();
      const size_t k = self->k_;
      if (full) {
        self->have_rest_ = true;
        self->full_step_ = steps;
        ARKStepGetErrWeights(self->mem_, tmp2);
        const double* w = N_VGetArrayPointer(tmp2);
        double* g0 = self->stiff0_.data();
        double* g1 = N_VGetArrayPointer(tmp1);
        self->EvalCompact(t, yd, g0, Part::kRest);
        const double srur = std::sqrt(std::numeric_limits<double>::epsilon());
        for (size_t j = 0; j < k; ++j) {
          double* col = rest + j * k;
          const double yj = yd[j];
          const double inc = srur * std::max({std::min(std::abs(yj), 1e3), 1.0 / w[j], 1.0});
          yd[j] = yj + inc;
          const double dy = yd[j] - yj;
          self->EvalCompact(t, yd, g1, Part::kRest);
          yd[j] = yj;
          for (size_t i = 0; i < k; ++i) col[i] = (g1[i] - g0[i]) / dy;
        }
      } else {
        *jcur = SUNFALSE;
      }
      for (size_t i = 0; i < k * k; ++i) jac[i] += rest[i];
    }
    self->FormReduced(jac, gamma);
    return 0;
  }

  void Eigs(double t, double* yd) {
    const size_t k = k_;
    std::vector<double> js(k * k), jr(k * k), g0(k), g1(k);
    for (int part = 0; part < 2; ++part) {
      const Part pp = part == 0 ? Part::kStiff : Part::kRest;
      double* out = part == 0 ? js.data() : jr.data();
      EvalCompact(t, yd, g0.data(), pp);
      for (size_t j = 0; j < k; ++j) {
        const double yj = yd[j];
        const double inc = 1e-7 * std::max({std::min(std::abs(yj), 1e3), 1e-3, 1.0});
        yd[j] = yj + inc;
        const double dy = yd[j] - yj;
        EvalCompact(t, yd, g1.data(), pp);
        yd[j] = yj;
        for (size_t i = 0; i < k; ++i) out[j * k + i] = (g1[i] - g0[i]) / dy;
      }
    }
    for (int which = 0; which < 3; ++which) {
      Eigen::MatrixXd m(k, k);
      for (size_t c = 0; c < k; ++c)
        for (size_t r = 0; r < k; ++r)
          m(r, c) = which == 0   ? js[c * k + r]
                    : which == 1 ? jr[c * k + r]
                                 : js[c * k + r] + jr[c * k + r];
      Eigen::EigenSolver<Eigen::MatrixXd> es(m, true);
      std::fprintf(stderr, "t=%g %s eigenvalues:\n", t,
                   which == 0   ? "J_stiff"
                   : which == 1 ? "J_rest"
                                : "J");
      for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
        const auto ev = es.eigenvalues()[i];
        if (std::abs(ev) < 1e-3) continue;
        // the dominant state of the eigenvector
        Eigen::Index arg = 0;
        es.eigenvectors().col(i).cwiseAbs().maxCoeff(&arg);
        std::fprintf(stderr, "  %12.4f %+12.4fi  |%.3f| state %zu\n", ev.real(), ev.imag(),
                     std::abs(ev), active_[static_cast<size_t>(arg)]);
      }
    }
  }
  bool eig_done_ = false;

  bool AnalyticStiff(double t, const double* yd, double* out) {
    for (size_t r = 0; r < k_; ++r) scratch_[active_[r]] = yd[r];
    if (!rhs_->StiffJacobian(t, scratch_.data(), compact_of_.data(), k_, out)) return false;
    ++analytic_jacobians_;
    return true;
  }

  // Forward differences of f_stiff with the CVODE wrapper's increments (cvode_integrator.cc,
  // Cvode::Quotient: |y_j| capped at 1e3, δ_j ≥ √ε).
  void StiffQuotient(double t, double* yd, const double* w, double* g1, double* out) {
    const double srur = std::sqrt(std::numeric_limits<double>::epsilon());
    const size_t k = k_;
    double* g0 = stiff0_.data();
    EvalCompact(t, yd, g0, Part::kStiff);
    for (size_t j = 0; j < k; ++j) {
      double* col = out + j * k;
      const double yj = yd[j];
      const double inc = srur * std::max({std::min(std::abs(yj), 1e3), 1.0 / w[j], 1.0});
      yd[j] = yj + inc;
      const double dy = yd[j] - yj;
      EvalCompact(t, yd, g1, Part::kStiff);
      yd[j] = yj;
      for (size_t i = 0; i < k; ++i) col[i] = (g1[i] - g0[i]) / dy;
    }
  }

  // Kinematic rows (ẏ_r = y_c) eliminated before the LU, as in the CVODE wrapper
  // (Cvode::FormReduced): x_r = b_r + γ·x_c.
  void FormReduced(const double* jac, double gamma) {
    const size_t k = k_;
    for (size_t r = 0; r < k; ++r) partner_[r] = -1;
    for (size_t r = 0; r < k; ++r) {
      long only = -1;
      for (size_t c = 0; c < k; ++c) {
        const double v = jac[c * k + r];
        if (v == 0.0) continue;
        if (only >= 0 || v != 1.0 || c == r) {
          only = -2;
          break;
        }
        only = static_cast<long>(c);
      }
      if (only >= 0) partner_[r] = only;
    }
    for (size_t r = 0; r < k; ++r) {
      if (partner_[r] >= 0 && partner_[static_cast<size_t>(partner_[r])] >= 0) partner_[r] = -1;
    }
    kr_ = 0;
    kin_count_ = 0;
    for (size_t r = 0; r < k; ++r) {
      if (partner_[r] >= 0) {
        kin_[kin_count_++] = r;
      } else {
        reduced_of_[r] = kr_;
        kept_[kr_++] = r;
      }
    }
    gamma_ = gamma;
    const size_t n = kr_;
    for (size_t cc = 0; cc < n; ++cc) {
      const double* col = jac + kept_[cc] * k;
      double* m = lu_.data() + cc * n;
      for (size_t rr = 0; rr < n; ++rr) m[rr] = -gamma * col[kept_[rr]];
      m[cc] += 1.0;
    }
    for (size_t e = 0; e < kin_count_; ++e) {
      const size_t r = kin_[e];
      const double* col = jac + r * k;
      double* kc = kin_cols_.data() + e * n;
      double* m = lu_.data() + reduced_of_[static_cast<size_t>(partner_[r])] * n;
      for (size_t rr = 0; rr < n; ++rr) {
        kc[rr] = -gamma * col[kept_[rr]];
        m[rr] += gamma * kc[rr];
      }
    }
  }

  int Factor() {
    return cvode_kernels::LuFactor(lu_.data(), kr_, pivots_.data(), inv_diag_.data()) ? 0 : 1;
  }
  void SolveFactored(const double* b, double* x) {
    const size_t k = kr_;
    for (size_t rr = 0; rr < k; ++rr) work_[rr] = b[kept_[rr]];
    for (size_t e = 0; e < kin_count_; ++e) {
      const double br = b[kin_[e]];
      const double* kc = kin_cols_.data() + e * k;
      for (size_t rr = 0; rr < k; ++rr) work_[rr] -= kc[rr] * br;
    }
    for (size_t e = 0; e < kin_count_; ++e) kin_rhs_[e] = b[kin_[e]];
    cvode_kernels::LuSolve(lu_.data(), k, pivots_.data(), inv_diag_.data(), work_.data());
    for (size_t rr = 0; rr < k; ++rr) x[kept_[rr]] = work_[rr];
    for (size_t e = 0; e < kin_count_; ++e) {
      const size_t r = kin_[e];
      x[r] = kin_rhs_[e] + gamma_ * x[static_cast<size_t>(partner_[r])];
    }
  }

  static sunrealtype WrmsNorm(N_Vector x, N_Vector w) {
    return cvode_kernels::WrmsNorm(N_VGetArrayPointer(x), N_VGetArrayPointer(w),
                                   static_cast<size_t>(N_VGetLength_Serial(x)));
  }
  static void LinearSum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
    cvode_kernels::LinearSum(a, N_VGetArrayPointer(x), b, N_VGetArrayPointer(y),
                             N_VGetArrayPointer(z), static_cast<size_t>(N_VGetLength_Serial(x)));
  }

  ArkodeSettings s_;
  bool split_ = false;
  bool have_rest_ = false;
  long update_step_ = -1, full_step_ = 0;
  std::vector<double> rest_ = std::vector<double>(n_ * n_);
  std::vector<double> jacobian_ = std::vector<double>(n_ * n_);
  std::vector<double> stiff0_ = std::vector<double>(n_);
  std::vector<size_t> active_;
  std::vector<int> compact_of_ = std::vector<int>(n_);
  size_t k_ = 0;
  std::vector<double> full_ = std::vector<double>(n_);
  std::vector<double> scratch_ = std::vector<double>(n_);
  std::vector<double> fscratch_ = std::vector<double>(n_);
  std::vector<double> lu_ = std::vector<double>(n_ * n_);
  std::vector<size_t> pivots_ = std::vector<size_t>(n_);
  std::vector<double> inv_diag_ = std::vector<double>(n_);
  std::vector<long> partner_ = std::vector<long>(n_);
  std::vector<size_t> kin_ = std::vector<size_t>(n_), kept_ = std::vector<size_t>(n_);
  std::vector<size_t> reduced_of_ = std::vector<size_t>(n_);
  std::vector<double> kin_cols_ = std::vector<double>(n_ * n_);
  std::vector<double> kin_rhs_ = std::vector<double>(n_);
  size_t kr_ = 0, kin_count_ = 0;
  double gamma_ = 0.0;
  std::vector<double> work_ = std::vector<double>(n_);
  std::vector<double> x0_ = std::vector<double>(n_);
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr, dky_ = nullptr, abstol_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  void* mem_ = nullptr;
  const Rhs* rhs_ = nullptr;
  bool pending_ = true;
  long counted_before_ = 0;
  long stiff_jacobians_ = 0, analytic_jacobians_ = 0;
  SolverStats stats_before_;
  double t_ = 0.0;
};

}  // namespace

bool HaveArkode() { return true; }
std::unique_ptr<Integrator> MakeArkode(size_t n, const ArkodeSettings& s) {
  return std::make_unique<Arkode>(n, s);
}
#else
bool HaveArkode() { return false; }
std::unique_ptr<Integrator> MakeArkode(size_t, const ArkodeSettings&) { return nullptr; }
#endif

}  // namespace decel::sim
