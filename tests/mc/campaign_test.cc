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

}  // namespace
}  // namespace decel::io
