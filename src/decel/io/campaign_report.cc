// Campaign reports from cases.csv alone (so a merged or resumed campaign reports the same
// bytes as one run): metric statistics, requirements in the form of the Dragonfly POST2
// paper's Table 2, the footprint ellipse (and through time: footprint_time_report.h),
// regression and first-order sensitivity and the convergence of means.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "decel/io/campaign.h"
#include "decel/io/csv.h"
#include "decel/io/footprint_time_report.h"
#include "decel/io/outputs.h"
#include "decel/mc/first_order.h"
#include "decel/mc/footprint.h"
#include "decel/mc/random.h"
#include "decel/mc/regression.h"
#include "decel/mc/statistics.h"

namespace decel::io {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

double Cell(const std::string& s) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  return ParseNumber(s).value_or(std::numeric_limits<double>::quiet_NaN());
}

ojson J(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }
std::string G(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "—"; }

}  // namespace

// Streams the complete records of cases.csv, one at a time: the reports hold one metric column
// at most (percentiles and bootstrap need the sorted sample), never the whole table.
template <class F>
void ForEachRecord(const fs::path& path, size_t fields, F&& f) {
  CsvReader in(path.string(), {.quotes = true});
  CsvRecord r;
  in.Next(&r);  // the header
  std::vector<std::string> v;
  while (in.Next(&r)) {
    if (r.cells.size() != fields) continue;
    v.resize(fields);
    for (size_t i = 0; i < fields; ++i) v[i] = std::move(r.cells[i].text);
    f(v);
  }
}

// A Markdown table's header and rule: the `lead` columns, then one column per group.
std::string TableHeader(const std::vector<std::string>& lead,
                        const std::vector<std::string>& groups) {
  std::string h = "|", rule = "|";
  for (const auto& c : lead) h += " " + c + " |";
  for (const auto& g : groups) h += " " + g + " |";
  for (size_t i = 0; i < lead.size() + groups.size(); ++i) rule += "---|";
  return h + "\n" + rule + "\n";
}

