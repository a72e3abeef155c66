#include "decel/sim/run.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

#include "decel/decelerator/parachute_element.h"
#include "decel/dynamics/observer.h"
#include "decel/sim/checkpoint.h"
#include "decel/sim/cvode_integrator.h"
#include "decel/sim/dop853.h"
#include "decel/sim/event_locator.h"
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

using events::Crosses;
using events::Holds;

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
  Runner(const Model& m, HistorySink* sink, const RunOptions& options)
      : m_(m),
        options_(options),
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
        next_tick_(m.despin.size() + m.flight_software.size(),
                   std::numeric_limits<double>::quiet_NaN()) {
    // The periodic tasks in tick order: despin controllers, then flight-software functions.
    for (const auto& c : m.despin) tasks_.push_back(&c);
    for (const auto& f : m.flight_software) tasks_.push_back(f.get());
    d_.fsw.assign(m.fsw_state_size, 0.0);
    for (const auto& sn : m.sensors) sn->Initialize(d_);
    for (const auto& f : m.flight_software) f->Initialize(d_);
    d_.noise_seed = options.noise_case_set ? options.noise_seed : m.noise_seed;
    d_.noise_case = options.noise_case_set ? options.noise_case : 0;
    const IntegratorSettings& s = m.integrator;
    if (s.method == Method::kRk4) {
      integ_ = std::make_unique<Rk4>(n_);
    } else if (s.method == Method::kBdf) {
      integ_ = MakeCvode(n_, CvodeSettings{s.rtol, s.atol, AtolByState(m), 1000000, s.max_order});
      if (!integ_) throw std::runtime_error("this build of Decel has no SUNDIALS CVODE (bdf)");
    } else if (s.method == Method::kDop853) {
      integ_ = std::make_unique<Dop853>(n_, Dop853Settings{s.rtol, s.atol, AtolByState(m)});
    } else {
      Dopri5Settings ds{s.rtol, s.atol};
      ds.atol_state = AtolByState(m);
      integ_ = std::make_unique<Dopri5>(n_, std::move(ds));
    }
    step_view_.Bind(integ_.get());
    for (size_t k = 0; k < sys_.elements().size(); ++k) {
      for (auto& o : sys_.elements()[k]->MakeObservers(sys_)) {
        observers_.push_back(std::move(o));
        observer_element_.push_back(k);
      }
    }
    // Checkpoint requests: a flag per event, the times in increasing order.
    checkpoint_event_.assign(m.events.size(), 0);
    for (const auto& q : options_.checkpoints) {
      if (q.event.empty()) {
        checkpoint_times_.push_back(q.time);
        continue;
      }
      for (size_t i = 0; i < m.events.size(); ++i) {
        if (m.events[i].name == q.event) checkpoint_event_[i] = 1;
      }
    }
    std::sort(checkpoint_times_.begin(), checkpoint_times_.end());
    if (!checkpoint_times_.empty()) next_checkpoint_time_ = checkpoint_times_.front();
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

  // The crossing of event i inside the last step (sim/event_locator.h).
  double Locate(size_t i, double t0, double h, double g0, double g1) {
    return LocateCrossing(*m_.events[i].trigger, sys_, d_, *integ_, m_.integrator.event_tolerance,
                          t0, h, g0, g1, xd_.data());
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
      EventRecord rec{ev.name, t_, ev.trigger->Describe(), {}, ev.trigger->Detail(d_)};
      for (const auto& a : ev.actions) {
        a->Apply(sys_, t_, x_.data(), d_, &effect);
        rec.actions.push_back(a->Describe());
      }
      d_.event_times[i] = t_;
      armed_[i] = 0;
      if (checkpoint_event_[i]) due_events_.push_back(i);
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

  // Flight-software ticks (despin controllers, flight-software functions): the step is
  // shortened to end on the next tick, and at a tick each due task updates the discrete
  // state. A task that was just enabled ticks at once. See docs/events.md#flight-software.
  // Ticks of different periods meant for one instant may differ in their last bits
  // (3·0.1 ≠ 15·0.02): a tick within TickSlack of t_ is due at t_.
  double TickSlack() const { return 1e-12 * std::max(1.0, std::abs(t_)); }

  void ClampToTick(double* h, double* t1, bool* lands_on_grid) const {
    for (size_t k = 0; k < next_tick_.size(); ++k) {
      const double tk = next_tick_[k];
      if (std::isfinite(tk) && tk > t_ + TickSlack() && tk < *t1) {
        *t1 = tk;
        *h = tk - t_;
        *lands_on_grid = false;
      }
    }
  }

  bool RunTicks(RunResult& r) {
    bool changed = false;
    for (size_t k = 0; k < tasks_.size(); ++k) {
      const events::PeriodicTask& c = *tasks_[k];
      if (!c.ShouldRun(d_)) {
        next_tick_[k] = std::numeric_limits<double>::quiet_NaN();  // idle or finished
        continue;
      }
      if (std::isnan(next_tick_[k]) || t_ >= next_tick_[k] - TickSlack()) {
        changed = c.Tick(sys_, t_, x_.data(), d_) || changed;
        next_tick_[k] = c.ShouldRun(d_) ? c.NextTickAfter(t_ + TickSlack(), d_)
                                        : std::numeric_limits<double>::quiet_NaN();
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

  // ---- checkpoints (docs/restart.md) --------------------------------------------------------

  // At the top of the loop: the checkpoints due now (events that fired since the last step,
  // times reached), each a RunState given to the options' callback. A self-stepping
  // integrator (CVODE) keeps a history that cannot be saved, so it restarts here: the
  // restarted run then starts from exactly what it saved.
  void TakeCheckpoints() {
    std::vector<std::string> labels;
    for (size_t i : due_events_) labels.push_back(m_.events[i].name);
    due_events_.clear();
    while (next_checkpoint_time_ <= t_) {
      labels.push_back(CheckpointRequest{"", next_checkpoint_time_}.Label());
      ++next_checkpoint_index_;
      next_checkpoint_time_ = next_checkpoint_index_ < checkpoint_times_.size()
                                  ? checkpoint_times_[next_checkpoint_index_]
                                  : std::numeric_limits<double>::infinity();
    }
    if (integ_->self_stepping()) integ_->Reset(t_, x_.data());
    if (!options_.on_checkpoint) return;
    RunState st = Save();
    for (const auto& label : labels) {
      st.request = label;
      try {
        options_.on_checkpoint(st);
      } catch (const std::exception& e) {
        throw std::runtime_error(fmt::format("checkpoint '{}' not written: {}", label, e.what()));
      }
    }
  }

  RunState Save() const {
    RunState st;
    st.time = t_;
    const auto& range = recorder_.range_counts();
    for (size_t b = 0; b < sys_.body_count(); ++b) {
      const auto& body = sys_.body(b);
      RunState::Body sb;
      sb.name = body.name;
      sb.kind = body.kind;
      const size_t o = sys_.offset(b);
      sb.x.assign(x_.begin() + static_cast<long>(o),
                  x_.begin() + static_cast<long>(o + BodyStateSize(body.kind)));
      sb.mass = d_.mass[b];
      sb.active = d_.active[b] != 0;
      sb.aero_config = d_.aero_config[b];
      sb.command_torque_B = d_.command_torque_B[b];
      if (b < range.size()) sb.range = range[b];
      st.bodies.push_back(std::move(sb));
    }
    const auto& els = sys_.elements();
    for (size_t k = 0; k < els.size(); ++k) {
      RunState::Element se;
      se.name = els[k]->name();
      const size_t o = els[k]->layout().state_offset;
      se.x.assign(x_.begin() + static_cast<long>(o),
                  x_.begin() + static_cast<long>(o + els[k]->state_count()));
      // An element without modes copies none (a system without any has no mode block at all).
      const size_t nb = ModeBytes(k);
      if (nb > 0) {
        const auto* bytes = &d_.modes.At<unsigned char>(els[k]->layout().mode_offset);
        se.modes.assign(bytes, bytes + nb);
      }
      for (size_t j = 0; j < observers_.size(); ++j) {
        if (observer_element_[j] != k) continue;
        se.observers.emplace_back();
        observers_[j]->SaveState(&se.observers.back());
      }
      st.elements.push_back(std::move(se));
    }
    for (size_t i = 0; i < m_.events.size(); ++i) {
      RunState::Event e;
      e.name = m_.events[i].name;
      e.trigger = m_.events[i].trigger->Describe();
      e.fired = d_.event_times[i];
      e.armed = armed_[i] != 0;
      if (e.armed) {
        e.witness = g_prev_[i];
        e.witness_now = m_.events[i].trigger->Witness(sys_, t_, x_.data(), d_);
      }
      st.events.push_back(std::move(e));
    }
    for (size_t k = 0; k < m_.despin.size(); ++k) {
      st.controllers.push_back({m_.despin[k].settings().name, d_.spin_control[k], next_tick_[k]});
    }
    for (const auto& sn : m_.sensors) {
      const auto o = static_cast<long>(sn->state_offset());
      st.flight_software.push_back(
          {"sensor", sn->name(),
           std::vector<double>(d_.fsw.begin() + o,
                               d_.fsw.begin() + o + static_cast<long>(sn->state_size())),
           std::numeric_limits<double>::quiet_NaN()});
    }
    for (size_t j = 0; j < m_.flight_software.size(); ++j) {
      const auto& f = *m_.flight_software[j];
      const auto o = static_cast<long>(f.state_offset());
      st.flight_software.push_back(
          {"function", f.name(),
           std::vector<double>(d_.fsw.begin() + o,
                               d_.fsw.begin() + o + static_cast<long>(f.state_size())),
           next_tick_[m_.despin.size() + j]});
    }
    st.fired = events_;
    st.method = m_.integrator.method;
    st.f0 = f0_;
    st.f_now.resize(n_);
    sys_.Derivatives(t_, x_.data(), d_, st.f_now.data());  // pure: the run is not changed
    st.h = h_;
    st.grid = grid_;
    st.grid_step = m_.integrator.step;
    st.start_time = m_.start_time;
    st.nonfinite_trials = nonfinite_trials_;
    st.last_finite_h = last_finite_h_;
    st.next_output = next_output_;
    st.output_interval = m_.output.interval;
    st.last_row_time = last_row_time_;
    st.steps = steps_;
    st.rejected = rejected_;
    st.extra_evaluations = extra_evals_;
    st.evaluations = integ_->evaluations();
    st.solver = integ_->stats();
    st.rows = recorder_.rows();
    return st;
  }

  static size_t BodyStateSize(dynamics::BodyKind k) {
    return k == dynamics::BodyKind::kRigid6Dof ? dynamics::kRigidStateSize
                                               : dynamics::kPointStateSize;
  }

  // Bytes of element k's discrete block.
  size_t ModeBytes(size_t k) const {
    const auto& els = sys_.elements();
    const size_t end = k + 1 < els.size() ? els[k + 1]->layout().mode_offset : d_.modes.size();
    return end - els[k]->layout().mode_offset;
  }

  // Continues from a checkpoint (CheckRestart has accepted it) by the rules of
  // docs/restart.md "Mapping". False if the run already ended (a new event fired at once).
  bool Resume(const RunState& st, RunResult& r) {
    const IntegratorSettings& s = m_.integrator;
    t_ = st.time;
    // Mass the model's new elements move at t = 0 (a parachute deployed at the start takes its
    // pack off its vehicle): the elements' initial changes, element by element, on a copy.
    std::vector<double> moved(sys_.body_count(), 0.0);
    {
      dynamics::DiscreteState p = d_;
      for (size_t b = 0; b < sys_.body_count(); ++b) p.mass[b] = sys_.body(b).mass;
      dynamics::ElementModes fresh;
      p.modes = fresh;
      for (const auto& e : sys_.elements()) {
        std::vector<double> before(sys_.body_count());
        for (size_t b = 0; b < before.size(); ++b) before[b] = p.mass[b].mass;
        e->InitializeModes(sys_, p);
        if (FindElement(st, e->name())) continue;
        for (size_t b = 0; b < before.size(); ++b) moved[b] += p.mass[b].mass - before[b];
      }
    }
    std::vector<Recorder::RangeCounts> range(sys_.body_count());
    bool same_layout =
        st.bodies.size() == sys_.body_count() && st.elements.size() == sys_.elements().size();
    for (size_t b = 0; b < sys_.body_count(); ++b) {
      const RunState::Body* sb = FindBody(st, sys_.body(b).name);
      same_layout = same_layout && b < st.bodies.size() && sb == &st.bodies[b];
      if (!sb) continue;  // a new parachute's canopy: the model's initial values
      std::copy(sb->x.begin(), sb->x.end(), x_.begin() + static_cast<long>(sys_.offset(b)));
      d_.mass[b] = sb->mass;
      d_.mass[b].mass += moved[b];
      d_.active[b] = sb->active ? 1 : 0;
      d_.aero_config[b] = sb->aero_config;
      d_.command_torque_B[b] = sb->command_torque_B;
      range[b] = sb->range;
    }
    const auto& els = sys_.elements();
    std::vector<char> restored(observers_.size(), 0);
    for (size_t k = 0; k < els.size(); ++k) {
      const RunState::Element* se = FindElement(st, els[k]->name());
      same_layout = same_layout && k < st.elements.size() && se == &st.elements[k];
      if (!se) continue;  // new: its initial states and modes
      std::copy(se->x.begin(), se->x.end(),
                x_.begin() + static_cast<long>(els[k]->layout().state_offset));
      if (!se->modes.empty()) {  // an element without modes has no block (data() may be null)
        auto* bytes = &d_.modes.At<unsigned char>(0);
        std::memcpy(bytes + els[k]->layout().mode_offset, se->modes.data(), se->modes.size());
      }
      size_t j_saved = 0;
      for (size_t j = 0; j < observers_.size(); ++j) {
        if (observer_element_[j] != k) continue;
        if (j_saved >= se->observers.size() ||
            !observers_[j]->RestoreState(se->observers[j_saved++])) {
          throw std::invalid_argument(fmt::format(
              "the observers of element '{}' do not take the checkpoint's state", se->name));
        }
      }
    }
    for (size_t k = 0; k < m_.despin.size(); ++k) {
      for (const auto& c : st.controllers) {
        if (c.name != m_.despin[k].settings().name) continue;
        d_.spin_control[k] = c.mode;
        next_tick_[k] = c.next_tick;
      }
    }
    // Sensors and flight-software functions by kind and name (CheckRestart checked the sizes);
    // a new one starts from its initial block.
    for (const auto& b : st.flight_software) {
      for (const auto& sn : m_.sensors) {
        if (b.kind != "sensor" || b.name != sn->name()) continue;
        std::copy(b.state.begin(), b.state.end(),
                  d_.fsw.begin() + static_cast<long>(sn->state_offset()));
      }
      for (size_t j = 0; j < m_.flight_software.size(); ++j) {
        const auto& f = *m_.flight_software[j];
        if (b.kind != "function" || b.name != f.name()) continue;
        std::copy(b.state.begin(), b.state.end(),
                  d_.fsw.begin() + static_cast<long>(f.state_offset()));
        next_tick_[m_.despin.size() + j] = b.next_tick;
      }
    }
    events_ = st.fired;
    // Events by name: a carried one keeps its firing time and arming; its witness is the
    // saved one when the model's witness at the checkpoint is the one saved (same trigger,
    // same state), else evaluated here. A new one is armed if what arms it has fired.
    std::vector<char> known(m_.events.size(), 0);
    for (size_t i = 0; i < m_.events.size(); ++i) {
      for (const auto& e : st.events) {
        if (e.name != m_.events[i].name) continue;
        known[i] = 1;
        d_.event_times[i] = e.fired;
      }
    }
    std::vector<size_t> newly_armed;
    for (size_t i = 0; i < m_.events.size(); ++i) {
      if (known[i]) {
        const RunState::Event* e = FindEvent(st, m_.events[i].name);
        armed_[i] = e->armed ? 1 : 0;
        if (!e->armed) continue;
        const double g = Witness(i, t_, x_.data());
        g_prev_[i] = SameBits(g, e->witness_now) ? e->witness : g;
        continue;
      }
      const int parent = m_.events[i].armed_after;
      if (parent < 0 || !std::isnan(d_.event_times[static_cast<size_t>(parent)])) {
        Arm(i);
        newly_armed.push_back(i);
      }
    }
    // The derivative the next step starts from: the saved one when the model's derivative at
    // the checkpoint is the one saved (same layout, same dynamics there), else this model's.
    sys_.Derivatives(t_, x_.data(), d_, f0_.data());
    bool same_derivative = same_layout && st.f_now.size() == n_ && st.f0.size() == n_;
    for (size_t j = 0; same_derivative && j < n_; ++j) {
      same_derivative = SameBits(st.f_now[j], f0_[j]);
    }
    if (same_derivative) {
      std::copy(st.f0.begin(), st.f0.end(), f0_.begin());
    } else {
      ++extra_evals_;
    }
    steps_ = st.steps;
    rejected_ = st.rejected;
    extra_evals_ += st.extra_evaluations;
    integ_->ContinueCounters(st.evaluations, st.solver);
    last_finite_h_ = st.last_finite_h;
    nonfinite_trials_ = st.nonfinite_trials;
    integ_->Reset(t_, x_.data());
    // The grid and output times count from the model's start with its step and interval.
    if (st.method == Method::kRk4 && st.grid_step == s.step && st.start_time == m_.start_time) {
      grid_ = st.grid;
    } else {
      grid_ = static_cast<long>(std::floor((t_ - m_.start_time) / s.step));
      while (GridTime(grid_ + 1) <= t_) ++grid_;
      while (grid_ > 0 && GridTime(grid_) > t_) --grid_;
    }
    if (st.output_interval == m_.output.interval && st.start_time == m_.start_time) {
      next_output_ = st.next_output;
    } else {
      next_output_ =
          std::max(0L, static_cast<long>(std::ceil((t_ - m_.start_time) / m_.output.interval)));
      while (OutputTime(next_output_) <= t_) ++next_output_;
    }
    // The history goes on from a row at the checkpoint time, which the counts of rows (and of
    // rows out of range) do not count again.
    if (sink_) sink_->Begin(recorder_.columns());
    Emit(t_, x_.data());
    recorder_.ContinueCounts(std::move(range), st.rows);
    if (st.method == m_.integrator.method && same_derivative) {
      h_ = st.h;
    } else if (integ_->self_stepping()) {
      h_ = s.max_step;
    } else if (s.method != Method::kRk4 && !FirstStep(r)) {
      return false;
    }
    // New events whose condition already holds fire now; controllers due tick.
    if (FireHoldingOf(newly_armed, r) || RunTicks(r)) return false;
    return true;
  }

  bool FireHoldingOf(const std::vector<size_t>& which, RunResult& r) {
    std::vector<size_t> now;
    for (size_t j : which) {
      if (armed_[j] && m_.events[j].fire_if_true_when_armed &&
          Holds(m_.events[j].trigger->direction(), g_prev_[j])) {
        now.push_back(j);
      }
    }
    return now.empty() ? false : Fire(now, r);
  }

  static bool SameBits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  }
  static const RunState::Body* FindBody(const RunState& st, const std::string& name) {
    for (const auto& b : st.bodies) {
      if (b.name == name) return &b;
    }
    return nullptr;
  }
  static const RunState::Element* FindElement(const RunState& st, const std::string& name) {
    for (const auto& e : st.elements) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }
  static const RunState::Event* FindEvent(const RunState& st, const std::string& name) {
    for (const auto& e : st.events) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }

  // The start of a run from the model's initial state: false if the run already ended.
  bool Start(RunResult& r) {
    const IntegratorSettings& s = m_.integrator;
    const bool rk4 = s.method == Method::kRk4;
    t_ = m_.start_time;
    if (!AllFinite(x_)) {
      Fail(r, "the initial state is not finite");
      return false;
    }
    sys_.Normalize(x_.data());
    sys_.Derivatives(t_, x_.data(), d_, f0_.data());
    ++extra_evals_;
    integ_->Reset(t_, x_.data());
    if (sink_) sink_->Begin(recorder_.columns());
    EmitOutputs(t_, true, x_.data());
    if (RunTicks(r)) return false;  // controllers enabled from the start sample before arming
    for (size_t i = 0; i < m_.events.size(); ++i) {
      if (m_.events[i].armed_after < 0) Arm(i);
    }
    if (FireHolding(r) || RunTicks(r)) return false;

    grid_ = 0;
    h_ = 0.0;
    if (integ_->self_stepping()) {
      h_ = s.max_step;
    } else if (!rk4) {
      return FirstStep(r);
    }
    return true;
  }

  // The first DOPRI5 step (the deck's, else Hairer's starting step): false if it fails.
  bool FirstStep(RunResult& r) {
    const IntegratorSettings& s = m_.integrator;
    h_ = s.initial_step > 0.0 ? s.initial_step
                              : integ_->InitialStep(rhs_, t_, x_.data(), f0_.data(), s.max_step);
    if (std::isnan(h_)) {
      Fail(r, fmt::format("the derivatives are not finite in the trial step from t = {} s that "
                          "sizes the first step",
                          t_));
      return false;
    }
    if (!(h_ > 0.0)) {
      Fail(r, CollapseReason(h_, false));
      return false;
    }
    return true;
  }

  void Loop(RunResult& r) {
    const IntegratorSettings& s = m_.integrator;
    const bool rk4 = s.method == Method::kRk4;
    const double t_end = m_.end_time;
    if (options_.restart ? !Resume(*options_.restart, r) : !Start(r)) return;
    long& grid = grid_;  // RK4: index of the last grid point reached
    double& h = h_;
    bool& nonfinite_trials = nonfinite_trials_;  // the trial steps since the last accepted one
                                                 // had NaN errors
    const bool self_stepping = integ_->self_stepping();
    const double t_eps = 1e-12 * std::max(1.0, std::abs(t_end));
    while (t_end - t_ > t_eps) {
      if (t_ >= next_checkpoint_time_ || !due_events_.empty()) TakeCheckpoints();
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
      // A checkpoint time inside the step: end the step there (the proposal is kept).
      const double h_proposed = h;
      const bool to_checkpoint = next_checkpoint_time_ < t1;
      if (to_checkpoint) {
        t1 = next_checkpoint_time_;
        h = t1 - t_;
        lands_on_grid = false;
      }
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
      } else if (to_checkpoint) {
        h = h_proposed;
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
  const RunOptions& options_;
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
  std::vector<const events::PeriodicTask*> tasks_;  ///< despin controllers, then functions
  std::vector<double> next_tick_;                   ///< per task: its next tick [s], NaN if idle
  double t_ = 0.0;
  double last_finite_h_ = 0.0;  // the last finite trial step (CollapseReason)
  double last_row_time_ = -1e300;
  long next_output_ = 0;
  long steps_ = 0, rejected_ = 0, extra_evals_ = 0;
  double h_ = 0.0;                 // proposed next step [s]
  long grid_ = 0;                  // RK4: index of the last grid point reached
  bool nonfinite_trials_ = false;  // the trial steps since the last accepted one had NaN errors
  std::vector<size_t> observer_element_;  // per observer: its element's index
  // Checkpoints: per event, whether one is taken after it fires; the requested times in
  // increasing order, the next of them (+∞ when none is left); the events fired since the
  // last loop top that take one.
  std::vector<char> checkpoint_event_;
  std::vector<double> checkpoint_times_;
  size_t next_checkpoint_index_ = 0;
  double next_checkpoint_time_ = std::numeric_limits<double>::infinity();
  std::vector<size_t> due_events_;
};

}  // namespace

RunResult Run(const Model& model, HistorySink* sink) { return Run(model, sink, RunOptions{}); }

RunResult Run(const Model& model, HistorySink* sink, const RunOptions& options) {
  if (options.restart) {
    const auto problems = CheckRestart(model, *options.restart);
    if (!problems.empty()) {
      std::string all;
      for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
      throw std::invalid_argument(all);
    }
  }
  Runner runner(model, sink, options);
  return runner.Go();
}

}  // namespace decel::sim
