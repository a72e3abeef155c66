// decel study (docs/studies.md) against known answers: the drag area that gives a stated
// steady descent rate, CdS = 2mg/(ρv²), found by the optimiser on a constant-density,
// flat-planet deck; response surfaces of responses that are exactly linear in the inputs; a
// campaign study whose statistics move exactly with the input; the same study.csv bytes on 1
// and 2 threads; and bad input: a located error, exit status 2, nothing written.
#include "decel/io/study.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/files.h"

namespace decel::io {
namespace {
namespace fs = std::filesystem;
using test_support::ColumnIndex;
using test_support::ReadCsvRows;
using test_support::ReadFile;
using test_support::UniqueTempDir;
using test_support::WriteFile;

constexpr double kG = 9.80665;
const std::string kDir = std::string(DECEL_SOURCE_DIR) + "/tests/io/study/";

struct Cli {
  int status = -1;
  std::string out, err;
};

Cli Decel(const std::string& args, const fs::path& scratch) {
  const fs::path so = scratch / "stdout.txt", se = scratch / "stderr.txt";
  const std::string cmd =
      std::string(DECEL_BINARY) + " " + args + " >" + so.string() + " 2>" + se.string();
  const int s = std::system(cmd.c_str());
  return {WIFEXITED(s) ? WEXITSTATUS(s) : -1, ReadFile(so), ReadFile(se)};
}

double Cell(const std::string& s) { return s.empty() ? std::nan("") : std::stod(s); }

TEST(Study, FindsTheDragAreaOfAStatedDescentRate) {
  const fs::path dir = UniqueTempDir("decel_study_");
  const Cli r = Decel(
      "study " + kDir + "descent_rate.yaml -o " + (dir / "out").string() + " --threads 2 -q", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const double m = 100.0, rho = 1.2, v = 6.0;
  const double cds = 2.0 * m * kG / (rho * v * v);  // 45.40116 m^2
  const auto sum = nlohmann::json::parse(ReadFile(dir / "out" / "summary.json"));
  const auto& opt = sum["optimum"];
  EXPECT_EQ(opt["status"], "converged") << sum["optimization"]["message"];
  const double found = opt["inputs"]["parachutes[0].stages[0].drag_area"];
  EXPECT_NEAR(found, cds, 1e-5 * cds);  // stated tolerance: 10 ppm
  EXPECT_NEAR(opt["objective"].get<double>(), found, 0.0);
  EXPECT_NEAR(opt["constraints"]["rate_m_s <= 6 m/s"]["value"].get<double>(), v, 1e-6);
  EXPECT_TRUE(opt["constraints"]["rate_m_s <= 6 m/s"]["satisfied"].get<bool>());
  // The run's steady-descent metric (docs/outputs.md: within about 0.5 % of v_e).
  EXPECT_NEAR(opt["metrics"]["steady_rate_m_s"].get<double>(), v, 0.01 * v);

  // study.csv: 5 design rows at the levels 10, 22.5, 35, 47.5, 60 m^2, each with the closed-
  // form rate, then one row per evaluation.
  const auto rows = ReadCsvRows(dir / "out" / "study.csv");
  ASSERT_GE(rows.size(), 7u);
  const auto& h = rows[0];
  const size_t in = ColumnIndex(h, "parachutes[0].stages[0].drag_area_m2"),
               rate = ColumnIndex(h, "rate_m_s"), phase = ColumnIndex(h, "phase"),
               feasible = ColumnIndex(h, "feasible");
  const double levels[] = {10.0, 22.5, 35.0, 47.5, 60.0};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(rows[i + 1][phase], "design");
    EXPECT_EQ(rows[i + 1][ColumnIndex(h, "kind")], "level");
    EXPECT_EQ(rows[i + 1][ColumnIndex(h, "status")], "completed");
    EXPECT_DOUBLE_EQ(Cell(rows[i + 1][in]), levels[i]);
    EXPECT_NEAR(Cell(rows[i + 1][rate]), std::sqrt(2 * m * kG / (rho * levels[i])), 1e-7);
    EXPECT_EQ(rows[i + 1][feasible], levels[i] >= cds ? "1" : "0");
  }
  const int evaluations = sum["optimization"]["evaluations"];
  EXPECT_EQ(rows.size(), 1u + 5u + static_cast<size_t>(evaluations));
  for (size_t i = 6; i < rows.size(); ++i) EXPECT_EQ(rows[i][phase], "optimize");
  EXPECT_NE(r.out.find("converged"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

// The final altitude h0 − v0 T − g T²/2 and rate v0 + g T are linear in (h0, v0): the fitted
// quadratic has R² = 1, the coefficients 1, −T (altitude) and 0, 1 (rate), no curvature, and
// the main effects are the coefficients times the ranges.
TEST(Study, ResponseSurfaceOfALinearResponse) {
  const fs::path dir = UniqueTempDir("decel_study_");
  StudyOptions o;
  o.out_dir = (dir / "out").string();
  const Study st = LoadStudy(kDir + "vacuum_drop.yaml");
  EXPECT_TRUE(st.plan.bound) << st.plan.Describe();
  const StudyOutcome r = RunStudy(st, o);
  EXPECT_EQ(r.design_points, 4u + 4u + 2u);
  const auto sum = nlohmann::json::parse(ReadFile(dir / "out" / "summary.json"));
  EXPECT_NEAR(sum["design"]["alpha"].get<double>(), std::sqrt(2.0), 1e-15);
  const double T = 2.0;
  const auto& alt = sum["response_surfaces"]["final_altitude_m"];
  EXPECT_EQ(alt["model"], "quadratic");
  EXPECT_NEAR(alt["r2"].get<double>(), 1.0, 1e-12);
  const auto& c = alt["coefficients"];
  EXPECT_NEAR(c["intercept"].get<double>(), -kG * T * T / 2, 1e-8);
  EXPECT_NEAR(c["linear"]["bodies[0].initial.altitude"].get<double>(), 1.0, 1e-11);
  EXPECT_NEAR(c["linear"]["bodies[0].initial.speed"].get<double>(), -T, 1e-10);
  EXPECT_NEAR(c["quadratic"]["bodies[0].initial.speed"].get<double>(), 0.0, 1e-11);
  EXPECT_NEAR(
      c["interaction"]["bodies[0].initial.altitude * bodies[0].initial.speed"].get<double>(), 0.0,
      1e-12);
  // Main effects: from z = −1 to +1, i.e. over the whole range: 200 m and −T·20 m/s.
  EXPECT_NEAR(alt["main_effects"]["bodies[0].initial.altitude"].get<double>(), 200.0, 1e-8);
  EXPECT_NEAR(alt["main_effects"]["bodies[0].initial.speed"].get<double>(), -40.0, 1e-8);
  const auto& rate = sum["response_surfaces"]["final_rate_m_s"]["coefficients"];
  EXPECT_NEAR(rate["intercept"].get<double>(), kG * T, 1e-9);
  EXPECT_NEAR(rate["linear"]["bodies[0].initial.speed"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(rate["linear"]["bodies[0].initial.altitude"].get<double>(), 0.0, 1e-12);
  // The axial points lie outside the bounds (circumscribed): v0 = 15 ± √2·10 m/s.
  const auto rows = ReadCsvRows(dir / "out" / "study.csv");
  ASSERT_EQ(rows.size(), 11u);
  const size_t v0 = ColumnIndex(rows[0], "bodies[0].initial.speed_m_s");
  EXPECT_NEAR(Cell(rows[7][v0]), 15.0 - std::sqrt(2.0) * 10.0, 1e-12);
  EXPECT_EQ(rows[7][ColumnIndex(rows[0], "kind")], "axial");
  fs::remove_all(dir);
}

// Each point a campaign of the deck's 16 cases with the deck's seed: the same draws at every
// point, so the mean and the 10th percentile of the final altitude move by exactly −T·Δv0 and
// the optimiser's answer is the lowest speed.
TEST(Study, CampaignStatisticsPerPoint) {
  const fs::path dir = UniqueTempDir("decel_study_");
  const Cli r = Decel(
      "study " + kDir + "vacuum_campaign.yaml -o " + (dir / "out").string() + " --threads 2 -q",
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = ReadCsvRows(dir / "out" / "study.csv");
  const auto& h = rows[0];
  const size_t mean = ColumnIndex(h, "final_altitude_mean_m"),
               p10 = ColumnIndex(h, "final_altitude_p10_m"),
               pass = ColumnIndex(h, "final_altitude_pass_rate"),
               failed = ColumnIndex(h, "failed_cases");
  ASSERT_GE(rows.size(), 4u);
  for (size_t i = 2; i <= 3; ++i) {
    EXPECT_NEAR(Cell(rows[i][mean]) - Cell(rows[1][mean]), -2.0 * 10.0 * double(i - 1), 1e-9);
    EXPECT_NEAR(Cell(rows[i][p10]) - Cell(rows[1][p10]), -2.0 * 10.0 * double(i - 1), 1e-9);
    EXPECT_LE(Cell(rows[i][pass]), Cell(rows[i - 1][pass]));
    EXPECT_EQ(rows[i][failed], "0");
  }
  // The mean of 16 uniform start altitudes in [950, 1050] m, less 5 m/s·2 s and g T²/2.
  EXPECT_NEAR(Cell(rows[1][mean]), 1000.0 - 10.0 - kG * 2.0, 30.0);
  const auto sum = nlohmann::json::parse(ReadFile(dir / "out" / "summary.json"));
  EXPECT_NEAR(sum["optimum"]["inputs"]["bodies[0].initial.speed"].get<double>(), 5.0, 1e-3);
  EXPECT_EQ(sum["campaign"]["runs"], 16);
  fs::remove_all(dir);
}

// No feasible point: 1 m/s needs CdS = 1634 m^2, beyond the 60 m^2 bound. The study runs, the
// optimum's status is failed with the least-violating point (the bound), and decel exits 1.
TEST(Study, InfeasibleOptimisationFails) {
  const fs::path dir = UniqueTempDir("decel_study_");
  std::string text = ReadFile(kDir + "descent_rate.yaml");
  const std::string from = "at_most: 6 m/s";
  text.replace(text.find(from), from.size(), "at_most: 1 m/s");
  WriteFile(dir / "deck.yaml", text);
  const Cli r =
      Decel("study " + (dir / "deck.yaml").string() + " -q -o " + (dir / "out").string(), dir);
  EXPECT_EQ(r.status, 1) << r.err;
  const auto sum = nlohmann::json::parse(ReadFile(dir / "out" / "summary.json"));
  EXPECT_EQ(sum["optimum"]["status"], "failed");
  EXPECT_FALSE(sum["optimum"]["feasible"].get<bool>());
  EXPECT_NEAR(sum["optimum"]["inputs"]["parachutes[0].stages[0].drag_area"].get<double>(), 60.0,
              1e-6);
  EXPECT_NE(sum["optimization"]["message"].get<std::string>().find("no feasible point"),
            std::string::npos);
  fs::remove_all(dir);
}

// The same deck gives the same study.csv bytes on 1 and 2 threads.
TEST(Study, SameBytesForAnyThreadCount) {
  const fs::path dir = UniqueTempDir("decel_study_");
  for (const char* deck : {"vacuum_drop.yaml", "descent_rate.yaml"}) {
    const Cli a = Decel(
        std::string("study ") + kDir + deck + " -q --threads 1 -o " + (dir / "t1").string(), dir);
    const Cli b = Decel(
        std::string("study ") + kDir + deck + " -q --threads 2 -o " + (dir / "t2").string(), dir);
    ASSERT_EQ(a.status, 0) << a.err;
    ASSERT_EQ(b.status, 0) << b.err;
    const std::string csv = ReadFile(dir / "t1" / "study.csv");
    EXPECT_FALSE(csv.empty());
    EXPECT_EQ(csv, ReadFile(dir / "t2" / "study.csv")) << deck;
  }
  fs::remove_all(dir);
}

// Bad input: each is a located error (FILE:LINE:COL), exit status 2, and nothing is written.
TEST(Study, BadInputIsLocatedAndWritesNothing) {
  const std::string base = ReadFile(kDir + "vacuum_drop.yaml");
  const std::string descent = ReadFile(kDir + "descent_rate.yaml");
  struct Case {
    std::string from, to, message;
    const std::string* deck = nullptr;
  };
  const Case cases[] = {
      {"run_metric: main.steady_descent_rate_m_s", "run_metric: main.steady_rate_m_s",
       "no run metric 'main.steady_rate_m_s'", &descent},
      {"metric: rate, at_most: 6 m/s", "metric: rate, at_most: 6 kg", "kg", &descent},
      {"path: bodies[0].initial.altitude\n", "path: bodies[0].initial.altitudes\n",
       "no input 'bodies[0].initial.altitudes'"},
      {"max: 1100 m", "max: 800 m", "max must be greater than min"},
      {"min: 5 m/s", "min: 5", "unit"},
      {"design: {type: central_composite, alpha: rotatable, center_points: 2}",
       "optimize: {algorithm: simplex, minimize: final_rate}", "expected one of: cobyla"},
      {"design: {type: central_composite, alpha: rotatable, center_points: 2}",
       "design: {type: box_behnken}", "at least 3 inputs"},
  };
  for (const Case& c : cases) {
    const fs::path dir = UniqueTempDir("decel_study_bad_");
    std::string text = c.deck ? *c.deck : base;
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    const fs::path deck = dir / "bad.yaml";
    WriteFile(deck, text);
    // The line of the change: its 1-based number in the deck.
    const int line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    const Cli r = Decel("study " + deck.string() + " -o " + (dir / "out").string(), dir);
    EXPECT_EQ(r.status, 2) << c.to << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(deck.string() + ":" + std::to_string(line) + ":"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << c.to;
    // decel check finds the same problem.
    const Cli chk = Decel("check " + deck.string(), dir);
    EXPECT_EQ(chk.status, 2) << c.to;
    fs::remove_all(dir);
  }
  // A deck without a study section.
  const fs::path dir = UniqueTempDir("decel_study_bad_");
  const Cli r = Decel("study " + std::string(DECEL_SOURCE_DIR) +
                          "/examples/dcldyn/mortar_drogue.yaml -o " + (dir / "out").string(),
                      dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no study section"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// What a study holds before its first run is bounded (the mutation fuzz; docs/studies.md
// "Limits"), each as one located error: a study's campaign has at most 1e6 runs (2^30 threw
// std::bad_alloc after study.csv was begun: a slot per case); the response surface's
// least-squares fit at most 1e8 cells and 1e11 points x terms^2 (Box-Behnken on 300 inputs:
// 179,400 points and 45,451 terms, 65 GB); a repeated input or metric is one error, not one per
// earlier copy (300 copies of an input gave 44,850).
TEST(Study, DesignsAndCampaignsAreBoundedBeforeAnythingRuns) {
  auto load_errors = [](const std::string& text) {
    const fs::path dir = UniqueTempDir("decel_study_bounds_");
    WriteFile(dir / "bad.yaml", text);
    std::string msg = "no error";
    size_t n = 0;
    try {
      LoadStudy((dir / "bad.yaml").string());
    } catch (const InputError& e) {
      msg = e.diagnostics().Format();
      n = e.diagnostics().size();
    }
    fs::remove_all(dir);
    return std::make_pair(n, msg);
  };
  // The campaign study with 1e6 + 1 runs: at monte_carlo.runs (line 27 of the deck).
  std::string text = ReadFile(kDir + "vacuum_campaign.yaml");
  text.replace(text.find("runs: 16"), 8, "runs: 1000001");
  auto [n, msg] = load_errors(text);
  EXPECT_EQ(n, 1u) << msg;
  EXPECT_NE(msg.find("bad.yaml:27:9: error: monte_carlo.runs: a study runs the campaign at every "
                     "point and keeps its cases' metrics: at most 1000000 runs"),
            std::string::npos)
      << msg;
  // 300 inputs, the thresholds of 300 events, on Box-Behnken (at design.type) and on a
  // 100-point Latin hypercube (allowed: 100 points determine no surface of 300 inputs).
  std::string events, inputs;
  for (int k = 0; k < 300; ++k) {
    events += "  - {name: e" + std::to_string(k) + ", when: {altitude_below: " + std::to_string(k) +
              " m}, body: probe, actions: [terminate]}\n";
    inputs += "    - {path: \"events[" + std::to_string(k) +
              "].when.altitude_below\", min: " + std::to_string(k) +
              " m, max: " + std::to_string(k + 1) + " m}\n";
  }
  const std::string base = ReadFile(kDir + "vacuum_drop.yaml");
  std::string many = base.substr(0, base.find("study:"));
  many += "events:\n" + events + "study:\n  inputs:\n" + inputs +
          "  metrics:\n    - {name: final_altitude, final: probe.altitude_m}\n  design: ";
  std::tie(n, msg) = load_errors(many + "{type: box_behnken}\n");
  EXPECT_EQ(n, 1u) << msg.substr(0, 2000);
  EXPECT_NE(msg.find("error: study.design.type: 179401 points on 300 inputs are too many for "
                     "the response surfaces (a 45451-term least-squares fit"),
            std::string::npos)
      << msg.substr(0, 2000);
  std::tie(n, msg) = load_errors(many + "{type: latin_hypercube, points: 100}\n");
  EXPECT_EQ(n, 0u) << msg.substr(0, 2000);
  // 14 inputs on 1e6 Latin-hypercube points: a 120-term quadratic, 1.2e8 cells (at points).
  std::string fourteen =
      base.substr(0, base.find("study:")) + "events:\n" + events + "study:\n  inputs:\n";
  for (int k = 0; k < 14; ++k) {
    fourteen += "    - {path: \"events[" + std::to_string(k) +
                "].when.altitude_below\", min: " + std::to_string(k) +
                " m, max: " + std::to_string(k + 1) + " m}\n";
  }
  fourteen += "  metrics:\n    - {name: final_altitude, final: probe.altitude_m}\n  design: ";
  std::tie(n, msg) = load_errors(fourteen + "{type: latin_hypercube, points: 1000000}\n");
  EXPECT_EQ(n, 1u) << msg;
  EXPECT_NE(msg.find("error: study.design.points: 1000000 points on 14 inputs are too many"),
            std::string::npos)
      << msg;
  std::tie(n, msg) = load_errors(fourteen + "{type: latin_hypercube, points: 100000}\n");
  EXPECT_EQ(n, 0u) << msg;
  // An input three times and a metric three times: two errors each.
  text = base;
  const std::string input =
      "    - path: bodies[0].initial.speed\n      min: 5 m/s\n      max: 25 m/s\n";
  text.replace(text.find(input), input.size(), input + input + input);
  const std::string metric = "    - {name: final_rate, final: probe.v_down_m_s}\n";
  text.replace(text.find(metric), metric.size(), metric + metric + metric);
  std::tie(n, msg) = load_errors(text);
  EXPECT_EQ(n, 4u) << msg;
}

}  // namespace
}  // namespace decel::io
