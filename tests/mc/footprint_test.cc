// Footprint ellipse against a bivariate normal with known axes; polygon containment; SRC
// regression on a linear model with known coefficients; ordered pool.
#include "decel/mc/footprint.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "decel/mc/case_pool.h"
#include "decel/mc/distributions.h"
#include "decel/mc/random.h"
#include "decel/mc/regression.h"

namespace decel::mc {
namespace {

// Points a·cos θ u1 + b v2 … : principal sigmas 300 m and 100 m, major axis at 30° from north
// towards east. Expected semi-axes √5.991·σ: 734.3 m and 244.8 m; the sample σ of N = 20000
// points has relative standard error 1/√(2N) = 0.5 %.
TEST(Footprint, EllipseOfBivariateNormal) {
  const size_t n = 20000;
  const double th = 30.0 * M_PI / 180.0;
  std::vector<double> e(n), nn(n);
  for (size_t i = 0; i < n; ++i) {
    const double z1 = NormalQuantile(Stream(StreamKey(9, i, 1)).Uniform(0)) * 300.0;
    const double z2 = NormalQuantile(Stream(StreamKey(9, i, 2)).Uniform(0)) * 100.0;
    // Major axis direction (north, east) = (cos θ, sin θ); minor (−sin θ, cos θ).
    nn[i] = 1000.0 + z1 * std::cos(th) - z2 * std::sin(th);
    e[i] = -500.0 + z1 * std::sin(th) + z2 * std::cos(th);
  }
  const Ellipse el = ConfidenceEllipse(e, nn, 0.95);
  const double k = std::sqrt(-2.0 * std::log(0.05));
  EXPECT_NEAR(k, 2.447746830680816, 1e-12);
  EXPECT_NEAR(el.semi_major / (k * 300.0), 1.0, 4 * 0.005 * 1.2);
  EXPECT_NEAR(el.semi_minor / (k * 100.0), 1.0, 4 * 0.005 * 1.5);
  EXPECT_NEAR(el.clock_angle_deg, 30.0, 1.0);
  EXPECT_NEAR(el.center_north, 1000.0, 4 * 300.0 / std::sqrt(double(n)));
  EXPECT_NEAR(el.center_east, -500.0, 4 * 300.0 / std::sqrt(double(n)));
  // About 95 % of the points fall inside the ellipse (binomial standard error 0.15 %).
  size_t inside = 0;
  for (size_t i = 0; i < n; ++i) {
    const double dn = nn[i] - el.center_north, de = e[i] - el.center_east;
    const double t = el.clock_angle_deg * M_PI / 180.0;
    const double a = dn * std::cos(t) + de * std::sin(t), b = -dn * std::sin(t) + de * std::cos(t);
    inside +=
        (a * a) / (el.semi_major * el.semi_major) + (b * b) / (el.semi_minor * el.semi_minor) <=
        1.0;
  }
  EXPECT_NEAR(double(inside) / n, 0.95, 4 * std::sqrt(0.95 * 0.05 / n));
}

TEST(Footprint, PolygonContainment) {
  const std::vector<std::pair<double, double>> box = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  EXPECT_TRUE(InsidePolygon(box, 0.0, 0.0));
  EXPECT_TRUE(InsidePolygon(box, 1.0, 0.5));  // on an edge
  EXPECT_FALSE(InsidePolygon(box, 1.01, 0.0));
  const std::vector<std::pair<double, double>> tri = {{0, 0}, {4, 0}, {0, 4}};
  EXPECT_TRUE(InsidePolygon(tri, 1, 1));
  EXPECT_FALSE(InsidePolygon(tri, 3, 3));
}

// y = 3 x1 + 1 x2 + 0 x3 with independent unit-variance inputs: SRC = (3, 1, 0)/√10 exactly
// in the limit, R² = 1.
TEST(Regression, StandardisedCoefficientsOfALinearModel) {
  const size_t n = 5000;
  std::vector<std::vector<double>> x(3, std::vector<double>(n));
  std::vector<double> y(n);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < 3; ++j) x[j][i] = NormalQuantile(Stream(StreamKey(4, i, j)).Uniform(0));
    y[i] = 3 * x[0][i] + x[1][i];
  }
  const auto r = StandardisedRegression(x, y);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.r_squared, 1.0, 1e-12);
  EXPECT_NEAR(r.src[0], 3 / std::sqrt(10.0), 0.02);
  EXPECT_NEAR(r.src[1], 1 / std::sqrt(10.0), 0.02);
  EXPECT_NEAR(r.src[2], 0.0, 1e-10);
  // From co-moments (the campaign report's streaming form): the same coefficients.
  std::vector<double> mean(4, 0.0), c(16, 0.0);
  auto v = [&](size_t a, size_t i) { return a < 3 ? x[a][i] : y[i]; };
  for (size_t a = 0; a < 4; ++a) {
    for (size_t i = 0; i < n; ++i) mean[a] += v(a, i) / double(n);
  }
  for (size_t a = 0; a < 4; ++a) {
    for (size_t b = 0; b < 4; ++b) {
      for (size_t i = 0; i < n; ++i) c[a * 4 + b] += (v(a, i) - mean[a]) * (v(b, i) - mean[b]);
    }
  }
  const auto rm = StandardisedRegressionFromMoments(c, 3, n);
  ASSERT_TRUE(rm.ok);
  EXPECT_NEAR(rm.r_squared, 1.0, 1e-10);
  for (size_t j = 0; j < 3; ++j) EXPECT_NEAR(rm.src[j], r.src[j], 1e-9);
}

