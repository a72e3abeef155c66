#include "decel/io/study_spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "decel/mc/designs.h"
#include "decel/sim/recorder.h"

namespace decel::io {

const char* ToString(DesignType t) {
  switch (t) {
    case DesignType::kNone:
      return "none";
    case DesignType::kFullFactorial:
      return "full_factorial";
    case DesignType::kCentralComposite:
      return "central_composite";
    case DesignType::kBoxBehnken:
      return "box_behnken";
    case DesignType::kLatinHypercube:
      return "latin_hypercube";
  }
  return "none";
}

DeckNode ExtractSection(DeckNode& root, const std::string& key) {
  DeckNode out;
  if (!root.IsMap()) return out;
  for (size_t i = 0; i < root.entries.size(); ++i) {
    if (root.entries[i].first != key) continue;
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
// Bounds on a design's response-surface fit (docs/studies.md "Limits"): points x terms of the
// least-squares matrix (8 bytes each, and as much again for its QR) and points x terms^2
// (the QR's work).
constexpr double kMaxSurfaceCells = 1e8;
constexpr double kMaxSurfaceWork = 1e11;

// Metric values are in their column unit, angles in degrees (as in history.csv): a limit is
// converted the same way.
double ToMetricUnit(const std::string& unit, double si) {
  return unit == "deg" || unit == "deg_s" ? si * 180.0 / std::numbers::pi : si;
}

struct Parser {
  StudySpec& s;
  const DeckNode& deck;
  Diagnostics& diag;

  int MetricIndex(const MapReader& r, const std::string& key, const std::string& name) {
    for (size_t i = 0; i < s.metrics.size(); ++i) {
      if (s.metrics[i].name == name) return static_cast<int>(i);
    }
    std::string names;
    for (const auto& m : s.metrics) names += (names.empty() ? "" : ", ") + m.name;
    r.Error(key, fmt::format("no metric named '{}' (the study's metrics: {})", name, names));
    return -1;
  }

  int AddResponse(StudyResponse resp) {
    for (size_t i = 0; i < s.responses.size(); ++i) {
      const auto& o = s.responses[i];
      if (o.metric == resp.metric && o.statistic == resp.statistic &&
          o.percentile == resp.percentile && o.below == resp.below &&
          o.inclusive == resp.inclusive && o.limit == resp.limit) {
        return static_cast<int>(i);
      }
    }
    const mc::MetricDef& m = s.metrics[resp.metric];
    const std::string suffix = m.unit.empty() ? "" : "_" + m.unit;
    if (resp.statistic == StudyResponse::Statistic::kPercentile) {
      resp.column = fmt::format("{}_p{}{}", m.name, resp.percentile, suffix);
      resp.unit = m.unit;
    } else if (resp.statistic == StudyResponse::Statistic::kPassRate) {
      resp.column = m.name + "_pass_rate";
      for (const auto& o : s.responses) {
        if (o.column == resp.column) resp.column += fmt::format("_{}", s.responses.size());
      }
    }
    s.responses.push_back(std::move(resp));
    return static_cast<int>(s.responses.size() - 1);
  }

  // A response named in an objective or constraint: `metric` with, for a campaign, one of
  // `mean: true` (the default), `percentile: P`, `pass_rate: {at_most|below|at_least|above: L}`.
  int Response(const MapReader& r) {
    const int mi = MetricIndex(r, "metric", r.String("metric"));
    StudyResponse resp;
    resp.statistic =
        s.campaign ? StudyResponse::Statistic::kMean : StudyResponse::Statistic::kValue;
    const bool pct = r.Has("percentile"), pass = r.Has("pass_rate");
    if (!s.campaign && (pct || pass)) {
      r.Error(pct ? "percentile" : "pass_rate",
              "a percentile or pass rate is a statistic over a campaign: the deck has no "
              "monte_carlo section");
      return -1;
    }
    if (pct && pass) r.Error("pass_rate", "give one of percentile and pass_rate");
    if (mi < 0) {
      r.Get("percentile");
      r.Get("pass_rate");
      return -1;
    }
    resp.metric = static_cast<size_t>(mi);
    const std::string unit = s.metrics[resp.metric].unit;
    if (pct) {
      resp.statistic = StudyResponse::Statistic::kPercentile;
      resp.percentile = r.Number("percentile", std::nullopt, {0.0, 100.0});
    } else if (pass) {
      resp.statistic = StudyResponse::Statistic::kPassRate;
      MapReader p = r.Map("pass_rate", true);
      int found = 0;
      for (const char* key : {"below", "above", "at_most", "at_least"}) {
        if (!p.Has(key)) continue;
        ++found;
        const std::string k(key);
        resp.below = k == "below" || k == "at_most";
        resp.inclusive = k == "at_most" || k == "at_least";
        resp.limit = ToMetricUnit(unit, p.Quantity(key, UnitDimension(unit)));
      }
      if (found != 1 && p.valid())
        p.Error("at_most", "expected exactly one of below, above, at_most, at_least");
    }
    return AddResponse(resp);
  }

  StudyQuantity Quantity(const DeckNode& n, const std::string& key, bool allow_input) {
    StudyQuantity q;
    if (n.IsScalar()) {
      q.text = n.scalar;
      for (size_t i = 0; i < s.metrics.size(); ++i) {
        if (s.metrics[i].name == n.scalar) {
          StudyResponse resp;
          resp.metric = i;
          resp.statistic =
              s.campaign ? StudyResponse::Statistic::kMean : StudyResponse::Statistic::kValue;
          q.response = AddResponse(resp);
          return q;
        }
      }
      std::string names;
      for (const auto& m : s.metrics) names += (names.empty() ? "" : ", ") + m.name;
      AddError(diag, n,
               fmt::format("no metric named '{}' (the study's metrics: {})", n.scalar, names));
      return q;
    }
    MapReader r(&n, &diag);
    if (!r.valid()) return q;
    if (allow_input && r.Has("input")) {
      const std::string path = r.String("input");
      q.text = "input " + path;
      for (size_t i = 0; i < s.inputs.size(); ++i) {
        if (s.inputs[i].path == path) q.input = static_cast<int>(i);
      }
      if (q.input < 0) r.Error("input", fmt::format("'{}' is not one of the study's inputs", path));
      return q;
    }
    (void)key;
    q.response = Response(r);
    q.text = q.response >= 0 ? s.responses[static_cast<size_t>(q.response)].column : "";
    return q;
  }

  void Inputs(const MapReader& r, const CampaignSpec* campaign) {
    for (const MapReader& in : r.MapList("inputs", true)) {
      if (!in.valid()) continue;
      StudyInput x;
      x.path = in.String("path");
      const DeckNode* t = FindDeckPath(deck, x.path, &x.where);
      auto skip = [&] {
        in.Get("min");
        in.Get("max");
        in.Get("start");
      };
      if (!t) {
        in.Error("path", fmt::format("no input '{}' in the deck (paths are written like "
                                     "bodies[0].mass or parachutes[0].stages[0].drag_area)",
                                     x.path));
        skip();
        continue;
      }
      const auto q = t->IsScalar() ? ParseAnyQuantity(t->scalar) : std::nullopt;
      if (!q) {
        in.Error("path", fmt::format("'{}' is not a number with a unit (found '{}')", x.path,
                                     t->IsScalar() ? t->scalar : "a section"));
        skip();
        continue;
      }
      for (const auto& o : s.inputs) {  // one error for a repeated path, not one per copy
        if (o.path == x.path) {
          in.Error("path", fmt::format("'{}' is a study input twice", x.path));
          break;
        }
      }
      if (campaign) {
        for (const auto& d : campaign->dispersions) {
          if (d.path == x.path)
            in.Error("path",
                     fmt::format("'{}' is also dispersed by the monte_carlo section", x.path));
        }
      }
      x.dim = q->second;
      x.nominal = q->first;
      const size_t before = diag.size();
      x.lower = in.Quantity("min", x.dim);
      x.upper = in.Quantity("max", x.dim);
      if (diag.size() == before && !(x.lower < x.upper)) {
        in.Error("max", fmt::format("max must be greater than min (the bounds of '{}' are "
                                    "reversed or equal)",
                                    x.path));
      }
      if (in.Has("start")) {
        const size_t b2 = diag.size();
        x.start = in.Quantity("start", x.dim);
        if (diag.size() == b2 && diag.size() == before &&
            (*x.start < x.lower || *x.start > x.upper))
          in.Error("start", "the start must lie within [min, max]");
      }
      const std::string suf = UnitSuffix(x.dim);
      x.column = x.path + (suf.empty() ? "" : "_" + suf);
      s.inputs.push_back(std::move(x));
    }
    if (s.inputs.empty() && r.Has("inputs") && diag.empty())
      r.Error("inputs", "a study needs at least one input");
  }

  void Design(const MapReader& d) {
    const size_t errors_before = diag.size();
    const std::string type =
        d.Choice("type", {"full_factorial", "central_composite", "box_behnken", "latin_hypercube"});
    const size_t k = s.inputs.size();
    if (type == "full_factorial") {
      s.design = DesignType::kFullFactorial;
      s.levels = d.Integer("levels", 3, 2, 101);
      double n = std::pow(static_cast<double>(s.levels), static_cast<double>(k));
      if (n > 100000)
        d.Error("levels",
                fmt::format("{}^{} = {} points is too many (at most 100000)", s.levels, k, n));
    } else if (type == "central_composite") {
      s.design = DesignType::kCentralComposite;
      s.center_points = d.Integer("center_points", 1, 0, 100);
      const DeckNode* a = d.Get("alpha");
      s.alpha_text = a && a->IsScalar() ? a->scalar : "rotatable";
      if (s.alpha_text == "rotatable") {
        s.alpha = mc::RotatableAlpha(std::max<size_t>(k, 1));
      } else if (s.alpha_text == "face_centered") {
        s.alpha = 1.0;
      } else {
        s.alpha = d.Number("alpha", std::nullopt, MapReader::Positive());
      }
      s.inscribed =
          d.Choice("placement", {"circumscribed", "inscribed"}, "circumscribed") == "inscribed";
      if (k > 16) d.Error("type", "a central composite design of more than 16 inputs is too big");
    } else if (type == "box_behnken") {
      s.design = DesignType::kBoxBehnken;
      s.center_points = d.Integer("center_points", 1, 0, 100);
      if (k < 3 && !s.inputs.empty())
        d.Error("type", fmt::format("a Box-Behnken design needs at least 3 inputs (the study has "
                                    "{}); use central_composite or full_factorial",
                                    k));
    } else {
      s.design = DesignType::kLatinHypercube;
      s.points = static_cast<size_t>(d.Integer("points", std::nullopt, 1, 1000000));
      s.seed = static_cast<uint64_t>(d.Integer("seed", 1, 0));
    }
    // The response surfaces are least-squares fits, by QR, of an n x p matrix: n points, p the
    // terms of the largest model they determine. Bounded before anything runs (Box-Behnken on
    // 300 inputs is 179,400 points and a 45,451-term quadratic: 65 GB and ~1e15 flops).
    const double kd = static_cast<double>(k), pts = DesignPoints(type, kd);
    double terms = 0;
    for (double t : {(kd + 1) * (kd + 2) / 2, 1 + kd + kd * (kd - 1) / 2, kd + 1}) {
      if (t <= pts) {
        terms = t;
        break;
      }
    }
    if (k > 0 && diag.size() == errors_before &&
        (pts * terms > kMaxSurfaceCells || pts * terms * terms > kMaxSurfaceWork)) {
      d.Error(type == "latin_hypercube" ? "points" : "type",
              fmt::format("{} points on {} inputs are too many for the response surfaces (a "
                          "{}-term least-squares fit to {} points: at most {:g} cells and {:g} "
                          "points x terms^2)",
                          pts, k, terms, pts, kMaxSurfaceCells, kMaxSurfaceWork));
    }
  }

  // The number of points of a design of type `type` on k inputs (as mc/designs.h makes them).
  double DesignPoints(const std::string& type, double k) const {
    if (type == "full_factorial") return std::pow(static_cast<double>(s.levels), k);
    if (type == "central_composite") return std::pow(2.0, k) + 2 * k + s.center_points;
    if (type == "box_behnken") return 2 * k * (k - 1) + s.center_points;
    return static_cast<double>(s.points);
  }

  void Optimize(const MapReader& o) {
    s.optimize = true;
    auto& st = s.optimizer;
    const std::string alg =
        o.Choice("algorithm", {"cobyla", "bobyqa", "direct_l", "crs2", "isres"}, "cobyla");
    for (mc::Algorithm a : {mc::Algorithm::kCobyla, mc::Algorithm::kBobyqa, mc::Algorithm::kDirectL,
                            mc::Algorithm::kCrs2, mc::Algorithm::kIsres}) {
      if (alg == mc::ToString(a)) st.algorithm = a;
    }
    if (st.algorithm == mc::Algorithm::kBobyqa && s.inputs.size() < 2 && !s.inputs.empty())
      o.Error("algorithm", "bobyqa needs at least 2 inputs (Powell's method); use cobyla");
    const bool mn = o.Has("minimize"), mx = o.Has("maximize");
    if (mn == mx) {
      o.Error(mn ? "maximize" : "minimize", "give exactly one of minimize and maximize");
    } else {
      s.minimize = mn;
      st.minimize = mn;
      s.objective =
          Quantity(*o.Get(mn ? "minimize" : "maximize"), mn ? "minimize" : "maximize", true);
    }
    for (const MapReader& c : o.MapList("constraints")) {
      if (!c.valid()) continue;
      StudyConstraint con;
      con.of.response = Response(c);
      int found = 0;
      for (const char* key : {"at_most", "at_least"}) {
        if (!c.Has(key)) continue;
        ++found;
        con.at_most = std::string(key) == "at_most";
        if (con.of.response < 0) {
          c.Get(key);
          continue;
        }
        const StudyResponse& resp = s.responses[static_cast<size_t>(con.of.response)];
        const bool rate = resp.statistic == StudyResponse::Statistic::kPassRate;
        const std::string& unit = s.metrics[resp.metric].unit;
        con.limit = rate ? c.Number(key, std::nullopt, {0.0, 1.0})
                         : ToMetricUnit(unit, c.Quantity(key, UnitDimension(unit)));
        con.name =
            fmt::format("{} {} {}", resp.column, con.at_most ? "<=" : ">=", c.Get(key)->scalar);
      }
      if (found != 1) c.Error("metric", "a constraint needs exactly one of at_most, at_least");
      s.constraints.push_back(std::move(con));
    }
    st.max_evaluations = o.Integer("max_evaluations", 100, 1, 1000000);
    st.x_tolerance = o.Number("x_tolerance", 1e-4, MapReader::Positive());
    st.f_tolerance = o.Number("f_tolerance", 0.0, MapReader::NonNegative());
    st.initial_step = o.Number("initial_step", 0.25, {0.0, 1.0, true});
    st.constraint_tolerance = o.Number("constraint_tolerance", 1e-6, MapReader::NonNegative());
    st.seed = static_cast<uint64_t>(o.Integer("seed", static_cast<int>(s.seed), 0));
    for (const auto& in : s.inputs) {
      st.lower.push_back(in.lower);
      st.upper.push_back(in.upper);
    }
    bool any_start = false;
    for (const auto& in : s.inputs) any_start = any_start || in.start.has_value();
    if (any_start) {
      for (const auto& in : s.inputs)
        st.start.push_back(in.start.value_or(0.5 * (in.lower + in.upper)));
    }
  }
};

}  // namespace

StudySpec ParseStudy(const DeckNode& section, const DeckNode& deck, const sim::Model& model,
                     const CampaignSpec* campaign, Diagnostics& diag) {
  StudySpec s;
  MapReader r(&section, &diag);
  if (!r.valid()) return s;
  s.campaign = campaign != nullptr;
  Parser p{s, deck, diag};
  p.Inputs(r, campaign);

  // Metrics: the study's own, or a campaign's.
  const sim::Recorder rec(model);
  for (const MapReader& m : r.MapList("metrics")) {
    if (!m.valid()) continue;
    mc::MetricDef def = ParseMetricEntry(m, model, rec.columns(), diag);
    for (const auto& o : s.metrics) {  // one error for a repeated name, not one per copy
      if (o.name == def.name) {
        m.Error("name", fmt::format("duplicate metric '{}'", def.name));
        break;
      }
    }
    s.metrics.push_back(std::move(def));
  }
  if (s.metrics.empty() && campaign) s.metrics = campaign->metrics;
  if (s.metrics.empty() && !r.Has("metrics")) {
    r.Error("metrics", "a study needs metrics (the same keys as monte_carlo metrics)");
  }
  for (size_t i = 0; i < s.metrics.size(); ++i) {
    StudyResponse resp;
    resp.metric = i;
    resp.unit = s.metrics[i].unit;
    const std::string suffix = resp.unit.empty() ? "" : "_" + resp.unit;
    resp.statistic =
        s.campaign ? StudyResponse::Statistic::kMean : StudyResponse::Statistic::kValue;
    resp.column = s.metrics[i].name + (s.campaign ? "_mean" : "") + suffix;
    s.responses.push_back(std::move(resp));
  }

  if (r.Has("design")) p.Design(r.Map("design", true));
  if (r.Has("optimize")) p.Optimize(r.Map("optimize", true));
  if (!r.Has("design") && !r.Has("optimize"))
    r.Error("design", "a study needs a design, an optimize section, or both");
  ReportUnknownKeys(section, diag);
  return s;
}

}  // namespace decel::io
