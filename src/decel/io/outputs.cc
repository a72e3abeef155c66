#include "decel/io/outputs.h"

#include <fcntl.h>
#include <fmt/compile.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "decel/sim/recorder.h"

namespace decel::io {
namespace fs = std::filesystem;

namespace {
// Renames tmp to path; on failure removes tmp and throws.
void RenameInto(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(fmt::format("cannot rename {} to {}: {}", tmp, path, ec.message()));
  }
}
}  // namespace

OutputFolderLock::OutputFolderLock(const std::string& dir) {
  // Only another holder is an error: a folder that cannot be opened for reading, or a file
  // system without flock (some network mounts), is written unlocked as before.
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) return;
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      throw OutputFolderBusy(
          fmt::format("output folder '{}' is in use by another decel process", dir));
    }
  }
}

OutputFolderLock::~OutputFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

CsvHistoryWriter::CsvHistoryWriter(std::string path) : path_(std::move(path)) {
  file_ = std::fopen((path_ + ".tmp").c_str(), "wb");
  if (!file_) {
    throw std::runtime_error(fmt::format("cannot write {}.tmp: {}", path_, std::strerror(errno)));
  }
}

CsvHistoryWriter::~CsvHistoryWriter() {
  if (file_) {
    std::fclose(file_);
    std::remove((path_ + ".tmp").c_str());
  }
}

void CsvHistoryWriter::Fail(const std::string& what) {
  if (error_.empty()) {
    error_ = fmt::format("{} {}.tmp: {}", what, path_, std::strerror(errno));
  }
  throw std::runtime_error(error_);
}

void CsvHistoryWriter::Flush() {
  if (!error_.empty()) throw std::runtime_error(error_);
  if (buf_.size() > 0 && std::fwrite(buf_.data(), 1, buf_.size(), file_) != buf_.size()) {
    Fail("error writing");
  }
  buf_.clear();
}

void CsvHistoryWriter::Begin(const std::vector<std::string>& columns) {
  buf_.clear();
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i) buf_.push_back(',');
    buf_.append(columns[i]);
  }
  buf_.push_back('\n');
}

void CsvHistoryWriter::Row(const double* v, size_t n) {
  if (!error_.empty()) throw std::runtime_error(error_);
  for (size_t i = 0; i < n; ++i) {
    if (i) buf_.push_back(',');
    // The format compiled once (FMT_COMPILE): the same shortest round-trip text as "{}".
    if (std::isfinite(v[i])) fmt::format_to(fmt::appender(buf_), FMT_COMPILE("{}"), v[i]);
  }
  buf_.push_back('\n');
  if (buf_.size() > (1u << 20)) Flush();
}

void CsvHistoryWriter::End() {
  if (!file_) return;
  Flush();
  if (std::fflush(file_) != 0) Fail("error writing");
  std::FILE* f = file_;
  file_ = nullptr;  // closed below whatever happens; the destructor must not close it again
  if (std::fclose(f) != 0) {
    std::remove((path_ + ".tmp").c_str());
    Fail("error closing");
  }
  RenameInto(path_ + ".tmp", path_);
}

nlohmann::json DeckToJson(const DeckNode& n) {
  switch (n.kind) {
    case DeckNode::Kind::kNull:
      return nullptr;
    case DeckNode::Kind::kScalar:
      return n.scalar;
    case DeckNode::Kind::kSequence: {
      auto a = nlohmann::json::array();
      for (const auto& i : n.items) a.push_back(DeckToJson(i));
      return a;
    }
    case DeckNode::Kind::kMap: {
      auto o = nlohmann::json::object();
      for (const auto& [k, v] : n.entries) o[k] = DeckToJson(v);
      return o;
    }
  }
  return nullptr;
}

namespace {
nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }
}  // namespace

