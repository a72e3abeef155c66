#include "decel/io/checkpoint_file.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "decel/core/units.h"
#include "decel/io/outputs.h"
#include "decel/mc/sha256.h"

namespace decel::io {
namespace {

using json = nlohmann::ordered_json;

json Num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

json Nums(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(Num(x));
  return a;
}

json Mat(const Mat3& m) {
  json a = json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a.push_back(Num(m(r, c)));
  }
  return a;
}

std::string Hex(const std::vector<unsigned char>& b) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s;
  s.reserve(2 * b.size());
  for (unsigned char c : b) {
    s.push_back(kDigits[c >> 4]);
    s.push_back(kDigits[c & 15]);
  }
  return s;
}

const char* MethodName(sim::Method m) {
  switch (m) {
    case sim::Method::kRk4:
      return "rk4";
    case sim::Method::kDopri5:
      return "dopri5";
    case sim::Method::kBdf:
      return "bdf";
    case sim::Method::kDop853:
      return "dop853";
  }
  return "?";
}

// Reads values out of the JSON with the path of each for messages.
class Reader {
 public:
  explicit Reader(std::string where) : where_(std::move(where)) {}
  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    throw CheckpointFileError(fmt::format("{}: {}: {}", where_, path, what));
  }
  const json& At(const json& j, const char* key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key)) Fail(path, fmt::format("'{}' is missing", key));
    return j.at(key);
  }
  double Double(const json& v, const std::string& path) const {
    if (v.is_number()) return v.get<double>();
    if (v.is_string()) {
      const auto s = v.get<std::string>();
      if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
      if (s == "inf") return std::numeric_limits<double>::infinity();
      if (s == "-inf") return -std::numeric_limits<double>::infinity();
    }
    Fail(path, "not a number");
  }
  double Double(const json& j, const char* key, const std::string& path) const {
    return Double(At(j, key, path), path + "." + key);
  }
  long Long(const json& j, const char* key, const std::string& path) const {
    const json& v = At(j, key, path);
    if (!v.is_number_integer()) Fail(path + "." + key, "not an integer");
    return v.get<long>();
  }
  bool Bool(const json& j, const char* key, const std::string& path) const {
    const json& v = At(j, key, path);
    if (!v.is_boolean()) Fail(path + "." + key, "not true or false");
    return v.get<bool>();
  }
  std::string String(const json& j, const char* key, const std::string& path) const {
    const json& v = At(j, key, path);
    if (!v.is_string()) Fail(path + "." + key, "not a string");
    return v.get<std::string>();
  }
  const json& Array(const json& j, const char* key, const std::string& path) const {
    const json& v = At(j, key, path);
    if (!v.is_array()) Fail(path + "." + key, "not a list");
    return v;
  }
  std::vector<double> Doubles(const json& j, const char* key, const std::string& path) const {
    const json& a = Array(j, key, path);
    std::vector<double> v;
    v.reserve(a.size());
    for (size_t i = 0; i < a.size(); ++i) {
      v.push_back(Double(a[i], fmt::format("{}.{}[{}]", path, key, i)));
    }
    return v;
  }
  Mat3 Matrix(const json& j, const char* key, const std::string& path) const {
    const auto v = Doubles(j, key, path);
    if (v.size() != 9) Fail(path + "." + key, "not 9 numbers");
    Mat3 m;
    size_t k = 0;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m(r, c) = v[k++];
    }
    return m;
  }
  Vec3 Vector3(const json& j, const char* key, const std::string& path) const {
    const auto v = Doubles(j, key, path);
    if (v.size() != 3) Fail(path + "." + key, "not 3 numbers");
    return Vec3(v[0], v[1], v[2]);
  }
  std::vector<unsigned char> Bytes(const json& j, const char* key, const std::string& path) const {
    const std::string s = String(j, key, path);
    if (s.size() % 2 != 0) Fail(path + "." + key, "an odd number of hexadecimal digits");
    std::vector<unsigned char> b(s.size() / 2);
    auto digit = [&](char c) -> int {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      Fail(path + "." + key, "not hexadecimal");
    };
    for (size_t i = 0; i < b.size(); ++i) {
      b[i] = static_cast<unsigned char>(16 * digit(s[2 * i]) + digit(s[2 * i + 1]));
    }
    return b;
  }

 private:
  std::string where_;
};

}  // namespace

