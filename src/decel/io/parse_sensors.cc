#include "decel/io/parse_sensors.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "decel/io/deck_lookup.h"
#include "decel/io/parse_common.h"

namespace decel::io {
namespace {

using dynamics::BodyKind;
using events::Signal;

// The scalar transducers: type, signal, output name, SI unit, dimension.
struct ScalarKind {
  const char* type;
  Signal signal;
  const char* unit;
  Dimension dim;
};
const ScalarKind kScalars[] = {
    {"pressure", Signal::kPressure, "Pa", dim::kPressure},
    {"total_aoa", Signal::kTotalAoa, "rad", dim::kAngle},
    {"dynamic_pressure", Signal::kDynamicPressure, "Pa", dim::kPressure},
    {"mach", Signal::kMach, "1", dim::kNone},
    {"altitude", Signal::kAltitude, "m", dim::kLength},
    {"speed", Signal::kSpeed, "m/s", dim::kSpeed},
};

Dimension DimensionOfUnit(const std::string& unit) {
  if (unit == "m/s^2") return dim::kAcceleration;
  if (unit == "rad/s") return dim::kAngularRate;
  for (const auto& k : kScalars) {
    if (unit == k.unit) return k.dim;
  }
  return dim::kNone;
}

Vec3 Triple(const MapReader& r, const char* key, const Dimension& d) {
  if (!r.Has(key)) return Vec3::Zero();
  const auto v = r.QuantityList(key, d, 3);
  return v.size() == 3 ? Vec3(v[0], v[1], v[2]) : Vec3::Zero();
}

// One IMU triad: `white` and `walk` are the deck's names of N and K (IEEE 952 terms).
events::TriadErrors ParseTriad(const MapReader& m, const Dimension& u, const char* white,
                               const char* walk) {
  events::TriadErrors e;
  e.bias = Triple(m, "bias", u);
  e.scale_factor = Triple(m, "scale_factor", dim::kNone);
  e.misalignment = Triple(m, "misalignment", dim::kAngle);
  // N: u·√s (VRW m/s/√s, ARW rad/√s); K: u/√s.
  e.white = DensityQuantity(m, white, u * dim::kTime, 0.0);
  e.walk = DensityQuantity(m, walk, u, 0.0);
  return e;
}

bool ValidName(const std::string& n) {
  return !n.empty() && n.find_first_of(" ,.\"'") == std::string::npos;
}

}  // namespace

double DensityQuantity(const MapReader& r, const std::string& key, const Dimension& d,
                       double fallback) {
  const DeckNode* n = r.Get(key);
  if (!n) return fallback;
  if (!n->IsScalar()) {
    AddError(r.diag(), *n, "expected a noise density '<number> <unit>/sqrt(<time unit>)'");
    return fallback;
  }
  const std::string& text = n->scalar;
  const size_t at = text.rfind("/sqrt(");
  if (at == std::string::npos || text.back() != ')') {
    AddError(r.diag(), *n,
             fmt::format("expected a noise density '<number> <unit>/sqrt(<time unit>)' or "
                         "'<number> <unit>/sqrt(Hz)' of {}/sqrt(s), got '{}'",
                         d.ToString(), text));
    return fallback;
  }
  const std::string inner = text.substr(at + 6, text.size() - at - 7);
  const bool hz = inner == "Hz";
  std::string err;
  const auto head = ParseQuantity(text.substr(0, at), hz ? d / dim::kTime : d, &err);
  if (!head) {
    AddError(r.diag(), *n, fmt::format("noise density '{}': {}", text, err));
    return fallback;
  }
  double si = *head;
  if (!hz) {
    const auto t = ParseUnit(inner, dim::kTime, &err);
    if (!t || !(t->dimension == dim::kTime)) {
      AddError(r.diag(), *n,
               fmt::format("noise density '{}': '{}' is not a time unit (or Hz)", text, inner));
      return fallback;
    }
    si /= std::sqrt(t->scale);
  }
  if (!(si >= 0.0) || !std::isfinite(si)) {
    AddError(r.diag(), *n, fmt::format("noise density '{}' must be finite and >= 0", text));
    return fallback;
  }
  return si;
}

std::shared_ptr<const events::FlightFunction> FlightSoftwareDeck::Find(
    const std::string& name) const {
  for (const auto& f : functions) {
    if (f.function && f.function->name() == name) return f.function;
  }
  return nullptr;
}

std::string FlightSoftwareDeck::Names() const {
  std::string s;
  for (const auto& f : functions) {
    if (f.function) s += (s.empty() ? "" : ", ") + f.function->name();
  }
  return s.empty() ? "none" : s;
}

FlightSoftwareDeck ParseFlightSoftware(const MapReader& top, sim::Model* model) {
  const dynamics::System& sys = model->system;
  FlightSoftwareDeck out;
  model->noise_seed = static_cast<uint64_t>(top.Integer("noise_seed", 0, 0));
  for (const MapReader& r : top.MapList("sensors")) {
    if (!r.valid()) continue;
    const std::string name = r.String("name");
    if (!ValidName(name)) {
      r.Error("name", fmt::format("sensor name '{}' must be non-empty without spaces, commas, "
                                  "dots or quotes",
                                  name));
    }
    for (const auto& s : out.sensors) {
      if (s->name() == name) r.Error("name", fmt::format("duplicate sensor name '{}'", name));
    }
    std::string types = "imu";
    for (const auto& k : kScalars) types += std::string(", ") + k.type;
    const std::string type = r.String("type");
    const size_t body = ResolveBody(r, sys, "body");
    const double period = ParseTickPeriod(r, model->start_time, model->end_time);
    std::shared_ptr<events::Sensor> sensor;
    if (type == "imu") {
      if (sys.body_count() > body && sys.body(body).kind != BodyKind::kRigid6Dof) {
        r.Error("body", fmt::format("an IMU needs a rigid_6dof body; '{}' is a point mass",
                                    sys.body(body).name));
      }
      const auto acc = ParseTriad(r.Map("accelerometer"), dim::kAcceleration,
                                  "velocity_random_walk", "bias_random_walk");
      const auto gyro =
          ParseTriad(r.Map("gyro"), dim::kAngularRate, "angle_random_walk", "rate_random_walk");
      if (period > 0.0) sensor = std::make_shared<events::Imu>(name, body, period, acc, gyro);
    } else {
      const ScalarKind* kind = nullptr;
      for (const auto& k : kScalars) {
        if (type == k.type) kind = &k;
      }
      if (!kind) {
        r.Error("type", fmt::format("unknown sensor type '{}' (types: {})", type, types));
        continue;
      }
      if (kind->signal == Signal::kTotalAoa && sys.body_count() > body &&
          sys.body(body).kind != BodyKind::kRigid6Dof) {
        r.Error("body", fmt::format("a total_aoa sensor needs a rigid_6dof body; '{}' is a "
                                    "point mass",
                                    sys.body(body).name));
      }
      events::ScalarErrors e;
      e.bias = r.Quantity("bias", kind->dim, 0.0);
      e.scale_factor = r.Quantity("scale_factor", dim::kNone, 0.0);
      e.noise = r.Quantity("noise", kind->dim, 0.0, MapReader::NonNegative());
      e.walk = DensityQuantity(r, "bias_random_walk", kind->dim, 0.0);
      e.lsb = r.Quantity("lsb", kind->dim, 0.0, MapReader::NonNegative());
      if (r.Has("range")) {
        const auto range = r.QuantityList("range", kind->dim, 2);
        if (range.size() == 2) {
          e.min = range[0];
          e.max = range[1];
          if (!(e.min < e.max)) r.Error("range", "the range needs [min, max] with min < max");
        }
      }
      if (period > 0.0 && e.min < e.max) {
        sensor = std::make_shared<events::ScalarSensor>(name, body, period, kind->signal,
                                                        kind->type, kind->unit, e);
      }
    }
    if (sensor) out.sensors.push_back(sensor);
  }
  for (const MapReader& r : top.MapList("flight_software")) {
    if (!r.valid()) continue;
    const std::string name = r.String("name");
    if (!ValidName(name)) {
      r.Error("name", fmt::format("flight-software name '{}' must be non-empty without spaces, "
                                  "commas, dots or quotes",
                                  name));
    }
    if (out.Find(name)) r.Error("name", fmt::format("duplicate flight-software name '{}'", name));
    const std::string type = r.Choice("type", {"threshold", "smart_trigger"});
    const double period = ParseTickPeriod(r, model->start_time, model->end_time);
    // input: SENSOR.OUTPUT
    const std::string in = r.String("input");
    events::SensorInput input;
    const size_t dot = in.find('.');
    for (const auto& s : out.sensors) {
      if (dot != std::string::npos && s->name() == in.substr(0, dot)) input.sensor = s;
    }
    int output = -1;
    if (input.sensor) output = input.sensor->FindOutput(in.substr(dot + 1));
    if (!input.sensor || output < 0) {
      std::string list;
      for (const auto& s : out.sensors) {
        for (const auto& o : s->outputs())
          list += (list.empty() ? "" : ", ") + s->name() + "." + o.name;
      }
      r.Error("input", fmt::format("no sensor output '{}' (outputs: {})", in,
                                   list.empty() ? "none; add a sensors: section" : list));
      continue;
    }
    input.output = static_cast<size_t>(output);
    const Dimension d = DimensionOfUnit(input.unit());
    FlightFunctionSpec spec{nullptr, r.String("after", ""), r};
    if (type == "threshold") {
      events::ThresholdSettings s;
      const bool above = r.Has("above"), below = r.Has("below");
      if (above == below) {
        r.Error("", "a threshold needs exactly one of 'above' and 'below'");
        continue;
      }
      s.above = above;
      s.level = r.Quantity(above ? "above" : "below", d);
      const bool arm_above = r.Has("arm_above"), arm_below = r.Has("arm_below");
      if (arm_above && arm_below) r.Error("arm_below", "give at most one of arm_above, arm_below");
      if (arm_above || arm_below) {
        s.arm_above = arm_above;
        s.arm = r.Quantity(arm_above ? "arm_above" : "arm_below", d);
      }
      s.persistence = r.Integer("persistence", 1, 1);
      if (period > 0.0) {
        spec.function = std::make_shared<events::ThresholdFunction>(name, period, -1, input, s);
      }
    } else if (type == "smart_trigger") {
      events::SmartTriggerSettings s;
      s.window = r.Quantity("window", dim::kTime, std::nullopt, MapReader::Positive());
      s.limit = r.Quantity("limit", d);
      s.rebound = r.Quantity("rebound", d, 0.0, MapReader::NonNegative());
      if (spec.after.empty()) {
        r.Error("after", "a smart_trigger needs 'after: EVENT', the event that opens its window");
      }
      if (period > 0.0 && s.window > 0.0 && s.rebound >= 0.0) {
        spec.function = std::make_shared<events::SmartTrigger>(name, period, -1, input, s);
      }
    }
    out.functions.push_back(std::move(spec));
  }
  return out;
}

void ResolveFlightSoftware(FlightSoftwareDeck& fsw, const std::vector<std::string>& event_names,
                           sim::Model* model) {
  size_t offset = 0;
  for (const auto& s : fsw.sensors) {
    s->set_state_offset(offset);
    offset += s->state_size();
    model->sensors.push_back(s);
  }
  for (auto& f : fsw.functions) {
    if (!f.function) continue;
    if (!f.after.empty()) {
      int idx = -1;
      for (size_t i = 0; i < event_names.size(); ++i) {
        if (event_names[i] == f.after) idx = static_cast<int>(i);
      }
      if (idx < 0) f.reader.Error("after", fmt::format("no event named '{}'", f.after));
      f.function->set_enable_event(idx);
    }
    f.function->set_state_offset(offset);
    offset += f.function->state_size();
    model->flight_software.push_back(f.function);
  }
  model->fsw_state_size = offset;
}

}  // namespace decel::io
