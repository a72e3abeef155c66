// Event-based metrics in one pass (HistorySink::Event): a quantity at an event and peaks and
// minima between events, for events on an output time (the row is already written and no second
// one follows) and off it, checked against the case's own history written by decel replay.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "decel/io/campaign.h"
#include "decel/mc/metric_sink.h"

namespace decel::io {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ls(line);
  for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

// A point mass falling from rest; RK4 on a 5 ms grid with rows every 5 ms. `on_grid` fires at
// 10 ms (an output time), `off_grid` at 12.3 ms, `late` at 20 ms (an output time); each sets a
// new mass, so a row before or after the action is told apart by the mass.
const char* kDeck = R"yaml(
name: event_rows
planet: {catalog: earth}
bodies:
  - name: probe
    type: point_mass
    mass: 10 kg
    initial: {latitude: 10 deg, longitude: 20 deg, altitude: 1 km, velocity_ned: [0 m/s, 0 m/s, 0 m/s]}
events:
  - {name: on_grid, when: {time: 0.01 s}, actions: [{set_mass_properties: {body: probe, mass: 5 kg}}]}
  - {name: off_grid, when: {time: 0.0123 s}, actions: [{set_mass_properties: {body: probe, mass: 4 kg}}]}
  - {name: late, when: {time: 0.02 s}, actions: [{set_mass_properties: {body: probe, mass: 3 kg}}]}
end_time: 0.03 s
output: {interval: 0.005 s}
integrator: {method: rk4, step: 0.005 s}
monte_carlo:
  runs: 3
  seed: 5
  bootstrap: 0
  dispersions:
    - path: bodies[0].mass
      normal: {mean: 10 kg, sigma: 1 kg}
  metrics:
    - {name: m_on, at_event: {event: on_grid, quantity: probe.mass_kg}}
    - {name: alt_on, at_event: {event: on_grid, quantity: probe.altitude_m}}
    - {name: m_off, at_event: {event: off_grid, quantity: probe.mass_kg}}
    - {name: alt_off, at_event: {event: off_grid, quantity: probe.altitude_m}}
    - {name: alt_late, at_event: {event: late, quantity: probe.altitude_m}}
    - {name: m_min_on_late, minimum: probe.mass_kg, from: on_grid, to: late}
    - {name: m_peak_on_late, peak: probe.mass_kg, from: on_grid, to: late}
    - {name: m_peak_off, peak: probe.mass_kg, from: off_grid}
    - {name: m_peak_late, peak: probe.mass_kg, from: late}
    - {name: alt_max_on_off, peak: probe.altitude_m, from: on_grid, to: off_grid}
    - {name: alt_min_on_off, minimum: probe.altitude_m, from: on_grid, to: off_grid}
    - {name: alt_min_to_late, minimum: probe.altitude_m, to: late}
    - {name: m_final, final: probe.mass_kg}
)yaml";

TEST(EventMetrics, EventsOnAndOffTheOutputGridInOnePass) {
  const fs::path dir = fs::path(::testing::TempDir()) / "mc_event_rows";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "deck.yaml") << kDeck;
  const Campaign c = LoadCampaign((dir / "deck.yaml").string());
  CampaignOptions o;
  o.out_dir = (dir / "out").string();
  o.threads = 1;
  RunCampaign(c, o);
  for (uint64_t k = 0; k < 3; ++k) {
    fs::path rd = dir / "r";
    rd += std::to_string(k);
    const auto [fresh, on_file] = ReplayCase(o.out_dir, k, rd.string());
    ASSERT_EQ(fresh, on_file);
    // The case's history: rows by time text, columns by name.
    std::ifstream h(rd / "history.csv");
    std::string line;
    std::getline(h, line);
    const auto cols = Split(line);
    std::map<std::string, std::vector<std::string>> rows;
    std::map<std::string, int> count;
    while (std::getline(h, line)) {
      auto f = Split(line);
      ++count[f[0]];
      rows[f[0]] = f;
    }
    auto at = [&](const std::string& t, const std::string& col) {
      const size_t j = static_cast<size_t>(std::find(cols.begin(), cols.end(), col) - cols.begin());
      EXPECT_LT(j, cols.size()) << col;
      EXPECT_EQ(count[t], 1) << "one row at t = " << t;
      return rows.at(t).at(j);
    };
    std::string body = on_file;
    if (!body.empty()) body.pop_back();
    const auto rec = Split(body);
    // case,seed,status,reason,mass, then the 13 metrics in deck order.
    ASSERT_EQ(rec.size(), 5u + 13u) << on_file;
    const std::string mass = rec[4];
    auto metric = [&](size_t i) { return rec[5 + i]; };
    EXPECT_EQ(metric(0), mass);  // the row at 10 ms is before the action
    EXPECT_EQ(metric(0), at("0.01", "probe.mass_kg"));
    EXPECT_EQ(metric(1), at("0.01", "probe.altitude_m"));
    EXPECT_EQ(metric(2), "5");  // at 12.3 ms: after on_grid, before off_grid
    EXPECT_EQ(metric(3), at("0.0123", "probe.altitude_m"));
    EXPECT_EQ(metric(4), at("0.02", "probe.altitude_m"));
    EXPECT_EQ(metric(5), "4");  // rows 10 … 20 ms: m, 5, 4, 4 (20 ms: before)
    EXPECT_EQ(metric(6), mass);
    EXPECT_EQ(metric(7), "5");  // from 12.3 ms: 5, 4, 4, 3, 3
    EXPECT_EQ(metric(8), "4");  // from 20 ms: 4 (before the action), 3
    // Falling from rest, so the window's first row is its highest and its last its lowest.
    EXPECT_EQ(metric(9), at("0.01", "probe.altitude_m"));
    EXPECT_EQ(metric(10), at("0.0123", "probe.altitude_m"));
    EXPECT_EQ(metric(11), at("0.02", "probe.altitude_m"));
    EXPECT_EQ(metric(12), "3");
    EXPECT_LT(std::stod(metric(4)), std::stod(metric(3)));
  }
}