nlohmann::json MakeSummary(const CompiledDeck& deck, const sim::RunResult& r) {
  const sim::Model& m = *deck.model;
  nlohmann::json j;
  j["decel_version"] = DECEL_VERSION_STRING;
  j["deck"] = deck.path;
  j["name"] = m.name;
  j["status"] = sim::ToString(r.status);
  j["reason"] = r.reason;
  j["final_time_s"] = r.time;
  auto evs = nlohmann::json::array();
  for (const auto& e : r.events) {
    evs.push_back(
        {{"name", e.name}, {"time_s", e.time}, {"trigger", e.trigger}, {"actions", e.actions}});
    if (!e.detail.empty()) evs.back()["detail"] = e.detail;  // a flight-software decision
  }
  j["events"] = evs;
  // Every metric that is null says why (docs/outputs.md "Parachute metrics").
  auto metrics = nlohmann::json::object();
  auto reasons = nlohmann::json::object();
  for (const auto& mt : r.metrics) {
    metrics[mt.name] = Finite(mt.value);
    if (!std::isfinite(mt.value)) {
      reasons[mt.name] = mt.null_reason.empty() ? "not a finite number" : mt.null_reason;
    }
  }
  j["metrics"] = metrics;
  j["metric_null_reasons"] = reasons;
  // Final (or last good) state of every active body, in the history's columns.
  const auto& names = sim::BodyQuantityNames();
  std::vector<double> q(names.size());
  auto fin = nlohmann::json::object();
  auto range = nlohmann::json::object();
  const sim::LocalFrame frame = sim::LocalFrame::Of(m);
  std::vector<double> xdot(m.system.state_size());
  const bool have_state = !r.state.empty() && r.state.size() == m.system.state_size();
  if (have_state) m.system.Derivatives(r.time, r.state.data(), r.discrete, xdot.data());
  for (size_t b = 0; b < m.system.body_count(); ++b) {
    const std::string& bn = m.system.body(b).name;
    if (r.discrete.active.size() > b && r.discrete.active[b] && have_state) {
      sim::BodyQuantities(m.system, b, r.time, r.state.data(), r.discrete, q.data(), nullptr,
                          xdot.data(), &frame);
      auto o = nlohmann::json::object();
      for (size_t k : sim::WrittenQuantities(m.system.body(b))) o[names[k]] = Finite(q[k]);
      fin[bn] = o;
    }
    if (b < r.range.size()) {
      const auto& rc = r.range[b];
      auto o = nlohmann::json::object();
      if (rc.atmosphere) o["atmosphere_rows"] = rc.atmosphere;
      if (rc.wind) o["wind_rows"] = rc.wind;
      if (rc.aero) o["aero_rows"] = rc.aero;
      if (!o.empty()) range[bn] = o;
    }
  }
  j["final_state"] = fin;
  j["out_of_range"] = range;
  if (!range.empty()) {
    j["warnings"] = {
        "models were evaluated outside their tables or validity ranges "
        "(values clamped to the edge); see out_of_range"};
  }
  const char* method = m.integrator.method == sim::Method::kRk4      ? "rk4"
                       : m.integrator.method == sim::Method::kBdf    ? "bdf"
                       : m.integrator.method == sim::Method::kDop853 ? "dop853"
                                                                     : "dopri5";
  j["integrator"] = {{"method", method},
                     {"steps", r.steps},
                     {"rejected_steps", r.rejected},
                     {"derivative_evaluations", r.evaluations},
                     {"history_rows", r.rows}};
  if (m.integrator.method == sim::Method::kBdf) {
    j["integrator"]["newton_iterations"] = r.solver.newton_iterations;
    j["integrator"]["newton_convergence_failures"] = r.solver.newton_failures;
    j["integrator"]["error_test_failures"] = r.solver.error_test_failures;
    j["integrator"]["newton_matrix_updates"] = r.solver.matrix_updates;
    j["integrator"]["full_jacobians"] = r.solver.full_jacobians;
    j["integrator"]["stiff_part_jacobians"] = r.solver.stiff_jacobians;
    j["integrator"]["analytic_stiff_part_jacobians"] = r.solver.analytic_stiff_jacobians;
  }
  nlohmann::json integ = {{"method", method}, {"event_tolerance_s", m.integrator.event_tolerance}};
  if (m.integrator.method == sim::Method::kRk4) {
    integ["step_s"] = m.integrator.step;
  } else {
    integ["rtol"] = m.integrator.rtol;
    integ["atol"] = m.integrator.atol;
    const std::pair<const char*, double> by_kind[] = {
        {"atol_position_m", m.integrator.atol_position},
        {"atol_velocity_m_s", m.integrator.atol_velocity},
        {"atol_attitude", m.integrator.atol_attitude},
        {"atol_rate_rad_s", m.integrator.atol_rate}};
    for (const auto& [key, value] : by_kind) {
      if (!std::isnan(value)) integ[key] = value;
    }
    integ["max_step_s"] = m.integrator.max_step;
    integ["initial_step_s"] = m.integrator.initial_step;
    integ["max_steps"] = m.integrator.max_steps;
    if (m.integrator.method == sim::Method::kBdf) integ["max_order"] = m.integrator.max_order;
  }
  j["resolved_inputs"] = {
      {"deck", DeckToJson(deck.tree)},
      {"si",
       {{"end_time_s", m.end_time},
        {"output_interval_s", m.output.interval},
        {"integrator", integ},
        {"planet",
         {{"name", m.system.environment().planet.name},
          {"equatorial_radius_m", m.system.environment().planet.equatorial_radius},
          {"flattening", m.system.environment().planet.flattening},
          {"rotation_rate_rad_s", m.system.environment().planet.rotation_rate},
          {"gravity", m.system.environment().planet.gravity->name()}}},
        {"atmosphere", m.system.environment().atmosphere->name()},
        {"wind", m.system.environment().wind->name()}}}};
  auto bodies = nlohmann::json::array();
  for (const auto& b : m.system.bodies()) {
    const auto& I = b.mass.inertia;
    bodies.push_back(
        {{"name", b.name},
         {"mass_kg", b.mass.mass},
         {"inertia_kg_m2",
          {{I(0, 0), I(0, 1), I(0, 2)}, {I(1, 0), I(1, 1), I(1, 2)}, {I(2, 0), I(2, 1), I(2, 2)}}},
         {"reference_area_m2", b.reference.area},
         {"reference_length_m", b.reference.length},
         {"reference_span_m", b.reference.span},
         {"aero", b.aero->name()}});
  }
  j["resolved_inputs"]["si"]["bodies"] = bodies;
  j["wall_time_s"] = r.wall_seconds;
  return j;
}

void WriteEventsCsv(const std::string& path, const sim::RunResult& r) {
  // A `detail` column (the sensed values behind a flight-software decision) only when some
  // event has one, so the runs without flight software keep their four columns.
  const bool detail = std::any_of(r.events.begin(), r.events.end(),
                                  [](const sim::EventRecord& e) { return !e.detail.empty(); });
  std::string s = detail ? "name,time_s,trigger,actions,detail\n" : "name,time_s,trigger,actions\n";
  for (const auto& e : r.events) {
    std::string acts;
    for (const auto& a : e.actions) acts += (acts.empty() ? "" : "; ") + a;
    s += fmt::format("{},{},\"{}\",\"{}\"", e.name, e.time, e.trigger, acts);
    s += detail ? fmt::format(",\"{}\"\n", e.detail) : std::string("\n");
  }
  WriteFileAtomic(path, s);
}

void WriteFileAtomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(fmt::format("cannot write {}: {}", tmp, std::strerror(errno)));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int err = errno;
  // fclose flushes: a full disk may show only here.
  if (std::fclose(f) != 0 || !written) {
    const std::string why = std::strerror(written ? errno : err);
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("error writing {}: {}", tmp, why));
  }
  RenameInto(tmp, path);
}

}  // namespace decel::io
