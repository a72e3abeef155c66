#include "decel/sim/run.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "decel/dynamics/observer.h"
#include "decel/sim/cvode_integrator.h"
#include "decel/sim/integrator.h"

namespace decel::sim {

const char* ToString(RunStatus s) {
  switch (s) {
    case RunStatus::kCompleted:
      return "completed";
    case RunStatus::kTerminated:
      return "terminated";
    case RunStatus::kFailed:
      return "failed";
  }
  return "?";
}

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

class SystemRhs final : public Rhs {
 public:
  SystemRhs(const dynamics::System& sys, const dynamics::DiscreteState& d) : sys_(sys), d_(d) {}
  void Eval(double t, const double* x, double* xdot) const override {
    sys_.Derivatives(t, x, d_, xdot);
  }
  bool Inert(size_t j) const override { return sys_.StateInert(j, d_); }
  bool EvalStiff(double t, const double* x, double* xdot) const override {
    return sys_.StiffDerivatives(t, x, d_, xdot);
  }
  bool StiffJacobian(double t, const double* x, const int* compact, size_t k,
                     double* jac) const override {
    return sys_.StiffJacobian(t, x, d_, compact, k, jac);
  }

 private:
  const dynamics::System& sys_;
  const dynamics::DiscreteState& d_;
};

bool AllFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

bool Crosses(events::Crossing dir, double g0, double g1) {
  const bool falling = g0 >= 0.0 && g1 < 0.0;
  const bool rising = g0 <= 0.0 && g1 > 0.0;
  switch (dir) {
    case events::Crossing::kFalling:
      return falling;
    case events::Crossing::kRising:
      return rising;
    case events::Crossing::kEither:
      return falling || rising;
  }
  return false;
}

// The condition an event waits for already holds (fires as soon as it is armed).
bool Holds(events::Crossing dir, double g) {
  switch (dir) {
    case events::Crossing::kFalling:
      return g < 0.0;
    case events::Crossing::kRising:
      return g > 0.0 && std::isfinite(g);
    case events::Crossing::kEither:
      return false;
  }
  return false;
}

// The step just taken, as observers see it: the integrator's dense output on it.
class DenseStep final : public dynamics::StepView {
 public:
  explicit DenseStep(size_t n) : buffer_(n) {}
  void Bind(const Integrator* integ) { integ_ = integ; }
  void Set(double t0, double h, bool ends_at_event) {
    t0_ = t0;
    h_ = h;
    ends_at_event_ = ends_at_event;
  }
  double t0() const override { return t0_; }
  double h() const override { return h_; }
  bool ends_at_event() const override { return ends_at_event_; }
  const double* StateAt(double theta) const override {
    integ_->DenseAt(t0_ + theta * h_, buffer_.data());
    return buffer_.data();
  }

 private:
  const Integrator* integ_ = nullptr;
  mutable std::vector<double> buffer_;
  double t0_ = 0.0, h_ = 0.0;
  bool ends_at_event_ = false;
};

// The events fired so far, looked up by name (the last firing counts).
class FiredEventTimes final : public dynamics::FiredEvents {
 public:
  explicit FiredEventTimes(const std::vector<EventRecord>& events) : events_(events) {}
  double LastTime(const std::string& name) const override {
    double t = std::numeric_limits<double>::quiet_NaN();
    for (const auto& e : events_) {
      if (e.name == name) t = e.time;
    }
    return t;
  }

 private:
  const std::vector<EventRecord>& events_;
};

class Runner {
 public:
  Runner(const Model& m, HistorySink* sink)
      : m_(m),
        sys_(m.system),
        sink_(sink),
        n_(sys_.state_size()),
        d_(sys_.InitialDiscreteState(m.events.size(), m.despin.size())),
        rhs_(sys_, d_),
        recorder_(m),
        x_(m.initial_state),
        f0_(n_),
        x1_(n_),
        f1_(n_),
        xe_(n_),
        fe_(n_),
        xd_(n_),
        armed_(m.events.size(), 0),
        g_prev_(m.events.size(), 0.0),
        g1_(m.events.size(), 0.0),
        te_(m.events.size(), 0.0),
        step_view_(n_),
        next_tick_(m.despin.size(), std::numeric_limits<double>::quiet_NaN()) {
    const IntegratorSettings& s = m.integrator;
    if (s.method == Method::kRk4) {
      integ_ = std::make_unique<Rk4>(n_);
    } else if (s.method == Method::kBdf) {
      integ_ = MakeCvode(n_, CvodeSettings{s.rtol, s.atol, AtolByState(m), 1000000, 5});
      if (!integ_) throw std::runtime_error("this build of Decel has no SUNDIALS CVODE (bdf)");
    } else {
      Dopri5Settings ds{s.rtol, s.atol};
      ds.atol_state = AtolByState(m);
      integ_ = std::make_unique<Dopri5>(n_, std::move(ds));
    }
    step_view_.Bind(integ_.get());
    for (const auto& e : sys_.elements()) {
      for (auto& o : e->MakeObservers(sys_)) observers_.push_back(std::move(o));
    }
  }

