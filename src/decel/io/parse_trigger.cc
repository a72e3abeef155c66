#include "decel/io/parse_trigger.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "decel/events/composite_trigger.h"
#include "decel/io/deck_lookup.h"
#include "decel/io/parse_common.h"

namespace decel::io {
namespace {

struct TriggerSpec {
  const char* key;
  events::Signal signal;
  events::Crossing dir;
  Dimension dim;
};

using events::Crossing;
using events::Signal;

// Signal triggers: witness = signal (+ bias) − value; docs/events.md#witness-functions.
const TriggerSpec kTriggers[] = {
    {"altitude_below", Signal::kAltitude, Crossing::kFalling, dim::kLength},
    {"altitude_above", Signal::kAltitude, Crossing::kRising, dim::kLength},
    {"mach_below", Signal::kMach, Crossing::kFalling, dim::kNone},
    {"mach_above", Signal::kMach, Crossing::kRising, dim::kNone},
    {"dynamic_pressure_below", Signal::kDynamicPressure, Crossing::kFalling, dim::kPressure},
    {"dynamic_pressure_above", Signal::kDynamicPressure, Crossing::kRising, dim::kPressure},
    {"speed_below", Signal::kSpeed, Crossing::kFalling, dim::kSpeed},
    {"speed_above", Signal::kSpeed, Crossing::kRising, dim::kSpeed},
    {"time", Signal::kTime, Crossing::kRising, dim::kTime},
    {"total_aoa_below", Signal::kTotalAoa, Crossing::kFalling, dim::kAngle},
    {"total_aoa_above", Signal::kTotalAoa, Crossing::kRising, dim::kAngle},
    {"sensed_acceleration_below", Signal::kSensedAcceleration, Crossing::kFalling,
     dim::kAcceleration},
    {"sensed_acceleration_above", Signal::kSensedAcceleration, Crossing::kRising,
     dim::kAcceleration},
    {"pressure_below", Signal::kPressure, Crossing::kFalling, dim::kPressure},
    {"pressure_above", Signal::kPressure, Crossing::kRising, dim::kPressure},
    {"down_velocity_below", Signal::kDownVelocity, Crossing::kFalling, dim::kSpeed},
    {"down_velocity_above", Signal::kDownVelocity, Crossing::kRising, dim::kSpeed},
    {"spin_rate_below", Signal::kSpinRate, Crossing::kFalling, dim::kAngularRate},
    {"spin_rate_above", Signal::kSpinRate, Crossing::kRising, dim::kAngularRate},
};

// One condition of a composite: exactly one trigger key, `after_event` allowed (it does not
// arm anything here: it is −∞ until its event fired).
std::shared_ptr<const events::Trigger> ParseCondition(const MapReader& c,
                                                      const TriggerContext& ctx) {
  std::shared_ptr<const events::Trigger> t;
  int found = ParseTriggerKeys(c, ctx, &t);
  if (c.Has("after_event")) {
    ++found;
    auto ref = ParseAfterEvent(c);
    if (ctx.refs) ctx.refs->push_back(EventReference{ref, c, ctx.owner});
    t = ref;
  }
  if (c.valid() && found != 1) {
    AddError(c.diag(), *c.node(),
             fmt::format("expected exactly one trigger in a condition ({}); found {}",
                         TriggerKeyList(), found));
    return nullptr;
  }
  return t;
}

}  // namespace

std::shared_ptr<events::TimeSinceEventTrigger> ParseAfterEvent(const MapReader& c) {
  const std::string name = c.String("after_event");
  const double delay = c.Quantity("delay", dim::kTime, 0.0, MapReader::NonNegative());
  return std::make_shared<events::TimeSinceEventTrigger>(0, name, delay);
}

int FindEvent(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::string TriggerKeyList() {
  std::string s;
  for (const auto& ts : kTriggers) s += std::string(ts.key) + ", ";
  return s + "time_since_despin_above, flight_software, after_event, all, any";
}

int ParseTriggerKeys(const MapReader& w, const TriggerContext& ctx,
                     std::shared_ptr<const events::Trigger>* out) {
  int found = 0;
  const dynamics::System& sys = *ctx.sys;
  const std::string body_name = sys.body_count() > ctx.body ? sys.body(ctx.body).name : "";
  for (const auto& ts : kTriggers) {
    if (!w.Has(ts.key)) continue;
    ++found;
    const double v = w.Quantity(ts.key, ts.dim);
    // A sensor bias, for the sensed signals only: the pressure transducer (Dragonfly §III.H)
    // and the accelerometer (a constant IMU bias on the magnitude it reads).
    double bias = 0.0;
    if (ts.signal == Signal::kPressure || ts.signal == Signal::kSensedAcceleration) {
      bias = w.Quantity("bias", ts.dim, 0.0);
    }
    const bool needs_rigid = ts.signal == Signal::kTotalAoa || ts.signal == Signal::kSpinRate;
    if (needs_rigid && sys.body_count() > ctx.body &&
        sys.body(ctx.body).kind != dynamics::BodyKind::kRigid6Dof) {
      w.Error(ts.key, fmt::format("body '{}' is a point mass: it has no attitude for '{}'",
                                  body_name, ts.key));
    }
    *out = std::make_shared<events::SignalTrigger>(ts.signal, ctx.body, body_name, v, ts.dir, bias);
  }
  if (w.Has("time_since_despin_above")) {
    ++found;
    const double v = w.Quantity("time_since_despin_above", dim::kTime);
    const auto& names = *ctx.despin_names;
    size_t k = 0;
    if (w.Has("controller")) {
      const std::string n = w.String("controller");
      k = static_cast<size_t>(std::find(names.begin(), names.end(), n) - names.begin());
      if (k == names.size()) {
        w.Error("controller", fmt::format("no despin controller named '{}'", n));
        k = 0;
      }
    }
    if (names.empty()) {
      w.Error("time_since_despin_above", "the deck has no despin controller (despin:)");
    } else {
      *out = std::make_shared<events::TimeSinceDespinTrigger>(k, names[k], v);
    }
  }
  if (w.Has("flight_software")) {
    // A flight-software function's decision (docs/events.md#flight-software).
    ++found;
    const std::string n = w.String("flight_software");
    auto f = ctx.fsw ? ctx.fsw->Find(n) : nullptr;
    if (!f) {
      w.Error("flight_software",
              fmt::format("no flight-software function named '{}' (flight_software: {})", n,
                          ctx.fsw ? ctx.fsw->Names() : "none"));
    } else {
      *out = std::make_shared<events::FlightSoftwareTrigger>(f);
    }
  }
  using Kind = events::CompositeTrigger::Kind;
  for (const auto& [key, kind] : {std::pair{"all", Kind::kAll}, std::pair{"any", Kind::kAny}}) {
    if (!w.Has(key)) continue;
    ++found;
    const DeckNode* list = w.Get(key);
    std::vector<std::shared_ptr<const events::Trigger>> children;
    bool ok = true;
    if (!list || !list->IsSequence() || list->items.empty()) {
      w.Error(key, fmt::format("'{}' needs a non-empty list of conditions, e.g. "
                               "[{{altitude_below: 1000 m}}, {{mach_below: 1.5}}]",
                               key));
      continue;
    }
    for (const auto& item : list->items) {
      MapReader c(&item, &w.diag());
      if (!c.valid()) {
        ok = false;
        continue;
      }
      auto child = ParseCondition(c, ctx);
      if (!child) ok = false;
      children.push_back(child);
    }
    if (!ok) continue;
    try {
      *out = std::make_shared<events::CompositeTrigger>(kind, std::move(children));
    } catch (const std::invalid_argument& e) {
      w.Error(key, e.what());
    }
  }
  return found;
}

void ResolveEventReferences(const std::vector<EventReference>& refs,
                            const std::vector<std::string>& names) {
  for (const auto& r : refs) {
    const std::string& target = r.trigger->event_name();
    const int idx = FindEvent(names, target);
    if (idx < 0 || static_cast<size_t>(idx) == r.owner) {
      r.reader.Error("after_event", fmt::format("no other event named '{}'", target));
      continue;
    }
    r.trigger->set_event(static_cast<size_t>(idx));
  }
}

std::vector<DespinSpec> ParseDespin(const MapReader& top, const dynamics::System& sys,
                                    double start_time, double end_time) {
  std::vector<DespinSpec> out;
  for (const MapReader& r : top.MapList("despin")) {
    if (!r.valid()) continue;
    DespinSpec d{events::DespinSettings{}, "", r};
    events::DespinSettings& s = d.settings;
    s.name = r.String("name");
    if (s.name.empty() || s.name.find_first_of(" ,.\"") != std::string::npos) {
      r.Error("name", fmt::format("despin controller name '{}' must be non-empty without "
                                  "spaces, commas or dots",
                                  s.name));
    }
    for (const auto& o : out) {
      if (o.settings.name == s.name) r.Error("name", "duplicate despin controller name");
    }
    s.body = ResolveBody(r, sys, "body");
    if (sys.body_count() > s.body && sys.body(s.body).kind != dynamics::BodyKind::kRigid6Dof) {
      r.Error("body",
              fmt::format("body '{}' must be rigid_6dof to be despun", sys.body(s.body).name));
    }
    // Each controller owns its body's commanded torque (DiscreteState::command_torque_B).
    for (const auto& o : out) {
      if (o.settings.body == s.body && sys.body_count() > s.body) {
        r.Error("body", fmt::format("body '{}' already has despin controller '{}'",
                                    sys.body(s.body).name, o.settings.name));
      }
    }
    s.period = ParseTickPeriod(r, start_time, end_time);
    s.on_above = r.Quantity("on_above", dim::kAngularRate, std::nullopt, MapReader::NonNegative());
    s.off_below =
        r.Quantity("off_below", dim::kAngularRate, std::nullopt, MapReader::NonNegative());
    if (s.off_below > s.on_above) {
      r.Error("off_below", "the inner deadband (off_below) must not exceed on_above");
    }
    s.torque =
        r.Quantity("torque", dim::kForce * dim::kLength, std::nullopt, MapReader::Positive());
    d.after = r.String("after", "");
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace decel::io
