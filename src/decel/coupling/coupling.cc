#include "decel/coupling/coupling.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "decel/core/diagnostics.h"
#include "decel/io/deck.h"
#include "decel/io/deck_node.h"
#include "decel/sim/dop853.h"
#include "decel/sim/event_locator.h"

namespace decel::coupling {

namespace {

using dynamics::BodyKind;
namespace slot = dynamics::slot;

// Integrals carried beside the system's states over a host step: ∫F_I, ∫F_B, ∫M_B.
constexpr size_t kLoadStates = 9;

using events::Crosses;
using events::Holds;

bool Finite(const Vec3& v) { return v.allFinite(); }

// Removes the top-level `key` from the tree and returns it (null if absent).
io::DeckNode Extract(io::DeckNode& root, const std::string& key) {
  io::DeckNode out;
  if (!root.IsMap()) return out;
  for (size_t i = 0; i < root.entries.size(); ++i) {
    if (root.entries[i].first != key) continue;
    out = std::move(root.entries[i].second);
    const auto at = static_cast<long>(i);
    root.entries.erase(root.entries.begin() + at);
    if (i < root.key_marks.size()) root.key_marks.erase(root.key_marks.begin() + at);
    if (i < root.used.size()) root.used.erase(root.used.begin() + at);
    break;
  }
  return out;
}

io::DeckNode Scalar(const std::string& text, const io::DeckNode& where) {
  io::DeckNode n;
  n.kind = io::DeckNode::Kind::kScalar;
  n.scalar = text;
  n.mark = where.mark;
  n.base_dir = where.base_dir;
  return n;
}

// The host prescribes the vehicle's state from its first step: a vehicle body without an
// `initial:` map gets a placeholder one (the deck requires it; its values are never used).
// Returns false if `bodies:` has no body of that name.
bool GiveVehicleInitial(io::DeckNode& root, const std::string& vehicle) {
  io::DeckNode* bodies = nullptr;
  for (auto& [k, v] : root.entries) {
    if (k == "bodies") bodies = &v;
  }
  if (!bodies || !bodies->IsSequence()) return false;
  for (io::DeckNode& b : bodies->items) {
    const io::DeckNode* name = b.Find("name");
    if (!b.IsMap() || !name || !name->IsScalar() || name->scalar != vehicle) continue;
    if (b.Find("initial")) return true;
    io::DeckNode init;
    init.kind = io::DeckNode::Kind::kMap;
    init.mark = b.mark;
    init.base_dir = b.base_dir;
    init.path = b.path + ".initial";
    init.entries.emplace_back("altitude", Scalar("0 m", b));
    init.key_marks.push_back(b.mark);
    init.used.assign(1, false);
    b.entries.emplace_back("initial", std::move(init));
    b.key_marks.push_back(b.mark);
    b.used.push_back(false);
    return true;
  }
  return false;
}

}  // namespace

// The system's derivative plus the loads on the vehicle, integrated beside it.
class Coupling::AugmentedRhs final : public sim::Rhs {
 public:
  AugmentedRhs(const dynamics::System& sys, const dynamics::DiscreteState& d, size_t vehicle)
      : sys_(sys), d_(d), v_(vehicle), n_(sys.state_size()) {}
  void Eval(double t, const double* x, double* xdot) const override {
    sys_.Derivatives(t, x, d_, xdot);
    const Vec3& f = d_.work.force_I[v_];
    const Vec3& m = d_.work.moment_B[v_];
    const Vec3 f_B = d_.work.samples[v_].R_IB.transpose() * f;
    for (int k = 0; k < 3; ++k) {
      xdot[n_ + static_cast<size_t>(k)] = f[k];
      xdot[n_ + 3 + static_cast<size_t>(k)] = f_B[k];
      xdot[n_ + 6 + static_cast<size_t>(k)] = m[k];
    }
  }
  bool Inert(size_t j) const override { return j < n_ && sys_.StateInert(j, d_); }