  // The absolute tolerance of each state from the per-kind settings, or empty when none is
  // set (the integrators then use the one `atol`).
  static std::vector<double> AtolByState(const Model& m) {
    const IntegratorSettings& s = m.integrator;
    const double by_kind[] = {s.atol_position, s.atol_velocity, s.atol_attitude, s.atol_rate};
    if (std::none_of(std::begin(by_kind), std::end(by_kind),
                     [](double a) { return !std::isnan(a); })) {
      return {};
    }
    std::vector<double> atol(m.system.state_size(), s.atol);
    for (size_t j = 0; j < atol.size(); ++j) {
      const double a = by_kind[static_cast<size_t>(m.system.state_kind(j))];
      if (!std::isnan(a)) atol[j] = a;
    }
    return atol;
  }

  RunResult Go() {
    const auto wall0 = std::chrono::steady_clock::now();
    RunResult r;
    try {
      Loop(r);
    } catch (const std::exception& e) {
      r.status = RunStatus::kFailed;
      r.reason = fmt::format("internal error at t = {} s: {}", t_, e.what());
    }
    if (sink_) sink_->End();
    r.time = t_;
    r.state = x_;
    r.discrete = d_;
    r.events = std::move(events_);
    r.steps = steps_;
    r.rejected = rejected_;
    r.evaluations = integ_->evaluations() + extra_evals_;
    r.solver = integ_->stats();
    r.range = recorder_.range_counts();
    r.rows = recorder_.rows();
    Metrics(r);
    r.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
  }

 private:
  double OutputTime(long k) const {
    return m_.start_time + static_cast<double>(k) * m_.output.interval;
  }
  double GridTime(long k) const {
    return m_.start_time + static_cast<double>(k) * m_.integrator.step;
  }

  void Emit(double t, const double* x) {
    if (t == last_row_time_) return;  // an event row at an output time: write it once
    last_row_time_ = t;
    if (!sink_) return;  // nothing records rows: skip their (costly) evaluation
    const auto& row = recorder_.Fill(t, x, d_);
    sink_->Row(row.data(), row.size());
  }

  // Rows for the output times of the step just taken, up to tb (and tb itself if
  // `include_end`, where the state is x_end), using the integrator's dense output.
  void EmitOutputs(double tb, bool include_end, const double* x_end) {
    while (true) {
      const double to = OutputTime(next_output_);
      if (to > tb || (!include_end && to >= tb)) break;
      if (!sink_) {
        // Nothing records rows (Emit would return at once): no dense output either.
      } else if (to == tb) {
        Emit(to, x_end);
      } else {
        integ_->DenseAt(to, xd_.data());
        Emit(to, xd_.data());
      }
      ++next_output_;
    }
  }

  // Shows every observer the step just taken from t0 (length h).
  void Observe(double t0, double h, bool ends_at_event) {
    step_view_.Set(t0, h, ends_at_event);
    for (auto& o : observers_) o->OnStep(sys_, d_, step_view_);
  }

  void Metrics(RunResult& r) const {
    const FiredEventTimes fired(r.events);
    for (const auto& o : observers_) o->AppendMetrics(sys_, d_, fired, &r.metrics);
  }

  double Witness(size_t i, double t, const double* x) {
    return m_.events[i].trigger->Witness(sys_, t, x, d_);
  }