// The sink alone, in the order the run calls it when an event falls on a row already written:
// Row(t), Event(t), then the next row at a later time.
TEST(EventMetrics, EventOnAWrittenRowUsesThatRow) {
  std::vector<mc::MetricDef> defs(3);
  defs[0] = {"x_at", mc::MetricKind::kAtEvent, "x", "e", "", "", "", ""};
  defs[1] = {"x_peak_to", mc::MetricKind::kPeak, "x", "", "", "", "e", ""};
  defs[2] = {"x_min_from", mc::MetricKind::kMinimum, "x", "", "", "e", "", ""};
  mc::MetricSink s(defs);
  s.Reset();
  s.Begin({"time_s", "x"});
  const double r0[] = {0.0, 1.0}, r1[] = {1.0, 7.0}, r2[] = {2.0, 3.0}, r3[] = {3.0, 9.0};
  s.Row(r0, 2);
  s.Row(r1, 2);
  s.Event("e", 1.0);  // no second row at t = 1
  s.Row(r2, 2);
  s.Row(r3, 2);
  const auto v = s.Values(sim::RunResult{});
  EXPECT_EQ(v[0], 7.0);
  EXPECT_EQ(v[1], 7.0);  // rows 0 … 1
  EXPECT_EQ(v[2], 3.0);  // rows 1 … 3
  // An event off the written rows takes the next row.
  s.Reset();
  s.Begin({"time_s", "x"});
  s.Row(r0, 2);
  s.Event("e", 0.5);
  const double mid[] = {0.5, -2.0};
  s.Row(mid, 2);
  s.Row(r1, 2);
  const auto w = s.Values(sim::RunResult{});
  EXPECT_EQ(w[0], -2.0);
  EXPECT_EQ(w[1], 1.0);
  EXPECT_EQ(w[2], -2.0);
}

// A quantity at a time (kAtTime): rows of x = 3t + 1 every 1 s. At an output time the row's
// value; between rows the linear interpolation, exact for a linear x; after an event the delay
// counts from the event's time; an instant after the last row is undefined; a longitude is
// interpolated the short way across ±180°; a checkpoint's state restores the pending value.
TEST(EventMetrics, AtTimeInterpolatesBetweenRows) {
  auto at = [](const char* name, const char* q, double time, const char* after = "") {
    mc::MetricDef d;
    d.name = name;
    d.kind = mc::MetricKind::kAtTime;
    d.quantity = q;
    d.time = time;
    d.event = after;
    return d;
  };
  const std::vector<mc::MetricDef> defs = {at("x_2", "x", 2.0),
                                           at("x_2p5", "x", 2.5),
                                           at("x_e", "x", 0.7, "e"),
                                           at("x_late", "x", 7.5),
                                           at("lon_a", "v.longitude_deg", 0.25),
                                           at("lon_b", "v.longitude_deg", 0.75),
                                           at("x_e0", "x", 0.0, "e")};
  mc::MetricSink s(defs);
  s.Reset();
  s.Begin({"time_s", "x", "v.longitude_deg"});
  auto row = [&](double t, double lon) {
    const double r[] = {t, 3.0 * t + 1.0, lon};
    s.Row(r, 3);
  };
  row(0.0, 179.5);
  row(1.0, -179.5);
  s.Event("e", 1.3);  // off the rows: the delay counts from 1.3 s
  row(1.3, -179.2);
  row(2.0, -179.0);
  row(3.0, -178.0);
  const auto v = s.Values(sim::RunResult{});
  EXPECT_EQ(v[0], 7.0);                     // the row at 2 s
  EXPECT_DOUBLE_EQ(v[1], 8.5);              // 3·2.5 + 1 between the rows at 2 and 3 s
  EXPECT_DOUBLE_EQ(v[2], 3.0 * 2.0 + 1.0);  // 1.3 + 0.7 = 2 s
  EXPECT_TRUE(std::isnan(v[3]));            // after the last row
  EXPECT_DOUBLE_EQ(v[4], 179.75);           // a quarter of the 1° step across ±180°
  EXPECT_DOUBLE_EQ(v[5], -179.75);
  EXPECT_DOUBLE_EQ(v[6], 3.0 * 1.3 + 1.0);  // zero delay: the event's row

  // Checkpoint in the middle (after the row at 2 s): the restored sink finishes the same.
  s.Reset();
  s.Begin({"time_s", "x", "v.longitude_deg"});
  row(0.0, 0.0);
  row(1.0, 0.0);
  s.Event("e", 1.3);
  row(1.3, 0.0);
  row(2.0, 0.0);
  std::vector<std::vector<double>> saved;
  for (size_t i = 0; i < defs.size(); ++i) saved.push_back(s.SaveState(i));
  mc::MetricSink r(defs);
  r.Reset();
  r.Begin({"time_s", "x", "v.longitude_deg"});
  for (size_t i = 0; i < defs.size(); ++i) r.RestoreState(i, saved[i]);
  r.SkipNextRow();
  const double again[] = {2.0, 7.0, 0.0}, next[] = {3.0, 10.0, 0.0};
  r.Row(again, 3);
  r.Row(next, 3);
  const auto w = r.Values(sim::RunResult{});
  EXPECT_EQ(w[0], 7.0);
  EXPECT_DOUBLE_EQ(w[1], 8.5);
  EXPECT_DOUBLE_EQ(w[2], 7.0);
}

}  // namespace
}  // namespace decel::io
