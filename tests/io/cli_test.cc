// The command-line contract (docs/outputs.md): exit 0 success, 1 a run failed numerically, 2 bad
// input; a bad deck runs and overwrites nothing; outputs have the documented columns.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {
namespace fs = std::filesystem;

int Exit(const std::string& cmd) {
  const int s = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kBin = DECEL_BINARY;
const std::string kSrc = DECEL_SOURCE_DIR;

TEST(Cli, RunWritesTheDocumentedOutputs) {
  const fs::path out = fs::path(::testing::TempDir()) / "cli_run";
  fs::remove_all(out);
  ASSERT_EQ(Exit(kBin + " run " + kSrc + "/examples/first_drop.yaml -o " + out.string()), 0);
  const std::string header = Read(out / "history.csv").substr(0, 2000);
  for (const char* col : {"time_s,",
                          "probe.altitude_m",
                          "probe.latitude_deg",
                          "probe.longitude_deg",
                          "probe.v_north_m_s",
                          "probe.v_east_m_s",
                          "probe.v_down_m_s",
                          "probe.speed_m_s",
                          "probe.roll_deg",
                          "probe.pitch_deg",
                          "probe.yaw_deg",
                          "probe.p_deg_s",
                          "probe.q_deg_s",
                          "probe.r_deg_s",
                          "probe.mach",
                          "probe.qbar_Pa",
                          "probe.density_kg_m3",
                          "probe.pressure_Pa",
                          "probe.temperature_K",
                          "probe.speed_of_sound_m_s",
                          "probe.gravity_m_s2"}) {
    EXPECT_NE(header.find(col), std::string::npos) << col;
  }
  EXPECT_EQ(header.rfind("time_s,", 0), 0u);
  const std::string summary = Read(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"terminated\""), std::string::npos);
  EXPECT_NE(summary.find("\"wall_time_s\""), std::string::npos);
  EXPECT_NE(summary.find("\"resolved_inputs\""), std::string::npos);
  EXPECT_NE(Read(out / "events.csv").find("ballast_drop,"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "history.csv.tmp"));
}

TEST(Cli, BadDeckExitsTwoAndOverwritesNothing) {
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_bad";
  fs::remove_all(dir);
  fs::create_directories(dir / "out");
  { std::ofstream(dir / "out" / "history.csv") << "precious\n"; }
  { std::ofstream(dir / "bad.yaml") << "bodies: 3\nend_time: 1 parsec\n"; }
  const std::string cmd =
      kBin + " run " + (dir / "bad.yaml").string() + " -o " + (dir / "out").string();
  EXPECT_EQ(Exit(cmd), 2);
  EXPECT_EQ(Read(dir / "out" / "history.csv"), "precious\n");
  EXPECT_EQ(Exit(kBin + " check " + (dir / "bad.yaml").string()), 2);
  // The message names the file, the line and the key.
  const int s = std::system((cmd + " 2>" + (dir / "err.txt").string()).c_str());
  (void)s;
  const std::string err = Read(dir / "err.txt");
  EXPECT_NE(err.find("bad.yaml:2:11: error: end_time: unknown unit 'parsec'"), std::string::npos)
      << err;
  EXPECT_NE(err.find("bad.yaml:1:9: error: bodies: expected a list"), std::string::npos) << err;
}