CheckpointOrigin OriginOf(const CompiledDeck& deck) {
  CheckpointOrigin o;
  o.deck_name = deck.model ? deck.model->name : "";
  o.deck_file = deck.path;
  if (!deck.path.empty()) {
    std::ifstream in(deck.path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in) o.deck_sha256 = mc::Sha256Hex(ss.str());
  }
  return o;
}

json CheckpointToJson(const sim::RunState& st, const CheckpointOrigin& origin) {
  json j;
  j["format"] = kCheckpointFormat;
  j["version"] = kCheckpointVersion;
  j["decel_version"] = DECEL_VERSION_STRING;
  j["deck"] = {
      {"name", origin.deck_name}, {"file", origin.deck_file}, {"sha256", origin.deck_sha256}};
  if (origin.campaign) {
    json metrics = json::array();
    for (const auto& m : origin.campaign->metrics) {
      metrics.push_back(
          {{"name", m.name}, {"definition", m.definition}, {"values", Nums(m.values)}});
    }
    j["campaign"] = {{"seed", origin.campaign->seed},
                     {"case", origin.campaign->case_index},
                     {"metrics", metrics}};
  }
  j["request"] = st.request;
  j["time_s"] = Num(st.time);
  json bodies = json::array();
  for (const auto& b : st.bodies) {
    bodies.push_back(
        {{"name", b.name},
         {"kind", b.kind == dynamics::BodyKind::kRigid6Dof ? "rigid6dof" : "point3dof"},
         {"state", Nums(b.x)},
         {"mass_kg", Num(b.mass.mass)},
         {"inertia_kg_m2", Mat(b.mass.inertia)},
         {"inertia_inverse", Mat(b.mass.inertia_inv)},
         {"active", b.active},
         {"aero_config", b.aero_config},
         {"command_torque_N_m",
          Nums({b.command_torque_B.x(), b.command_torque_B.y(), b.command_torque_B.z()})},
         {"rows_out_of_range",
          {{"atmosphere", b.range.atmosphere}, {"wind", b.range.wind}, {"aero", b.range.aero}}}});
  }
  j["bodies"] = bodies;
  json elements = json::array();
  for (const auto& e : st.elements) {
    json obs = json::array();
    for (const auto& o : e.observers) obs.push_back(Nums(o));
    elements.push_back({{"name", e.name},
                        {"state_count", e.x.size()},
                        {"states", Nums(e.x)},
                        {"mode_bytes", e.modes.size()},
                        {"modes", Hex(e.modes)},
                        {"observers", obs}});
  }
  j["elements"] = elements;
  json events = json::array();
  for (const auto& e : st.events) {
    events.push_back({{"name", e.name},
                      {"trigger", e.trigger},
                      {"fired_s", Num(e.fired)},
                      {"armed", e.armed},
                      {"witness", Num(e.witness)},
                      {"witness_now", Num(e.witness_now)}});
  }
  j["events"] = events;
  json controllers = json::array();
  for (const auto& c : st.controllers) {
    controllers.push_back({{"name", c.name},
                           {"enabled", c.mode.enabled},
                           {"on", c.mode.on},
                           {"last_off_s", Num(c.mode.last_off)},
                           {"activations", c.mode.activations},
                           {"torque_N_m", Num(c.mode.torque)},
                           {"next_tick_s", Num(c.next_tick)}});
  }
  j["controllers"] = controllers;
  if (!st.flight_software.empty()) {  // sensors and flight-software functions (docs/events.md)
    json fsw = json::array();
    for (const auto& b : st.flight_software) {
      fsw.push_back({{"kind", b.kind},
                     {"name", b.name},
                     {"state", Nums(b.state)},
                     {"next_tick_s", Num(b.next_tick)}});
    }
    j["flight_software"] = fsw;
  }
  json fired = json::array();
  for (const auto& e : st.fired) {
    fired.push_back({{"name", e.name},
                     {"time_s", Num(e.time)},
                     {"trigger", e.trigger},
                     {"actions", e.actions}});
    if (!e.detail.empty()) fired.back()["detail"] = e.detail;
  }
  j["fired"] = fired;
  j["integrator"] = {{"method", MethodName(st.method)},
                     {"h_s", Num(st.h)},
                     {"grid", st.grid},
                     {"grid_step_s", Num(st.grid_step)},
                     {"start_time_s", Num(st.start_time)},
                     {"nonfinite_trials", st.nonfinite_trials},
                     {"last_finite_h_s", Num(st.last_finite_h)},
                     {"f0", Nums(st.f0)},
                     {"f_now", Nums(st.f_now)},
                     {"steps", st.steps},
                     {"rejected", st.rejected},
                     {"extra_evaluations", st.extra_evaluations},
                     {"evaluations", st.evaluations},
                     {"newton_iterations", st.solver.newton_iterations},
                     {"newton_failures", st.solver.newton_failures},
                     {"error_test_failures", st.solver.error_test_failures},
                     {"matrix_updates", st.solver.matrix_updates},
                     {"full_jacobians", st.solver.full_jacobians},
                     {"stiff_jacobians", st.solver.stiff_jacobians},
                     {"analytic_stiff_jacobians", st.solver.analytic_stiff_jacobians}};
  j["output"] = {{"next_output", st.next_output},
                 {"interval_s", Num(st.output_interval)},
                 {"last_row_time_s", Num(st.last_row_time)},
                 {"rows", st.rows}};
  return j;
}

