#include "decel/io/parse_events.h"

#include <fmt/format.h>

#include <stdexcept>

#include "decel/events/action.h"
#include "decel/events/element_events.h"
#include "decel/io/deck_lookup.h"
#include "decel/io/parse_bodies.h"
#include "decel/io/parse_connectors.h"

namespace decel::io {
namespace {

using dynamics::BodyKind;
using dynamics::MassProperties;

// One item of an event's `actions:` list.
std::shared_ptr<const events::Action> ParseAction(const DeckNode& n, const dynamics::System& sys,
                                                  Diagnostics& diag) {
  if (n.IsScalar()) {
    if (n.scalar == "terminate") return std::make_shared<events::TerminateAction>();
    AddError(diag, n,
             fmt::format("unknown action '{}'; expected terminate, set_mass_properties, "
                         "deploy, release or disreef",
                         n.scalar));
    return nullptr;
  }
  MapReader r(&n, &diag);
  if (!r.valid()) return nullptr;
  if (r.Has("set_mass_properties")) {
    MapReader m = r.Map("set_mass_properties", true);
    const size_t body = ResolveBody(m, sys, "body");
    const bool point = sys.body_count() > body && sys.body(body).kind == BodyKind::kPointMass3Dof;
    MassProperties mp;
    if (!ParseMassProperties(m, point, &mp)) return nullptr;
    return std::make_shared<events::SetMassPropertiesAction>(body, sys.body(body).name, mp);
  }
  if (r.Has("jettison")) {
    // A part leaves without a body of its own (events/action.h JettisonMassAction).
    MapReader m = r.Map("jettison", true);
    const size_t body = ResolveBody(m, sys, "body");
    const double mass = m.Quantity("mass", dim::kMass, std::nullopt, MapReader::Positive());
    return std::make_shared<events::JettisonMassAction>(body, sys.body(body).name, mass);
  }
  if (r.Has("set_configuration")) {
    MapReader m = r.Map("set_configuration", true);
    const size_t body = ResolveBody(m, sys, "body");
    const std::string name = m.String("configuration");
    const auto& cfgs = sys.body(body).configurations;
    for (size_t k = 0; k < cfgs.size(); ++k) {
      if (cfgs[k].name == name) {
        return std::make_shared<events::SetConfigurationAction>(
            body, static_cast<int>(k),
            fmt::format("{} switches to configuration '{}'", sys.body(body).name, name));
      }
    }
    m.Error("configuration",
            fmt::format("body '{}' has no configuration '{}'", sys.body(body).name, name));
    return nullptr;
  }
  if (r.Has("separate")) {
    MapReader m = r.Map("separate", true);
    const size_t body = ResolveBody(m, sys, "body");
    const size_t from = ResolveBody(m, sys, "from");
    Vec3 offset = Vec3::Zero(), dv = Vec3::Zero();
    if (m.Has("offset")) {
      auto o = m.QuantityList("offset", dim::kLength, 3);
      if (o.size() == 3) offset = Vec3(o[0], o[1], o[2]);
    }
    if (m.Has("velocity")) {
      auto v = m.QuantityList("velocity", dim::kSpeed, 3);
      if (v.size() == 3) dv = Vec3(v[0], v[1], v[2]);
    }
    if (!sys.body(body).starts_inactive) {
      m.Error("body", fmt::format("body '{}' must have initially_active: false to separate",
                                  sys.body(body).name));
    }
    return std::make_shared<events::SeparateAction>(
        body, from, offset, dv,
        fmt::format("{} separates from {}", sys.body(body).name, sys.body(from).name));
  }
  if (std::shared_ptr<const events::Action> act; ParseConnectorAction(r, sys, &act)) return act;
  for (const char* verb : {"deploy", "release", "disreef", "ignite", "fire"}) {
    if (!r.Has(verb)) continue;
    const std::string name = r.String(verb);
    // The elements that take this command (parachutes: deploy, release, disreef; connectors,
    // docs/harness.md, and an air delivery's restraint, docs/air_delivery.md: release; crew
    // escape, docs/crew_escape.md: a rocket motor ignite, a catapult fire; a separation
    // spring fire, docs/separations.md).
    const std::string v = verb;
    const std::string kind = v == "ignite"    ? "rocket motor"
                             : v == "fire"    ? "catapult or separation"
                             : v == "release" ? "parachute, connector or air delivery"
                                              : "parachute";
    std::string list;
    for (size_t k = 0; k < sys.elements().size(); ++k) {
      const dynamics::Element& e = *sys.elements()[k];
      const int cmd = e.FindCommand(verb);
      if (cmd < 0) continue;
      if (e.name() == name) return std::make_shared<events::ElementCommandAction>(sys, k, cmd);
      list += (list.empty() ? "" : ", ") + e.name();
    }
    r.Error(verb, fmt::format("no {} named '{}' (those that take {}: {})", kind, name, v,
                              list.empty() ? "none" : list));
    return nullptr;
  }
  if (r.Has("terminate")) {
    if (!r.Bool("terminate")) {
      r.Error("terminate", "terminate: false is not an action; remove it");
      return nullptr;
    }
    return std::make_shared<events::TerminateAction>();
  }
  AddError(diag, n,
           "expected an action: terminate, set_mass_properties: {...}, deploy: CHUTE, "
           "release: CHUTE or disreef: CHUTE (or ignite: MOTOR, fire: CATAPULT)");
  return nullptr;
}

}  // namespace

UserEvents ParseUserEvents(const MapReader& top, sim::Model* model) {
  Diagnostics& diag = top.diag();
  const dynamics::System& sys = model->system;
  UserEvents user;
  if (sys.body_count() == 0) {
    // Every event and controller acts on bodies: with none (an error at `bodies` already) they
    // are not compiled, and nothing in them is reported as unknown.
    for (const char* key : {"events", "despin", "sensors", "flight_software"}) {
      if (const DeckNode* n = top.Get(key)) MarkAllRead(*n);
    }
    return user;
  }
  // Flight software (despin controllers); their enabling events are resolved by ResolveEvents.
  user.despin = ParseDespin(top, sys, model->start_time, model->end_time);
  std::vector<std::string> despin_names;
  for (const auto& dsp : user.despin) despin_names.push_back(dsp.settings.name);
  // Sensors and flight software (their decisions fire events); `after:` resolved later.
  user.fsw = ParseFlightSoftware(top, model);
  for (const auto& er : top.MapList("events")) {
    if (!er.valid()) continue;
    events::EventDefinition ev;
    ev.name = er.String("name");
    if (ev.name.empty() || ev.name.find_first_of(" ,\"'") != std::string::npos ||
        ev.name.ends_with(".ground_impact")) {
      er.Error("name", fmt::format("event name '{}' must be non-empty, without spaces, commas or "
                                   "quotes, and not end in '.ground_impact' (reserved)",
                                   ev.name));
    }
    for (const auto& other : model->events) {
      if (other.name == ev.name)
        er.Error("name", fmt::format("duplicate event name '{}'", ev.name));
    }
    MapReader w = er.Map("when", true);
    const size_t body = ResolveBody(er, sys, "body");
    const TriggerContext tctx{&sys,     body, &despin_names, &user.nested, model->events.size(),
                              &user.fsw};
    int found = ParseTriggerKeys(w, tctx, &ev.trigger);
    std::optional<PendingEventRef> armed_after;
    if (w.Has("after_event")) {
      ++found;
      // The event is armed when the one it names fires.
      auto trigger = ParseAfterEvent(w);
      ev.trigger = trigger;
      armed_after = PendingEventRef{trigger->event_name(), er, "when", trigger};
    }
    if (w.valid() && found != 1) {
      er.Error("when",
               fmt::format("expected exactly one trigger ({}); found {}", TriggerKeyList(), found));
    }
    if (er.Has("after")) {
      std::string name = er.String("after");
      if (armed_after) {
        er.Error("after", "'after' cannot be combined with when.after_event");
      } else {
        armed_after = PendingEventRef{std::move(name), er, "after", nullptr};
      }
    }
    const DeckNode* acts = er.Get("actions");
    if (acts && acts->IsSequence()) {
      for (const auto& a : acts->items) {
        if (auto act = ParseAction(a, sys, diag)) ev.actions.push_back(act);
      }
    } else if (acts) {
      AddError(diag, *acts, "expected a list of actions");
    }
    model->events.push_back(std::move(ev));
    user.armed_after.push_back(std::move(armed_after));
  }
  return user;
}

void ResolveEvents(const MapReader& top, UserEvents& user, sim::Model* model) {
  std::vector<std::string> names;
  for (const auto& e : model->events) names.push_back(e.name);
  for (size_t i = 0; i < user.armed_after.size(); ++i) {
    if (!user.armed_after[i]) continue;
    const PendingEventRef& ref = *user.armed_after[i];
    const int idx = FindEvent(names, ref.name);
    if (idx < 0 || idx == static_cast<int>(i)) {
      ref.reader.Error(ref.key, fmt::format("no other event named '{}'", ref.name));
      continue;  // armed at the start; the deck does not run
    }
    if (ref.trigger) ref.trigger->set_event(static_cast<size_t>(idx));
    model->events[i].armed_after = idx;
  }
  ResolveEventReferences(user.nested, names);
  ResolveFlightSoftware(user.fsw, names, model);
  std::vector<DespinSpec>& despin = user.despin;
  for (size_t k = 0; k < despin.size(); ++k) {
    events::DespinSettings st = despin[k].settings;
    if (!despin[k].after.empty()) {
      st.enable_event = FindEvent(names, despin[k].after);
      if (st.enable_event < 0) {
        despin[k].reader.Error("after", fmt::format("no event named '{}'", despin[k].after));
      }
    }
    // With errors already reported (ParseDespin checks the same ranges) the deck will not
    // run: do not report them a second time from the constructor.
    if (!top.diag().empty()) continue;
    try {
      model->despin.emplace_back(k, st);
    } catch (const std::invalid_argument& e) {
      despin[k].reader.Error("period", e.what());
    }
  }
}

void AddGroundImpacts(const std::vector<bool>& stop_at_ground, sim::Model* model) {
  const dynamics::System& sys = model->system;
  for (size_t b = 0; b < sys.body_count(); ++b) {
    if (!stop_at_ground[b]) continue;
    events::EventDefinition ev;
    ev.name = sys.body(b).name + ".ground_impact";
    ev.trigger = std::make_shared<events::SignalTrigger>(
        events::Signal::kAltitude, b, sys.body(b).name, 0.0, events::Crossing::kFalling);
    ev.actions.push_back(std::make_shared<events::TerminateAction>());
    ev.fire_if_true_when_armed = false;
    model->events.push_back(std::move(ev));
  }
}

}  // namespace decel::io
