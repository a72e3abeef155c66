#include "decel/io/campaign_spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "decel/dynamics/system.h"
#include "decel/sim/recorder.h"

namespace decel::io {
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Finds the node with `path`, recording the child indices that lead to it.
const DeckNode* FindPath(const DeckNode& n, const std::string& path, std::vector<size_t>* where) {
  if (n.path == path) return &n;
  auto descend = [&](const DeckNode& child, size_t i) -> const DeckNode* {
    const std::string& cp = child.path;
    // Only descend into a child whose path is a prefix of the target.
    if (path.compare(0, cp.size(), cp) != 0) return nullptr;
    if (path.size() > cp.size() && path[cp.size()] != '.' && path[cp.size()] != '[') return nullptr;
    where->push_back(i);
    if (const DeckNode* f = FindPath(child, path, where)) return f;
    where->pop_back();
    return nullptr;
  };
  if (n.IsMap()) {
    for (size_t i = 0; i < n.entries.size(); ++i) {
      if (const DeckNode* f = descend(n.entries[i].second, i)) return f;
    }
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.items.size(); ++i) {
      if (const DeckNode* f = descend(n.items[i], i)) return f;
    }
  }
  return nullptr;
}

DeckNode* Walk(DeckNode* n, const std::vector<size_t>& where) {
  for (size_t i : where) n = n->IsMap() ? &n->entries[i].second : &n->items[i];
  return n;
}

// A sensor's noise density "<number> <unit>/sqrt(<time unit or Hz>)" (io/parse_sensors.h),
// which `multiply` scales by its leading number: the number and the text after it, or nullopt.
std::optional<std::pair<double, std::string>> SplitDensity(const std::string& text) {
  if (text.find("/sqrt(") == std::string::npos) return std::nullopt;
  const size_t sp = text.find_first_of(" \t");
  if (sp == std::string::npos) return std::nullopt;
  auto v = ParseNumber(text.substr(0, sp));
  if (!v) return std::nullopt;
  return std::make_pair(*v, text.substr(sp));
}

void CountNumbers(const DeckNode& n, size_t* count) {
  if (n.IsScalar()) {
    if (ParseAnyQuantity(n.scalar) || SplitDensity(n.scalar)) ++*count;
  }
  for (const auto& [k, v] : n.entries) CountNumbers(v, count);
  for (const auto& v : n.items) CountNumbers(v, count);
}

void MultiplyNumbers(DeckNode& n, double f) {
  if (n.IsScalar()) {
    if (auto q = ParseAnyQuantity(n.scalar)) {
      n.scalar = FormatSi(q->first * f, q->second);
    } else if (auto dq = SplitDensity(n.scalar)) {
      n.scalar = fmt::format("{}{}", dq->first * f, dq->second);
    }
  }
  for (auto& [k, v] : n.entries) MultiplyNumbers(v, f);
  for (auto& v : n.items) MultiplyNumbers(v, f);
}

// Shell-style match of '*' and '?' (no character classes).
bool Glob(const char* p, const char* s) {
  if (*p == '\0') return *s == '\0';
  if (*p == '*') return Glob(p + 1, s) || (*s != '\0' && Glob(p, s + 1));
  if (*s != '\0' && (*p == '?' || *p == *s)) return Glob(p + 1, s + 1);
  return false;
}

std::vector<std::string> EnsembleFiles(const MapReader& e) {
  std::vector<std::string> out;
  const DeckNode* files = e.Get("files", true);
  if (!files) return out;
  const std::string base = files->base_dir;
  auto resolve = [&](const std::string& s) {
    fs::path p(s);
    return p.is_absolute() ? p : fs::path(base) / p;
  };
  if (files->IsSequence()) {
    // An empty list drew from no member: every case indexed an empty list (a crash).
    if (files->items.empty()) AddError(e.diag(), *files, "an ensemble needs at least one file");
    for (const auto& it : files->items) {
      const fs::path p = resolve(it.scalar);
      if (!fs::is_regular_file(p)) AddError(e.diag(), it, fmt::format("no file '{}'", p.string()));
      out.push_back(fs::absolute(p).lexically_normal().string());
    }
  } else if (files->IsScalar()) {
    const fs::path pattern = resolve(files->scalar);
    const fs::path dir = pattern.parent_path();
    const std::string name = pattern.filename().string();
    std::error_code ec;
    if (fs::is_directory(pattern)) {
      for (const auto& de : fs::directory_iterator(pattern, ec)) {
        if (de.is_regular_file())
          out.push_back(fs::absolute(de.path()).lexically_normal().string());
      }
    } else {
      for (const auto& de : fs::directory_iterator(dir, ec)) {
        if (de.is_regular_file() && Glob(name.c_str(), de.path().filename().string().c_str())) {
          out.push_back(fs::absolute(de.path()).lexically_normal().string());
        }
      }
    }
    std::sort(out.begin(), out.end());
    if (out.empty())
      AddError(e.diag(), *files, fmt::format("no files match '{}'", pattern.string()));
  } else {
    AddError(e.diag(), *files, "expected a file pattern, a folder or a list of files");
  }
  return out;
}