sim::RunState CheckpointFromJson(const json& j, const std::string& where,
                                 CheckpointOrigin* origin) {
  const Reader r(where);
  if (!j.is_object() || !j.contains("format") || j["format"] != kCheckpointFormat) {
    throw CheckpointFileError(fmt::format("{}: not a Decel checkpoint (no \"format\": \"{}\")",
                                          where, kCheckpointFormat));
  }
  const long version = r.Long(j, "version", "checkpoint");
  if (version != kCheckpointVersion) {
    throw CheckpointFileError(
        fmt::format("{}: checkpoint format version {}; this decel reads version {}", where, version,
                    kCheckpointVersion));
  }
  sim::RunState st;
  const json& deck = r.At(j, "deck", "checkpoint");
  if (origin) {
    origin->deck_name = r.String(deck, "name", "deck");
    origin->deck_file = r.String(deck, "file", "deck");
    origin->deck_sha256 = r.String(deck, "sha256", "deck");
    origin->campaign.reset();
    if (j.contains("campaign")) {
      const json& c = j["campaign"];
      CheckpointCampaign cc;
      const json& seed = r.At(c, "seed", "campaign");
      const json& k = r.At(c, "case", "campaign");
      if (!seed.is_number_unsigned() || !k.is_number_unsigned()) {
        throw CheckpointFileError(
            fmt::format("{}: campaign: 'seed' and 'case' must be whole numbers", where));
      }
      cc.seed = seed.get<uint64_t>();
      cc.case_index = k.get<uint64_t>();
      const json& metrics = r.Array(c, "metrics", "campaign");
      for (size_t i = 0; i < metrics.size(); ++i) {
        const std::string at = fmt::format("campaign.metrics[{}]", i);
        cc.metrics.push_back({r.String(metrics[i], "name", at),
                              r.String(metrics[i], "definition", at),
                              r.Doubles(metrics[i], "values", at)});
      }
      origin->campaign = std::move(cc);
    }
  }
  st.request = r.String(j, "request", "checkpoint");
  st.time = r.Double(j, "time_s", "checkpoint");
  const json& bodies = r.Array(j, "bodies", "checkpoint");
  for (size_t i = 0; i < bodies.size(); ++i) {
    const std::string p = fmt::format("bodies[{}]", i);
    const json& b = bodies[i];
    sim::RunState::Body sb;
    sb.name = r.String(b, "name", p);
    const std::string kind = r.String(b, "kind", p);
    if (kind != "rigid6dof" && kind != "point3dof") r.Fail(p + ".kind", "unknown kind " + kind);
    sb.kind =
        kind == "rigid6dof" ? dynamics::BodyKind::kRigid6Dof : dynamics::BodyKind::kPointMass3Dof;
    sb.x = r.Doubles(b, "state", p);
    sb.mass.mass = r.Double(b, "mass_kg", p);
    sb.mass.inertia = r.Matrix(b, "inertia_kg_m2", p);
    sb.mass.inertia_inv = r.Matrix(b, "inertia_inverse", p);
    sb.active = r.Bool(b, "active", p);
    sb.aero_config = static_cast<int>(r.Long(b, "aero_config", p));
    sb.command_torque_B = r.Vector3(b, "command_torque_N_m", p);
    const json& rr = r.At(b, "rows_out_of_range", p);
    sb.range.atmosphere = r.Long(rr, "atmosphere", p + ".rows_out_of_range");
    sb.range.wind = r.Long(rr, "wind", p + ".rows_out_of_range");
    sb.range.aero = r.Long(rr, "aero", p + ".rows_out_of_range");
    st.bodies.push_back(std::move(sb));
  }
  const json& elements = r.Array(j, "elements", "checkpoint");
  for (size_t i = 0; i < elements.size(); ++i) {
    const std::string p = fmt::format("elements[{}]", i);
    const json& e = elements[i];
    sim::RunState::Element se;
    se.name = r.String(e, "name", p);
    se.x = r.Doubles(e, "states", p);
    if (r.Long(e, "state_count", p) != static_cast<long>(se.x.size())) {
      r.Fail(p + ".states", "not state_count values");
    }
    se.modes = r.Bytes(e, "modes", p);
    if (r.Long(e, "mode_bytes", p) != static_cast<long>(se.modes.size())) {
      r.Fail(p + ".modes", "not mode_bytes bytes");
    }
    const json& obs = r.Array(e, "observers", p);
    for (size_t k = 0; k < obs.size(); ++k) {
      const std::string po = fmt::format("{}.observers[{}]", p, k);
      if (!obs[k].is_array()) r.Fail(po, "not a list");
      std::vector<double> v;
      for (size_t m = 0; m < obs[k].size(); ++m) {
        v.push_back(r.Double(obs[k][m], fmt::format("{}[{}]", po, m)));
      }
      se.observers.push_back(std::move(v));
    }
    st.elements.push_back(std::move(se));
  }
  const json& events = r.Array(j, "events", "checkpoint");
  for (size_t i = 0; i < events.size(); ++i) {
    const std::string p = fmt::format("events[{}]", i);
    const json& e = events[i];
    sim::RunState::Event se;
    se.name = r.String(e, "name", p);
    se.trigger = r.String(e, "trigger", p);
    se.fired = r.Double(e, "fired_s", p);
    se.armed = r.Bool(e, "armed", p);
    se.witness = r.Double(e, "witness", p);
    se.witness_now = r.Double(e, "witness_now", p);
    st.events.push_back(std::move(se));
  }
  const json& controllers = r.Array(j, "controllers", "checkpoint");
  for (size_t i = 0; i < controllers.size(); ++i) {
    const std::string p = fmt::format("controllers[{}]", i);
    const json& c = controllers[i];
    sim::RunState::Controller sc;
    sc.name = r.String(c, "name", p);
    sc.mode.enabled = r.Bool(c, "enabled", p);
    sc.mode.on = r.Bool(c, "on", p);
    sc.mode.last_off = r.Double(c, "last_off_s", p);
    sc.mode.activations = static_cast<int>(r.Long(c, "activations", p));
    sc.mode.torque = r.Double(c, "torque_N_m", p);
    sc.next_tick = r.Double(c, "next_tick_s", p);
    st.controllers.push_back(sc);
  }
  if (j.contains("flight_software")) {
    const json& fsw = r.Array(j, "flight_software", "checkpoint");
    for (size_t i = 0; i < fsw.size(); ++i) {
      const std::string p = fmt::format("flight_software[{}]", i);
      sim::RunState::FlightSoftware b;
      b.kind = r.String(fsw[i], "kind", p);
      if (b.kind != "sensor" && b.kind != "function") r.Fail(p + ".kind", "not sensor or function");
      b.name = r.String(fsw[i], "name", p);
      b.state = r.Doubles(fsw[i], "state", p);
      b.next_tick = r.Double(fsw[i], "next_tick_s", p);
      st.flight_software.push_back(std::move(b));
    }
  }
  const json& fired = r.Array(j, "fired", "checkpoint");
  for (size_t i = 0; i < fired.size(); ++i) {
    const std::string p = fmt::format("fired[{}]", i);
    const json& e = fired[i];
    sim::EventRecord rec;
    rec.name = r.String(e, "name", p);
    rec.time = r.Double(e, "time_s", p);
    rec.trigger = r.String(e, "trigger", p);
    if (e.contains("detail")) rec.detail = r.String(e, "detail", p);
    const json& a = r.Array(e, "actions", p);
    for (const auto& s : a) {
      if (!s.is_string()) r.Fail(p + ".actions", "not a list of strings");
      rec.actions.push_back(s.get<std::string>());
    }
    st.fired.push_back(std::move(rec));
  }
  const json& in = r.At(j, "integrator", "checkpoint");
  const std::string method = r.String(in, "method", "integrator");
  if (method == "rk4") {
    st.method = sim::Method::kRk4;
  } else if (method == "dopri5") {
    st.method = sim::Method::kDopri5;
  } else if (method == "bdf") {
    st.method = sim::Method::kBdf;
  } else if (method == "dop853") {
    st.method = sim::Method::kDop853;
  } else {
    r.Fail("integrator.method", "unknown method " + method);
  }
  st.h = r.Double(in, "h_s", "integrator");
  st.grid = r.Long(in, "grid", "integrator");
  st.grid_step = r.Double(in, "grid_step_s", "integrator");
  st.start_time = r.Double(in, "start_time_s", "integrator");
  st.nonfinite_trials = r.Bool(in, "nonfinite_trials", "integrator");
  st.last_finite_h = r.Double(in, "last_finite_h_s", "integrator");
  st.f0 = r.Doubles(in, "f0", "integrator");
  st.f_now = r.Doubles(in, "f_now", "integrator");
  st.steps = r.Long(in, "steps", "integrator");
  st.rejected = r.Long(in, "rejected", "integrator");
  st.extra_evaluations = r.Long(in, "extra_evaluations", "integrator");
  st.evaluations = r.Long(in, "evaluations", "integrator");
  st.solver.newton_iterations = r.Long(in, "newton_iterations", "integrator");
  st.solver.newton_failures = r.Long(in, "newton_failures", "integrator");
  st.solver.error_test_failures = r.Long(in, "error_test_failures", "integrator");
  st.solver.matrix_updates = r.Long(in, "matrix_updates", "integrator");
  st.solver.full_jacobians = r.Long(in, "full_jacobians", "integrator");
  st.solver.stiff_jacobians = r.Long(in, "stiff_jacobians", "integrator");
  st.solver.analytic_stiff_jacobians = r.Long(in, "analytic_stiff_jacobians", "integrator");
  const json& out = r.At(j, "output", "checkpoint");
  st.next_output = r.Long(out, "next_output", "output");
  st.output_interval = r.Double(out, "interval_s", "output");
  st.last_row_time = r.Double(out, "last_row_time_s", "output");
  st.rows = r.Long(out, "rows", "output");
  return st;
}