  // Locates the crossing of event i inside the last step by the Illinois variant of regula
  // falsi on the dense output. Returns the time on the far side of the crossing.
  double Locate(size_t i, double t0, double h, double g0, double g1) {
    const double exact = m_.events[i].trigger->ExactTime(sys_, d_);
    if (std::isfinite(exact)) return std::clamp(exact, t0, t0 + h);
    const auto dir = m_.events[i].trigger->direction();
    double a = 0.0, b = 1.0, ga = g0, gb = g1;
    if (!std::isfinite(ga)) return t0 + h;  // armed by another event inside this step
    int side = 0;
    const double tol = m_.integrator.event_tolerance;
    for (int it = 0; it < 200 && (b - a) * h > tol; ++it) {
      double c = (ga - gb) != 0.0 ? a + (b - a) * ga / (ga - gb) : 0.5 * (a + b);
      if (!(c > a && c < b)) c = 0.5 * (a + b);
      integ_->DenseAt(t0 + c * h, xd_.data());
      const double gc = Witness(i, t0 + c * h, xd_.data());
      // A witness exactly on the threshold has not crossed yet (the condition is strict).
      if (Crosses(dir, ga, gc)) {
        b = c;
        gb = gc;
        if (side == -1) ga *= 0.5;
        side = -1;
      } else {
        a = c;
        ga = gc;
        if (side == +1) gb *= 0.5;
        side = +1;
      }
    }
    return t0 + b * h;
  }

  void Arm(size_t i) {
    armed_[i] = 1;
    g_prev_[i] = Witness(i, t_, x_.data());
  }

  // Fires the events in `which` at time t_ on state x_. Returns true if the run ends.
  bool Fire(const std::vector<size_t>& which, RunResult& r) {
    if (sink_) {
      for (size_t i : which) sink_->Event(m_.events[i].name, t_);
    }
    Emit(t_, x_.data());
    events::ActionEffect effect;
    std::vector<size_t> newly_armed;
    for (size_t i : which) {
      const auto& ev = m_.events[i];
      EventRecord rec{ev.name, t_, ev.trigger->Describe(), {}};
      for (const auto& a : ev.actions) {
        a->Apply(sys_, t_, x_.data(), d_, &effect);
        rec.actions.push_back(a->Describe());
      }
      d_.event_times[i] = t_;
      armed_[i] = 0;
      if (effect.terminate && r.reason.empty()) {
        r.reason = fmt::format("event '{}': {}", ev.name, rec.trigger);
      }
      events_.push_back(std::move(rec));
      for (size_t j = 0; j < m_.events.size(); ++j) {
        if (m_.events[j].armed_after == static_cast<int>(i)) newly_armed.push_back(j);
      }
    }
    sys_.Normalize(x_.data());
    sys_.Derivatives(t_, x_.data(), d_, f0_.data());
    ++extra_evals_;
    integ_->Reset(t_, x_.data());
    for (auto& o : observers_) o->OnDiscontinuity();
    if (effect.terminate) {
      r.status = RunStatus::kTerminated;
      return true;
    }
    for (size_t j = 0; j < m_.events.size(); ++j) {
      if (armed_[j]) g_prev_[j] = Witness(j, t_, x_.data());
    }
    for (size_t j : newly_armed) Arm(j);
    return FireHolding(r);
  }

  // Fires armed events whose condition already holds (at start, or just after arming).
  bool FireHolding(RunResult& r) {
    std::vector<size_t> now;
    for (size_t j = 0; j < m_.events.size(); ++j) {
      if (armed_[j] && m_.events[j].fire_if_true_when_armed &&
          Holds(m_.events[j].trigger->direction(), g_prev_[j])) {
        now.push_back(j);
      }
    }
    return now.empty() ? false : Fire(now, r);
  }

  // Flight-software ticks (despin controllers): the step is shortened to end on the next
  // tick, and at a tick each due controller updates the discrete state. A controller that
  // was just enabled ticks at once. See docs/events.md#despin.
  void ClampToTick(double* h, double* t1, bool* lands_on_grid) const {
    for (size_t k = 0; k < next_tick_.size(); ++k) {
      const double tk = next_tick_[k];
      if (std::isfinite(tk) && tk > t_ && tk < *t1) {
        *t1 = tk;
        *h = tk - t_;
        *lands_on_grid = false;
      }
    }
  }

  bool RunTicks(RunResult& r) {
    bool changed = false;
    for (size_t k = 0; k < m_.despin.size(); ++k) {
      const events::DespinController& c = m_.despin[k];
      if (!c.ShouldRun(d_)) continue;
      if (std::isnan(next_tick_[k]) || t_ >= next_tick_[k]) {
        changed = c.Tick(sys_, t_, x_.data(), d_) || changed;
        next_tick_[k] = c.NextTick(t_);
      }
    }
    if (!changed) return false;
    // The commanded torque changed: restart the integrator here; an event whose condition the
    // tick made true fires now.
    sys_.Derivatives(t_, x_.data(), d_, f0_.data());
    ++extra_evals_;
    integ_->Reset(t_, x_.data());
    std::vector<size_t> now;
    for (size_t j = 0; j < m_.events.size(); ++j) {
      if (!armed_[j]) continue;
      const double g = Witness(j, t_, x_.data());
      if (Crosses(m_.events[j].trigger->direction(), g_prev_[j], g)) now.push_back(j);
      g_prev_[j] = g;
    }
    return !now.empty() && (Fire(now, r) || RunTicks(r));
  }