// A dimensionless distribution (a multiplier's factor) or one with the value's dimension.
bool ParseDistribution(const MapReader& r, const Dimension& d, std::optional<double> nominal,
                       mc::Distribution* out) {
  int found = 0;
  if (r.Has("normal")) {
    ++found;
    MapReader m = r.Map("normal", true);
    const double mean = nominal && !m.Has("mean") ? *nominal : m.Quantity("mean", d);
    const size_t errors_before = m.diag().size();
    const double sigma = m.Quantity("sigma", d, std::nullopt, MapReader::NonNegative());
    const bool sigma_read = m.diag().size() == errors_before;  // else already reported
    *out = mc::Distribution::Normal(mean, sigma);
    if (r.Has("truncate")) {
      MapReader t = r.Map("truncate", true);
      out->kind = mc::DistKind::kTruncatedNormal;
      out->lo = t.Quantity("min", d, -std::numeric_limits<double>::infinity());
      out->hi = t.Quantity("max", d, std::numeric_limits<double>::infinity());
      if (!(out->lo < out->hi)) t.Error("max", "truncation needs min < max");
      if (sigma_read && sigma <= 0.0) m.Error("sigma", "a truncated normal needs sigma > 0");
    }
  }
  if (r.Has("uniform")) {
    ++found;
    MapReader m = r.Map("uniform", true);
    if (m.Has("half_width") && nominal) {
      const double h = m.Quantity("half_width", d, std::nullopt, MapReader::NonNegative());
      *out = mc::Distribution::Uniform(*nominal - h, *nominal + h);
    } else {
      *out = mc::Distribution::Uniform(m.Quantity("min", d), m.Quantity("max", d));
      if (out->b < out->a) m.Error("max", "uniform needs min <= max");
    }
  }
  if (r.Has("lognormal")) {
    ++found;
    MapReader m = r.Map("lognormal", true);
    const double sl = m.Number("sigma_ln", std::nullopt, MapReader::NonNegative());
    const double median = nominal && !m.Has("median")
                              ? *nominal
                              : m.Quantity("median", d, std::nullopt, MapReader::Positive());
    if (!(median > 0.0)) m.Error("median", "a log-normal needs a positive median");
    *out = mc::Distribution::LogNormal(std::log(std::max(median, 1e-300)), sl);
  }
  if (found != 1) {
    r.Error("path", fmt::format("expected exactly one distribution (normal, uniform, lognormal, "
                                "choice, multiply, ensemble); found {}",
                                found));
    return false;
  }
  return true;
}

// The names of the run's metrics (summary.json `metrics`, docs/outputs.md): what the elements'
// observers report, asked once of observers made for the model (the names do not depend on
// the run, only the values).
std::vector<std::string> RunMetricNames(const sim::Model& model) {
  class NoEvents final : public dynamics::FiredEvents {
   public:
    double LastTime(const std::string&) const override { return kNaN; }
  };
  const dynamics::System& sys = model.system;
  const dynamics::DiscreteState d =
      sys.InitialDiscreteState(model.events.size(), model.despin.size());
  dynamics::Metrics metrics;
  for (const auto& e : sys.elements()) {
    for (const auto& o : e->MakeObservers(sys)) o->AppendMetrics(sys, d, NoEvents(), &metrics);
  }
  std::vector<std::string> names;
  for (const auto& m : metrics) names.push_back(m.name);
  return names;
}