void WriteCheckpointFile(const std::string& path, const sim::RunState& state,
                         const CheckpointOrigin& origin) {
  WriteFileAtomic(path, JsonText(CheckpointToJson(state, origin), 1) + "\n");
}

sim::RunState ReadCheckpointFile(const std::string& path, CheckpointOrigin* origin) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointFileError(fmt::format("{}: cannot open the checkpoint file", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  json j;
  try {
    j = json::parse(ss.str());
  } catch (const json::parse_error& e) {
    throw CheckpointFileError(fmt::format("{}: not a checkpoint (not JSON: {})", path, e.what()));
  }
  return CheckpointFromJson(j, path, origin);
}

std::string CheckpointFileName(const std::string& request_label, double time, bool at_time) {
  std::string s = at_time ? fmt::format("t_{}s", time) : request_label;
  for (char& c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '.' || c == '-' || c == '_')) c = '_';
  }
  return s + ".json";
}

std::optional<sim::CheckpointRequest> ParseCheckpointRequest(const std::string& text,
                                                             std::string* error) {
  const bool numeric = !text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) ||
                                         text[0] == '-' || text[0] == '+' || text[0] == '.');
  if (!numeric) {
    if (text.empty()) {
      *error = "--checkpoint-at needs an event name or a time with its unit";
      return std::nullopt;
    }
    return sim::CheckpointRequest{text, std::numeric_limits<double>::quiet_NaN()};
  }
  std::string why;
  const auto t = ParseQuantity(text, dim::kTime, &why);
  if (!t) {
    *error = fmt::format("--checkpoint-at '{}': not an event name or a time with its unit ({})",
                         text, why);
    return std::nullopt;
  }
  return sim::CheckpointRequest{"", *t};
}

}  // namespace decel::io