 private:
  const dynamics::System& sys_;
  const dynamics::DiscreteState& d_;
  size_t v_, n_;
};

std::unique_ptr<Coupling> Coupling::FromText(const std::string& text, const std::string& name,
                                             const std::string& base_dir) {
  Diagnostics diag;
  io::DeckNode tree = io::LoadDeckText(text, name, base_dir, diag);
  return FromTree(std::move(tree), name, diag);
}

std::unique_ptr<Coupling> Coupling::FromFile(const std::string& path) {
  Diagnostics diag;
  io::DeckNode tree = io::LoadDeckFile(path, diag);
  return FromTree(std::move(tree), path, diag);
}

std::unique_ptr<Coupling> Coupling::FromTree(io::DeckNode tree, const std::string& name,
                                             Diagnostics& diag) {
  if (!diag.empty()) throw InputError(diag);
  io::DeckNode section = Extract(tree, "coupling");
  io::MapReader r(&section, &diag);
  Settings s;
  std::string vehicle;
  if (section.kind == io::DeckNode::Kind::kNull) {
    io::AddError(diag, tree,
                 "a coupling fragment needs a `coupling:` section naming the host's vehicle "
                 "(`coupling: {vehicle: BODY}`)");
  } else if (r.valid()) {
    vehicle = r.String("vehicle");
    s.frame = r.Choice("frame", {"local_ned", "inertial"}, "local_ned") == "inertial"
                  ? HostFrame::kInertial
                  : HostFrame::kLocalNed;
    io::MapReader o = r.Map("origin");
    if (o.valid()) {
      s.origin.latitude = o.Quantity("latitude", dim::kAngle, 0.0);
      s.origin.longitude = o.Quantity("longitude", dim::kAngle, 0.0);
      s.origin.altitude = o.Quantity("altitude", dim::kLength, 0.0);
    }
    if (s.frame == HostFrame::kInertial && o.valid()) {
      r.Error("origin", "an inertial host frame has no origin (it is Decel's frame I)");
    }
  }
  if (!vehicle.empty() && !GiveVehicleInitial(tree, vehicle)) {
    const io::DeckNode* at = section.Find("vehicle");
    io::AddError(diag, at ? *at : section,
                 fmt::format("no body called '{}' in `bodies:`", vehicle));
    vehicle.clear();
  }
  auto model = io::CompileModel(tree, std::filesystem::path(name).stem().string(), diag);
  if (r.valid()) io::ReportUnknownKeys(section, diag);
  if (model && !vehicle.empty()) {
    const int v = model->system.FindBody(vehicle);
    const io::DeckNode* at = section.Find("vehicle");
    if (v < 0) {
      io::AddError(diag, at ? *at : section,
                   fmt::format("no body called '{}' in `bodies:`", vehicle));
    } else {
      s.vehicle = static_cast<size_t>(v);
      if (model->system.body(s.vehicle).starts_inactive) {
        io::AddError(diag, at ? *at : section, "the host's vehicle cannot start inactive");
      }
    }
    if (!model->despin.empty()) {
      io::AddError(diag, section,
                   "flight-software controllers (despin) are not available in a coupling");
    }
    if (model->system.planar().enabled) {
      io::AddError(diag, section, "a coupling has no planar mode: the host owns the motion");
    }
    if (model->integrator.method == sim::Method::kBdf) {
      const io::DeckNode* integ = tree.Find("integrator");
      io::AddError(
          diag, integ ? *integ : section,
          "a coupling integrates with rk4, dopri5 or dop853 (method: bdf is not available)");
    }
  }
  if (!diag.empty() || !model) throw InputError(diag);
  return std::unique_ptr<Coupling>(new Coupling(std::move(model), s));
}

Coupling::Coupling(std::shared_ptr<const sim::Model> model, const Settings& s)
    : model_(std::move(model)),
      sys_(model_->system),
      vehicle_(s.vehicle),
      frame_(s.frame),
      n_(sys_.state_size()),
      d_(sys_.InitialDiscreteState(model_->events.size(), 0)),
      recorder_(*model_),
      x_(n_ + kLoadStates, 0.0),
      f0_(n_ + kLoadStates, 0.0),
      x1_(n_ + kLoadStates, 0.0),
      f1_(n_ + kLoadStates, 0.0),
      xe_(n_ + kLoadStates, 0.0),
      fe_(n_ + kLoadStates, 0.0),
      xd_(n_ + kLoadStates, 0.0),
      armed_(model_->events.size(), 0),
      g_prev_(model_->events.size(), 0.0),
      g1_(model_->events.size(), 0.0),
      te_(model_->events.size(), 0.0) {
  std::copy(model_->initial_state.begin(), model_->initial_state.end(), x_.begin());
  d_.prescribed.assign(sys_.body_count(), dynamics::PrescribedMotion{});
  const env::Planet& planet = sys_.environment().planet;
  origin_F_ = planet.GeodeticToFixed(s.origin);
  R_FH_ = planet.NedToFixedAt(origin_F_, s.origin);
  rhs_ = std::make_unique<AugmentedRhs>(sys_, d_, vehicle_);
  const sim::IntegratorSettings& is = model_->integrator;
  const size_t n = n_ + kLoadStates;
  if (is.method == sim::Method::kRk4) {
    integ_ = std::make_unique<sim::Rk4>(n);
  } else {
    sim::Dopri5Settings ds{is.rtol, is.atol};
    // The deck's tolerances by kind for the system's states; the load integrals ride on the
    // steps those choose (no error control of their own: their unit is not a state's).
    const double by_kind[] = {is.atol_position, is.atol_velocity, is.atol_attitude, is.atol_rate};
    ds.atol_state.assign(n, is.atol);
    for (size_t j = 0; j < n_; ++j) {
      const double a = by_kind[static_cast<size_t>(sys_.state_kind(j))];
      if (!std::isnan(a)) ds.atol_state[j] = a;
    }
    for (size_t j = n_; j < n; ++j) ds.atol_state[j] = std::numeric_limits<double>::max();
    if (is.method == sim::Method::kDop853) {
      integ_ = std::make_unique<sim::Dop853>(
          n, sim::Dop853Settings{ds.rtol, ds.atol, std::move(ds.atol_state)});
    } else {
      integ_ = std::make_unique<sim::Dopri5>(n, std::move(ds));
    }
  }
}

Coupling::~Coupling() = default;

void Coupling::SetVehicle(const VehicleState& s) {
  const env::Planet& planet = sys_.environment().planet;
  const Mat3 R_IF = planet.FixedToInertial(s.t);
  const Vec3 omega_I = planet.AngularVelocity();  // about the polar axis: the same in F and I
  Vec3 p_I, v_I, a_I, w_IB, alpha;
  Mat3 R_IB;
  const Mat3 R_HB = s.q_HB.normalized().toRotationMatrix();
  if (frame_ == HostFrame::kInertial) {
    p_I = s.p_H;
    v_I = s.v_H;
    a_I = s.a_H;
    R_IB = R_HB;
    w_IB = s.w_B;
    alpha = s.alpha_B;
  } else {
    const Mat3 R_IH = R_IF * R_FH_;
    p_I = R_IF * (origin_F_ + R_FH_ * s.p_H);
    const Vec3 v_rel_I = R_IH * s.v_H;
    v_I = v_rel_I + omega_I.cross(p_I);
    a_I = R_IH * s.a_H + 2.0 * omega_I.cross(v_rel_I) + omega_I.cross(omega_I.cross(p_I));
    R_IB = R_IH * R_HB;
    const Vec3 omega_B = R_IB.transpose() * omega_I;
    w_IB = s.w_B + omega_B;
    alpha = s.alpha_B - w_IB.cross(omega_B);
  }
  double* xv = x_.data() + sys_.offset(vehicle_);
  for (int k = 0; k < 3; ++k) {
    xv[slot::kPosition + k] = p_I[k];
    xv[slot::kVelocity + k] = v_I[k];
  }
  dynamics::PrescribedMotion& pm = d_.prescribed[vehicle_];
  pm.on = true;
  pm.acc_I = a_I;
  pm.alpha_B = alpha;
  if (sys_.body(vehicle_).kind == BodyKind::kRigid6Dof) {
    StoreQuat(Quat(R_IB), xv + slot::kQuaternion);
    for (int k = 0; k < 3; ++k) xv[slot::kRate + k] = w_IB[k];
  } else {
    pm.alpha_B.setZero();
  }
}

Loads Coupling::ToHost(const Vec3& f_I, const Vec3& m_B) const {
  const env::Planet& planet = sys_.environment().planet;
  const Mat3 R_IH =
      frame_ == HostFrame::kInertial ? Mat3::Identity() : Mat3(planet.FixedToInertial(t_) * R_FH_);
  Loads l;
  l.force_H = R_IH.transpose() * f_I;
  l.force_B = sys_.MotionOf(vehicle_, x_.data()).R_IB.transpose() * f_I;
  l.moment_B = m_B;
  return l;
}

double Coupling::Witness(size_t i, double t, const double* x) const {
  return model_->events[i].trigger->Witness(sys_, t, x, d_);
}

// The crossing of event i in the last step, located as the run loop does (sim/event_locator.h).
double Coupling::Locate(size_t i, double t0, double h, double g0, double g1) {
  return sim::LocateCrossing(*model_->events[i].trigger, sys_, d_, *integ_,
                             model_->integrator.event_tolerance, t0, h, g0, g1, xd_.data());
}

void Coupling::Arm(size_t i) {
  armed_[i] = 1;
  g_prev_[i] = Witness(i, t_, x_.data());
}

// Re-evaluates after the state or the modes jumped (events, commands, the host's new state).
void Coupling::AfterDiscontinuity() {
  sys_.Normalize(x_.data());
  rhs_->Eval(t_, x_.data(), f0_.data());
  integ_->Reset(t_, x_.data());
}

// Fires events `which` at t_; an impulsive change of the vehicle's velocity (the pack's
// ejection recoil, the snatch) is kept as an impulse for the host. Returns true if the
// coupling ends (a terminate action).
bool Coupling::Fire(const std::vector<size_t>& which) {
  events::ActionEffect effect;
  std::vector<size_t> newly_armed;
  const Vec3 v0 = sys_.MotionOf(vehicle_, x_.data()).v_I;
  for (size_t i : which) {
    const auto& ev = model_->events[i];
    for (const auto& a : ev.actions) a->Apply(sys_, t_, x_.data(), d_, &effect);
    d_.event_times[i] = t_;
    armed_[i] = 0;
    fired_.push_back(ev.name);
    if (effect.terminate && reason_.empty()) {
      reason_ = fmt::format("event '{}': {}", ev.name, ev.trigger->Describe());
    }
    for (size_t j = 0; j < model_->events.size(); ++j) {
      if (model_->events[j].armed_after == static_cast<int>(i)) newly_armed.push_back(j);
    }
  }
  const Vec3 v1 = sys_.MotionOf(vehicle_, x_.data()).v_I;
  impulse_I_ += sys_.BodyMass(vehicle_, x_.data(), d_) * (v1 - v0);
  AfterDiscontinuity();
  if (effect.terminate) {
    status_ = Status::kTerminated;
    return true;
  }
  for (size_t j = 0; j < model_->events.size(); ++j) {
    if (armed_[j]) g_prev_[j] = Witness(j, t_, x_.data());
  }
  for (size_t j : newly_armed) Arm(j);
  return FireHolding();
}

bool Coupling::FireHolding() {
  std::vector<size_t> now;
  for (size_t j = 0; j < model_->events.size(); ++j) {
    if (armed_[j] && model_->events[j].fire_if_true_when_armed &&
        Holds(model_->events[j].trigger->direction(), g_prev_[j])) {
      now.push_back(j);
    }
  }
  return now.empty() ? false : Fire(now);
}

void Coupling::Start(double t) {
  t_ = t;
  started_ = true;
  // The elements' states relative to the vehicle where the host put it (a canopy deployed at
  // the start hangs behind it).
  sys_.PlaceInitialState(t_, x_.data());
  AfterDiscontinuity();
  for (size_t i = 0; i < model_->events.size(); ++i) {
    if (model_->events[i].armed_after < 0) Arm(i);
  }
  FireHolding();
}

std::string Coupling::Step(const VehicleState& s, double dt, const AirData* air) {
  if (status_ != Status::kRunning) {
    return fmt::format("the coupling has {} ({}): no further step",
                       status_ == Status::kTerminated ? "terminated" : "failed", reason_);
  }
  if (!(dt > 0.0) || !std::isfinite(dt)) return fmt::format("the step dt = {} s is not > 0", dt);
  if (!std::isfinite(s.t) || !Finite(s.p_H) || !Finite(s.v_H) || !Finite(s.w_B) || !Finite(s.a_H) ||
      !Finite(s.alpha_B) || !s.q_HB.coeffs().allFinite()) {
    return "the vehicle state is not finite";
  }
  if (!(s.q_HB.norm() > 0.5 && s.q_HB.norm() < 2.0)) {
    return fmt::format("the attitude quaternion has norm {} (not a unit quaternion)",
                       s.q_HB.norm());
  }
  if (air &&
      !(air->density > 0.0 && air->temperature > 0.0 && air->pressure >= 0.0 &&
        air->speed_of_sound > 0.0 &&
        std::isfinite(air->density + air->temperature + air->pressure + air->speed_of_sound) &&
        Finite(air->wind_ned))) {
    return "the air data are not physical (density, temperature, sound speed > 0, pressure >= 0)";
  }
  if (started_ && std::abs(s.t - t_) > 1e-9 * std::max(1.0, std::abs(t_))) {
    return fmt::format("the step starts at t = {} s, not where the last one ended ({} s)", s.t, t_);
  }
  fired_.clear();
  d_.host_air.on = air != nullptr;
  if (air) {
    d_.host_air.air =
        env::AtmosphereSample{air->temperature, air->pressure, air->density, air->speed_of_sound};
    d_.host_air.wind_N = air->wind_ned;
  }
  SetVehicle(s);
  if (!started_) {
    Start(s.t);
  } else {
    // The host's state at the start of its step replaces the one Decel extrapolated: an
    // event whose condition that jump crossed fires now.
    t_ = s.t;
    AfterDiscontinuity();
    std::vector<size_t> now;
    for (size_t j = 0; j < model_->events.size(); ++j) {
      if (!armed_[j]) continue;
      const double g = Witness(j, t_, x_.data());
      if (Crosses(model_->events[j].trigger->direction(), g_prev_[j], g)) now.push_back(j);
      g_prev_[j] = g;
    }
    if (!now.empty()) Fire(now);
  }
  // The load integrals restart (no derivative reads them: f0_ from the reset stays valid).
  for (size_t k = 0; k < kLoadStates; ++k) x_[n_ + k] = 0.0;
  const double t_start = t_;
  const double t_end = t_ + dt;
  const sim::IntegratorSettings& is = model_->integrator;
  const bool rk4 = is.method == sim::Method::kRk4;
  const double t_eps = 1e-12 * std::max(1.0, std::abs(t_end));
  if (!rk4 && !(h_ > 0.0)) {
    h_ = is.initial_step > 0.0 ? is.initial_step
                               : integ_->InitialStep(*rhs_, t_, x_.data(), f0_.data(), is.max_step);
  }
  auto fail = [&](const std::string& why) {
    status_ = Status::kFailed;
    reason_ = why;
    return why;
  };
  long steps = 0;
  while (status_ == Status::kRunning && t_end - t_ > t_eps) {
    if (++steps > is.max_steps) return fail(fmt::format("step limit reached at t = {} s", t_));
    double h = rk4 ? is.step : std::min(h_, is.max_step);
    bool shortened = false;
    if (t_ + h >= t_end - t_eps) {
      shortened = t_end - t_ < h;
      h = t_end - t_;
    }
    const double t1 = t_ + h;
    const sim::StepOutcome out =
        integ_->Step(*rhs_, t_, x_.data(), f0_.data(), h, x1_.data(), f1_.data());
    if (out.failure) return fail(fmt::format("the integrator failed at t = {} s", t_));
    if (!out.accepted) {
      h_ = out.h_next;
      if (!(h_ >= std::max(is.min_step, 1e-15 * std::abs(t_)))) {
        return fail(fmt::format("step size collapsed to {} s at t = {} s", h_, t_));
      }
      continue;
    }
    if (!std::all_of(x1_.begin(), x1_.end(), [](double v) { return std::isfinite(v); })) {
      return fail(fmt::format("the state became non-finite in the step from t = {} s", t_));
    }
    double t_event = t1 + 1.0;
    for (size_t i = 0; i < model_->events.size(); ++i) {
      if (!armed_[i]) continue;
      g1_[i] = Witness(i, t1, x1_.data());
      te_[i] = Crosses(model_->events[i].trigger->direction(), g_prev_[i], g1_[i])
                   ? Locate(i, t_, h, g_prev_[i], g1_[i])
                   : t1 + 1.0;
      t_event = std::min(t_event, te_[i]);
    }
    if (t_event <= t1) {
      std::vector<size_t> which;
      for (size_t i = 0; i < model_->events.size(); ++i) {
        if (armed_[i] && te_[i] <= t_event + is.event_tolerance) which.push_back(i);
      }
      const double he = t_event - t_;
      if (he > 0.0) {
        integ_->Step(*rhs_, t_, x_.data(), f0_.data(), he, xe_.data(), fe_.data(), true);
        x_ = xe_;
      }
      t_ = t_event;
      Fire(which);
      continue;
    }
    std::swap(x_, x1_);
    std::swap(f0_, f1_);
    sys_.Normalize(x_.data());
    t_ = t1;
    for (size_t i = 0; i < model_->events.size(); ++i) {
      if (armed_[i]) g_prev_[i] = g1_[i];
    }
    if (!rk4 && !shortened) h_ = out.h_next;
  }
  if (status_ == Status::kRunning) t_ = t_end;
  const double span = t_ - t_start;
  if (span > 0.0) {
    const Vec3 fI(x_[n_], x_[n_ + 1], x_[n_ + 2]);
    const Vec3 fB(x_[n_ + 3], x_[n_ + 4], x_[n_ + 5]);
    const Vec3 mB(x_[n_ + 6], x_[n_ + 7], x_[n_ + 8]);
    mean_ = ToHost((fI + impulse_I_) / span, mB / span);
    // The body-axis force averaged as the body turned (the impulses in the final axes).
    mean_.force_B = (fB + sys_.MotionOf(vehicle_, x_.data()).R_IB.transpose() * impulse_I_) / span;
  }
  impulse_I_.setZero();
  end_ =
      ToHost(Vec3(f0_[n_], f0_[n_ + 1], f0_[n_ + 2]), Vec3(f0_[n_ + 6], f0_[n_ + 7], f0_[n_ + 8]));
  if (!(span > 0.0)) mean_ = end_;  // ended where it started (an event at the reset)
  return "";
}

std::string Coupling::Command(const std::string& element, const std::string& verb, int arg) {
  if (status_ != Status::kRunning) return "the coupling has ended: no command";
  if (!started_) return "the first step starts the coupling: command after it";
  const auto& elements = sys_.elements();
  for (size_t e = 0; e < elements.size(); ++e) {
    if (elements[e]->name() != element) continue;
    const int cmd = elements[e]->FindCommand(verb);
    if (cmd < 0) return fmt::format("element '{}' has no command '{}'", element, verb);
    fired_.clear();
    const Vec3 v0 = sys_.MotionOf(vehicle_, x_.data()).v_I;
    elements[e]->Command(cmd, arg, sys_, t_, x_.data(), d_);
    const Vec3 v1 = sys_.MotionOf(vehicle_, x_.data()).v_I;
    impulse_I_ += sys_.BodyMass(vehicle_, x_.data(), d_) * (v1 - v0);
    AfterDiscontinuity();
    for (size_t j = 0; j < model_->events.size(); ++j) {
      if (armed_[j]) g_prev_[j] = Witness(j, t_, x_.data());
    }
    FireHolding();
    return "";
  }
  return fmt::format("no element called '{}'", element);
}

const std::vector<double>& Coupling::Outputs() { return recorder_.Fill(t_, x_.data(), d_); }

int Coupling::FindColumn(const std::string& name) const {
  const auto& c = recorder_.columns();
  const auto it = std::find(c.begin(), c.end(), name);
  return it == c.end() ? -1 : static_cast<int>(it - c.begin());
}

}  // namespace decel::coupling