mc::MetricDef ParseMetric(const MapReader& r, const sim::Model& model,
                          const std::vector<std::string>& columns, Diagnostics& diag) {
  mc::MetricDef m;
  m.name = r.String("name");
  if (m.name.empty() || m.name.find_first_of(" ,\"") != std::string::npos) {
    r.Error("name", "a metric name must be non-empty without spaces, commas or quotes");
  }
  auto check_event = [&](const MapReader& rr, const std::string& key, const std::string& ev) {
    for (const auto& e : model.events) {
      if (e.name == ev) return;
    }
    std::string names;
    for (const auto& e : model.events) names += (names.empty() ? "" : ", ") + e.name;
    rr.Error(key, fmt::format("no event named '{}' (events: {})", ev, names));
  };
  auto check_column = [&](const MapReader& rr, const std::string& key, const std::string& q) {
    if (std::find(columns.begin(), columns.end(), q) == columns.end()) {
      rr.Error(key, fmt::format("no history quantity '{}' (e.g. {}.qbar_Pa; the quantities are "
                                "those of history.csv)",
                                q, model.system.body_count() ? model.system.body(0).name : "body"));
    }
  };
  int found = 0;
  if (r.Has("event_time")) {
    ++found;
    m.kind = mc::MetricKind::kEventTime;
    m.event = r.String("event_time");
    check_event(r, "event_time", m.event);
    m.unit = "s";
  }
  if (r.Has("time_between")) {
    ++found;
    m.kind = mc::MetricKind::kTimeBetween;
    const DeckNode* tb = r.Get("time_between");
    if (tb && tb->IsSequence() && tb->items.size() == 2) {
      m.event = tb->items[0].scalar;
      m.event_to = tb->items[1].scalar;
      check_event(r, "time_between", m.event);
      check_event(r, "time_between", m.event_to);
    } else {
      r.Error("time_between", "expected [first_event, second_event]");
    }
    m.unit = "s";
  }
  for (const char* key : {"peak", "minimum", "final"}) {
    if (!r.Has(key)) continue;
    ++found;
    m.kind = std::string(key) == "peak"      ? mc::MetricKind::kPeak
             : std::string(key) == "minimum" ? mc::MetricKind::kMinimum
                                             : mc::MetricKind::kFinal;
    m.quantity = r.String(key);
    check_column(r, key, m.quantity);
    m.unit = mc::ColumnUnit(m.quantity);
    if (m.kind != mc::MetricKind::kFinal) {
      if (r.Has("from")) {
        m.from = r.String("from");
        check_event(r, "from", m.from);
      }
      if (r.Has("to")) {
        m.to = r.String("to");
        check_event(r, "to", m.to);
      }
    }
  }
  if (r.Has("run_metric")) {
    ++found;
    m.kind = mc::MetricKind::kRunMetric;
    m.quantity = r.String("run_metric");
    const std::vector<std::string> names = RunMetricNames(model);
    if (std::find(names.begin(), names.end(), m.quantity) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      r.Error("run_metric", fmt::format("no run metric '{}' (the run's metrics: {})", m.quantity,
                                        list.empty() ? "none" : list));
    }
    m.unit = mc::ColumnUnit(m.quantity);
  }
  if (r.Has("at_event")) {
    ++found;
    m.kind = mc::MetricKind::kAtEvent;
    MapReader a = r.Map("at_event", true);
    m.event = a.String("event");
    check_event(a, "event", m.event);
    m.quantity = a.String("quantity");
    check_column(a, "quantity", m.quantity);
    m.unit = mc::ColumnUnit(m.quantity);
  }
  if (r.Has("at_time")) {
    ++found;
    m.kind = mc::MetricKind::kAtTime;
    MapReader a = r.Map("at_time", true);
    m.quantity = a.String("quantity");
    check_column(a, "quantity", m.quantity);
    m.time = a.Quantity("time", dim::kTime, std::nullopt, MapReader::NonNegative());
    if (a.Has("after")) {
      m.event = a.String("after");
      check_event(a, "after", m.event);
    }
    m.unit = mc::ColumnUnit(m.quantity);
  }
  if (found != 1) {
    r.Error("name", fmt::format("metric '{}': expected exactly one of event_time, time_between, "
                                "peak, minimum, at_event, at_time, final, run_metric; found {}",
                                m.name, found));
  }
  (void)diag;
  return m;
}

}  // namespace

Dimension UnitDimension(const std::string& unit) {
  if (unit == "m") return dim::kLength;
  if (unit == "m_s") return dim::kSpeed;
  if (unit == "m_s2") return dim::kAcceleration;
  if (unit == "deg") return dim::kAngle;
  if (unit == "deg_s") return dim::kAngularRate;
  if (unit == "Pa") return dim::kPressure;
  if (unit == "K") return dim::kTemperature;
  if (unit == "kg_m3") return dim::kDensity;
  if (unit == "N") return dim::kForce;
  if (unit == "kg") return dim::kMass;
  if (unit == "s") return dim::kTime;
  if (unit == "W_m2") return dim::kForce * dim::kSpeed / dim::kArea;   // heat rate
  if (unit == "J_m2") return dim::kForce * dim::kLength / dim::kArea;  // heat load
  if (unit == "N_m") return dim::kForce * dim::kLength;                // torque
  return dim::kNone;
}

std::string UnitSuffix(const Dimension& d) {
  if (d == dim::kNone) return "";
  if (d == dim::kSpeed) return "m_s";
  if (d == dim::kAcceleration) return "m_s2";
  if (d == dim::kDensity) return "kg_m3";
  if (d == dim::kPressure) return "Pa";
  if (d == dim::kForce) return "N";
  if (d == dim::kAngularRate) return "rad_s";
  std::string s = d.ToString();
  std::string out;
  for (char c : s) {
    if (c == '/' || c == '*')
      out += '_';
    else if (c != '^')
      out += c;
  }
  return out;
}

