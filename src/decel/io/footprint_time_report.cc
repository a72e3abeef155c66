#include "decel/io/footprint_time_report.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "decel/io/csv.h"
#include "decel/io/outputs.h"
#include "decel/mc/first_order.h"
#include "decel/mc/footprint.h"
#include "decel/mc/statistics.h"

namespace decel::io {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double CellValue(const std::string& s) {
  if (s.empty()) return kNaN;
  return ParseNumber(s).value_or(kNaN);
}
ojson Json(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }
std::string Short(double v) { return std::isfinite(v) ? fmt::format("{:.3g}", v) : "—"; }

// The columns of one cases.csv the section needs: the dispersed inputs (x[i][case]) and the
// generated latitude and longitude at each instant (lat[k][case], lon[k][case]).
struct Columns {
  std::vector<std::vector<double>> x, lat, lon;
  size_t n = 0;
};

Columns ReadColumns(const fs::path& path, const CampaignSpec& s, bool inputs) {
  const Footprint& fp = *s.footprint;
  const size_t nd = s.dispersions.size(), nf = 4 + nd + s.metrics.size();
  const size_t nt = fp.times.size();
  Columns c;
  c.x.resize(inputs ? nd : 0);
  c.lat.resize(nt);
  c.lon.resize(nt);
  CsvReader in(path.string(), {.quotes = true});
  CsvRecord r;
  in.Next(&r);  // the header
  while (in.Next(&r)) {
    if (r.cells.size() != nf) continue;
    ++c.n;
    for (size_t i = 0; i < c.x.size(); ++i) c.x[i].push_back(CellValue(r.cells[4 + i].text));
    for (size_t k = 0; k < nt; ++k) {
      c.lat[k].push_back(CellValue(r.cells[4 + nd + fp.time_latitude[k]].text));
      c.lon[k].push_back(CellValue(r.cells[4 + nd + fp.time_longitude[k]].text));
    }
  }
  return c;
}

// Sample variance (n − 1) of the finite values; NaN with fewer than 2.
double Variance(const std::vector<double>& v) {
  const mc::MetricStatistics st = mc::Describe(v, 0, 0);
  return st.n > 1 ? st.std_dev * st.std_dev : kNaN;
}

// The projections of a campaign's positions at instant k on the axes (unit vectors in
// east/north) of the full campaign's ellipse at that instant, about `frame`'s origin.
void Project(const Columns& c, size_t k, const mc::TangentFrame& frame, double sin_c, double cos_c,
             std::vector<double>* major, std::vector<double>* minor) {
  major->assign(c.n, kNaN);
  minor->assign(c.n, kNaN);
  for (size_t j = 0; j < c.n; ++j) {
    if (!std::isfinite(c.lat[k][j]) || !std::isfinite(c.lon[k][j])) continue;
    const auto [e, n] = frame.EastNorth(c.lat[k][j], c.lon[k][j]);
    (*major)[j] = e * sin_c + n * cos_c;
    (*minor)[j] = e * cos_c - n * sin_c;
  }
}
}  // namespace

