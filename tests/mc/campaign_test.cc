// Campaign execution: identical bytes across thread counts and shards merged, resume after an
// interruption mid-line, a requirement pass rate against an exact probability, and deck errors.
#include "decel/io/campaign.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/files.h"

namespace decel::io {
namespace {
namespace fs = std::filesystem;

// A point mass whose mass is dispersed and passed straight through as a metric.
const char* kDeck = R"yaml(
name: passthrough
planet: {catalog: earth}
bodies:
  - name: probe
    type: point_mass
    mass: 10 kg
    initial: {latitude: 10 deg, longitude: 20 deg, altitude: 1 km, velocity_ned: [0 m/s, 0 m/s, 0 m/s]}
end_time: 0.01 s
output: {interval: 0.005 s}
integrator: {method: rk4, step: 0.005 s}
monte_carlo:
  runs: RUNS
  seed: 99
  sampling: SAMPLING
  bootstrap: 50
  dispersions:
    - path: bodies[0].mass
      normal: {mean: 10 kg, sigma: 1 kg}
      group: mass
    - path: bodies[0].initial.altitude
      uniform: {min: 900 m, max: 1100 m}
      group: initial_state
  metrics:
    - {name: mass, peak: probe.mass_kg}
    - {name: start_altitude, peak: probe.altitude_m}
  requirements:
    - {metric: mass, below: 11 kg, percentile: 99}
)yaml";

std::string DeckText(int runs, const char* sampling = "monte_carlo") {
  std::string text = kDeck;
  text.replace(text.find("RUNS"), 4, std::to_string(runs));
  text.replace(text.find("SAMPLING"), 8, sampling);
  return text;
}

// Loads `text` as dir/bad.yaml, which must fail: the InputError's diagnostics.
Diagnostics LoadBadCampaign(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << text;
  try {
    LoadCampaign((dir / "bad.yaml").string());
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "expected InputError";
  return {};
}

fs::path WriteDeck(const std::string& name, int runs, const char* sampling = "monte_carlo") {
  const std::string text = DeckText(runs, sampling);
  const fs::path dir = fs::path(::testing::TempDir()) / ("mc_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "deck.yaml") << text;
  return dir;
}

CampaignOptions Opt(const fs::path& out, int threads) {
  CampaignOptions o;
  o.out_dir = out.string();
  o.threads = threads;
  return o;
}

TEST(Campaign, SameBytesForOneOrTwoThreadsAndForMergedShards) {
  const fs::path dir = WriteDeck("det", 60, "latin_hypercube");
  const Campaign c = LoadCampaign((dir / "deck.yaml").string());
  RunCampaign(c, Opt(dir / "t1", 1));
  RunCampaign(c, Opt(dir / "t2", 2));
  for (uint64_t k = 0; k < 3; ++k) {
    CampaignOptions o = Opt(dir / ("s" + std::to_string(k)), 2);
    o.shard_index = k;
    o.shard_count = 3;
    RunCampaign(c, o);
  }
  MergeShards({(dir / "s2").string(), (dir / "s0").string(), (dir / "s1").string()},
              (dir / "merged").string());
  for (const char* f :
       {"cases.csv", "summary.json", "summary.md", "convergence.csv", "manifest.json"}) {
    const std::string one = test_support::ReadFile(dir / "t1" / f);
    ASSERT_FALSE(one.empty()) << f;
    EXPECT_EQ(one, test_support::ReadFile(dir / "t2" / f)) << f;
    EXPECT_EQ(one, test_support::ReadFile(dir / "merged" / f)) << f;
  }
  // A missing shard is refused.
  EXPECT_THROW(MergeShards({(dir / "s0").string(), (dir / "s1").string()}, (dir / "bad").string()),
               std::runtime_error);
}

TEST(Campaign, ResumeAfterAnInterruptionMidLine) {
  const fs::path dir = WriteDeck("resume", 40);
  const Campaign c = LoadCampaign((dir / "deck.yaml").string());
  RunCampaign(c, Opt(dir / "clean", 2));
  RunCampaign(c, Opt(dir / "cut", 2));
  // Simulate a kill: keep 17 records and half of the 18th line, and no reports.
  const std::string full = test_support::ReadFile(dir / "cut" / "cases.csv");
  size_t pos = 0;
  for (int i = 0; i < 18; ++i) pos = full.find('\n', pos) + 1;
  fs::resize_file(dir / "cut" / "cases.csv", pos + 25);
  fs::remove(dir / "cut" / "summary.json");
  CampaignOptions o = Opt(dir / "cut", 2);
  o.resume = true;
  const CampaignOutcome r = RunCampaign(c, o);
  EXPECT_EQ(r.skipped, 17u);
  EXPECT_EQ(r.run, 23u);
  EXPECT_EQ(r.records, 40u);
  EXPECT_EQ(test_support::ReadFile(dir / "cut" / "cases.csv"),
            test_support::ReadFile(dir / "clean" / "cases.csv"));
  EXPECT_EQ(test_support::ReadFile(dir / "cut" / "summary.json"),
            test_support::ReadFile(dir / "clean" / "summary.json"));
  // Resuming a finished campaign runs nothing; another campaign's folder is refused.
  EXPECT_EQ(RunCampaign(c, o).run, 0u);
  CampaignOptions other = o;
  other.seed = 5;
  EXPECT_THROW(RunCampaign(c, other), std::runtime_error);
}

// mass ~ Normal(10 kg, 1 kg): P(mass < 11 kg) = Φ(1) = 0.841345; N = 3000 gives a binomial
// standard error √(p(1−p)/N) = 0.667 %.
TEST(Campaign, RequirementPassRateMatchesTheExactProbability) {
  const fs::path dir = WriteDeck("rate", 3000);
  const Campaign c = LoadCampaign((dir / "deck.yaml").string());
  RunCampaign(c, Opt(dir / "out", 2));
  const std::string s = test_support::ReadFile(dir / "out" / "summary.json");
  const size_t at = s.find("\"percent_meeting\": ");
  ASSERT_NE(at, std::string::npos);
  const double pct = std::stod(s.substr(at + 19));
  const double se = 100.0 * std::sqrt(0.841345 * (1 - 0.841345) / 3000);
  EXPECT_NEAR(pct, 84.1345, 3 * se);
  // The metric is the draw itself: the recorded input equals the metric in every case.
  std::istringstream in(test_support::ReadFile(dir / "out" / "cases.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "case,seed,status,reason,bodies[0].mass_kg,bodies[0].initial.altitude_m,"
            "mass_kg,start_altitude_m");
  std::getline(in, line);
  std::vector<std::string> f;
  std::stringstream ls(line.substr(line.rfind('"') + 2));
  for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0], f[2]);
  // The altitude goes through geodetic → planet-fixed → geodetic (exact to < 1e-9 m).
  EXPECT_NEAR(std::stod(f[1]), std::stod(f[3]), 1e-9);
}

TEST(Campaign, ReplayReproducesTheRecord) {
  const fs::path dir = WriteDeck("replay", 12);
  const Campaign c = LoadCampaign((dir / "deck.yaml").string());
  RunCampaign(c, Opt(dir / "out", 2));
  const auto [fresh, on_file] = ReplayCase((dir / "out").string(), 7, (dir / "r7").string());
  EXPECT_EQ(fresh, on_file);
  EXPECT_TRUE(fs::exists(dir / "r7" / "history.csv"));
}

TEST(Campaign, BadPathsAndUnitsAreDeckErrorsWithLocations) {
  std::string text = DeckText(5);
  text.replace(text.find("path: bodies[0].mass"), 20, "path: bodies[0].mas");
  text.replace(text.find("max: 1100 m"), 11, "max: 1100 s");
  auto line_of = [&](const std::string& what) {
    return 1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find(what)), '\n');
  };
  const std::string at_path = "bad.yaml:" + std::to_string(line_of("bodies[0].mas")) + ":";
  const std::string at_unit = "bad.yaml:" + std::to_string(line_of("1100 s")) + ":";
  const std::string msg =
      LoadBadCampaign(fs::path(::testing::TempDir()) / "mc_errors", text).Format();
  EXPECT_NE(msg.find(at_path), std::string::npos) << msg;
  EXPECT_NE(msg.find("no input 'bodies[0].mas' in the deck"), std::string::npos) << msg;
  EXPECT_NE(msg.find(at_unit), std::string::npos) << msg;
  EXPECT_NE(msg.find("max"), std::string::npos) << msg;
}