TEST(CasePool, EmitsInCaseOrderWhateverTheThreads) {
  std::vector<uint64_t> cases;
  for (uint64_t c = 0; c < 300; c += 3) cases.push_back(c);
  for (int threads : {1, 2, 4}) {
    std::vector<uint64_t> seen;
    RunOrdered(
        cases, {threads, 4},
        [](int, uint64_t c) {
          volatile double s = 0;
          for (uint64_t k = 0; k < (c * 7919) % 20000; ++k) s = s + 1.0;
          return std::to_string(c);
        },
        [&](uint64_t c, std::string&& r) {
          EXPECT_EQ(r, std::to_string(c));
          seen.push_back(c);
        });
    EXPECT_EQ(seen, cases) << threads;
  }
  EXPECT_THROW(RunOrdered(
                   cases, {2, 0},
                   [](int, uint64_t c) -> std::string {
                     if (c == 30) throw std::runtime_error("boom");
                     return "";
                   },
                   [](uint64_t, std::string&&) {}),
               std::runtime_error);
}

// A thread the system cannot start does not end the process (`decel mc --threads 1000` under
// an 8 GB address-space limit: 1000 stacks of 8 MB do not fit, and std::thread's exception with
// the started threads still joinable called std::terminate): the started ones do the work, in
// order. Run in a child process with an address-space limit 256 MB above what it uses; exits
// 0 when every case was emitted once, in order.
[[noreturn]] [[maybe_unused]] void RunOrderedUnderAddressLimit() {  // unused under ASan
  long pages = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  rlimit rl{};
  rl.rlim_cur = rl.rlim_max = static_cast<rlim_t>(pages) * 4096 + (rlim_t{256} << 20);
  setrlimit(RLIMIT_AS, &rl);
  std::vector<uint64_t> cases, seen;
  for (uint64_t c = 0; c < 200; ++c) cases.push_back(c);
  RunOrdered(
      cases, {1000, 0}, [](int, uint64_t c) { return std::to_string(c); },
      [&](uint64_t c, std::string&& r) {
        if (r == std::to_string(c)) seen.push_back(c);
      });
  std::exit(seen == cases ? 0 : 1);
}

TEST(CasePool, ThreadsThatCannotStartLeaveTheWorkToTheOthers) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "an address-space limit does not mix with AddressSanitizer's shadow memory";
#else
  EXPECT_EXIT(RunOrderedUnderAddressLimit(), ::testing::ExitedWithCode(0), "");
#endif
}

}  // namespace
}  // namespace decel::mc