  bool Fail(RunResult& r, const std::string& why) {
    r.status = RunStatus::kFailed;
    r.reason = why;
    return true;
  }

  // Why the step size fell below the smallest allowed (or is not a number): non-finite
  // derivatives at t_, or in every trial step from t_, are named as the cause; otherwise the
  // step collapsed on a finite but unresolvable right-hand side.
  std::string CollapseReason(double h, bool nonfinite_trials) const {
    static constexpr const char* kKinds[] = {"position", "velocity", "attitude", "rate"};
    for (size_t j = 0; j < f0_.size(); ++j) {
      if (!std::isfinite(f0_[j])) {
        return fmt::format("the derivative of state {} (a {} state) is {} at t = {} s", j,
                           kKinds[static_cast<size_t>(sys_.state_kind(j))], f0_[j], t_);
      }
    }
    if (nonfinite_trials) {
      return fmt::format(
          "the derivatives are not finite in every trial step from t = {} s (the step was "
          "reduced to {:.3g} s)",
          t_, last_finite_h_);
    }
    double largest = 0.0;
    for (double v : f0_) largest = std::max(largest, std::abs(v));
    return fmt::format("step size collapsed to {} s at t = {} s (largest derivative {:.3g})", h, t_,
                       largest);
  }

  void Loop(RunResult& r) {
    const IntegratorSettings& s = m_.integrator;
    const bool rk4 = s.method == Method::kRk4;
    t_ = m_.start_time;
    const double t_end = m_.end_time;
    if (!AllFinite(x_)) {
      Fail(r, "the initial state is not finite");
      return;
    }
    sys_.Normalize(x_.data());
    sys_.Derivatives(t_, x_.data(), d_, f0_.data());
    ++extra_evals_;
    integ_->Reset(t_, x_.data());
    if (sink_) sink_->Begin(recorder_.columns());
    EmitOutputs(t_, true, x_.data());
    if (RunTicks(r)) return;  // controllers enabled from the start sample before arming
    for (size_t i = 0; i < m_.events.size(); ++i) {
      if (m_.events[i].armed_after < 0) Arm(i);
    }
    if (FireHolding(r) || RunTicks(r)) return;

    long grid = 0;  // RK4: index of the last grid point reached
    double h = 0.0;
    const bool self_stepping = integ_->self_stepping();
    if (self_stepping) {
      h = s.max_step;
    } else if (!rk4) {
      h = s.initial_step > 0.0 ? s.initial_step
                               : integ_->InitialStep(rhs_, t_, x_.data(), f0_.data(), s.max_step);
      if (std::isnan(h)) {
        Fail(r, fmt::format("the derivatives are not finite in the trial step from t = {} s that "
                            "sizes the first step",
                            t_));
        return;
      }
      if (!(h > 0.0)) {
        Fail(r, CollapseReason(h, false));
        return;
      }
    }
    bool nonfinite_trials = false;  // the trial steps since the last accepted one had NaN errors
    const double t_eps = 1e-12 * std::max(1.0, std::abs(t_end));
    while (t_end - t_ > t_eps) {
      if (steps_ + rejected_ >= s.max_steps) {
        Fail(r, fmt::format("step limit of {} reached at t = {} s", s.max_steps, t_));
        return;
      }
      double t1;
      bool lands_on_grid = false;
      if (rk4) {
        const double tg = GridTime(grid + 1);
        t1 = std::min(tg, t_end);
        lands_on_grid = t1 == tg;
        if (t_end - t1 <= t_eps) t1 = t_end;
        h = t1 - t_;
      } else {
        h = std::min(h, s.max_step);
        if (t_ + h >= t_end - t_eps) {
          h = t_end - t_;
          t1 = t_end;
        } else {
          t1 = t_ + h;
        }
      }
      ClampToTick(&h, &t1, &lands_on_grid);
      const StepOutcome out =
          integ_->Step(rhs_, t_, x_.data(), f0_.data(), h, x1_.data(), f1_.data());
      if (out.failure) {
        Fail(r, fmt::format("the integrator failed at t = {} s: {}", t_, out.failure));
        return;
      }
      if (self_stepping && out.h_taken < h) {
        // CVODE stopped short of the requested step: that is the step taken.
        h = out.h_taken;
        t1 = t_ + h;
      }
      if (!out.accepted) {
        ++rejected_;
        nonfinite_trials = !std::isfinite(out.error);
        if (std::isfinite(h)) last_finite_h_ = h;
        h = out.h_next;
        if (!(h >= std::max(s.min_step, 8.0 * kEps * std::abs(t_)))) {
          Fail(r, CollapseReason(h, nonfinite_trials));
          return;
        }
        continue;
      }
      nonfinite_trials = false;
      if (!AllFinite(x1_)) {
        Fail(r, fmt::format("the state became non-finite in the step from t = {} s (h = {} s)", t_,
                            h));
        return;
      }
      // Events: earliest crossing in (t_, t1].
      double t_event = t1 + 1.0;
      for (size_t i = 0; i < m_.events.size(); ++i) {
        if (!armed_[i]) continue;
        g1_[i] = Witness(i, t1, x1_.data());
        te_[i] = Crosses(m_.events[i].trigger->direction(), g_prev_[i], g1_[i])
                     ? Locate(i, t_, h, g_prev_[i], g1_[i])
                     : t1 + 1.0;
        t_event = std::min(t_event, te_[i]);
      }
      if (t_event <= t1) {
        std::vector<size_t> which;
        for (size_t i = 0; i < m_.events.size(); ++i) {
          if (armed_[i] && te_[i] <= t_event + s.event_tolerance) which.push_back(i);
        }
        // Land exactly on the event time with one step of the same method from t_ (a
        // self-stepping integrator interpolates instead, and restarts after the event).
        const double he = t_event - t_;
        if (he > 0.0 && self_stepping) {
          integ_->DenseAt(t_event, xe_.data());
          EmitOutputs(t_event, false, xe_.data());
          Observe(t_, he, true);
          x_ = xe_;
        } else if (he > 0.0) {
          integ_->Step(rhs_, t_, x_.data(), f0_.data(), he, xe_.data(), fe_.data(), true);
          if (!AllFinite(xe_)) {
            Fail(r, fmt::format("the state became non-finite at t = {} s", t_event));
            return;
          }
          EmitOutputs(t_event, false, xe_.data());
          Observe(t_, he, true);
          x_ = xe_;
        }
        t_ = t_event;
        ++steps_;
        if (rk4 && lands_on_grid && t_event == t1) ++grid;
        if (Fire(which, r) || RunTicks(r)) return;
        continue;
      }
      EmitOutputs(t1, true, x1_.data());
      Observe(t_, h, false);
      std::swap(x_, x1_);
      std::swap(f0_, f1_);
      if (!self_stepping) sys_.Normalize(x_.data());
      t_ = t1;
      for (size_t i = 0; i < m_.events.size(); ++i) {
        if (armed_[i]) g_prev_[i] = g1_[i];
      }
      ++steps_;
      if (rk4) {
        if (lands_on_grid) ++grid;
      } else if (self_stepping) {
        h = s.max_step;
      } else {
        h = out.h_next;
        if (!(h >= std::max(s.min_step, 8.0 * kEps * std::abs(t_))) && t_end - t_ > t_eps) {
          Fail(r, CollapseReason(h, false));
          return;
        }
      }
      if (RunTicks(r)) return;
    }
    t_ = t_end;
    Emit(t_, x_.data());
    r.status = RunStatus::kCompleted;
    r.reason = "end time reached";
  }

  const Model& m_;
  const dynamics::System& sys_;
  HistorySink* sink_;
  size_t n_;
  dynamics::DiscreteState d_;
  SystemRhs rhs_;
  Recorder recorder_;
  std::unique_ptr<Integrator> integ_;
  std::vector<double> x_, f0_, x1_, f1_, xe_, fe_, xd_;
  std::vector<char> armed_;
  std::vector<double> g_prev_, g1_, te_;
  std::vector<EventRecord> events_;
  DenseStep step_view_;
  std::vector<std::unique_ptr<dynamics::StepObserver>> observers_;
  std::vector<double> next_tick_;  ///< per despin controller: its next tick [s], NaN if idle
  double t_ = 0.0;
  double last_finite_h_ = 0.0;  // the last finite trial step (CollapseReason)
  double last_row_time_ = -1e300;
  long next_output_ = 0;
  long steps_ = 0, rejected_ = 0, extra_evals_ = 0;
};

}  // namespace

RunResult Run(const Model& model, HistorySink* sink) {
  Runner runner(model, sink);
  return runner.Go();
}

}  // namespace decel::sim