// One mistake, one error: a dispersion of a path that is not in the deck does not also report
// its distribution's keys as unknown, and a truncated normal's sigma with a wrong unit is not
// also reported as "sigma > 0" missing.
TEST(Campaign, EachMistakeIsReportedOnce) {
  std::string text = DeckText(5);
  text.replace(text.find("path: bodies[0].mass"), 20, "path: bodies[0].mas");
  text.replace(text.find("uniform: {min: 900 m, max: 1100 m}"), 34,
               "normal: {sigma: 5 deg}\n      truncate: {min: 900 m, max: 1100 m}");
  const Diagnostics d = LoadBadCampaign(fs::path(::testing::TempDir()) / "mc_errors_once", text);
  const std::string msg = d.Format();
  EXPECT_EQ(d.size(), 2u) << msg;
  EXPECT_NE(msg.find("no input 'bodies[0].mas' in the deck"), std::string::npos) << msg;
  EXPECT_NE(msg.find("normal.sigma: incompatible unit 'deg'"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("unknown key"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("needs sigma > 0"), std::string::npos) << msg;
}

// Nothing is allocated per case before the first case runs beyond what the limits bound
// (docs/monte_carlo.md "Limits"): `runs` above 1e8 is located at the key; Latin hypercube
// strata (4 bytes a case and input) at most 1e8; a `--runs` override out of range is refused
// before the output folder is made (1e12 runs threw std::bad_alloc from the resume bitmap
// after making it, and 2^64 - 1 crashed).
TEST(Campaign, RunCountsAreBounded) {
  const fs::path dir = fs::path(::testing::TempDir()) / "mc_run_bounds";
  std::string msg = LoadBadCampaign(dir, DeckText(100000001)).Format();
  EXPECT_NE(msg.find("bad.yaml:13:9: error: monte_carlo.runs: value 100000001 is out of range"),
            std::string::npos)
      << msg;
  // Two sampled inputs: 5e7 runs are 1e8 strata (allowed), 5e7 + 1 are not.
  EXPECT_NO_THROW(
      LoadCampaign((WriteDeck("lhs_ok", 50000000, "latin_hypercube") / "deck.yaml").string()));
  msg = LoadBadCampaign(dir, DeckText(50000001, "latin_hypercube")).Format();
  EXPECT_NE(msg.find("bad.yaml:13:9: error: monte_carlo.runs: latin_hypercube keeps a stratum per "
                     "case and input: 50000001 runs x 2 inputs is more than 100000000"),
            std::string::npos)
      << msg;
  const fs::path deck = WriteDeck("run_bounds", 5) / "deck.yaml";
  const Campaign c = LoadCampaign(deck.string());
  for (uint64_t runs : {uint64_t{0}, uint64_t{100000001}, uint64_t{1000000000000}, ~uint64_t{0}}) {
    CampaignOptions o = Opt(dir / "out", 1);
    o.runs = runs;
    fs::remove_all(dir / "out");
    EXPECT_THROW(RunCampaign(c, o), std::runtime_error) << runs;
    EXPECT_FALSE(fs::exists(dir / "out")) << runs;
    EXPECT_NE(RunCountProblem(c.spec, runs), "") << runs;
  }
  EXPECT_EQ(RunCountProblem(c.spec, 100000000), "");
}

// A path belongs to one correlation set, once: in two sets, or twice in one, it is a located
// error at the path (it was refused only when the campaign started: "an input belongs to two
// correlation sets or does not exist", unlocated, after the output folder was written).
TEST(Campaign, APathInTwoCorrelationSetsIsLocated) {
  std::string text = DeckText(5);
  text.replace(
      text.find("  metrics:"), 0,
      "  correlations:\n"
      "    - {paths: [\"bodies[0].mass\", \"bodies[0].initial.altitude\"], "
      "coefficient: 0.5}\n"
      "    - {paths: [\"bodies[0].initial.altitude\", \"bodies[0].mass\"], "
      "coefficient: -0.5}\n"
      "    - {paths: [\"bodies[0].mass\", \"bodies[0].mass\"], matrix: [[1, 0], [0, 1]]}\n");
  const Diagnostics d = LoadBadCampaign(fs::path(::testing::TempDir()) / "mc_corr_twice", text);
  const std::string msg = d.Format();
  EXPECT_EQ(d.size(), 4u) << msg;
  for (const char* want : {"bad.yaml:26:16: error: monte_carlo.correlations[1].paths[0]: "
                           "'bodies[0].initial.altitude' is already in correlations[0]",
                           "bad.yaml:26:46: error: monte_carlo.correlations[1].paths[1]: "
                           "'bodies[0].mass' is already in correlations[0]",
                           "bad.yaml:27:16: error: monte_carlo.correlations[2].paths[0]: "
                           "'bodies[0].mass' is already in correlations[0]",
                           "bad.yaml:27:34: error: monte_carlo.correlations[2].paths[1]: "
                           "'bodies[0].mass' is already in correlations[0]"}) {
    EXPECT_NE(msg.find(want), std::string::npos) << want << "\n" << msg;
  }
  // Twice in one set (and in no other).
  text = DeckText(5);
  text.replace(text.find("  metrics:"), 0,
               "  correlations:\n"
               "    - {paths: [\"bodies[0].mass\", \"bodies[0].mass\"], coefficient: 0.5}\n");
  const std::string msg2 =
      LoadBadCampaign(fs::path(::testing::TempDir()) / "mc_corr_twice", text).Format();
  EXPECT_NE(msg2.find("bad.yaml:25:34: error: monte_carlo.correlations[0].paths[1]: "
                      "'bodies[0].mass' is listed twice in this "
                      "correlation set"),
            std::string::npos)
      << msg2;
}

// An ensemble of an empty file list is a located error (every case indexed the empty list:
// a segmentation fault in the first case, after the folder was written).
TEST(Campaign, AnEnsembleOfNoFilesIsLocated) {
  std::string text = DeckText(5);
  text.replace(text.find("    - path: bodies[0].initial.altitude"), 0,
               "    - {path: name, ensemble: {files: []}}\n");
  const Diagnostics d = LoadBadCampaign(fs::path(::testing::TempDir()) / "mc_no_files", text);
  const std::string msg = d.Format();
  EXPECT_EQ(d.size(), 1u) << msg;
  EXPECT_NE(msg.find("bad.yaml:21:38: error: monte_carlo.dispersions[1].ensemble.files: an "
                     "ensemble needs at least one file"),
            std::string::npos)
      << msg;
}

// A footprint region that bounds nothing is one located error: a box whose bounds are
// reversed or equal, a polygon without area or with crossing edges (a figure eight), more than
// 1000 polygon points (edges are checked pairwise), an origin at or beyond a pole. Each was
// accepted (91 deg gave an origin of 91 deg; a figure eight counted by the even-odd rule).
TEST(Campaign, AFootprintRegionMustBoundSomething) {
  std::string big = "[";
  for (int k = 0; k < 1001; ++k) {
    const double a = 2 * 3.141592653589793 * k / 1001;
    big += (k ? ", [" : "[") + std::to_string(1000 * std::cos(a)) + " m, " +
           std::to_string(1000 * std::sin(a)) + " m]";
  }
  big += "]";
  const std::pair<std::string, std::string> cases[] = {
      {"box: {east: [10 km, -10 km], north: [-5 km, 5 km]}",
       "footprint.box.east: expected [min, max] with min < max"},
      {"box: {east: [-10 km, 10 km], north: [5 km, 5 km]}",
       "footprint.box.north: expected [min, max] with min < max"},
      {"polygon: [[0 m, 0 m], [1 m, 1 m], [2 m, 2 m]]",
       "footprint.polygon: the polygon has no area"},
      {"polygon: [[0 m, 0 m], [0 m, 0 m], [0 m, 0 m], [0 m, 0 m]]",
       "footprint.polygon: the polygon has no area"},
      {"polygon: [[0 m, 0 m], [1 km, 1 km], [1 km, 0 m], [0 m, 1 km]]",
       "footprint.polygon: the polygon's edges 0 and 2 cross"},
      {"polygon: " + big, "footprint.polygon: 1001 points: a footprint polygon has at most 1000"},
      {"polygon: [[0 m, 0 m], [1 km, 0 m], [0 m, 1 km]], origin: {latitude: 91 deg, longitude: 0 "
       "deg}",
       "footprint.origin.latitude: value"},
      {"polygon: [[0 m, 0 m], [1 km, 0 m], [0 m, 1 km]], origin: {latitude: -90 deg, longitude: 0 "
       "deg}",
       "footprint.origin.latitude: the origin must be off the poles"},
      {"polygon: [[0 m, 0 m], [1 km, 0 m], [0 m, 1 s]]",
       "footprint.polygon[2][1]: incompatible unit 's'"},
  };
  for (const auto& [region, message] : cases) {
    std::string text = DeckText(5);
    text.replace(text.find("  requirements:"), 0,
                 "    - {name: lat, final: probe.latitude_deg}\n"
                 "    - {name: lon, final: probe.longitude_deg}\n");
    text += "  footprint: {latitude: lat, longitude: lon, " + region + "}\n";
    const Diagnostics d = LoadBadCampaign(fs::path(::testing::TempDir()) / "mc_region", text);
    const std::string msg = d.Format();
    EXPECT_EQ(d.size(), 1u) << region << "\n" << msg;
    EXPECT_NE(msg.find("bad.yaml:31:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("error: monte_carlo." + message), std::string::npos) << msg;
  }
}

// A path dispersed four times is three errors, one at each later copy (one per earlier copy
// gave 6 here, and 499,500 for 1000 copies: 9 s and 60 MB of messages).
TEST(Campaign, ARepeatedDispersionIsOneErrorPerCopy) {
  std::string text = DeckText(5);
  const std::string item = "    - path: bodies[0].mass\n      normal: {mean: 10 kg, sigma: 1 kg}\n";
  text.replace(text.find(item), item.size(), item + item + item + item);
  const std::string metric = "    - {name: mass, peak: probe.mass_kg}\n";
  text.replace(text.find(metric), metric.size(), metric + metric + metric);
  const Diagnostics d = LoadBadCampaign(fs::path(::testing::TempDir()) / "mc_repeated", text);
  const std::string msg = d.Format();
  EXPECT_EQ(d.size(), 5u) << msg;
  for (int line : {20, 22, 24}) {
    EXPECT_NE(
        msg.find("bad.yaml:" + std::to_string(line) + ":13: error: monte_carlo.dispersions[" +
                 std::to_string((line - 18) / 2) + "].path: 'bodies[0].mass' is dispersed twice"),
        std::string::npos)
        << msg;
  }
}

}  // namespace
}  // namespace decel::io
