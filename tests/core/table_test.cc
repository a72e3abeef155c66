#include "decel/core/table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace decel {
namespace {

TEST(Table1D, InterpolatesAndReportsRange) {
  Table1D t({0.0, 1.0, 3.0}, {10.0, 20.0, 0.0});
  bool out = false;
  EXPECT_DOUBLE_EQ(t.Evaluate(0.5, &out), 15.0);
  EXPECT_DOUBLE_EQ(t.Evaluate(2.0, &out), 10.0);
  EXPECT_DOUBLE_EQ(t.Evaluate(3.0, &out), 0.0);
  EXPECT_FALSE(out);
  EXPECT_DOUBLE_EQ(t.Evaluate(4.0, &out), 0.0);  // clamped to the edge
  EXPECT_TRUE(out);
  out = false;
  EXPECT_DOUBLE_EQ(t.Evaluate(-1.0, &out), 10.0);
  EXPECT_TRUE(out);
  EXPECT_DOUBLE_EQ(t.Slope(2.0), -10.0);
}

// A long table is searched through its index (core/table.h): the segment and fraction must be
// those of the plain binary search (std::upper_bound, clamped to the last segment), bit for
// bit, everywhere: on and between breakpoints, at the cells' edges, in a cluster of breakpoints
// far denser than the cells (the walk hands over to bisection), at the ends, outside, at NaN.
TEST(Table1D, IndexedSearchFindsTheBinarySearchSegment) {
  std::vector<double> x;
  for (int i = 0; i < 300; ++i) x.push_back(10.0 * i + 0.37 * std::sin(i));  // even spacing
  for (int i = 0; i < 200; ++i) x.push_back(3000.0 + 1e-3 * i);              // a cluster
  for (int i = 1; i < 100; ++i) x.push_back(3001.0 + std::pow(1.1, i));      // widening
  std::vector<double> y(x.size());
  for (size_t i = 0; i < x.size(); ++i)
    y[i] = std::cos(0.01 * x[i]) + 1e-3 * static_cast<double>(i);
  const Table1D t(x, y);
  const auto reference = [&](double v, double* frac) {
    const size_t n = x.size();
    size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin());
    i = std::clamp<size_t>(i, 1, n - 1) - 1;
    *frac = (v - x[i]) / (x[i + 1] - x[i]);
    return i;
  };
  std::vector<double> probes = {x.front(), x.back(), std::nextafter(x.back(), 0.0)};
  for (double v : x) {
    probes.insert(probes.end(), {v, std::nextafter(v, -1e300), std::nextafter(v, 1e300)});
  }
  const double width = (x.back() - x.front()) / static_cast<double>(2 * x.size());
  for (size_t c = 0; c <= 2 * x.size(); ++c) {
    const double edge = x.front() + static_cast<double>(c) * width;
    probes.insert(probes.end(), {edge, std::nextafter(edge, -1e300), std::nextafter(edge, 1e300)});
  }
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> anywhere(x.front(), x.back());
  std::uniform_real_distribution<double> cluster(2999.9, 3000.3);
  for (int k = 0; k < 20000; ++k) probes.insert(probes.end(), {anywhere(gen), cluster(gen)});
  long checked = 0;
  for (double v : probes) {
    if (v < x.front() || v > x.back()) continue;
    double f = 0.0, f_ref = 0.0;
    const size_t i = t.Locate(v, &f), i_ref = reference(v, &f_ref);
    ASSERT_EQ(i, i_ref) << "at x = " << v;
    ASSERT_EQ(std::bit_cast<uint64_t>(f), std::bit_cast<uint64_t>(f_ref)) << "at x = " << v;
    ASSERT_EQ(std::bit_cast<uint64_t>(t.Evaluate(v)),
              std::bit_cast<uint64_t>(y[i_ref] + f_ref * (y[i_ref + 1] - y[i_ref])));
    ++checked;
  }
  EXPECT_GT(checked, 40000);
  // Outside and NaN as before: clamped and reported, NaN on the last segment.
  bool out = false;
  EXPECT_DOUBLE_EQ(t.Evaluate(-5.0, &out), y.front());
  EXPECT_TRUE(out);
  out = false;
  EXPECT_DOUBLE_EQ(t.Evaluate(1e9, &out), y.back());
  EXPECT_TRUE(out);
  double f = 0.0;
  EXPECT_EQ(t.Locate(std::numeric_limits<double>::quiet_NaN(), &f), x.size() - 2);
  EXPECT_TRUE(std::isnan(f));
}

TEST(Table1D, RejectsBadBreakpoints) {
  EXPECT_THROW(Table1D({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(Table1D({1.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(Table1D({0.0, 1.0}, {1.0}), std::invalid_argument);
}

TEST(GridTable, MultilinearIsExactForMultilinearFunctions) {
  // f = 1 + 2x - 3y + 0.5z + 0.25xy - xz + 0.1xyz is reproduced exactly inside each cell.
  std::vector<double> ax{0.0, 0.5, 2.0}, ay{-1.0, 1.0, 4.0, 5.0}, az{0.0, 10.0};
  auto f = [](double x, double y, double z) {
    return 1 + 2 * x - 3 * y + 0.5 * z + 0.25 * x * y - x * z + 0.1 * x * y * z;
  };
  std::vector<double> v;
  for (double x : ax)
    for (double y : ay)
      for (double z : az) v.push_back(f(x, y, z));
  GridTable g({ax, ay, az}, v);
  for (double x : {0.1, 0.5, 1.7})
    for (double y : {-0.5, 2.0, 4.9})
      for (double z : {0.0, 3.3, 9.0}) {
        const double p[3] = {x, y, z};
        bool out = false;
        EXPECT_NEAR(g.Evaluate(p, &out), f(x, y, z), 1e-12);
        EXPECT_FALSE(out);
      }
  const double outside[3] = {3.0, 0.0, 5.0};
  bool out = false;
  EXPECT_NEAR(g.Evaluate(outside, &out), f(2.0, 0.0, 5.0), 1e-12);
  EXPECT_TRUE(out);
}

TEST(GridTable, RejectsSizeMismatch) {
  EXPECT_THROW(GridTable({{0.0, 1.0}, {0.0, 1.0}}, {1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(GridTable({{0.0, 1.0, 1.0}}, {1.0, 2.0, 3.0}), std::invalid_argument);
}

}  // namespace
}  // namespace decel