void WriteFootprintThroughTime(const Campaign& c, const fs::path& dir, ojson* summary,
                               std::string* md) {
  const CampaignSpec& s = c.spec;
  if (!s.footprint || s.footprint->times.empty()) return;
  const Footprint& fp = *s.footprint;
  const env::Planet& planet = c.model->system.environment().planet;
  const std::vector<std::string> groups = s.Groups();
  const size_t nd = s.dispersions.size(), ng = groups.size(), nt = fp.times.size();
  std::vector<size_t> group_of(nd);
  std::vector<char> categorical(nd);
  for (size_t i = 0; i < nd; ++i) {
    const Dispersion& d = s.dispersions[i];
    const std::string g = d.group.empty() ? "ungrouped" : d.group;
    group_of[i] = static_cast<size_t>(std::find(groups.begin(), groups.end(), g) - groups.begin());
    categorical[i] = d.mode == DispersionMode::kEnsemble || d.mode == DispersionMode::kText ||
                     !d.numeric_choices.empty();
  }
  const Columns full = ReadColumns(dir / "cases.csv", s, true);
  // One group at a time (decel mc --sensitivity), where it ran.
  std::vector<std::optional<Columns>> oat(ng);
  bool any_oat = false;
  for (size_t g = 0; g < ng; ++g) {
    const fs::path gc = dir / "sensitivity" / groups[g] / "cases.csv";
    if (!fs::exists(gc)) continue;
    oat[g] = ReadColumns(gc, s, false);
    any_oat = true;
  }

  ojson rows = ojson::array();
  std::string csv = "time_s,points,semi_major_m,semi_minor_m,clock_angle_deg";
  for (const char* axis : {"major", "minor"}) {
    for (const auto& g : groups) csv += fmt::format(",first_order_{}.{}", axis, g);
  }
  if (any_oat) {
    for (const char* axis : {"major", "minor"}) {
      for (const auto& g : groups) csv += fmt::format(",one_at_a_time_{}.{}", axis, g);
    }
  }
  csv += "\n";
  std::string table = "| time [s] | points | semi-major [km] | semi-minor [km] | clock [deg] |";
  std::string rule = "|---|---|---|---|---|";
  for (const auto& g : groups) {
    table += fmt::format(" {} |", g);
    rule += "---|";
  }
  table += "\n" + rule + "\n";

  std::vector<double> east, north, major, minor, gmajor, gminor;
  for (size_t k = 0; k < nt; ++k) {
    mc::MeanPoint mean;
    for (size_t j = 0; j < full.n; ++j) {
      if (std::isfinite(full.lat[k][j]) && std::isfinite(full.lon[k][j]))
        mean.Add(full.lat[k][j], full.lon[k][j]);
    }
    const size_t count = mean.count();
    const double lat0 = mean.latitude_deg(), lon0 = mean.longitude_deg();
    const mc::TangentFrame frame(planet, lat0, lon0);
    east.clear();
    north.clear();
    for (size_t j = 0; j < full.n; ++j) {
      if (!std::isfinite(full.lat[k][j]) || !std::isfinite(full.lon[k][j])) continue;
      const auto [e, n] = frame.EastNorth(full.lat[k][j], full.lon[k][j]);
      east.push_back(e);
      north.push_back(n);
    }
    mc::Ellipse el;
    el.n = east.size();
    const bool enough = east.size() >= 3;
    if (enough) el = mc::ConfidenceEllipse(east, north, 0.95);
    const double clock = el.clock_angle_deg * std::numbers::pi / 180.0;
    Project(full, k, frame, std::sin(clock), std::cos(clock), &major, &minor);
    // First-order shares of each axis by group (a group without a usable index: null).
    std::vector<double> fo[2] = {std::vector<double>(ng, 0.0), std::vector<double>(ng, 0.0)};
    std::vector<char> fo_ok[2] = {std::vector<char>(ng, 0), std::vector<char>(ng, 0)};
    for (size_t i = 0; i < nd && enough; ++i) {
      for (int a = 0; a < 2; ++a) {
        const mc::FirstOrderResult f =
            mc::FirstOrderIndex(full.x[i], a == 0 ? major : minor, categorical[i] != 0);
        if (!f.ok) continue;
        fo[a][group_of[i]] += f.index;
        fo_ok[a][group_of[i]] = 1;
      }
    }
    std::vector<double> one[2] = {std::vector<double>(ng, kNaN), std::vector<double>(ng, kNaN)};
    const double var_full[2] = {Variance(major), Variance(minor)};
    for (size_t g = 0; g < ng && enough; ++g) {
      if (!oat[g]) continue;
      Project(*oat[g], k, frame, std::sin(clock), std::cos(clock), &gmajor, &gminor);
      for (int a = 0; a < 2; ++a) {
        const double v = Variance(a == 0 ? gmajor : gminor);
        if (var_full[a] > 0.0) one[a][g] = v / var_full[a];
      }
    }
    // An axis shorter than 1e-6 of the other is round-off (every point on one line): its
    // variance has no shares.
    const bool axis_ok[2] = {el.semi_major > 0.0,
                             el.semi_minor > 1e-6 * el.semi_major && el.semi_minor > 0.0};
    for (int a = 0; a < 2; ++a) {
      if (axis_ok[a]) continue;
      fo_ok[a].assign(ng, 0);
      one[a].assign(ng, kNaN);
    }
    auto share = [&](int a, size_t g) { return fo_ok[a][g] ? fo[a][g] : kNaN; };
    ojson row = {{"time_s", fp.times[k]},
                 {"points", el.n},
                 {"origin_latitude_deg", count ? Json(lat0) : ojson(nullptr)},
                 {"origin_longitude_deg", count ? Json(lon0) : ojson(nullptr)},
                 {"semi_major_m", enough ? Json(el.semi_major) : ojson(nullptr)},
                 {"semi_minor_m", enough ? Json(el.semi_minor) : ojson(nullptr)},
                 {"clock_angle_deg", enough ? Json(el.clock_angle_deg) : ojson(nullptr)}};
    for (int a = 0; a < 2; ++a) {
      ojson o = ojson::object(), p = ojson::object();
      for (size_t g = 0; g < ng; ++g) {
        o[groups[g]] = Json(share(a, g));
        p[groups[g]] = Json(one[a][g]);
      }
      row[a == 0 ? "first_order_major" : "first_order_minor"] = o;
      if (any_oat) row[a == 0 ? "one_at_a_time_major" : "one_at_a_time_minor"] = p;
    }
    rows.push_back(std::move(row));
    auto num = [](double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); };
    csv += fmt::format("{},{},{},{},{}", fp.times[k], el.n, num(enough ? el.semi_major : kNaN),
                       num(enough ? el.semi_minor : kNaN), num(enough ? el.clock_angle_deg : kNaN));
    for (int a = 0; a < 2; ++a) {
      for (size_t g = 0; g < ng; ++g) csv += fmt::format(",{}", num(share(a, g)));
    }
    if (any_oat) {
      for (int a = 0; a < 2; ++a) {
        for (size_t g = 0; g < ng; ++g) csv += fmt::format(",{}", num(one[a][g]));
      }
    }
    csv += "\n";
    table += fmt::format("| {} | {} | {} | {} | {} |", fp.times[k], el.n,
                         enough ? fmt::format("{:.4g}", el.semi_major / 1000.0) : "—",
                         enough ? fmt::format("{:.4g}", el.semi_minor / 1000.0) : "—",
                         enough ? fmt::format("{:.1f}", el.clock_angle_deg) : "—");
    for (size_t g = 0; g < ng; ++g)
      table += fmt::format(" {} / {} |", Short(share(0, g)), Short(share(1, g)));
    table += "\n";
  }
  ojson names = ojson::array();
  for (size_t k = 0; k < nt; ++k) {
    names.push_back(s.metrics[fp.time_latitude[k]].name);
    names.push_back(s.metrics[fp.time_longitude[k]].name);
  }
  (*summary)["footprint_through_time"] = {
      {"after", fp.times_after.empty() ? ojson(nullptr) : ojson(fp.times_after)},
      {"probability", 0.95},
      {"metrics", names},
      {"rows", rows}};
  *md += fmt::format(
      "\n## Footprint through time\n\nAt each time after {} the positions of the cases still "
      "running, their 95 % ellipse about their mean point, and the first-order share "
      "(Σ ε² over each group's inputs) of the variance along the ellipse's major / minor "
      "axis{}.\n\n",
      fp.times_after.empty() ? "the start" : "`" + fp.times_after + "`",
      any_oat ? " (one-at-a-time shares in summary.json and footprint_through_time.csv)" : "");
  *md += table;
  WriteFileAtomic((dir / "footprint_through_time.csv").string(), csv);
}

}  // namespace decel::io