// Bytes that are not UTF-8 in the deck (the mutation fuzz): a located error before anything is
// run or written (the run went ahead and summary.json, UTF-8 JSON, then failed to write).
TEST(Cli, BytesThatAreNotUtf8) {
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_utf8";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string deck =
      "planet: {shape: flat, gravity: {model: constant, g: 9.8 m/s^2}}\n"
      "atmosphere: {model: us1976}\n"
      "bodies: [{name: ball, type: point_mass, mass: 2 kg, initial: {altitude: 10 m}}]\n"
      "end_time: 1 s\n";
  { std::ofstream(dir / "stray.yaml") << "name: dr\xd2op\n" << deck; }
  const std::string run = kBin + " run " + (dir / "stray.yaml").string() + " -o " +
                          (dir / "out").string() + " 2>" + (dir / "err.txt").string();
  const int s = std::system(run.c_str());
  EXPECT_TRUE(WIFEXITED(s) && WEXITSTATUS(s) == 2);
  EXPECT_NE(Read(dir / "err.txt").find("stray.yaml:1:9: error: byte 0xd2 is not UTF-8 text"),
            std::string::npos)
      << Read(dir / "err.txt");
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// A deck whose file name is not UTF-8 runs, and its summary.json stays valid JSON: the bytes of
// the name that are not UTF-8 are written as U+FFFD.
TEST(Cli, FileNameThatIsNotUtf8) {
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_utf8_name";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream(dir / "dr\xd2op.yaml")
        << "planet: {shape: flat, gravity: {model: constant, g: 9.8 m/s^2}}\n"
           "atmosphere: {model: us1976}\n"
           "bodies: [{name: ball, type: point_mass, mass: 2 kg, initial: {altitude: 10 m}}]\n"
           "end_time: 1 s\n";
  }
  const std::string run = kBin + " run '" + (dir / "dr\xd2op.yaml").string() + "' -o " +
                          (dir / "out").string() + " -q 2>" + (dir / "err.txt").string();
  const int s = std::system(run.c_str());
  EXPECT_TRUE(WIFEXITED(s) && WEXITSTATUS(s) == 0) << Read(dir / "err.txt");
  const std::string summary = Read(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("dr\xef\xbf\xbdop.yaml"), std::string::npos) << summary.substr(0, 300);
  EXPECT_EQ(summary.find("\xd2"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Cli, FailedRunExitsOneWithStatusInSummary) {
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_fail";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream(dir / "unstable.yaml") << R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: exponential, surface_density: 1.2 kg/m^3, scale_height: 1e9 m}
bodies:
  - {name: leaf, type: point_mass, mass: 1 g, reference: {area: 100 m^2}, aero: {CD: 1},
     initial: {altitude: 1e6 m, velocity_ned: [0 m/s, 0 m/s, 100 m/s]}}
integrator: {method: rk4, step: 1 s}
end_time: 1000 s
)yaml";
  }
  EXPECT_EQ(
      Exit(kBin + " run " + (dir / "unstable.yaml").string() + " -o " + (dir / "out").string()), 1);
  const std::string summary = Read(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("non-finite"), std::string::npos) << summary;
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(Exit(kBin), 2);
  EXPECT_EQ(Exit(kBin + " frobnicate"), 2);
  EXPECT_EQ(Exit(kBin + " run"), 2);
  EXPECT_EQ(Exit(kBin + " --help"), 0);
  EXPECT_EQ(Exit(kBin + " run --help"), 0);
}

// Runs cmd and returns what it printed on standard output.
std::string Output(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>/dev/null").c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}

// `decel run` on a campaign deck runs the nominal case and says so; `decel check` lists what
// the deck holds, its own events apart from the implicit ones.
TEST(Cli, CampaignDeckRunsItsNominalCaseAndCheckSaysWhatTheDeckHolds) {
  const fs::path out = fs::path(::testing::TempDir()) / "cli_campaign_nominal";
  fs::remove_all(out);
  const std::string deck = kSrc + "/examples/monte_carlo/first_drop_mc.yaml";
  const std::string run = Output(kBin + " run " + deck + " -o " + out.string());
  EXPECT_NE(run.find("a campaign deck (200 runs): running its nominal case"), std::string::npos)
      << run;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  const std::string check = Output(kBin + " check " + deck);
  EXPECT_NE(check.find(": ok\n  1 body: probe (rigid_6dof)\n  0 parachutes\n"
                       "  1 event of the deck's: ballast_drop\n"
                       "  1 event implicit (element phases: parachutes, air delivery, crew escape; "
                       "ground impact): "
                       "probe.ground_impact\n"),
            std::string::npos)
      << check;
  EXPECT_NE(check.find("campaign: 200 runs, 7 dispersions"), std::string::npos) << check;
}

// The campaign command line (the mutation fuzz of `decel mc`; docs/monte_carlo.md "Limits"):
// `--runs 0` and a count beyond 1e8 are refused before the output folder is made (0 ran the
// deck's 1000 runs, 1e12 threw std::bad_alloc after making the folder, 2^64 - 1 crashed),
// `--threads` is 1 to 1024 (1000 threads aborted under an 8 GB address-space limit; -1 meant
// all cores without a word), and `--seed 0` is a seed (it ran the deck's seed 99).
TEST(Cli, CampaignRunsSeedAndThreadsOnTheCommandLine) {
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_mc_bounds";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "out";
  const std::string mc =
      kBin + " mc " + kSrc + "/tests/mc/trivial_mc.yaml -q -o " + out.string() + " ";
  for (const char* bad :
       {"--runs 0", "--runs 100000001", "--runs 1000000000000", "--runs 18446744073709551615",
        "--threads 0", "--threads -1", "--threads 1025"}) {
    EXPECT_EQ(Exit(mc + bad), 2) << bad;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
  ASSERT_EQ(Exit(mc + "--runs 3 --seed 0 --threads 1"), 0);
  const std::string manifest = Read(out / "manifest.json");
  EXPECT_NE(manifest.find("\"runs\": 3,"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"seed\": 0,"), std::string::npos) << manifest;
}

}  // namespace
