// Winds made in the deck instead of read from per-case files (docs/atmosphere.md, "Winds"):
// the `scale` factor of a table wind, the power-law profile against its closed form, and the
// seeded Gauss-Markov turbulence (`gust`) on it as a campaign draws it: one seed per case, its
// ensemble statistics over seeds checked against the stated sigma and correlation, and the
// same seed giving the same bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "decel/env/gust_model.h"
#include "decel/env/wind_models.h"
#include "decel/io/parse_env.h"

namespace decel::io {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Parsed {
  std::shared_ptr<const env::Wind> wind;
  Diagnostics diag;
};

Parsed ParseDeck(const std::string& yaml, const std::string& dir = ".") {
  Parsed r;
  DeckNode root = LoadDeckText(yaml, "wind.yaml", dir, r.diag);
  MapReader top(&root, &r.diag);
  r.wind = ParseWind(top.Map("wind"));
  ReportUnknownKeys(root, r.diag);
  return r;
}

bool SameBits(const Vec3& a, const Vec3& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

// ---- table scale ----------------------------------------------------------------------------

// v = scale * table, exactly (one multiplication of the interpolated value), inline and CSV.
TEST(TableWindScale, MultipliesTheTableExactly) {
  const std::string table =
      "model: table, altitude: [0 m, 1000 m, 3000 m], north: [0 m/s, 10 m/s, 30 m/s],"
      " east: [5 m/s, 5.3 m/s, -5 m/s], down: [0 m/s, 1 m/s, 0 m/s]";
  const Parsed one = ParseDeck("wind: {" + table + "}\n");
  const Parsed scaled = ParseDeck("wind: {" + table + ", scale: 0.37}\n");
  ASSERT_TRUE(one.diag.empty() && scaled.diag.empty()) << scaled.diag.Format();
  for (double h : {0.0, 123.4, 999.0, 1000.0, 2222.2, 3000.0, 5000.0}) {
    bool out1 = false, out2 = false;
    const Vec3 a = one.wind->VelocityNed(h, 0.0, &out1);
    const Vec3 b = scaled.wind->VelocityNed(h, 0.0, &out2);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(b[i], 0.37 * a[i]) << "h = " << h;
    EXPECT_EQ(out1, out2);
  }
  // Interpolated by hand: at 500 m, north 5, east 5.15, down 0.5; times 0.37.
  const Vec3 mid = scaled.wind->VelocityNed(500.0, 0.0);
  EXPECT_NEAR(mid.x(), 0.37 * 5.0, 1e-14);
  EXPECT_NEAR(mid.y(), 0.37 * 5.15, 1e-14);
  EXPECT_NEAR(mid.z(), 0.37 * 0.5, 1e-14);

  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "decel_table_wind_scale";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "zonal.csv") << "altitude [km], zonal [m/s]\n0, 2\n100, 102\n";
  const Parsed z1 = ParseDeck("wind: {model: table, file: zonal.csv, components: zonal}\n", dir);
  const Parsed z2 = ParseDeck(
      "wind: {model: table, file: zonal.csv, components: zonal, scale: 1.3,\n"
      "       gust: {seed: 3, sigma: 1 m/s, correlation_length: 1 km, top: 10 km}}\n",
      dir);
  ASSERT_TRUE(z1.diag.empty() && z2.diag.empty()) << z2.diag.Format();
  const auto* gust = dynamic_cast<const env::GustWind*>(z2.wind.get());
  ASSERT_NE(gust, nullptr);
  for (double h : {0.0, 5e3, 42e3, 99e3}) {
    // The factor scales the table, not the gust added to it.
    const Vec3 expected = 1.3 * z1.wind->VelocityNed(h, 0.0) + gust->Gust(h);
    EXPECT_TRUE(SameBits(z2.wind->VelocityNed(h, 0.0), expected)) << "h = " << h;
  }
  EXPECT_NEAR(z2.wind->VelocityNed(50e3, 0.0).y() - gust->Gust(50e3).y(), 1.3 * 52.0, 1e-12);
}

TEST(TableWindScale, RejectsANegativeOrDimensionalScale) {
  const std::string table = "model: table, altitude: [0 m, 1 km], north: [1 m/s, 2 m/s], east: ";
  const Parsed neg = ParseDeck("wind: {" + table + "[0 m/s, 0 m/s],\n       scale: -0.1}\n");
  ASSERT_EQ(neg.diag.size(), 1u) << neg.diag.Format();
  EXPECT_EQ(neg.diag.items()[0].path, "wind.scale");
  EXPECT_EQ(neg.diag.items()[0].line, 2);
  const Parsed unit = ParseDeck("wind: {" + table + "[0 m/s, 0 m/s], scale: 2 m/s}\n");
  ASSERT_EQ(unit.diag.size(), 1u) << unit.diag.Format();
  EXPECT_EQ(unit.diag.items()[0].path, "wind.scale");
  EXPECT_THROW((void)env::TableWind({0.0}, {1.0}, {1.0}, {1.0}).WithScale(-1.0),
               std::invalid_argument);
}

// ---- power law ------------------------------------------------------------------------------

// V(h) = V_ref (h/h_ref)^alpha toward psi. With alpha = 1/7, h = h_ref * 2^(+-7) gives exactly
// 2 V_ref and V_ref/2; other heights against the formula; zero at and below the ground.
TEST(PowerLawWind, MeanProfileIsTheClosedForm) {
  const Parsed p = ParseDeck(
      "wind: {model: power_law, speed_at_reference: 6 m/s, reference_altitude: 1000 m,\n"
      "       exponent: 0.14285714285714285, direction_to: 30 deg}\n");
  ASSERT_TRUE(p.diag.empty()) << p.diag.Format();
  EXPECT_EQ(p.wind->name(), "power_law");
  const double c = std::cos(30.0 * kDeg), s = std::sin(30.0 * kDeg);
  auto expect = [&](double h, double speed) {
    bool out = false;
    const Vec3 v = p.wind->VelocityNed(h, 17.0, &out);
    EXPECT_NEAR(v.x(), speed * c, 1e-12 * (1.0 + speed)) << "h = " << h;
    EXPECT_NEAR(v.y(), speed * s, 1e-12 * (1.0 + speed)) << "h = " << h;
    EXPECT_EQ(v.z(), 0.0);
    EXPECT_FALSE(out);
  };
  expect(1000.0, 6.0);
  expect(128000.0, 12.0);       // 2^7 h_ref
  expect(1000.0 / 128.0, 3.0);  // 2^-7 h_ref
  for (double h : {1.0, 10.0, 100.0, 500.0, 2000.0})
    expect(h, 6.0 * std::pow(h / 1000.0, 1.0 / 7.0));
  expect(0.0, 0.0);
  expect(-50.0, 0.0);
  // direction_from is direction_to + 180 deg; the exponent defaults to 1/7.
  const Parsed from = ParseDeck(
      "wind: {model: power_law, speed_at_reference: 6 m/s, reference_altitude: 1 km,\n"
      "       direction_from: 210 deg}\n");
  ASSERT_TRUE(from.diag.empty()) << from.diag.Format();
  for (double h : {10.0, 700.0}) {
    const Vec3 a = p.wind->VelocityNed(h, 0.0), b = from.wind->VelocityNed(h, 0.0);
    EXPECT_NEAR(a.x(), b.x(), 1e-12);
    EXPECT_NEAR(a.y(), b.y(), 1e-12);
  }
  // Toward the east (90 deg): a positive east component only.
  const Parsed east = ParseDeck(
      "wind: {model: power_law, speed_at_reference: 4 m/s, reference_altitude: 10 m,\n"
      "       exponent: 0, direction_to: 90 deg}\n");
  ASSERT_TRUE(east.diag.empty()) << east.diag.Format();
  const Vec3 v = east.wind->VelocityNed(3000.0, 0.0);
  EXPECT_NEAR(v.x(), 0.0, 1e-15);
  EXPECT_EQ(v.y(), 4.0);
}

TEST(PowerLawWind, Diagnostics) {
  const Parsed none = ParseDeck(
      "wind:\n  model: power_law\n  speed_at_reference: 6 m/s\n  reference_altitude: 1 km\n");
  ASSERT_EQ(none.diag.size(), 1u) << none.diag.Format();
  EXPECT_NE(none.diag.items()[0].message.find("direction_to"), std::string::npos);
  EXPECT_EQ(none.diag.items()[0].line, 2);  // located at the section

  const Parsed both = ParseDeck(
      "wind: {model: power_law, speed_at_reference: 6 m/s, reference_altitude: 1 km,\n"
      "       direction_to: 0 deg, direction_from: 180 deg}\n");
  ASSERT_EQ(both.diag.size(), 1u) << both.diag.Format();
  EXPECT_EQ(both.diag.items()[0].path, "wind.direction_from");
  EXPECT_EQ(both.diag.items()[0].line, 2);

  const Parsed bad = ParseDeck(
      "wind:\n  model: power_law\n  speed_at_reference: -1 m/s\n  reference_altitude: 0 m\n"
      "  exponent: -0.1\n  direction_to: 10\n");
  ASSERT_EQ(bad.diag.size(), 4u) << bad.diag.Format();
  EXPECT_EQ(bad.diag.items()[0].path, "wind.speed_at_reference");
  EXPECT_EQ(bad.diag.items()[0].line, 3);
  EXPECT_EQ(bad.diag.items()[1].path, "wind.reference_altitude");
  EXPECT_EQ(bad.diag.items()[2].path, "wind.exponent");
  EXPECT_EQ(bad.diag.items()[3].path, "wind.direction_to");  // an angle needs its unit
  EXPECT_EQ(bad.diag.items()[3].line, 6);

  const Parsed missing = ParseDeck("wind: {model: power_law, direction_to: 0 deg}\n");
  ASSERT_EQ(missing.diag.size(), 2u) << missing.diag.Format();
}

// ---- ground taper ---------------------------------------------------------------------------

// v(h) = min(1, max(h, 0)/H) * v_model(h): linear to zero at the ground, the model above H.
TEST(GroundTaper, LinearToZeroAtTheGround) {
  const std::string shear =
      "model: linear_shear, north: 2 m/s, east: -4 m/s, north_gradient: 0.01 1/s";
  const Parsed plain = ParseDeck("wind: {" + shear + "}\n");
  const Parsed tapered = ParseDeck("wind: {" + shear + ", ground_taper: 200 m}\n");
  ASSERT_TRUE(plain.diag.empty() && tapered.diag.empty()) << tapered.diag.Format();
  for (double h : {-10.0, 0.0, 50.0, 100.0, 199.0, 200.0, 1000.0}) {
    const Vec3 v = tapered.wind->VelocityNed(h, 0.0);
    const double north = 2.0 + 0.01 * h, east = -4.0;
    const double f = h <= 0.0 ? 0.0 : std::min(1.0, h / 200.0);
    EXPECT_NEAR(v.x(), f * north, 1e-14) << h;
    EXPECT_NEAR(v.y(), f * east, 1e-14) << h;
    EXPECT_EQ(v.z(), 0.0);
    if (h >= 200.0) {
      EXPECT_TRUE(SameBits(v, plain.wind->VelocityNed(h, 0.0)));
    }
  }
  EXPECT_EQ(tapered.wind->name(), "linear_shear");
  const Parsed zero = ParseDeck("wind: {" + shear + ",\n       ground_taper: 0 m}\n");
  ASSERT_EQ(zero.diag.size(), 1u) << zero.diag.Format();
  EXPECT_EQ(zero.diag.items()[0].path, "wind.ground_taper");
  EXPECT_EQ(zero.diag.items()[0].line, 2);
  const Parsed unitless = ParseDeck("wind: {" + shear + ", ground_taper: 100}\n");
  ASSERT_EQ(unitless.diag.size(), 1u) << unitless.diag.Format();
}

// ---- turbulence on the power law, one seed per case -------------------------------------------

const char* kAirdrop =
    "wind: {model: power_law, speed_at_reference: 6 m/s, reference_altitude: 1000 m,\n"
    "       direction_to: 0 deg,\n"
    "       gust: {seed: SEED, sigma: 1 m/s, correlation_length: 300 m, top: 1500 m}}\n";

Parsed Airdrop(const std::string& seed) {
  std::string text = kAirdrop;
  text.replace(text.find("SEED"), 4, seed);
  return ParseDeck(text);
}

// The seed is a number whose integer part keys the stream (so a campaign can draw it as a
// uniform number); the same seed gives the same bits, another seed another field, and the
// mean is the power law.
TEST(PowerLawTurbulence, SameSeedSameBits) {
  const Parsed a = Airdrop("123456789"), b = Airdrop("123456789.75"), c = Airdrop("123456790");
  ASSERT_TRUE(a.diag.empty() && b.diag.empty() && c.diag.empty()) << b.diag.Format();
  env::GustParams gp;
  gp.seed = 123456789;
  gp.sigma = 1.0;
  gp.correlation_length = 300.0;
  gp.top = 1500.0;
  env::PowerLawWindParams mp;
  mp.speed_at_reference = 6.0;
  mp.reference_altitude = 1000.0;
  const env::GustWind direct(std::make_shared<const env::PowerLawWind>(mp), gp);
  int differ = 0;
  for (double h = 0.0; h <= 1500.0; h += 37.3) {
    const Vec3 va = a.wind->VelocityNed(h, 0.0);
    EXPECT_TRUE(SameBits(va, b.wind->VelocityNed(h, 0.0))) << h;
    EXPECT_TRUE(SameBits(va, direct.VelocityNed(h, 5.0))) << h;
    differ += va.x() != c.wind->VelocityNed(h, 0.0).x();
    const Vec3 mean = va - direct.Gust(h);
    EXPECT_NEAR(mean.x(), 6.0 * std::pow(h / 1000.0, 1.0 / 7.0), 1e-12);
    EXPECT_NEAR(mean.y(), 0.0, 1e-12);
  }
  EXPECT_GT(differ, 35);  // 41 heights
  const Parsed neg = Airdrop("-1");
  ASSERT_EQ(neg.diag.size(), 1u) << neg.diag.Format();
  EXPECT_EQ(neg.diag.items()[0].path, "wind.gust.seed");
}

// Over 4000 seeds (cases), the turbulence at a height has mean 0 and standard deviation sigma,
// and its values at two heights one correlation length L apart correlate by exp(-1), at the
// grid nodes (L/16 = 18.75 m: 375 m and 675 m are nodes 20 and 36). Seeds k and k+1 are
// uncorrelated. Tolerances at about 4.5 standard errors of N = 4000 samples: mean 1/sqrt(N)
// = 0.016, std 1/sqrt(2N) = 0.011, correlation (1 - r^2)/sqrt(N) = 0.014 (0.016 at r = 0).
TEST(PowerLawTurbulence, EnsembleHasTheStatedSigmaAndCorrelation) {
  const int n = 4000;
  const double h1 = 375.0, h2 = 675.0;
  env::GustParams gp;
  gp.sigma = 1.0;
  gp.correlation_length = 300.0;
  gp.top = 1500.0;
  auto mean_wind = std::make_shared<const env::PowerLawWind>(
      env::PowerLawWindParams{6.0, 1000.0, 1.0 / 7.0, 0.0});
  std::vector<double> a(n), b(n), e(n);
  for (int k = 0; k < n; ++k) {
    gp.seed = 1000003ull * static_cast<uint64_t>(k) + 17;  // as a uniform draw would scatter them
    const env::GustWind w(mean_wind, gp);
    ASSERT_DOUBLE_EQ(w.spacing(), 18.75);
    const Vec3 g1 = w.VelocityNed(h1, 0.0) - mean_wind->VelocityNed(h1, 0.0);
    a[k] = g1.x();
    e[k] = g1.y();
    b[k] = (w.VelocityNed(h2, 0.0) - mean_wind->VelocityNed(h2, 0.0)).x();
  }
  auto mean = [](const std::vector<double>& x) {
    double m = 0.0;
    for (double v : x) m += v;
    return m / static_cast<double>(x.size());
  };
  auto cov = [&](const std::vector<double>& x, const std::vector<double>& y) {
    const double mx = mean(x), my = mean(y);
    double c = 0.0;
    for (size_t i = 0; i < x.size(); ++i) c += (x[i] - mx) * (y[i] - my);
    return c / static_cast<double>(x.size() - 1);
  };
  EXPECT_NEAR(mean(a), 0.0, 0.07);
  EXPECT_NEAR(mean(b), 0.0, 0.07);
  EXPECT_NEAR(std::sqrt(cov(a, a)), 1.0, 0.05);
  EXPECT_NEAR(std::sqrt(cov(b, b)), 1.0, 0.05);
  EXPECT_NEAR(std::sqrt(cov(e, e)), 1.0, 0.05);
  const double r = cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
  EXPECT_NEAR(r, std::exp(-1.0), 0.065);
  // North and east are independent streams; successive seeds are independent fields.
  EXPECT_NEAR(cov(a, e), 0.0, 0.072);
  std::vector<double> a0(a.begin(), a.end() - 1), a1(a.begin() + 1, a.end());
  EXPECT_NEAR(cov(a0, a1), 0.0, 0.072);
}

}  // namespace
}  // namespace decel::io