void WriteReports(const Campaign& c, const std::string& dir_s) {
  const fs::path dir(dir_s);
  const fs::path cases = dir / "cases.csv";
  const CampaignSpec& s = c.spec;
  const size_t nd = s.dispersions.size(), nm = s.metrics.size(), nf = 4 + nd + nm;
  std::map<std::string, size_t> status_count;
  size_t n = 0;
  ForEachRecord(cases, nf, [&](const std::vector<std::string>& f) {
    ++n;
    ++status_count[f[2]];
  });
  // A longitude metric (a `*longitude_deg` quantity) is analysed on its values taken within
  // 180° of its first finite value, so a spread across the ±180° meridian stays continuous
  // (cases.csv keeps the values in (−180°, 180°]); every other cell as written.
  std::vector<double> unwrap_ref(nm, std::nan(""));
  for (size_t i = 0; i < nm; ++i) {
    if (!s.metrics[i].listed || !s.metrics[i].quantity.ends_with("longitude_deg")) continue;
    ForEachRecord(cases, nf, [&](const std::vector<std::string>& f) {
      const double v = Cell(f[4 + nd + i]);
      if (std::isnan(unwrap_ref[i]) && std::isfinite(v)) unwrap_ref[i] = v;
    });
  }
  auto metric_cell = [&](size_t m, const std::string& text) {
    double v = Cell(text);
    const double ref = unwrap_ref[m];
    if (std::isfinite(ref) && std::isfinite(v)) {
      if (v - ref > 180.0) v -= 360.0;
      if (v - ref < -180.0) v += 360.0;
    }
    return v;
  };
  auto column = [&](size_t field) {
    std::vector<double> x;
    x.reserve(n);
    ForEachRecord(cases, nf, [&](const std::vector<std::string>& f) {
      x.push_back(field >= 4 + nd ? metric_cell(field - 4 - nd, f[field]) : Cell(f[field]));
    });
    return x;
  };
  ojson sum;
  sum["name"] = c.name;
  sum["runs"] = s.runs;
  sum["seed"] = s.seed;
  sum["cases"] = n;
  ojson sc = ojson::object();
  for (const auto& [k, v] : status_count) sc[k] = v;
  sum["status"] = sc;
  sum["percentile_definition"] = "Hyndman-Fan type 7 (linear interpolation of order statistics)";
  sum["bootstrap_resamples"] = s.bootstrap;
  sum["bootstrap_interval"] = "percentile 95 %";

  std::string md = fmt::format(
      "# Monte Carlo campaign `{}`\n\n{} cases (seed {}, {}):", c.name, n, s.seed,
      s.sampling == mc::Sampling::kLatinHypercube ? "Latin hypercube" : "plain Monte Carlo");
  for (const auto& [k, v] : status_count) md += fmt::format(" {} {},", v, k);
  md.back() = '.';
  md += "\n\n";

  // Metric statistics.
  std::vector<mc::MetricStatistics> stats(nm);
  ojson jm = ojson::object();
  md +=
      "## Metrics\n\nPercentiles: Hyndman–Fan type 7; [95 % bootstrap interval].\n\n"
      "| metric | unit | n | mean | std | min | 1 % | 5 % | 50 % | 95 % | 99 % | max |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string conv = "metric,n,mean,ci95_low,ci95_high,std\n";
  std::vector<ojson> req_json(s.requirements.size());
  std::vector<std::string> req_md(s.requirements.size());
  for (size_t i = 0; i < nm; ++i) {
    const auto& m = s.metrics[i];
    if (!m.listed) continue;  // generated for the footprint through time
    const std::vector<double> x = column(4 + nd + i);
    stats[i] =
        mc::Describe(x, s.bootstrap, mc::StreamKey(s.seed, 0, mc::Fnv1a64("bootstrap:" + m.name)));
    const auto& st = stats[i];
    ojson o;
    o["unit"] = m.unit;
    o["n"] = st.n;
    o["mean"] = J(st.mean);
    o["mean_ci95"] = {J(st.mean_ci.lo), J(st.mean_ci.hi)};
    o["std"] = J(st.std_dev);
    o["std_ci95"] = {J(st.std_ci.lo), J(st.std_ci.hi)};
    o["min"] = J(st.min);
    o["max"] = J(st.max);
    ojson p = ojson::object();
    for (size_t k = 0; k < mc::kPercentiles.size(); ++k) {
      p[fmt::format("p{}", static_cast<int>(std::lround(mc::kPercentiles[k] * 100)))] = {
          {"value", J(st.percentile[k])},
          {"ci95", {J(st.percentile_ci[k].lo), J(st.percentile_ci[k].hi)}}};
    }
    o["percentiles"] = p;
    jm[m.name] = o;
    auto cell = [&](double v, mc::Interval ci) {
      return fmt::format("{} [{}, {}]", G(v), G(ci.lo), G(ci.hi));
    };
    md += fmt::format("| {} | {} | {} | {} | {} | {} ", m.name, m.unit.empty() ? "1" : m.unit, st.n,
                      cell(st.mean, st.mean_ci), cell(st.std_dev, st.std_ci), G(st.min));
    for (size_t k = 0; k < mc::kPercentiles.size(); ++k)
      md += "| " + cell(st.percentile[k], st.percentile_ci[k]) + " ";
    md += fmt::format("| {} |\n", G(st.max));
    // Requirements (Dragonfly POST2 paper, Tables 1-2): percent of all cases meeting the limit
    // (a case without the metric, e.g. failed, does not meet it), and the margin between the
    // relevant percentile and the limit in standard deviations, positive when met.
    for (size_t ri = 0; ri < s.requirements.size(); ++ri) {
      const auto& r = s.requirements[ri];
      if (r.metric != m.name) continue;
      const size_t idx = i;
      size_t meet = 0;
      for (double v : x) {
        if (!std::isfinite(v)) continue;
        meet += r.below ? (r.inclusive ? v <= r.limit : v < r.limit)
                        : (r.inclusive ? v >= r.limit : v > r.limit);
      }
      std::vector<double> sorted;
      for (double v : x) {
        if (std::isfinite(v)) sorted.push_back(v);
      }
      std::sort(sorted.begin(), sorted.end());
      const double pv = mc::Percentile(sorted, r.percentile / 100.0);
      const double sd = stats[idx].std_dev;
      const double margin = (r.below ? r.limit - pv : pv - r.limit) / sd;
      const double pct = n ? 100.0 * static_cast<double>(meet) / static_cast<double>(n) : 0.0;
      const bool pass = r.below ? (r.inclusive ? pv <= r.limit : pv < r.limit)
                                : (r.inclusive ? pv >= r.limit : pv > r.limit);
      req_json[ri] = ojson({{"metric", r.metric},
                            {"requirement", r.text},
                            {"percentile", r.percentile},
                            {"percentile_value", J(pv)},
                            {"limit", r.limit},
                            {"unit", s.metrics[idx].unit},
                            {"percent_meeting", pct},
                            {"margin_sigma", J(margin)},
                            {"pass", pass}});
      req_md[ri] = fmt::format(
          "| {} | {} | {} | {} | {} {} | {:.2f} % | {} | {} |\n", r.metric, r.text,
          r.percentile == 100 ? "max"
          : r.percentile == 0 ? "min"
                              : fmt::format("{:g} %", r.percentile),
          G(pv), G(r.limit), s.metrics[idx].unit, pct, G(margin), pass ? "pass" : "**FAIL**");
    }
    // Convergence of the mean with its 95 % interval (Dragonfly paper, Fig. 14).
    for (const auto& pt : mc::Convergence(x)) {
      conv += fmt::format("{},{},{},{},{},{}\n", m.name, pt.n, pt.mean, pt.mean - pt.half_width,
                          pt.mean + pt.half_width, pt.std_dev);
    }
  }
  sum["metrics"] = jm;
  ojson jr = ojson::array();
  for (auto& r : req_json) {
    if (!r.is_null()) jr.push_back(std::move(r));
  }
  if (!s.requirements.empty()) {
    md +=
        "\n## Requirements\n\nPercent of all cases meeting each requirement (a case without a "
        "value counts "
        "as not meeting it); margin = (limit − percentile)/σ for an upper limit, (percentile − "
        "limit)/σ for a "
        "lower one.\n\n| metric | requirement | percentile | value | limit | cases meeting | "
        "margin [σ] | verdict |\n"
        "|---|---|---|---|---|---|---|---|\n";
  }
  for (const auto& r : req_md) md += r;
  sum["requirements"] = jr;

  // Footprint in the local north/east frame at the origin (the target, or the mean point).
  if (s.footprint) {
    const auto& fp = *s.footprint;
    size_t ilat = 0, ilon = 0;
    while (ilat < nm && s.metrics[ilat].name != fp.latitude) ++ilat;
    while (ilon < nm && s.metrics[ilon].name != fp.longitude) ++ilon;
    // Two passes over the records: the mean point (when there is no target), then the local
    // coordinates, their running moments (Welford) and footprint.csv, one point at a time.
    auto each_point = [&](auto&& f) {
      if (ilat >= nm || ilon >= nm) return;
      ForEachRecord(cases, nf, [&](const std::vector<std::string>& r) {
        const double la = Cell(r[4 + nd + ilat]), lo = Cell(r[4 + nd + ilon]);
        if (std::isfinite(la) && std::isfinite(lo)) f(la, lo);
      });
    };
    const env::Planet& planet = c.model->system.environment().planet;
    double lat0 = 0, lon0 = 0;
    if (fp.origin) {
      lat0 = fp.origin->first;
      lon0 = fp.origin->second;
    } else {
      mc::MeanPoint mean;
      each_point([&](double la, double lo) { mean.Add(la, lo); });
      lat0 = mean.latitude_deg();
      lon0 = mean.longitude_deg();
    }
    const mc::TangentFrame frame(planet, lat0, lon0);
    size_t inside = 0, np = 0;
    double me = 0, mn = 0, see = 0, snn = 0, sen = 0;
    const std::string pts_path = (dir / "footprint.csv").string();
    std::FILE* pts = std::fopen((pts_path + ".tmp").c_str(), "wb");
    if (!pts) throw std::runtime_error(fmt::format("cannot write '{}'", pts_path));
    fmt::print(pts, "case_order,east_m,north_m\n");
    each_point([&](double la, double lo) {
      const auto [e, no] = frame.EastNorth(la, lo);
      fmt::print(pts, "{},{},{}\n", np, e, no);
      ++np;
      const double de = e - me, dn = no - mn;
      me += de / static_cast<double>(np);
      mn += dn / static_cast<double>(np);
      see += de * (e - me);
      snn += dn * (no - mn);
      sen += de * (no - mn);
      if (!fp.polygon.empty()) inside += mc::InsidePolygon(fp.polygon, e, no);
    });
    const bool write_ok = std::fclose(pts) == 0;
    if (!write_ok) throw std::runtime_error(fmt::format("cannot write '{}'", pts_path));
    fs::rename(pts_path + ".tmp", pts_path);
    const double dof = np > 1 ? static_cast<double>(np - 1) : 1.0;
    const mc::Ellipse el =
        mc::EllipseFromMoments(np, me, mn, see / dof, snn / dof, sen / dof, 0.95);
    ojson f = {{"origin_latitude_deg", lat0},
               {"origin_longitude_deg", lon0},
               {"origin", fp.origin ? "target" : "mean"},
               {"points", el.n},
               {"center_east_m", el.center_east},
               {"center_north_m", el.center_north},
               {"semi_major_m", el.semi_major},
               {"semi_minor_m", el.semi_minor},
               {"clock_angle_deg", el.clock_angle_deg},
               {"sigma_east_m", el.sigma_east},
               {"sigma_north_m", el.sigma_north},
               {"correlation", el.correlation},
               {"probability", 0.95}};
    md += fmt::format(
        "\n## Footprint\n\n{} points in the local north/east frame at {:.6f}°, {:.6f}° ({}).\n\n"
        "| 95 % ellipse | semi-major | semi-minor | clock angle (from north, towards east) | "
        "centre east | centre north |\n"
        "|---|---|---|---|---|---|\n| | {:.1f} m | {:.1f} m | {:.1f}° | {:.1f} m | {:.1f} m |\n",
        el.n, lat0, lon0, fp.origin ? "target" : "mean landing point", el.semi_major, el.semi_minor,
        el.clock_angle_deg, el.center_east, el.center_north);
    if (!fp.polygon.empty()) {
      const double pct = n ? 100.0 * static_cast<double>(inside) / static_cast<double>(n) : 0.0;
      f["percent_inside_target"] = pct;
      md += fmt::format("\nInside the target region: {:.2f} % of all cases", pct);
      if (fp.required_percent > 0) {
        f["required_percent"] = fp.required_percent;
        f["pass"] = pct >= fp.required_percent;
        md += fmt::format(" (required {:g} %: {})", fp.required_percent,
                          pct >= fp.required_percent ? "pass" : "**FAIL**");
      }
      md += ".\n";
    }
    sum["footprint"] = f;
    WriteFootprintThroughTime(c, dir, &sum, &md);
  }

  // Regression sensitivity: SRC of each metric on the (numeric) dispersed inputs; a group's
  // share is the sum of its inputs' SRC² (the linear share of the variance for independent
  // inputs). Ensemble and text choices are indices without an order and are left out.
  std::vector<size_t> reg_inputs;
  for (size_t i = 0; i < nd; ++i) {
    if (s.dispersions[i].mode == DispersionMode::kValue ||
        s.dispersions[i].mode == DispersionMode::kMultiply)
      reg_inputs.push_back(i);
  }
  ojson jsens = ojson::object();
  const auto groups = s.Groups();
  std::vector<std::vector<double>> reg_share(nm, std::vector<double>(groups.size(), std::nan("")));
  if (!reg_inputs.empty() && nm > 0) {
    md +=
        "\n## Sensitivity (regression on the full campaign)\n\nShare of each metric's variance "
        "explained linearly by "
        "each dispersion group: Σ SRC² over the group's inputs (standardised regression "
        "coefficients).\n\n" +
        TableHeader({"metric", "R²"}, groups);
    // Two streaming passes: per metric, the means over its complete cases (every regressed
    // input and the metric finite), then the co-moment matrix about those means.
    const size_t p = reg_inputs.size(), q = p + 1;
    std::vector<size_t> cnt(nm, 0);
    std::vector<double> mean(nm * q, 0.0), com(nm * q * q, 0.0), v(q);
    auto complete = [&](const std::vector<std::string>& f, size_t m) {
      if (!s.metrics[m].listed) return false;
      for (size_t k = 0; k < p; ++k) v[k] = Cell(f[4 + reg_inputs[k]]);
      v[p] = metric_cell(m, f[4 + nd + m]);
      for (double e : v) {
        if (!std::isfinite(e)) return false;
      }
      return true;
    };
    ForEachRecord(cases, nf, [&](const std::vector<std::string>& f) {
      for (size_t m = 0; m < nm; ++m) {
        if (!complete(f, m)) continue;
        ++cnt[m];
        for (size_t a = 0; a < q; ++a) mean[m * q + a] += v[a];
      }
    });
    for (size_t m = 0; m < nm; ++m) {
      for (size_t a = 0; a < q; ++a)
        mean[m * q + a] /= std::max<double>(1.0, static_cast<double>(cnt[m]));
    }
    ForEachRecord(cases, nf, [&](const std::vector<std::string>& f) {
      for (size_t m = 0; m < nm; ++m) {
        if (!complete(f, m)) continue;
        for (size_t a = 0; a < q; ++a) {
          for (size_t b = 0; b < q; ++b) {
            com[(m * q + a) * q + b] += (v[a] - mean[m * q + a]) * (v[b] - mean[m * q + b]);
          }
        }
      }
    });
    for (size_t m = 0; m < nm; ++m) {
      if (!s.metrics[m].listed) continue;
      const std::vector<double> cm(com.begin() + static_cast<long>(m * q * q),
                                   com.begin() + static_cast<long>((m + 1) * q * q));
      const auto rr = mc::StandardisedRegressionFromMoments(cm, p, cnt[m]);
      ojson o;
      o["r_squared"] = J(rr.r_squared);
      o["ok"] = rr.ok;
      ojson src = ojson::object(), share = ojson::object();
      std::vector<double> gs(groups.size(), 0.0);
      for (size_t k = 0; k < reg_inputs.size(); ++k) {
        const Dispersion& d = s.dispersions[reg_inputs[k]];
        src[d.path] = J(rr.src[k]);
        const std::string g = d.group.empty() ? "ungrouped" : d.group;
        const size_t gi =
            static_cast<size_t>(std::find(groups.begin(), groups.end(), g) - groups.begin());
        if (std::isfinite(rr.src[k])) gs[gi] += rr.src[k] * rr.src[k];
      }
      md += fmt::format("| {} | {} |", s.metrics[m].name, rr.ok ? G(rr.r_squared) : "—");
      for (size_t g = 0; g < groups.size(); ++g) {
        share[groups[g]] = rr.ok ? J(gs[g]) : ojson(nullptr);
        md += fmt::format(" {} |", rr.ok ? G(gs[g]) : "—");
      }
      md += "\n";
      o["src"] = src;
      o["group_share"] = share;
      jsens[s.metrics[m].name] = o;
      if (rr.ok) reg_share[m] = gs;
    }
  }
  sum["regression_sensitivity"] = jsens;

  // First-order sensitivity of each metric to every dispersed input, ensembles and choices
  // included (mc/first_order.h: the bias-corrected correlation ratio, classes of equal input
  // for a member index, ⌊√n⌋ rank classes otherwise); a group's share is the sum of its inputs'.
  ojson jfirst = ojson::object();
  if (nd > 0 && nm > 0) {
    std::vector<std::vector<double>> xin(nd);
    for (size_t i = 0; i < nd; ++i) xin[i] = column(4 + i);
    md +=
        "\n## Sensitivity (first order, on the full campaign)\n\nShare of each metric's variance "
        "explained by each dispersion group through its inputs alone, linear or not: Σ over the "
        "group's inputs of the bias-corrected correlation ratio ε² (Kelley 1935) of the metric on "
        "the input, which keeps ensemble members and choices (classes of equal index); "
        "interactions are not counted. These are estimates from the campaign's cases: for "
        "independent inputs and a response additive in them the shares sum to 1, and sampling "
        "error can put the sum a little above it.\n\n" +
        TableHeader({"metric"}, groups);
    for (size_t m = 0; m < nm; ++m) {
      if (!s.metrics[m].listed) continue;
      const std::vector<double> y = column(4 + nd + m);
      ojson o, idx = ojson::object(), share = ojson::object();
      std::vector<double> gs(groups.size(), 0.0);
      std::vector<bool> gok(groups.size(), false);
      for (size_t i = 0; i < nd; ++i) {
        const Dispersion& d = s.dispersions[i];
        const bool categorical = d.mode == DispersionMode::kEnsemble ||
                                 d.mode == DispersionMode::kText || !d.numeric_choices.empty();
        const mc::FirstOrderResult f = mc::FirstOrderIndex(xin[i], y, categorical);
        idx[d.path] = f.ok ? J(f.index) : ojson(nullptr);
        const std::string g = d.group.empty() ? "ungrouped" : d.group;
        const size_t gi =
            static_cast<size_t>(std::find(groups.begin(), groups.end(), g) - groups.begin());
        if (f.ok) {
          gs[gi] += f.index;
          gok[gi] = true;
        }
      }
      md += fmt::format("| {} |", s.metrics[m].name);
      for (size_t g = 0; g < groups.size(); ++g) {
        share[groups[g]] = gok[g] ? J(gs[g]) : ojson(nullptr);
        md += fmt::format(" {} |", gok[g] ? G(gs[g]) : "—");
      }
      md += "\n";
      o["index"] = idx;
      o["group_share"] = share;
      jfirst[s.metrics[m].name] = o;
    }
  }
  sum["first_order_sensitivity"] = jfirst;

  // One group dispersed at a time (decel mc --sensitivity: DIR/sensitivity/<group>/cases.csv,
  // the same cases with only that group's inputs drawn): share = var(metric | only g) /
  // var(metric | all), beside the regression share of the full campaign.
  std::vector<std::vector<double>> oat(nm, std::vector<double>(groups.size(), std::nan("")));
  bool any_oat = false;
  for (size_t g = 0; g < groups.size(); ++g) {
    const fs::path gc = dir / "sensitivity" / groups[g] / "cases.csv";
    if (!fs::exists(gc)) continue;
    any_oat = true;
    for (size_t m = 0; m < nm; ++m) {
      if (!s.metrics[m].listed) continue;
      std::vector<double> x;
      ForEachRecord(gc, nf, [&](const std::vector<std::string>& f) {
        x.push_back(metric_cell(m, f[4 + nd + m]));
      });
      const mc::MetricStatistics st = mc::Describe(x, 0, 0);
      const double full = stats[m].std_dev * stats[m].std_dev;
      if (st.n > 1 && full > 0.0) oat[m][g] = st.std_dev * st.std_dev / full;
    }
  }
  if (any_oat) {
    ojson jo = ojson::object();
    md +=
        "\n## Sensitivity: one group at a time and regression\n\nOne at a time: the variance of "
        "the metric "
        "with only that group dispersed (the same cases, the other inputs at their deck values) "
        "over its variance "
        "in the full campaign; it includes the group's non-linear effects but not its interactions "
        "with other "
        "groups. Regression: Σ SRC² of the group's inputs in the full campaign, the share "
        "explained linearly. "
        "They agree for a linear response of independent inputs (R² ≈ 1); one-at-a-time shares "
        "summing to less "
        "than 1 point to interactions, a regression share below the one-at-a-time share to "
        "non-linearity.\n\n"
        "| metric | group | one at a time | regression |\n|---|---|---|---|\n";
    for (size_t m = 0; m < nm; ++m) {
      if (!s.metrics[m].listed) continue;
      ojson o = ojson::object();
      for (size_t g = 0; g < groups.size(); ++g) {
        o[groups[g]] = {{"one_at_a_time", J(oat[m][g])}, {"regression", J(reg_share[m][g])}};
        md += fmt::format("| {} | {} | {} | {} |\n", s.metrics[m].name, groups[g], G(oat[m][g]),
                          G(reg_share[m][g]));
      }
      jo[s.metrics[m].name] = o;
    }
    sum["sensitivity_share"] = jo;
  }
  WriteFileAtomic((dir / "summary.json").string(), JsonText(sum, 2) + "\n");
  WriteFileAtomic((dir / "summary.md").string(), md);

  WriteFileAtomic((dir / "convergence.csv").string(), conv);
}

}  // namespace decel::io