std::string FormatSi(double v, const Dimension& d) {
  if (d == dim::kNone) return fmt::format("{}", v);
  // The unit parser reads '*' and '/' left to right, so every denominator factor gets its own
  // '/' ("kg/m/s^2" for a pressure; Dimension::ToString's "kg/m*s^2" would read as kg*s^2/m).
  std::string unit = d.ToString();
  const size_t slash = unit.find('/');
  if (slash != std::string::npos) {
    for (size_t i = slash; i < unit.size(); ++i) {
      if (unit[i] == '*') unit[i] = '/';
    }
  }
  return fmt::format("{} {}", v, unit);
}

std::optional<std::pair<double, Dimension>> ParseAnyQuantity(const std::string& text) {
  const size_t start = text.find_first_not_of(" \t");
  if (start == std::string::npos) return std::nullopt;
  const size_t sp = text.find_first_of(" \t", start);
  const std::string num =
      text.substr(start, sp == std::string::npos ? std::string::npos : sp - start);
  auto v = ParseNumber(num);
  if (!v) return std::nullopt;
  if (sp == std::string::npos || text.find_first_not_of(" \t", sp) == std::string::npos) {
    return std::make_pair(*v, dim::kNone);
  }
  std::string err;
  auto u = ParseUnit(text.substr(sp), dim::kMass, &err);
  if (!u) return std::nullopt;
  return std::make_pair(*v * u->scale + u->offset, u->dimension);
}

std::vector<std::string> CampaignSpec::Groups() const {
  std::vector<std::string> g;
  for (const auto& d : dispersions) {
    const std::string name = d.group.empty() ? "ungrouped" : d.group;
    if (std::find(g.begin(), g.end(), name) == g.end()) g.push_back(name);
  }
  return g;
}

std::vector<mc::SampledInput> CampaignSpec::Inputs() const {
  std::vector<mc::SampledInput> in;
  for (const auto& d : dispersions) in.push_back({d.path, d.dist});
  return in;
}

mc::MetricDef ParseMetricEntry(const MapReader& r, const sim::Model& model,
                               const std::vector<std::string>& columns, Diagnostics& diag) {
  return ParseMetric(r, model, columns, diag);
}

const DeckNode* FindDeckPath(const DeckNode& root, const std::string& path,
                             std::vector<size_t>* where) {
  where->clear();
  return FindPath(root, path, where);
}

DeckNode ExtractMonteCarlo(DeckNode& root) {
  DeckNode out;
  if (!root.IsMap()) return out;
  for (size_t i = 0; i < root.entries.size(); ++i) {
    if (root.entries[i].first != "monte_carlo") continue;
    out = std::move(root.entries[i].second);
    root.entries.erase(root.entries.begin() + static_cast<long>(i));
    if (i < root.key_marks.size())
      root.key_marks.erase(root.key_marks.begin() + static_cast<long>(i));
    if (i < root.used.size()) root.used.erase(root.used.begin() + static_cast<long>(i));
    break;
  }
  return out;
}

