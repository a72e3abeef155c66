// Unit parsing at the input boundary: exact definitions (NIST SP 811) and clear refusals.
#include "decel/core/units.h"

#include <gtest/gtest.h>

#include <numbers>

namespace decel {
namespace {

double Q(const char* text, const Dimension& d) {
  std::string err;
  auto v = ParseQuantity(text, d, &err);
  EXPECT_TRUE(v.has_value()) << text << ": " << err;
  return v.value_or(-1.0);
}

std::string Err(const char* text, const Dimension& d) {
  std::string err;
  EXPECT_FALSE(ParseQuantity(text, d, &err).has_value()) << text;
  return err;
}

TEST(Units, ExactDefinitions) {
  EXPECT_DOUBLE_EQ(Q("30000 ft", dim::kLength), 9144.0);
  EXPECT_DOUBLE_EQ(Q("1 slug", dim::kMass), 14.593902937206364);
  EXPECT_DOUBLE_EQ(Q("1 lbf", dim::kForce), 4.4482216152605);
  EXPECT_DOUBLE_EQ(Q("20 ft/s", dim::kSpeed), 6.096);
  EXPECT_DOUBLE_EQ(Q("3.6 slug*ft^2", dim::kInertia), 3.6 * 14.593902937206364 * 0.3048 * 0.3048);
  EXPECT_DOUBLE_EQ(Q("0.3 deg", dim::kAngle), 0.3 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(Q("1 psf", dim::kPressure), 4.4482216152605 / (0.3048 * 0.3048));
  EXPECT_DOUBLE_EQ(Q("8.906868e-4 slug/ft^3", dim::kDensity),
                   8.906868e-4 * 14.593902937206364 / (0.3048 * 0.3048 * 0.3048));
  EXPECT_DOUBLE_EQ(Q("-1 1/rad", dim::kAngle.Pow(-1)), -1.0);
  EXPECT_DOUBLE_EQ(Q("-1 1/deg", dim::kAngle.Pow(-1)), -180.0 / std::numbers::pi);
  EXPECT_DOUBLE_EQ(Q("7.5 rpm", dim::kAngularRate), 7.5 * 2.0 * std::numbers::pi / 60.0);
  EXPECT_DOUBLE_EQ(Q("9.5e4 N/m", dim::kStiffness), 9.5e4);
  EXPECT_DOUBLE_EQ(Q("8978.1383 km^3/s^2", dim::kGravParam), 8978.1383e9);
  EXPECT_DOUBLE_EQ(Q("411.8389 degR", dim::kTemperature), 411.8389 * 5.0 / 9.0);
  EXPECT_DOUBLE_EQ(Q("15 degC", dim::kTemperature), 288.15);
  EXPECT_DOUBLE_EQ(Q("0.0278 kg/mol", dim::kMolarMass), 0.0278);
  EXPECT_DOUBLE_EQ(Q("1.5", dim::kNone), 1.5);
  EXPECT_DOUBLE_EQ(Q("2 h", dim::kTime), 7200.0);
}

TEST(Units, PoundIsMassOrForceByContext) {
  EXPECT_DOUBLE_EQ(Q("2 lb", dim::kMass), 2 * 0.45359237);
  EXPECT_DOUBLE_EQ(Q("2 lb", dim::kForce), 2 * 4.4482216152605);
}

TEST(Units, Refusals) {
  EXPECT_NE(Err("30000", dim::kLength).find("missing unit"), std::string::npos);
  EXPECT_NE(Err("30 s", dim::kLength).find("incompatible unit 's'"), std::string::npos);
  EXPECT_NE(Err("3 furlong", dim::kLength).find("unknown unit 'furlong'"), std::string::npos);
  EXPECT_NE(Err("ft", dim::kLength).find("expected a number"), std::string::npos);
  EXPECT_NE(Err("10 deg/", dim::kAngularRate).find("ends with an operator"), std::string::npos);
  EXPECT_NE(Err("10 m", dim::kNone).find("incompatible"), std::string::npos);
  EXPECT_NE(Err("nan m", dim::kLength).find("expected a number"), std::string::npos);
  // The most negative int as an exponent (its magnitude does not fit an int).
  EXPECT_NE(Err("1 m^-2147483648", dim::kLength).find("exponent -2147483648 in unit"),
            std::string::npos);
  EXPECT_NE(Err("1 m^-65", dim::kLength).find("out of range (at most ±64)"), std::string::npos);
}

TEST(Units, DimensionNames) {
  EXPECT_EQ(dim::kAcceleration.ToString(), "m/s^2");
  EXPECT_EQ(dim::kInertia.ToString(), "m^2*kg");
  EXPECT_EQ(dim::kNone.ToString(), "1");
  EXPECT_EQ(dim::kAngle.Pow(-1).ToString(), "1/rad");
}

}  // namespace
}  // namespace decel
