// The trigger keys of an event's `when:` map and of the conditions inside `all:`/`any:`
// (docs/deck.md#triggers-when, docs/events.md), and the `despin:` flight-software section.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "decel/dynamics/system.h"
#include "decel/events/despin_controller.h"
#include "decel/events/trigger.h"
#include "decel/io/deck_node.h"
#include "decel/io/parse_sensors.h"

namespace decel::io {

/// An `after_event` condition inside a composite trigger, bound to its event's index once all
/// events are known (ResolveEventReferences).
struct EventReference {
  std::shared_ptr<events::TimeSinceEventTrigger> trigger;
  MapReader reader;  ///< the condition's map (for the error location)
  size_t owner = 0;  ///< index of the event whose trigger holds it
};

struct TriggerContext {
  const dynamics::System* sys = nullptr;
  size_t body = 0;  ///< the event's `body:` (default the first)
  /// Despin controllers, in order (required, may be empty).
  const std::vector<std::string>* despin_names = nullptr;
  std::vector<EventReference>* refs = nullptr;  ///< collects nested after_event (optional)
  size_t owner = 0;                             ///< index of the event being parsed
  /// Flight-software functions `flight_software: NAME` may name (null: none).
  const FlightSoftwareDeck* fsw = nullptr;
};

/// Reads every trigger key of `w` except a top-level `after_event` (which the event compiler
/// handles because it also arms the event): signal triggers (`altitude_below`, ...,
/// `pressure_above` with optional `bias`, `time_since_despin_above`) and composites (`all`,
/// `any`). Returns how many trigger keys it found; *out is the trigger of the last one.
int ParseTriggerKeys(const MapReader& w, const TriggerContext& ctx,
                     std::shared_ptr<const events::Trigger>* out);

/// `after_event: NAME` and its `delay:` (a time, default 0 s) of `c`: the trigger, bound to no
/// event yet (set_event once every event is known).
std::shared_ptr<events::TimeSinceEventTrigger> ParseAfterEvent(const MapReader& c);

/// Index of the event called `name` in `names` (event names are unique), or -1.
int FindEvent(const std::vector<std::string>& names, const std::string& name);

/// The names of every trigger key, for the "expected exactly one trigger" message.
std::string TriggerKeyList();

/// Binds each nested after_event to its event by name; errors for an unknown name or the
/// event itself. `names[i]` is the name of event i.
void ResolveEventReferences(const std::vector<EventReference>& refs,
                            const std::vector<std::string>& names);

/// A parsed `despin:` item, before its enabling event (`after:`) is resolved.
struct DespinSpec {
  events::DespinSettings settings;
  std::string after;  ///< enabling event name, "" = enabled at the start
  MapReader reader;
};

/// `despin: [{name, body, period, on_above, off_below, torque, after}]`.
/// `start_time` and `end_time` bound the period (ParseTickPeriod).
std::vector<DespinSpec> ParseDespin(const MapReader& top, const dynamics::System& sys,
                                    double start_time, double end_time);

}  // namespace decel::io