namespace {
// The footprint through time (Dragonfly POST2 paper, Figs. 19-20): for each instant of
// `through_time`, two generated at_time metrics of the latitude and longitude quantities of the
// footprint's metrics, kept out of the metric tables (docs/monte_carlo.md).
void ParseThroughTime(const MapReader& t, const sim::Model& model, CampaignSpec* s, Footprint* fp) {
  constexpr size_t kMaxTimes = 200;
  const double from = t.Quantity("from", dim::kTime, std::nullopt, MapReader::NonNegative());
  const double to = t.Quantity("to", dim::kTime, std::nullopt, MapReader::NonNegative());
  const double step = t.Quantity("step", dim::kTime, std::nullopt, MapReader::Positive());
  if (t.Has("after")) {
    fp->times_after = t.String("after");
    bool known = false;
    std::string names;
    for (const auto& e : model.events) {
      known = known || e.name == fp->times_after;
      names += (names.empty() ? "" : ", ") + e.name;
    }
    if (!known)
      t.Error("after", fmt::format("no event named '{}' (events: {})", fp->times_after,
                                   names.empty() ? "none" : names));
  }
  if (!(step > 0.0) || !(to >= from)) {
    if (to < from) t.Error("to", "expected `to` at or after `from`");
    return;
  }
  const double count = std::floor((to - from) / step * (1.0 + 1e-12)) + 1.0;
  if (count > static_cast<double>(kMaxTimes)) {
    t.Error("step", fmt::format("{} instants from `from` to `to`: at most {} (a larger step)",
                                count, kMaxTimes));
    return;
  }
  const mc::MetricDef* q[2] = {nullptr, nullptr};
  for (const auto& m : s->metrics) {
    if (m.name == fp->latitude) q[0] = &m;
    if (m.name == fp->longitude) q[1] = &m;
  }
  for (int k = 0; k < 2; ++k) {
    const bool has_quantity =
        q[k] && !q[k]->quantity.empty() && q[k]->kind != mc::MetricKind::kRunMetric;
    if (!has_quantity) {
      t.Error("from", fmt::format("the footprint's {} metric has no history quantity to follow "
                                  "through time",
                                  k == 0 ? "latitude" : "longitude"));
      return;
    }
  }
  const std::string lat_q = q[0]->quantity, lon_q = q[1]->quantity;
  for (size_t i = 0; i < static_cast<size_t>(count); ++i) {
    const double time = from + static_cast<double>(i) * step;
    fp->times.push_back(time);
    for (int k = 0; k < 2; ++k) {
      mc::MetricDef m;
      m.name = fmt::format("footprint_t{}s.{}", time, k == 0 ? "latitude" : "longitude");
      m.kind = mc::MetricKind::kAtTime;
      m.quantity = k == 0 ? lat_q : lon_q;
      m.event = fp->times_after;
      m.time = time;
      m.unit = "deg";
      m.listed = false;
      (k == 0 ? fp->time_latitude : fp->time_longitude).push_back(s->metrics.size());
      s->metrics.push_back(std::move(m));
    }
  }
}
// At most this many footprint polygon points (its edges are checked pairwise).
constexpr size_t kMaxPolygonVertices = 1000;

// Why a footprint polygon bounds no region (empty if it does): an area of zero (repeated or
// collinear points) or two edges that cross (a self-intersecting outline has no one inside).
std::string PolygonProblem(const std::vector<std::pair<double, double>>& p) {
  const size_t n = p.size();
  double area2 = 0, scale = 0;
  for (size_t i = 0; i < n; ++i) {
    const auto& [x0, y0] = p[i];
    const auto& [x1, y1] = p[(i + 1) % n];
    area2 += x0 * y1 - x1 * y0;
    scale = std::max({scale, std::abs(x0), std::abs(y0)});
  }
  auto cross = [](const std::pair<double, double>& o, const std::pair<double, double>& a,
                  const std::pair<double, double>& b) {
    return (a.first - o.first) * (b.second - o.second) -
           (a.second - o.second) * (b.first - o.first);
  };
  for (size_t i = 0; i < n; ++i) {
    const auto &a = p[i], &b = p[(i + 1) % n];
    for (size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a point
      const auto &c = p[j], &d = p[(j + 1) % n];
      const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a),
                   d4 = cross(c, d, b);
      if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
        return fmt::format(
            "the polygon's edges {} and {} cross (list the points around the "
            "region, without a figure eight)",
            i, j);
    }
  }
  if (!(std::abs(area2) > 1e-12 * scale * scale))
    return "the polygon has no area (its points are repeated or on one line)";
  return "";
}
}  // namespace

