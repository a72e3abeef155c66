// The campaign footprint about the mean landing point when the points straddle the ±180°
// meridian: the mean point lies between them (near 180°), not on the far side of the planet,
// and the ellipse is centred on it. Points dispersed uniformly in longitude over 179.9°–180.1°
// on the equator of a sphere: the mean point is at 180° (±0.01°), the centre within 0.2 km,
// and the east–west standard deviation is R·(0.2°/√12) (the uniform's), against 1 % here; the
// longitude metric's own statistics and regression see the same continuous spread.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "decel/core/diagnostics.h"
#include "decel/io/campaign.h"
#include "support/files.h"

namespace decel::io {
namespace {
namespace fs = std::filesystem;

// A 10 kg point mass at 1 km over a non-rotating sphere of radius 6371 km, at rest, at
// longitude LON (the decks below replace it).
const std::string kSphereProbe = R"yaml(
planet: {catalog: earth, shape: sphere, radius: 6371 km, rotation: false}
bodies:
  - name: probe
    type: point_mass
    mass: 10 kg
    initial: {latitude: 0 deg, longitude: LON, altitude: 1 km, velocity_ned: [0 m/s, 0 m/s, 0 m/s]}
)yaml";

std::string SphereDeck(const std::string& name, const std::string& lon, const std::string& rest) {
  std::string d = kSphereProbe;
  d.replace(d.find("LON"), 3, lon);
  return "name: " + name + d + rest;
}

const std::string kDeck = SphereDeck("antimeridian", "180 deg", R"yaml(
end_time: 0.01 s
output: {interval: 0.005 s}
integrator: {method: rk4, step: 0.005 s}
monte_carlo:
  runs: 400
  seed: 5
  sampling: latin_hypercube
  bootstrap: 0
  dispersions:
    - path: bodies[0].initial.longitude
      uniform: {min: 179.9 deg, max: 180.1 deg}
  metrics:
    - {name: lat, final: probe.latitude_deg}
    - {name: lon, final: probe.longitude_deg}
  footprint: {latitude: lat, longitude: lon}
)yaml");

// Runs the campaign of `deck` (2 threads) in `dir` (DIR/out) and returns its summary.json.
nlohmann::json RunAndReport(const std::string& deck, const fs::path& dir) {
  std::ofstream(dir / "deck.yaml") << deck;
  const Campaign c = LoadCampaign((dir / "deck.yaml").string());
  CampaignOptions o;
  o.out_dir = (dir / "out").string();
  o.threads = 2;
  RunCampaign(c, o);
  WriteReports(c, o.out_dir);
  return nlohmann::json::parse(test_support::ReadFile(dir / "out" / "summary.json"));
}

TEST(FootprintReport, MeanPointOfPointsAcrossTheAntimeridian) {
  const auto j = RunAndReport(kDeck, test_support::UniqueTempDir("decel_footprint_report_"));
  const auto& f = j.at("footprint");
  const double lon0 = f.at("origin_longitude_deg").get<double>();
  EXPECT_NEAR(std::abs(lon0), 180.0, 0.01);
  EXPECT_NEAR(f.at("origin_latitude_deg").get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(f.at("center_east_m").get<double>(), 0.0, 200.0);
  const double sigma = 6371.0e3 * (0.2 * std::numbers::pi / 180.0) / std::sqrt(12.0);
  EXPECT_NEAR(f.at("sigma_east_m").get<double>(), sigma, 0.01 * sigma);
  // The longitude metric's statistics and sensitivities are taken on its unwrapped values: its
  // standard deviation is the uniform's 0.2°/√12, not ~180°, and it is linear in the dispersed
  // start longitude (R² = 1), not scrambled by the jump at ±180°.
  const auto& lon = j.at("metrics").at("lon");
  EXPECT_NEAR(lon.at("std").get<double>(), 0.2 / std::sqrt(12.0), 0.01 * 0.2 / std::sqrt(12.0));
  EXPECT_NEAR(std::abs(lon.at("mean").get<double>()), 180.0, 0.01);
  EXPECT_NEAR(j.at("regression_sensitivity").at("lon").at("r_squared").get<double>(), 1.0, 1e-6);
}

// The footprint through time (campaign `footprint.through_time`) against a closed form: point
// masses on a non-rotating sphere without air, launched horizontally from 1 km with north and
// east velocities drawn uniformly (east spread 3× the north's, Latin hypercube). At time t the
// ground track is (v_e, v_n)·t·R/(R + h) (h within 0.5 km of 1 km over 10 s: 1e-4 of the
// scale), so the 95 % ellipse has semi-axes √χ²₂(0.95)·σ·t·R/(R + h) with σ the uniform's
// (max − min)/√12, its major axis east (clock angle 90°), the east group carries the major
// axis's variance and the north group the minor's. Rows every 1 s; 2.5 s and 7.5 s fall
// between rows (interpolated: exact for the linear horizontal motion), 12.5 s after the
// runs end (no points).
const std::string kThroughTimeDeck = SphereDeck("through_time", "10 deg", R"yaml(
end_time: 10 s
output: {interval: 1 s}
integrator: {method: rk4, step: 0.01 s}
monte_carlo:
  runs: 400
  seed: 11
  sampling: latin_hypercube
  bootstrap: 0
  dispersions:
    - {path: "bodies[0].initial.velocity_ned[0]", uniform: {min: -10 m/s, max: 10 m/s}, group: north}
    - {path: "bodies[0].initial.velocity_ned[1]", uniform: {min: -30 m/s, max: 30 m/s}, group: east}
  metrics:
    - {name: lat, final: probe.latitude_deg}
    - {name: lon, final: probe.longitude_deg}
  footprint:
    latitude: lat
    longitude: lon
    through_time: {from: 0 s, to: 12.5 s, step: 2.5 s}
)yaml");

TEST(FootprintThroughTime, EllipseAndSharesOfAStraightLineSpread) {
  const fs::path dir = test_support::UniqueTempDir("decel_footprint_time_");
  std::ofstream(dir / "deck.yaml") << kThroughTimeDeck;
  const Campaign c = LoadCampaign((dir / "deck.yaml").string());
  // Six instants, two generated metrics each, kept out of the metric tables.
  ASSERT_EQ(c.spec.metrics.size(), 2u + 12u);
  EXPECT_FALSE(c.spec.metrics[2].listed);
  const auto j = RunAndReport(kThroughTimeDeck, dir);
  EXPECT_FALSE(j.at("metrics").contains("footprint_t2.5s.latitude"));
  const auto& rows = j.at("footprint_through_time").at("rows");
  ASSERT_EQ(rows.size(), 6u);
  const double chi = std::sqrt(-2.0 * std::log(0.05));
  const double sigma_e = 60.0 / std::sqrt(12.0), sigma_n = 20.0 / std::sqrt(12.0);
  const double scale = 6371.0 / 6372.0;
  // t = 0: every case at the same point.
  EXPECT_EQ(rows[0].at("points").get<int>(), 400);
  EXPECT_NEAR(rows[0].at("semi_major_m").get<double>(), 0.0, 1e-6);
  EXPECT_TRUE(rows[0].at("first_order_major").at("east").is_null());
  for (size_t k = 1; k <= 4; ++k) {
    const auto& r = rows[k];
    const double t = 2.5 * static_cast<double>(k);
    SCOPED_TRACE(t);
    EXPECT_EQ(r.at("time_s").get<double>(), t);
    EXPECT_EQ(r.at("points").get<int>(), 400);
    EXPECT_NEAR(r.at("semi_major_m").get<double>(), chi * sigma_e * t * scale,
                0.01 * chi * sigma_e * t);
    EXPECT_NEAR(r.at("semi_minor_m").get<double>(), chi * sigma_n * t * scale,
                0.02 * chi * sigma_n * t);
    EXPECT_NEAR(r.at("clock_angle_deg").get<double>(), 90.0, 2.0);
    EXPECT_GT(r.at("first_order_major").at("east").get<double>(), 0.97);
    EXPECT_LT(r.at("first_order_major").at("north").get<double>(), 0.03);
    EXPECT_GT(r.at("first_order_minor").at("north").get<double>(), 0.9);
    EXPECT_LT(r.at("first_order_minor").at("east").get<double>(), 0.1);
  }
  // After the runs' end (10 s): no point, no ellipse.
  EXPECT_EQ(rows[5].at("points").get<int>(), 0);
  EXPECT_TRUE(rows[5].at("semi_major_m").is_null());
  EXPECT_TRUE(fs::exists(dir / "out" / "footprint_through_time.csv"));
}

// Only the east speed dispersed: every point lies on the east-west line, the minor axis is
// round-off (below 1e-6 of the major) and has no shares; the major axis is all the east group's.
TEST(FootprintThroughTime, AnAxisOfRoundOffHasNoShares) {
  std::string deck = kThroughTimeDeck;
  const std::string north =
      "    - {path: \"bodies[0].initial.velocity_ned[0]\", uniform: {min: -10 m/s, max: 10 m/s}, "
      "group: north}\n";
  ASSERT_NE(deck.find(north), std::string::npos);
  deck.erase(deck.find(north), north.size());
  const auto j = RunAndReport(deck, test_support::UniqueTempDir("decel_footprint_time_line_"));
  const auto& r = j.at("footprint_through_time").at("rows").at(4);  // 10 s
  EXPECT_LT(r.at("semi_minor_m").get<double>(), 1e-6 * r.at("semi_major_m").get<double>());
  EXPECT_TRUE(r.at("first_order_minor").at("east").is_null());
  EXPECT_GT(r.at("first_order_major").at("east").get<double>(), 0.99);
}

// Bad `through_time` entries are located errors, and nothing is run.
TEST(FootprintThroughTime, BadEntriesAreLocatedErrors) {
  const std::string base = kThroughTimeDeck;
  const std::string good = "through_time: {from: 0 s, to: 12.5 s, step: 2.5 s}";
  const std::pair<std::string, std::string> cases[] = {
      {"through_time: {from: 5 s, to: 1 s, step: 1 s}", "expected `to` at or after `from`"},
      {"through_time: {from: 0 s, to: 1000 s, step: 1 s}", "at most 200"},
      {"through_time: {from: 0 s, to: 10 s, step: 0 s}", "step"},
      {"through_time: {from: 0 s, to: 10 m, step: 1 s}", "to"},
      {"through_time: {from: 0 s, to: 10 s, step: 1 s, after: nothing}", "no event named"}};
  for (const auto& [entry, message] : cases) {
    SCOPED_TRACE(entry);
    std::string deck = base;
    deck.replace(deck.find(good), good.size(), entry);
    const fs::path dir = test_support::UniqueTempDir("decel_footprint_time_bad_");
    std::ofstream(dir / "deck.yaml") << deck;
    try {
      (void)LoadCampaign((dir / "deck.yaml").string());
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("deck.yaml:"), std::string::npos) << what;
      EXPECT_NE(what.find(message), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace decel::io
