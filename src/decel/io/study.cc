#include "decel/io/study.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "decel/io/csv.h"
#include "decel/io/deck.h"
#include "decel/io/outputs.h"
#include "decel/mc/campaign_runner.h"
#include "decel/mc/case_pool.h"
#include "decel/mc/designs.h"
#include "decel/mc/optimizer.h"
#include "decel/mc/response_surface.h"
#include "decel/mc/statistics.h"
#include "decel/sim/run.h"

namespace decel::io {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Num(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }
ojson J(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

// What one point (a run, or a campaign of the deck's cases) gives.
struct PointResult {
  std::string status;  ///< completed / terminated / failed / invalid
  std::string reason;
  std::vector<double> responses;  ///< per StudySpec::responses
  uint64_t failed_cases = 0;      ///< campaign points
};

bool Failed(const std::string& status) { return status == "failed" || status == "invalid"; }

// The campaign's case models at one study point: the point's inputs before the case's draws.
class PointModels final : public mc::CaseModels {
 public:
  PointModels(const mc::CaseModels& models, std::vector<double> x)
      : models_(models), x_(std::move(x)) {}
  std::shared_ptr<const sim::Model> Build(const std::vector<double>& v,
                                          std::string* reason) const override {
    std::vector<double> all = x_;
    all.insert(all.end(), v.begin(), v.end());
    return models_.Build(all, reason);
  }

 private:
  const mc::CaseModels& models_;
  std::vector<double> x_;
};

class Evaluator {
 public:
  explicit Evaluator(const Study& s) : s_(s) {
    if (s.campaign) {
      sampler_ =
          std::make_unique<mc::Sampler>(s.campaign->Inputs(), s.campaign->correlations,
                                        s.campaign->seed, s.campaign->runs, s.campaign->sampling);
      active_.assign(s.campaign->dispersions.size(), 1);
    }
  }

  // One run of the deck at x (SI) with `sink` (the caller's, one per thread).
  PointResult Run(const std::vector<double>& x, mc::MetricSink& sink) const {
    PointResult p;
    std::vector<double> v(s_.bind.dispersions.size(), kNaN);
    std::copy(x.begin(), x.end(), v.begin());
    std::string reason;
    const auto model = s_.plan.models->Build(v, &reason);
    p.responses.assign(s_.spec.responses.size(), kNaN);
    if (!model) {
      p.status = "invalid";
      p.reason = reason;
      return p;
    }
    sink.Reset();
    const sim::RunResult r = sim::Run(*model, &sink);
    p.status = sim::ToString(r.status);
    p.reason = r.reason;
    if (!sink.error().empty()) {
      p.status = "failed";
      p.reason = sink.error();
    }
    const std::vector<double> m = sink.Values(r);
    for (size_t i = 0; i < p.responses.size(); ++i) p.responses[i] = m[s_.spec.responses[i].metric];
    return p;
  }

  // The deck's campaign at x: its cases on `threads` threads, then each response's statistic.
  PointResult Campaign(const std::vector<double>& x, int threads) const {
    const CampaignSpec& c = *s_.campaign;
    PointModels models(*s_.plan.models, x);
    std::vector<std::vector<double>> values(c.runs);
    std::vector<char> bad(c.runs, 0);
    mc::RunPlan plan;
    plan.runs = c.runs;
    plan.threads = threads;
    mc::RunCases(
        models, *sampler_, s_.spec.metrics, active_, plan,
        [&](const mc::CaseResult& r) {
          values[r.k] = r.metrics;  // distinct slots: safe from the worker threads
          bad[r.k] = Failed(r.status);
          return std::string();
        },
        [](uint64_t, mc::CaseOutput&&) {});
    PointResult p;
    p.status = "completed";
    for (char b : bad) p.failed_cases += static_cast<uint64_t>(b);
    if (p.failed_cases == c.runs) {
      p.status = "failed";
      p.reason = "every case failed";
    }
    p.responses.assign(s_.spec.responses.size(), kNaN);
    for (size_t i = 0; i < p.responses.size(); ++i) {
      const StudyResponse& resp = s_.spec.responses[i];
      std::vector<double> col;
      size_t pass = 0;
      for (const auto& v : values) {
        const double y = v.empty() ? kNaN : v[resp.metric];
        if (std::isfinite(y)) col.push_back(y);
        if (std::isfinite(y) && resp.statistic == StudyResponse::Statistic::kPassRate) {
          pass += resp.below ? (resp.inclusive ? y <= resp.limit : y < resp.limit)
                             : (resp.inclusive ? y >= resp.limit : y > resp.limit);
        }
      }
      switch (resp.statistic) {
        case StudyResponse::Statistic::kValue:
        case StudyResponse::Statistic::kMean: {
          double sum = 0.0;
          for (double y : col) sum += y;
          p.responses[i] = col.empty() ? kNaN : sum / static_cast<double>(col.size());
          break;
        }
        case StudyResponse::Statistic::kPercentile:
          std::sort(col.begin(), col.end());
          p.responses[i] = mc::Percentile(col, resp.percentile / 100.0);
          break;
        case StudyResponse::Statistic::kPassRate:
          // Of all cases: a case without a value (failed) does not pass.
          p.responses[i] = static_cast<double>(pass) / static_cast<double>(c.runs);
          break;
      }
    }
    return p;
  }

 private:
  const Study& s_;
  std::unique_ptr<mc::Sampler> sampler_;
  std::vector<char> active_;
};

// The value of the objective or a constraint's quantity at a point.
double QuantityValue(const StudyQuantity& q, const std::vector<double>& x, const PointResult& p) {
  if (q.response >= 0) return p.responses[static_cast<size_t>(q.response)];
  if (q.input >= 0) return x[static_cast<size_t>(q.input)];
  return kNaN;
}

// c ≤ 0 when the constraint holds, scaled by |limit| (or 1 for a zero limit) so that COBYLA
// and the augmented Lagrangian see violations of comparable size.
double ConstraintValue(const StudyConstraint& c, double v) {
  const double scale = c.limit != 0.0 ? std::abs(c.limit) : 1.0;
  return (c.at_most ? v - c.limit : c.limit - v) / scale;
}

// The design's points in coded units and their kinds.
std::vector<mc::DesignPoint> DesignPoints(const StudySpec& s) {
  const size_t k = s.inputs.size();
  switch (s.design) {
    case DesignType::kNone:
      return {};
    case DesignType::kFullFactorial:
      return mc::FullFactorial(k, s.levels);
    case DesignType::kCentralComposite: {
      auto pts = mc::CentralComposite(k, s.alpha, s.center_points);
      if (s.inscribed) {
        for (auto& p : pts) {
          for (double& z : p.z) z /= std::max(s.alpha, 1.0);
        }
      }
      return pts;
    }
    case DesignType::kBoxBehnken:
      return mc::BoxBehnken(k, s.center_points);
    case DesignType::kLatinHypercube:
      return mc::LatinHypercube(k, s.points, s.seed);
  }
  return {};
}

std::vector<double> Natural(const StudySpec& s, const std::vector<double>& z) {
  std::vector<double> x(z.size());
  for (size_t i = 0; i < z.size(); ++i) {
    const double c = 0.5 * (s.inputs[i].lower + s.inputs[i].upper);
    const double h = 0.5 * (s.inputs[i].upper - s.inputs[i].lower);
    // The bounds themselves exactly (c ± h can round off them).
    x[i] = z[i] == -1.0 ? s.inputs[i].lower : z[i] == 1.0 ? s.inputs[i].upper : c + h * z[i];
  }
  return x;
}

std::string TermName(const StudySpec& s, size_t i) { return s.inputs[i].path; }

ojson SurfaceJson(const StudySpec& s, const mc::ResponseSurface& coded,
                  const mc::ResponseSurface& natural) {
  const size_t k = s.inputs.size();
  auto coefficients = [&](const mc::ResponseSurface& r) {
    ojson o;
    o["intercept"] = r.intercept;
    ojson lin = ojson::object(), quad = ojson::object(), inter = ojson::object();
    for (size_t i = 0; i < k; ++i) {
      lin[TermName(s, i)] = r.linear[i];
      if (r.model == mc::SurfaceModel::kQuadratic) quad[TermName(s, i)] = r.quadratic[i];
      for (size_t j = i + 1; j < k; ++j) {
        if (r.model != mc::SurfaceModel::kLinear)
          inter[TermName(s, i) + " * " + TermName(s, j)] =
              r.interaction[mc::InteractionIndex(k, i, j)];
      }
    }
    o["linear"] = lin;
    o["quadratic"] = quad;
    o["interaction"] = inter;
    return o;
  };
  ojson o;
  o["model"] = mc::ToString(coded.model);
  o["points"] = coded.n;
  o["terms"] = coded.Terms();
  o["r2"] = J(coded.r2);
  o["adjusted_r2"] = J(coded.adjusted_r2);
  o["rmse"] = J(coded.rmse);
  o["coefficients"] = coefficients(natural);
  o["coded_coefficients"] = coefficients(coded);
  ojson me = ojson::object(), ie = ojson::object();
  for (size_t i = 0; i < k; ++i) {
    me[TermName(s, i)] = 2.0 * coded.linear[i];
    for (size_t j = i + 1; j < k; ++j) {
      if (coded.model != mc::SurfaceModel::kLinear)
        ie[TermName(s, i) + " * " + TermName(s, j)] =
            2.0 * coded.interaction[mc::InteractionIndex(k, i, j)];
    }
  }
  o["main_effects"] = me;
  o["interactions"] = ie;
  return o;
}

}  // namespace

std::string StudyHeader(const Study& st) {
  const StudySpec& s = st.spec;
  std::string h = "index,phase,kind,status,reason";
  for (const auto& in : s.inputs) h += "," + in.column;
  for (const auto& r : s.responses) h += "," + r.column;
  if (s.campaign) h += ",failed_cases";
  if (s.optimize) h += ",objective,feasible";
  return h;
}

Study LoadStudy(const std::string& deck_path) {
  Diagnostics diag;
  DeckNode tree = LoadDeckFile(deck_path, diag);
  Study st;
  st.deck_file = deck_path;
  st.name = fs::path(deck_path).stem().string();
  if (!diag.empty()) throw InputError(diag);
  DeckNode section = ExtractSection(tree, "study");
  DeckNode mc_section = ExtractMonteCarlo(tree);
  st.model = CompileModel(tree, st.name, diag);
  if (section.kind == DeckNode::Kind::kNull) {
    diag.Add(Diagnostic{deck_path, 1, 1, "study",
                        "the deck has no study section (docs/studies.md; decel run runs a deck "
                        "without one)"});
  }
  if (st.model && mc_section.kind != DeckNode::Kind::kNull) {
    st.campaign = ParseCampaign(mc_section, tree, *st.model, diag);
  }
  if (st.model && section.kind != DeckNode::Kind::kNull) {
    st.spec = ParseStudy(section, tree, *st.model, st.campaign ? &*st.campaign : nullptr, diag);
    if (st.campaign) CheckStudyCampaign(mc_section, *st.campaign, diag);
  }
  if (!diag.empty()) throw InputError(diag);
  st.name = st.model->name;
  // The inputs as value dispersions (the distribution is never drawn: the study sets the
  // values), then the campaign's dispersions.
  for (const auto& in : st.spec.inputs) {
    Dispersion d;
    d.path = in.path;
    d.mode = DispersionMode::kValue;
    d.dist = mc::Distribution::Uniform(in.lower, in.upper);
    d.dim = in.dim;
    d.column = in.column;
    d.where = in.where;
    st.bind.dispersions.push_back(std::move(d));
  }
  if (st.campaign) {
    for (const auto& d : st.campaign->dispersions) st.bind.dispersions.push_back(d);
    st.bind.correlations = st.campaign->correlations;
  }
  st.bind.metrics = st.spec.metrics;
  st.plan = BindCampaign(st.bind, tree, st.model, st.name);
  st.deck = std::move(tree);
  return st;
}

StudyOutcome RunStudy(const Study& st, const StudyOptions& o) {
  const StudySpec& s = st.spec;
  const size_t k = s.inputs.size();
  fs::create_directories(o.out_dir);
  const OutputFolderLock lock(o.out_dir);
  const fs::path dir(o.out_dir);
  fs::remove(dir / "summary.json");
  const std::string csv_path = (dir / "study.csv").string();
  WriteFileAtomic(csv_path, StudyHeader(st) + "\n");
  std::FILE* f = std::fopen(csv_path.c_str(), "ab");
  if (!f) throw std::runtime_error(fmt::format("cannot append to '{}'", csv_path));
  struct Closer {
    std::FILE* f;
    ~Closer() {
      if (f) std::fclose(f);
    }
  } closer{f};
  auto write = [&](const std::string& line) {
    if (std::fwrite(line.data(), 1, line.size(), f) != line.size() || std::fflush(f) != 0)
      throw std::runtime_error("cannot write study.csv");
  };
  const int threads = std::max(1, o.threads);
  const Evaluator eval(st);
  StudyOutcome out;
  size_t index = 0;

  auto objective_of = [&](const std::vector<double>& x, const PointResult& p) {
    return QuantityValue(s.objective, x, p);
  };
  auto feasible_of = [&](const std::vector<double>& x, const PointResult& p) -> int {
    if (Failed(p.status)) return -1;
    for (const auto& c : s.constraints) {
      const double v = ConstraintValue(c, QuantityValue(c.of, x, p));
      if (!std::isfinite(v)) return -1;
      if (v > s.optimizer.constraint_tolerance) return 0;
    }
    return 1;
  };
  auto record = [&](size_t i, const char* phase, const char* kind, const std::vector<double>& x,
                    const PointResult& p) {
    std::string line = fmt::format("{},{},{},{},{}", i, phase, kind, p.status, CsvQuote(p.reason));
    for (double v : x) {
      line += ',';
      line += Num(v);
    }
    for (double v : p.responses) {
      line += ',';
      line += Num(v);
    }
    if (s.campaign) line += fmt::format(",{}", p.failed_cases);
    if (s.optimize) {
      const int fz = feasible_of(x, p);
      line += ',';
      line += Num(Failed(p.status) ? kNaN : objective_of(x, p));
      line += fz < 0 ? std::string(",") : fmt::format(",{}", fz);
    }
    return line + "\n";
  };

  // ---- The design: points in parallel (single runs) or one campaign after another.
  const std::vector<mc::DesignPoint> design = DesignPoints(s);
  std::vector<std::vector<double>> xs(design.size());
  for (size_t i = 0; i < design.size(); ++i) xs[i] = Natural(s, design[i].z);
  std::vector<PointResult> results(design.size());
  if (!design.empty()) {
    if (s.campaign) {
      for (size_t i = 0; i < design.size(); ++i) {
        results[i] = eval.Campaign(xs[i], threads);
        write(record(index++, "design", mc::ToString(design[i].kind), xs[i], results[i]));
        if (o.progress) o.progress(fmt::format("design point {}/{}", i + 1, design.size()));
      }
    } else {
      std::vector<std::unique_ptr<mc::MetricSink>> sinks;
      for (int t = 0; t < threads; ++t)
        sinks.push_back(std::make_unique<mc::MetricSink>(s.metrics));
      std::vector<uint64_t> cases(design.size());
      for (size_t i = 0; i < cases.size(); ++i) cases[i] = i;
      mc::RunOrdered(
          cases, {threads, 0},
          [&](int w, uint64_t c) {
            results[c] = eval.Run(xs[c], *sinks[static_cast<size_t>(w)]);
            return record(c, "design", mc::ToString(design[c].kind), xs[c], results[c]);
          },
          [&](uint64_t c, std::string&& line) {
            write(line);
            if (o.progress) o.progress(fmt::format("design point {}/{}", c + 1, design.size()));
          });
      index = design.size();
    }
  }
  out.design_points = design.size();
  std::map<std::string, size_t> status_count;
  for (const auto& r : results) {
    ++status_count[r.status];
    out.failed += Failed(r.status);
  }

  ojson sum;
  sum["name"] = st.name;
  sum["decel_version"] = DECEL_VERSION_STRING;
  sum["deck_file"] =
      st.deck_file.empty() ? "" : fs::absolute(st.deck_file).lexically_normal().string();
  sum["models"] =
      st.plan.bound ? "compiled once, every input bound to its parameter" : st.plan.Describe();
  if (st.campaign) {
    sum["campaign"] = {{"runs", st.campaign->runs}, {"seed", st.campaign->seed}};
  } else {
    sum["campaign"] = nullptr;
  }
  ojson ins = ojson::array();
  for (const auto& in : s.inputs) {
    ins.push_back({{"path", in.path},
                   {"column", in.column},
                   {"unit", UnitSuffix(in.dim)},
                   {"min", in.lower},
                   {"max", in.upper},
                   {"nominal", in.nominal}});
  }
  sum["inputs"] = ins;
  std::string console;

  // ---- Response surfaces over the design's successful points.
  if (s.design != DesignType::kNone) {
    ojson d;
    d["type"] = ToString(s.design);
    d["points"] = design.size();
    if (s.design == DesignType::kFullFactorial) d["levels"] = s.levels;
    if (s.design == DesignType::kCentralComposite) {
      d["alpha"] = s.alpha;
      d["alpha_rule"] = s.alpha_text;
      d["placement"] = s.inscribed ? "inscribed" : "circumscribed";
    }
    if (s.design == DesignType::kCentralComposite || s.design == DesignType::kBoxBehnken)
      d["center_points"] = s.center_points;
    if (s.design == DesignType::kLatinHypercube) d["seed"] = s.seed;
    ojson sc = ojson::object();
    for (const auto& [key, n] : status_count) sc[key] = n;
    d["status"] = sc;
    sum["design"] = d;
    console += fmt::format("design: {}, {} points ({} failed)\n", ToString(s.design), design.size(),
                           out.failed);
    std::vector<double> center(k), half(k);
    for (size_t i = 0; i < k; ++i) {
      center[i] = 0.5 * (s.inputs[i].lower + s.inputs[i].upper);
      half[i] = 0.5 * (s.inputs[i].upper - s.inputs[i].lower);
    }
    ojson surfaces = ojson::object();
    for (size_t ri = 0; ri < s.responses.size(); ++ri) {
      std::vector<std::vector<double>> z;
      std::vector<double> y;
      for (size_t i = 0; i < design.size(); ++i) {
        const double v = results[i].responses[ri];
        if (Failed(results[i].status) || !std::isfinite(v)) continue;
        std::vector<double> zi(k);
        for (size_t j = 0; j < k; ++j) zi[j] = (xs[i][j] - center[j]) / half[j];
        z.push_back(std::move(zi));
        y.push_back(v);
      }
      mc::ResponseSurface coded;
      std::string why;
      const std::string& col = s.responses[ri].column;
      if (!mc::FitResponseSurface(z, y, &coded, &why)) {
        surfaces[col] = {{"error", why}, {"points", y.size()}};
        console += fmt::format("  {}: no surface ({})\n", col, why);
        continue;
      }
      surfaces[col] = SurfaceJson(s, coded, coded.ToNatural(center, half));
      console += fmt::format("  {}: {} surface, R² = {:.6f} over {} points\n", col,
                             mc::ToString(coded.model), coded.r2, coded.n);
    }
    sum["response_surfaces"] = surfaces;
  }

  // ---- Optimisation: one evaluation after another (each a run, or a campaign on the threads).
  if (s.optimize) {
    mc::MetricSink sink(s.metrics);
    std::vector<std::vector<double>> path_x;
    std::vector<PointResult> path_r;
    const mc::Evaluate evaluate = [&](const std::vector<double>& x) {
      PointResult p = s.campaign ? eval.Campaign(x, threads) : eval.Run(x, sink);
      write(record(index++, "optimize", "evaluation", x, p));
      mc::Evaluation e;
      e.ok = !Failed(p.status);
      e.objective = objective_of(x, p);
      for (const auto& c : s.constraints)
        e.constraints.push_back(ConstraintValue(c, QuantityValue(c.of, x, p)));
      path_x.push_back(x);
      path_r.push_back(std::move(p));
      if (o.progress) o.progress(fmt::format("evaluation {}", path_x.size()));
      return e;
    };
    const mc::OptimizerResult r = mc::Optimize(s.optimizer, s.constraints.size(), evaluate);
    out.evaluations = static_cast<size_t>(r.evaluations);
    out.optimum_status = r.status;
    ojson opt;
    opt["status"] = r.status;
    opt["message"] = r.message;
    opt["algorithm"] = mc::ToString(s.optimizer.algorithm);
    if (!s.constraints.empty() && !(s.optimizer.algorithm == mc::Algorithm::kCobyla ||
                                    s.optimizer.algorithm == mc::Algorithm::kIsres)) {
      opt["constraint_handling"] = "NLopt AUGLAG (augmented Lagrangian) around the algorithm";
    }
    opt["sense"] = s.minimize ? "minimize" : "maximize";
    opt["objective_of"] = s.objective.text;
    opt["evaluations"] = r.evaluations;
    opt["best_evaluation"] = r.best_evaluation < 0
                                 ? ojson(nullptr)
                                 : ojson(design.size() + static_cast<size_t>(r.best_evaluation));
    ojson optimum;
    optimum["status"] = r.status;
    if (r.best_evaluation >= 0) {
      const PointResult& p = path_r[static_cast<size_t>(r.best_evaluation)];
      ojson xi = ojson::object();
      for (size_t i = 0; i < k; ++i) xi[s.inputs[i].path] = r.x[i];
      optimum["inputs"] = xi;
      optimum["objective"] = J(r.objective);
      optimum["feasible"] = r.feasible;
      ojson cs = ojson::object();
      for (size_t j = 0; j < s.constraints.size(); ++j) {
        const auto& c = s.constraints[j];
        const double v = QuantityValue(c.of, r.x, p);
        cs[c.name] = {{"value", J(v)},
                      {"limit", c.limit},
                      {"satisfied", ConstraintValue(c, v) <= s.optimizer.constraint_tolerance}};
      }
      optimum["constraints"] = cs;
      ojson ms = ojson::object();
      for (size_t i = 0; i < s.responses.size(); ++i) ms[s.responses[i].column] = J(p.responses[i]);
      optimum["metrics"] = ms;
    } else {
      optimum["inputs"] = nullptr;
      optimum["objective"] = nullptr;
      optimum["constraints"] = ojson::object();
    }
    opt["optimum"] = optimum;
    sum["optimization"] = opt;
    sum["optimum"] = optimum;
    console += fmt::format("optimisation ({}): {} after {} evaluations ({})\n",
                           mc::ToString(s.optimizer.algorithm), r.status, r.evaluations, r.message);
    if (r.best_evaluation >= 0) {
      for (size_t i = 0; i < k; ++i)
        console += fmt::format("  {} = {:.8g} {}\n", s.inputs[i].path, r.x[i],
                               UnitSuffix(s.inputs[i].dim));
      console += fmt::format("  objective ({}) = {:.8g}\n", s.objective.text, r.objective);
      for (size_t j = 0; j < s.constraints.size(); ++j)
        console += fmt::format("  constraint {}: {:.8g}\n", s.constraints[j].name,
                               QuantityValue(s.constraints[j].of, r.x,
                                             path_r[static_cast<size_t>(r.best_evaluation)]));
    }
    for (const auto& p : path_r) out.failed += Failed(p.status);
  }
  if (std::fclose(f) != 0) {
    closer.f = nullptr;
    throw std::runtime_error("cannot write study.csv");
  }
  closer.f = nullptr;
  WriteFileAtomic((dir / "summary.json").string(), JsonText(sum, 2) + "\n");
  out.console = console;
  return out;
}

}  // namespace decel::io