CampaignSpec ParseCampaign(const DeckNode& section, const DeckNode& deck, const sim::Model& model,
                           Diagnostics& diag) {
  CampaignSpec s;
  MapReader r(&section, &diag);
  if (!r.valid()) return s;
  s.runs = static_cast<uint64_t>(r.Integer("runs", 100, 1, static_cast<int>(kMaxRuns)));
  s.seed = static_cast<uint64_t>(r.Integer("seed", 1, 0));
  s.sampling =
      r.Choice("sampling", {"monte_carlo", "latin_hypercube"}, "monte_carlo") == "latin_hypercube"
          ? mc::Sampling::kLatinHypercube
          : mc::Sampling::kMonteCarlo;
  s.bootstrap = r.Integer("bootstrap", 1000, 0, 100000);

  // Dispersions.
  for (const MapReader& d : r.MapList("dispersions", true)) {
    if (!d.valid()) continue;
    Dispersion disp;
    disp.path = d.String("path");
    disp.group = d.String("group", "");
    const DeckNode* target = FindPath(deck, disp.path, &disp.where);
    if (!target) {
      d.Error("path", fmt::format("no input '{}' in the deck (paths are written like "
                                  "bodies[0].mass or wind.east)",
                                  disp.path));
      // The distribution is not read without a value to disperse: its keys are not unknown.
      for (const char* k :
           {"normal", "uniform", "lognormal", "choice", "multiply", "ensemble", "truncate"}) {
        if (const DeckNode* n = d.Get(k)) MarkAllRead(*n);
      }
      continue;
    }
    // One error for a repeated path, not one per earlier copy (1000 copies gave 499,500).
    for (const auto& other : s.dispersions) {
      if (other.path == disp.path) {
        d.Error("path", fmt::format("'{}' is dispersed twice", disp.path));
        break;
      }
    }
    if (d.Has("ensemble")) {
      disp.mode = DispersionMode::kEnsemble;
      MapReader e = d.Map("ensemble", true);
      disp.choices = EnsembleFiles(e);
      if (!target->IsScalar()) d.Error("path", "an ensemble replaces a file path (a scalar)");
      disp.dist = {
          mc::DistKind::kChoice, 0, 0, 0, 0, std::vector<double>(disp.choices.size(), 1.0)};
      disp.column = disp.path + "_index";
    } else if (d.Has("multiply")) {
      disp.mode = DispersionMode::kMultiply;
      size_t count = 0;
      CountNumbers(*target, &count);
      if (count == 0) d.Error("path", fmt::format("'{}' holds no numbers to multiply", disp.path));
      ParseDistribution(d.Map("multiply", true), dim::kNone, 1.0, &disp.dist);
      disp.column = disp.path + "_factor";
    } else if (d.Has("choice")) {
      MapReader c = d.Map("choice", true);
      const DeckNode* values = c.Get("values", true);
      std::vector<double> w;
      if (values && values->IsSequence() && !values->items.empty()) {
        auto nominal = target->IsScalar() ? ParseAnyQuantity(target->scalar) : std::nullopt;
        if (nominal) {
          disp.mode = DispersionMode::kValue;
          disp.dim = nominal->second;
          for (const auto& it : values->items) {
            auto v = ScalarQuantity(it, disp.dim, diag);
            disp.numeric_choices.push_back(v ? *v : kNaN);
          }
          disp.column =
              disp.path + (UnitSuffix(disp.dim).empty() ? "" : "_" + UnitSuffix(disp.dim));
        } else {
          disp.mode = DispersionMode::kText;
          for (const auto& it : values->items) disp.choices.push_back(it.scalar);
          disp.column = disp.path + "_index";
        }
        const size_t n = values->items.size();
        w = c.Has("weights") ? c.NumberList("weights", n) : std::vector<double>(n, 1.0);
        double sum = 0.0;
        for (double x : w) {
          if (x < 0.0) c.Error("weights", "weights must be non-negative");
          sum += x;
        }
        if (!(sum > 0.0)) c.Error("weights", "the weights must have a positive sum");
      } else if (values) {
        c.Error("values", "expected a non-empty list of values");
      }
      disp.dist = {mc::DistKind::kChoice, 0, 0, 0, 0, w};
    } else {
      disp.mode = DispersionMode::kValue;
      auto nominal = target->IsScalar() ? ParseAnyQuantity(target->scalar) : std::nullopt;
      if (!nominal) {
        d.Error("path", fmt::format("'{}' is not a number with a unit (found '{}'); use multiply "
                                    "for a table or list, ensemble for a file",
                                    disp.path, target->IsScalar() ? target->scalar : "a section"));
        d.Get("normal");
        d.Get("uniform");
        d.Get("lognormal");
        d.Get("truncate");
        continue;
      }
      disp.dim = nominal->second;
      ParseDistribution(d, disp.dim, nominal->first, &disp.dist);
      std::string perr;
      if (!ParseQuantity(FormatSi(nominal->first, disp.dim), disp.dim, &perr)) {
        d.Error("path", fmt::format("cannot write a value of dimension {} back: {}",
                                    disp.dim.ToString(), perr));
      }
      const std::string suf = UnitSuffix(disp.dim);
      disp.column = disp.path + (suf.empty() ? "" : "_" + suf);
    }
    if (!d.Has("truncate")) d.Get("truncate");
    s.dispersions.push_back(std::move(disp));
  }

  // Correlations: a matrix or one coefficient shared by every pair. A path belongs to at most
  // one set, once (the sampler's copula needs it: a path in two sets was refused only when the
  // campaign started, after its folder was written).
  std::vector<int> set_of(s.dispersions.size(), -1);
  int set_index = -1;
  for (const MapReader& c : r.MapList("correlations")) {
    ++set_index;
    if (!c.valid()) continue;
    const DeckNode* paths = c.Get("paths", true);
    mc::CorrelationSet set;
    bool bad_member = false;
    if (paths && paths->IsSequence()) {
      for (const auto& p : paths->items) {
        auto it = std::find_if(s.dispersions.begin(), s.dispersions.end(),
                               [&](const Dispersion& d) { return d.path == p.scalar; });
        bad_member = bad_member || it == s.dispersions.end();
        if (it == s.dispersions.end()) {
          AddError(diag, p, fmt::format("'{}' is not a dispersed path", p.scalar));
          continue;
        }
        const auto i = static_cast<size_t>(it - s.dispersions.begin());
        if (set_of[i] >= 0) {
          AddError(diag, p,
                   set_of[i] == set_index
                       ? fmt::format("'{}' is listed twice in this correlation set", p.scalar)
                       : fmt::format("'{}' is already in correlations[{}] (a path belongs to one "
                                     "set: give the two as one matrix)",
                                     p.scalar, set_of[i]));
          bad_member = true;
          continue;
        }
        set_of[i] = set_index;
        set.members.push_back(i);
      }
    }
    if (bad_member) {  // the coefficients are not checked against a list that is wrong
      for (const char* k : {"coefficient", "matrix"}) {
        if (const DeckNode* n = c.Get(k)) MarkAllRead(*n);
      }
      continue;
    }
    const size_t n = set.members.size();
    if (c.Has("coefficient")) {
      const double rho = c.Number("coefficient", std::nullopt, {-1.0, 1.0});
      set.matrix.assign(n * n, rho);
      for (size_t i = 0; i < n; ++i) set.matrix[i * n + i] = 1.0;
    } else if (const DeckNode* m = c.Get("matrix", true)) {
      if (m->IsSequence() && m->items.size() == n) {
        for (const auto& row : m->items) {
          if (!row.IsSequence() || row.items.size() != n) {
            AddError(diag, row, fmt::format("expected a row of {} numbers", n));
            continue;
          }
          for (const auto& x : row.items) {
            auto v = ParseNumber(x.scalar);
            if (!v) AddError(diag, x, "expected a number");
            set.matrix.push_back(v ? *v : 0.0);
          }
        }
      } else {
        AddError(diag, *m, fmt::format("expected a {}x{} matrix", n, n));
      }
    }
    std::vector<double> l;
    if (set.matrix.size() == n * n && n > 0) {
      bool sym = true;
      for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j < n; ++j) sym = sym && set.matrix[i * n + j] == set.matrix[j * n + i];
        sym = sym && set.matrix[i * n + i] == 1.0;
      }
      if (!sym || !mc::CholeskyPsd(set.matrix, n, &l)) {
        c.Error(c.Has("matrix") ? "matrix" : "coefficient",
                "a correlation matrix must be symmetric with a unit diagonal and positive "
                "semi-definite");
      } else {
        s.correlations.push_back(std::move(set));
      }
    }
  }

  // Metrics.
  const sim::Recorder rec(model);
  for (const MapReader& m : r.MapList("metrics")) {
    if (!m.valid()) continue;
    mc::MetricDef def = ParseMetric(m, model, rec.columns(), diag);
    for (const auto& o : s.metrics) {  // one error for a repeated name, not one per copy
      if (o.name == def.name) {
        m.Error("name", fmt::format("duplicate metric '{}'", def.name));
        break;
      }
    }
    s.metrics.push_back(std::move(def));
  }
  auto metric_unit = [&](const std::string& name) -> std::optional<std::string> {
    for (const auto& m : s.metrics) {
      if (m.name == name) return m.unit;
    }
    return std::nullopt;
  };

  // Requirements: the limit in the metric's unit (angles in degrees as in the history).
  for (const MapReader& q : r.MapList("requirements")) {
    if (!q.valid()) continue;
    Requirement req;
    req.metric = q.String("metric");
    const auto unit = metric_unit(req.metric);
    if (!unit) q.Error("metric", fmt::format("no metric named '{}'", req.metric));
    const Dimension d = UnitDimension(unit.value_or(""));
    const double to_unit = (unit == "deg" || unit == "deg_s") ? 180.0 / std::numbers::pi : 1.0;
    int found = 0;
    for (const char* key : {"below", "above", "at_most", "at_least"}) {
      if (!q.Has(key)) continue;
      ++found;
      const std::string k(key);
      req.below = k == "below" || k == "at_most";
      req.inclusive = k == "at_most" || k == "at_least";
      req.limit = q.Quantity(key, d) * to_unit;
      req.text = fmt::format("{} {}",
                             k == "below"     ? "<"
                             : k == "above"   ? ">"
                             : k == "at_most" ? "<="
                                              : ">=",
                             q.Get(key)->scalar);
    }
    if (found != 1) q.Error("metric", "expected exactly one of below, above, at_most, at_least");
    const DeckNode* p = q.Get("percentile");
    if (p && (p->scalar == "max" || p->scalar == "min")) {
      req.percentile = p->scalar == "max" ? 100.0 : 0.0;
    } else if (p) {
      req.percentile = q.Number("percentile", std::nullopt, {0.0, 100.0});
    } else {
      req.percentile = req.below ? 99.0 : 1.0;
    }
    s.requirements.push_back(std::move(req));
  }

  // Footprint.
  if (r.Has("footprint")) {
    MapReader f = r.Map("footprint", true);
    Footprint fp;
    fp.latitude = f.String("latitude");
    fp.longitude = f.String("longitude");
    for (const auto& [key, name] :
         {std::pair{"latitude", fp.latitude}, std::pair{"longitude", fp.longitude}}) {
      const auto u = metric_unit(name);
      if (!u)
        f.Error(key, fmt::format("no metric named '{}'", name));
      else if (*u != "deg")
        f.Error(key, fmt::format("metric '{}' is not an angle in degrees", name));
    }
    if (f.Has("origin")) {
      MapReader o = f.Map("origin", true);
      const double k = 180.0 / std::numbers::pi;
      const double half_pi = std::numbers::pi / 2;
      const double lat = o.Quantity("latitude", dim::kAngle, std::nullopt, {-half_pi, half_pi});
      if (std::abs(lat) == half_pi)
        o.Error("latitude",
                "the origin must be off the poles (a pole's tangent frame has no east)");
      const double lon = o.Quantity("longitude", dim::kAngle, std::nullopt,
                                    {-2 * std::numbers::pi, 2 * std::numbers::pi});
      fp.origin = std::make_pair(lat * k, lon * k);
    }
    if (f.Has("box")) {
      MapReader b = f.Map("box", true);
      const auto e = b.QuantityList("east", dim::kLength, 2);
      const auto n = b.QuantityList("north", dim::kLength, 2);
      if (e.size() == 2 && n.size() == 2) {
        fp.polygon = {{e[0], n[0]}, {e[1], n[0]}, {e[1], n[1]}, {e[0], n[1]}};
        for (const auto& [key, v] : {std::pair{"east", e}, std::pair{"north", n}}) {
          if (!(v[0] < v[1])) b.Error(key, "expected [min, max] with min < max");
        }
      }
    } else if (const DeckNode* poly = f.Get("polygon")) {
      if (poly->IsSequence() && poly->items.size() > kMaxPolygonVertices) {
        AddError(diag, *poly,
                 fmt::format("{} points: a footprint polygon has at most {}", poly->items.size(),
                             kMaxPolygonVertices));
        MarkAllRead(*poly);
      } else if (poly->IsSequence() && poly->items.size() >= 3) {
        bool ok = true;
        for (const auto& pt : poly->items) {
          if (!pt.IsSequence() || pt.items.size() != 2) {
            AddError(diag, pt, "expected [east, north] with length units");
            ok = false;
            continue;
          }
          // A number that is not a length is its own error (one per mistake).
          const auto east = ScalarQuantity(pt.items[0], dim::kLength, diag);
          const auto north = ScalarQuantity(pt.items[1], dim::kLength, diag);
          if (east && north)
            fp.polygon.emplace_back(*east, *north);
          else
            ok = false;
        }
        if (ok) {
          if (const std::string why = PolygonProblem(fp.polygon); !why.empty())
            AddError(diag, *poly, why);
        }
      } else {
        AddError(diag, *poly, "expected a list of at least 3 [east, north] points");
      }
    }
    fp.required_percent = f.Number("within_percent", 0.0, {0.0, 100.0});
    if (f.Has("through_time")) ParseThroughTime(f.Map("through_time", true), model, &s, &fp);
    s.footprint = fp;
  }
  if (const std::string why = RunCountProblem(s, s.runs); !why.empty())
    r.Error(r.Has("runs") ? "runs" : "sampling", why);
  ReportUnknownKeys(section, diag);
  return s;
}

void CheckStudyCampaign(const DeckNode& section, const CampaignSpec& spec, Diagnostics& diag) {
  if (spec.runs <= kMaxStudyRuns) return;
  MapReader r(&section, &diag);
  r.Error("runs", fmt::format("a study runs the campaign at every point and keeps its cases' "
                              "metrics: at most {} runs (the campaign has {})",
                              kMaxStudyRuns, spec.runs));
}

std::string RunCountProblem(const CampaignSpec& spec, uint64_t runs) {
  if (runs < 1 || runs > kMaxRuns)
    return fmt::format("{} runs is out of range: a campaign has 1 to {} cases", runs, kMaxRuns);
  const uint64_t inputs = spec.Inputs().size();
  if (spec.sampling == mc::Sampling::kLatinHypercube && inputs > kMaxStrata / runs) {
    return fmt::format(
        "latin_hypercube keeps a stratum per case and input: {} runs x {} inputs is more than "
        "{} (use fewer runs or sampling: monte_carlo)",
        runs, inputs, kMaxStrata);
  }
  return "";
}

void ApplyDraw(const Dispersion& d, double v, DeckNode* n) {
  switch (d.mode) {
    case DispersionMode::kValue:
      n->scalar = FormatSi(
          d.numeric_choices.empty() ? v : d.numeric_choices[static_cast<size_t>(v)], d.dim);
      break;
    case DispersionMode::kMultiply:
      MultiplyNumbers(*n, v);
      break;
    case DispersionMode::kEnsemble:
    case DispersionMode::kText:
      n->scalar = d.choices[static_cast<size_t>(v)];
      break;
  }
}

void ApplyCase(const CampaignSpec& spec, const std::vector<double>& v, DeckNode* tree) {
  for (size_t i = 0; i < spec.dispersions.size(); ++i) {
    if (std::isnan(v[i])) continue;
    ApplyDraw(spec.dispersions[i], v[i], Walk(tree, spec.dispersions[i].where));
  }
}

}  // namespace decel::io
