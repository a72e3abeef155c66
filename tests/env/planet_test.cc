// Planet shape, frames and the planet catalogue.
#include "decel/env/planet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "decel/env/gravity_models.h"
#include "decel/env/planet_catalog.h"
#include "decel/io/deck_node.h"
#include "decel/io/parse_env.h"

namespace decel::env {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kFt = 0.3048;

// Independent forward map in extended precision (so that the residual measures the inverse).
struct PointLd {
  long double x, y, z;
};
PointLd ForwardLd(double a, double f, const Geodetic& g) {
  const long double e2 = static_cast<long double>(f) * (2.0L - f);
  const long double sp = sinl(g.latitude), cp = cosl(g.latitude);
  const long double n = a / sqrtl(1.0L - e2 * sp * sp);
  return {(n + g.altitude) * cp * cosl(g.longitude), (n + g.altitude) * cp * sinl(g.longitude),
          (n * (1.0L - e2) + g.altitude) * sp};
}
double DistanceLd(const PointLd& p, const Vec3& q) {
  const long double dx = p.x - q.x(), dy = p.y - q.y(), dz = p.z - q.z();
  return static_cast<double>(sqrtl(dx * dx + dy * dy + dz * dz));
}

// Tolerance of a position of magnitude r: 1 nm, or one unit in the last place of r where the
// double grid is coarser (above |p| = 2^23 m ≈ 8.4e6 m one ulp is 1.86e-9 m).
double PositionTolerance(double r) { return std::max(1e-9, std::nextafter(r, 2 * r) - r); }

TEST(Planet, Wgs84RoundTripGrid) {
  const Planet earth = EarthWgs84();
  const double a = earth.equatorial_radius, f = earth.flattening;
  std::vector<double> lats;
  for (int i = -12; i <= 12; ++i) lats.push_back(i * 7.5 * kDeg);
  lats.insert(lats.end(), {89.999999 * kDeg, -89.9999999 * kDeg, 1e-9, 45.0 * kDeg});
  const std::vector<double> lons = {0.0, 30 * kDeg, 90 * kDeg, 179.9 * kDeg, -135 * kDeg};
  const std::vector<double> heights = {-5000.0, -1.0, 0.0, 1.0, 9144.0, 1e5, 1e6, 3e6, 8e6, 1e7};
  double worst = 0.0;
  for (double lat : lats) {
    for (double lon : lons) {
      for (double h : heights) {
        const Geodetic g{lat, lon, h};
        const Vec3 p = earth.GeodeticToFixed(g);
        const Geodetic back = earth.FixedToGeodetic(p);
        const double tol = PositionTolerance(p.norm());
        // The geodetic result reproduces the given point (extended-precision forward map).
        const double resid = DistanceLd(ForwardLd(a, f, back), p);
        worst = std::max(worst, resid / tol);
        EXPECT_LE(resid, tol) << "lat " << lat / kDeg << " lon " << lon / kDeg << " h " << h;
        // And agrees with the input: height and the arc of the latitude and longitude change.
        EXPECT_NEAR(back.altitude, h, tol) << lat / kDeg << " " << h;
        EXPECT_NEAR((back.latitude - lat) * p.norm(), 0.0, tol) << lat / kDeg << " " << h;
        if (std::abs(lat) < 89.9 * kDeg) {
          EXPECT_NEAR(WrapPi(back.longitude - lon) * p.norm(), 0.0, tol);
        }
      }
    }
  }
  EXPECT_LE(worst, 1.0);
}

TEST(Planet, Wgs84KnownPoints) {
  const Planet earth = EarthWgs84();
  // NESC start point: lat 0, lon 0, 30000 ft -> x = a + 9144 m.
  Vec3 p = earth.GeodeticToFixed({0.0, 0.0, 30000 * kFt});
  EXPECT_NEAR(p.x(), 6378137.0 + 9144.0, 1e-9);
  EXPECT_NEAR(p.y(), 0.0, 1e-9);
  EXPECT_NEAR(p.z(), 0.0, 1e-9);
  Geodetic g = earth.FixedToGeodetic(Vec3(6378137.0 + 9144.0, 0.0, 0.0));
  EXPECT_NEAR(g.altitude, 9144.0, 1e-9);
  EXPECT_EQ(g.latitude, 0.0);
  EXPECT_EQ(g.longitude, 0.0);
  // A start on the surface (NESC cases 9 and 10 start at 0 ft) is exactly at h = 0.
  EXPECT_EQ(earth.FixedToGeodetic(earth.GeodeticToFixed({0.0, 0.0, 0.0})).altitude, 0.0);
  // Semi-minor axis b = 6356752.3142 m (NIMA TR8350.2, table 3.1).
  const double b = earth.equatorial_radius * (1.0 - earth.flattening);
  EXPECT_NEAR(b, 6356752.3142, 1e-4);
  // Pole: z = b + h.
  p = earth.GeodeticToFixed({kPi / 2, 0.0, 1000.0});
  EXPECT_NEAR(p.z(), b + 1000.0, 1e-9);
  EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.0, 1e-9);
  g = earth.FixedToGeodetic(Vec3(0.0, 0.0, b + 1000.0));
  EXPECT_NEAR(g.latitude, kPi / 2, 1e-15);
  EXPECT_NEAR(g.altitude, 1000.0, 1e-9);
  g = earth.FixedToGeodetic(Vec3(0.0, 0.0, -(b + 2000.0)));
  EXPECT_NEAR(g.latitude, -kPi / 2, 1e-15);
  EXPECT_NEAR(g.altitude, 2000.0, 1e-9);
  // Equator: x = a + h along any longitude.
  g = earth.FixedToGeodetic(Vec3(0.0, -(6378137.0 + 5.0), 0.0));
  EXPECT_NEAR(g.longitude, -kPi / 2, 1e-15);
  EXPECT_NEAR(g.altitude, 5.0, 1e-9);
  // Geocentric radius of the surface at geodetic latitude φ (closed form):
  // √((a⁴cos²φ + b⁴sin²φ)/(a²cos²φ + b²sin²φ)).
  const double a = earth.equatorial_radius;
  const double c2 = 0.5, s2 = 0.5;
  const double rc =
      std::sqrt((a * a * a * a * c2 + b * b * b * b * s2) / (a * a * c2 + b * b * s2));
  EXPECT_NEAR(earth.GeodeticToFixed({45 * kDeg, 10 * kDeg, 0.0}).norm(), rc, 1e-8);
}

// Points inside the evolute (within a·e² ≈ 42.7 km of the centre) and at the centre: the result
// reproduces the point and its height is the distance to the nearest surface point.
TEST(Planet, Wgs84InteriorAndCentre) {
  const Planet earth = EarthWgs84();
  const double a = earth.equatorial_radius, f = earth.flattening, b = a * (1.0 - f);
  const std::vector<Vec3> pts = {Vec3(0, 0, 0),         Vec3(1000, 0, 0),     Vec3(30000, 0, 0),
                                 Vec3(1000, 2000, 500), Vec3(20000, 0, 3000), Vec3(0, 0, 1),
                                 Vec3(40000, 0, -1e-3), Vec3(3e6, 1e6, -2e6), Vec3(1e-3, 0, 0)};
  for (const Vec3& p : pts) {
    const Geodetic g = earth.FixedToGeodetic(p);
    ASSERT_TRUE(std::isfinite(g.latitude) && std::isfinite(g.altitude)) << p.transpose();
    EXPECT_LE(DistanceLd(ForwardLd(a, f, g), p), 1e-8) << p.transpose();
    // Brute-force nearest point of the meridian ellipse.
    const double rr = std::hypot(p.x(), p.y());
    double dmin = 1e300;
    for (int i = 0; i <= 200000; ++i) {
      const double t = -kPi / 2 + kPi * i / 200000.0;
      dmin = std::min(dmin, std::hypot(rr - a * std::cos(t), p.z() - b * std::sin(t)));
    }
    EXPECT_LE(std::abs(g.altitude), dmin + 1e-6) << p.transpose();
    EXPECT_GE(std::abs(g.altitude), dmin - 1.0) << p.transpose();  // grid spacing ~100 m
  }
  const Geodetic c = earth.FixedToGeodetic(Vec3::Zero());
  EXPECT_NEAR(c.altitude, -b, 1e-8);
  EXPECT_NEAR(std::abs(c.latitude), kPi / 2, 1e-15);
}

// Independent reference for the inverse, in extended precision: the foot point (a cos β, b sin β)
// of the meridian ellipse nearest to (R, |Z|), by a scan of β ∈ [0, π/2] and Newton's method on
// the normal condition (p − s(β))·s'(β) = 0; then tan φ = (a/b) tan β and h the signed
// distance along the normal. No shared code with Planet::FixedToGeodetic.
struct GeodeticLd {
  long double latitude, altitude;
};
GeodeticLd InverseLd(double a, double f, const Vec3& p) {
  const long double al = a, bl = al * (1.0L - static_cast<long double>(f));
  const long double R =
      sqrtl(static_cast<long double>(p.x()) * p.x() + static_cast<long double>(p.y()) * p.y());
  const long double Z = fabsl(static_cast<long double>(p.z()));
  const auto dist2 = [&](long double t) {
    const long double dr = R - al * cosl(t), dz = Z - bl * sinl(t);
    return dr * dr + dz * dz;
  };
  const long double half_pi = std::numbers::pi_v<long double> / 2;
  long double beta = 0.0L, best = dist2(0.0L);
  const int n = 128;
  for (int i = 1; i <= n; ++i) {
    const long double t = half_pi * i / n;
    if (dist2(t) < best) best = dist2(t), beta = t;
  }
  for (int it = 0; it < 60; ++it) {
    const long double sb = sinl(beta), cb = cosl(beta);
    // g(β) = (a² − b²) sin β cos β − aR sin β + bZ cos β, g'(β) below.
    const long double g = (al * al - bl * bl) * sb * cb - al * R * sb + bl * Z * cb;
    const long double dg = (al * al - bl * bl) * (cb * cb - sb * sb) - al * R * cb - bl * Z * sb;
    const long double next = std::clamp(beta - g / dg, 0.0L, half_pi);
    if (next == beta) break;
    beta = next;
  }
  const long double sb = sinl(beta), cb = cosl(beta);
  const long double phi = atan2l(al * sb, bl * cb);
  const long double h = (R - al * cb) * cosl(phi) + (Z - bl * sb) * sinl(phi);
  return {p.z() < 0.0 ? -phi : phi, h};
}

// The inverse against InverseLd over the whole space: random directions at radii from the
// centre to 100 a, the surface band −5 km … 120 km, the poles, the equatorial plane and points
// 1 mm off them, on WGS-84, Mars, the largest flattening of the iterated branch (1/150) and
// flatter ellipsoids (closed form only). Bounds: latitude 1e-14 rad; height 1e-11 m plus one
// ulp of |h| (the double result's own rounding).
TEST(Planet, InverseMatchesExtendedPrecisionFootPointEverywhere) {
  if (std::numeric_limits<long double>::digits < 64) GTEST_SKIP() << "no extended precision";
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const double f : {1.0 / 298.257223563, 1.0 / 169.8, 1.0 / 150.0, 1.0 / 140.0, 0.1}) {
    Planet pl = EarthWgs84();
    pl.flattening = f;
    const double a = pl.equatorial_radius, b = a * (1.0 - f);
    std::vector<Vec3> pts;
    const auto add = [&](double R, double Z, double lon) {
      pts.emplace_back(R * std::cos(lon), R * std::sin(lon), Z);
    };
    for (const double r :
         {0.01, 0.1, 0.3, 0.5, 0.59, 0.6, 0.61, 0.7, 0.9, 0.99, 1.5, 3.0, 10.0, 100.0}) {
      for (int k = 0; k < 400; ++k) {
        const double th = (u(rng) - 0.5) * kPi, lon = (u(rng) - 0.5) * 2 * kPi;
        const double rr = r * a * (1.0 + 0.01 * (u(rng) - 0.5));
        add(rr * std::cos(th), rr * std::sin(th), lon);
      }
    }
    for (int k = 0; k < 4000; ++k) {  // −5 km … 120 km above the surface
      const Geodetic g{(u(rng) - 0.5) * kPi, (u(rng) - 0.5) * 2 * kPi, -5e3 + 125e3 * u(rng)};
      pts.push_back(pl.GeodeticToFixed(g));
    }
    for (const double h : {-3e6, -1e3, -1.0, 0.0, 1e-3, 1.0, 2e4, 1.2e5, 1e7}) {
      add(0.0, b + h, 0.0);  // poles
      add(0.0, -(b + h), 0.0);
      add(a + h, 0.0, 0.3);   // equator
      add(a + h, 1e-3, 1.0);  // 1 mm off the equatorial plane
      add(a + h, -1e-3, 2.0);
      add(1e-3, b + h, 0.0);  // 1 mm off the axis
      add(1e-3, -(b + h), 0.0);
    }
    double worst_lat = 0.0, worst_h = 0.0, worst_band = 0.0;
    for (const Vec3& p : pts) {
      const Geodetic g = pl.FixedToGeodetic(p);
      const GeodeticLd ref = InverseLd(a, f, p);
      const double dlat = static_cast<double>(fabsl(g.latitude - ref.latitude));
      const double dh = static_cast<double>(fabsl(g.altitude - ref.altitude));
      const double ah = std::abs(g.altitude);
      const double tol_h = 1e-11 + (std::nextafter(ah, 2 * ah + 1) - ah);
      EXPECT_LE(dlat, 1e-14) << "f " << f << " p " << p.transpose();
      EXPECT_LE(dh, tol_h) << "f " << f << " p " << p.transpose() << " h " << g.altitude;
      worst_lat = std::max(worst_lat, dlat);
      worst_h = std::max(worst_h, dh / tol_h);
      if (ah <= 1.2e5) worst_band = std::max(worst_band, dh);
    }
    std::printf(
        "f = %.6g: %zu points, worst |dlat| %.2e rad, |dh|/tol %.2f, |dh| %.1e m at |h| <= 120 "
        "km\n",
        f, pts.size(), worst_lat, worst_h, worst_band);
  }
}

// One inversion gives the height and the frame: FixedToGeodeticAndNed is FixedToGeodetic and
// NedToFixedAt bit for bit (NaN angles without `angles`), and the frame is NedToFixed at the
// returned angles to round-off.
TEST(Planet, GeodeticAndNedFromOneInversion) {
  const Planet earth = EarthWgs84();
  const double a = earth.equatorial_radius;
  const std::vector<Vec3> pts = {Vec3(a + 9144.0, 0.0, 0.0), Vec3(4e6, 3e6, 3.5e6),
                                 Vec3(-1e6, -2e6, -5.9e6),   Vec3(0.0, 0.0, 6.4e6),
                                 Vec3(0.0, 0.0, -6.3e6),     Vec3(1e3, 2e3, 5e2),
                                 Vec3(3e6, -4e6, 1e-3),      Vec3(2e7, 1e7, 3e7)};
  for (const Vec3& p : pts) {
    const Geodetic g = earth.FixedToGeodetic(p);
    Mat3 R_FN, R_FN2;
    const Geodetic g2 = earth.FixedToGeodeticAndNed(p, &R_FN);
    const Geodetic g3 = earth.FixedToGeodeticAndNed(p, &R_FN2, false);
    EXPECT_EQ(g2.latitude, g.latitude);
    EXPECT_EQ(g2.longitude, g.longitude);
    EXPECT_EQ(g2.altitude, g.altitude);
    EXPECT_EQ(g3.altitude, g.altitude);
    EXPECT_TRUE(std::isnan(g3.latitude) && std::isnan(g3.longitude));
    EXPECT_EQ(R_FN, R_FN2);
    EXPECT_EQ(R_FN, earth.NedToFixedAt(p, g));
    EXPECT_LE((R_FN - earth.NedToFixed(g.latitude, g.longitude)).norm(), 1e-15) << p.transpose();
  }
}

TEST(Planet, NedFrameIsOrthonormalRightHandedAndNormal) {
  const Planet earth = EarthWgs84();
  const double a = earth.equatorial_radius, b = a * (1.0 - earth.flattening);
  for (double lat : {-90.0, -60.0, -5.0, 0.0, 33.0, 89.0, 90.0}) {
    for (double lon : {-170.0, 0.0, 45.0, 120.0}) {
      const double phi = lat * kDeg, lam = lon * kDeg;
      const Mat3 R = earth.NedToFixed(phi, lam);
      EXPECT_LE((R.transpose() * R - Mat3::Identity()).norm(), 1e-15);
      EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
      // Down is minus the outward ellipsoid normal ∝ (x/a², y/a², z/b²) at the surface point.
      const Vec3 s = earth.GeodeticToFixed({phi, lam, 0.0});
      const Vec3 normal = Vec3(s.x() / (a * a), s.y() / (a * a), s.z() / (b * b)).normalized();
      EXPECT_LE((R.col(2) + normal).norm(), 1e-12) << lat << " " << lon;
      // North and east are the directions of increasing latitude and longitude.
      const double d = 1e-7;
      const Vec3 dn =
          earth.GeodeticToFixed({phi + d, lam, 0.0}) - earth.GeodeticToFixed({phi - d, lam, 0.0});
      EXPECT_GT(dn.normalized().dot(R.col(0)), 1.0 - 1e-9) << lat << " " << lon;
      if (std::abs(lat) < 90.0) {
        const Vec3 de =
            earth.GeodeticToFixed({phi, lam + d, 0.0}) - earth.GeodeticToFixed({phi, lam - d, 0.0});
        EXPECT_GT(de.normalized().dot(R.col(1)), 1.0 - 1e-9) << lat << " " << lon;
      }
    }
  }
}

TEST(Planet, FixedToInertialRotatesEastward) {
  const Planet earth = EarthWgs84();
  const double t = 3600.0, w = 7.292115e-5;
  const Vec3 p_I = earth.FixedToInertial(t) * Vec3(1.0, 0.0, 0.0);
  EXPECT_NEAR(p_I.x(), std::cos(w * t), 1e-15);
  EXPECT_NEAR(p_I.y(), std::sin(w * t), 1e-15);
  EXPECT_EQ(earth.FixedToInertial(0.0), Mat3::Identity());
  // dR_IF/dt = [ω×]·R_IF with ω = AngularVelocity().
  const double dt = 1.0;  // truncation ω³dt²/6 ≈ 6e-14, roundoff ≈ 2e-16/dt
  const Mat3 dR = (earth.FixedToInertial(t + dt) - earth.FixedToInertial(t - dt)) / (2 * dt);
  const Vec3 om = earth.AngularVelocity();
  Mat3 skew;
  skew << 0, -om.z(), om.y(), om.z(), 0, -om.x(), -om.y(), om.x(), 0;
  EXPECT_LE((dR - skew * earth.FixedToInertial(t)).norm(), 1e-12);
}

TEST(Planet, SphereGeodeticIsGeocentric) {
  Planet s = EarthWgs84();
  s.shape = PlanetShape::kSphere;
  s.equatorial_radius = 6371007.1809;
  s.flattening = 0.0;
  const Vec3 p = s.GeodeticToFixed({30 * kDeg, 20 * kDeg, 9144.0});
  EXPECT_NEAR(p.norm(), 6371007.1809 + 9144.0, 1e-8);
  EXPECT_NEAR(std::asin(p.z() / p.norm()), 30 * kDeg, 1e-15);
  const Geodetic g = s.FixedToGeodetic(p);
  EXPECT_NEAR(g.latitude, 30 * kDeg, 1e-15);
  EXPECT_NEAR(g.longitude, 20 * kDeg, 1e-15);
  EXPECT_NEAR(g.altitude, 9144.0, 1e-9);
  const Geodetic pole = s.FixedToGeodetic(Vec3(0, 0, -7e6));
  EXPECT_NEAR(pole.latitude, -kPi / 2, 1e-15);
  EXPECT_NEAR(pole.altitude, 7e6 - 6371007.1809, 1e-9);
}

TEST(Planet, FlatPlanetIsNedOfOrigin) {
  Planet flat = EarthWgs84();
  flat.shape = PlanetShape::kFlat;
  flat.flattening = 0.0;
  flat.rotation_rate = 0.0;
  const double R = flat.equatorial_radius;
  const Vec3 p(1000.0, -2000.0, -300.0);
  const Geodetic g = flat.FixedToGeodetic(p);
  EXPECT_DOUBLE_EQ(g.latitude, 1000.0 / R);
  EXPECT_DOUBLE_EQ(g.longitude, -2000.0 / R);
  EXPECT_DOUBLE_EQ(g.altitude, 300.0);
  EXPECT_LE((flat.GeodeticToFixed(g) - p).norm(), 1e-10);
  EXPECT_EQ(flat.NedToFixed(0.3, 0.2), Mat3::Identity());
  EXPECT_EQ(flat.FixedToInertial(100.0), Mat3::Identity());
}

TEST(PlanetCatalog, Constants) {
  const PlanetConstants& e = EarthConstants();
  EXPECT_EQ(e.equatorial_radius, 6378137.0);
  EXPECT_EQ(1.0 / e.flattening, 298.257223563);
  EXPECT_EQ(e.gm, 3.986004418e14);
  EXPECT_EQ(e.j2, 1.08262982e-3);
  EXPECT_EQ(e.rotation_rate, 7.292115e-5);
  EXPECT_EQ(e.shape, PlanetShape::kEllipsoid);

  const PlanetConstants& m = MarsConstants();
  EXPECT_EQ(m.gm, 4.282837e13);
  EXPECT_EQ(m.equatorial_radius, 3396.19e3);
  EXPECT_NEAR(m.equatorial_radius * (1.0 - m.flattening), 3376.20e3, 1e-6);
  EXPECT_EQ(m.j2, 1.96045e-3);
  EXPECT_EQ(m.rotation_rate, 7.088218e-5);
  // Sidereal day 24.6229 h (docs/references.md).
  EXPECT_NEAR(2 * kPi / m.rotation_rate / 3600.0, 24.6229, 1e-4);

  const PlanetConstants& t = TitanConstants();
  EXPECT_EQ(t.shape, PlanetShape::kSphere);
  EXPECT_EQ(t.gm, 8978.1383e9);
  EXPECT_EQ(t.equatorial_radius, 2574.76e3);
  EXPECT_NEAR(t.rotation_rate, 4.5607e-6, 0.00005e-6);  // docs/references.md, Titan
  EXPECT_NEAR(t.gm / (t.equatorial_radius * t.equatorial_radius), 1.354, 0.0005);
  EXPECT_EQ(t.j2, 31.808e-6);
  // Built-in normalised harmonics: C̄20 = −J2/√5, C̄22 = C22/√(5/12).
  ASSERT_EQ(t.harmonics.degree, 2);
  EXPECT_NEAR(t.harmonics.C(2, 0) * std::sqrt(5.0), -31.808e-6, 1e-18);
  EXPECT_NEAR(t.harmonics.C(2, 2) * std::sqrt(5.0 / 12.0), 9.98e-6, 1e-18);

  EXPECT_FALSE(FindPlanetConstants("pluto").has_value());
  ASSERT_TRUE(FindPlanetConstants("mars").has_value());
  const Planet mars = Mars();
  EXPECT_EQ(mars.name, "mars");
  ASSERT_NE(mars.gravity, nullptr);
  EXPECT_EQ(mars.gravity->name(), "j2");
}

// ---- ParsePlanet ------------------------------------------------------------------------------

struct Parsed {
  Planet planet;
  Diagnostics diag;
};

Parsed Parse(const std::string& yaml, const std::string& dir = "/tmp") {
  Parsed out;
  io::DeckNode root = io::LoadDeckText(yaml, "test.yaml", dir, out.diag);
  io::MapReader r(&root, &out.diag);
  out.planet = io::ParsePlanet(r.Map("planet"));
  io::ReportUnknownKeys(root, out.diag);
  return out;
}

// A temporary folder holding a coefficient file.
std::string WriteCoefficients(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "decel_planet";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir.string();
}

// The diagnostics contain one at `line` for `key_path`.
::testing::AssertionResult HasError(const Diagnostics& d, int line, const std::string& key_path,
                                    const std::string& text = "") {
  const std::string all = d.Format();
  const std::string where = "test.yaml:" + std::to_string(line) + ":";
  for (const auto& item : d.items()) {
    const std::string f = item.Format();
    if (f.find(where) != std::string::npos && f.find(key_path) != std::string::npos &&
        f.find(text) != std::string::npos) {
      return ::testing::AssertionSuccess();
    }
  }
  return ::testing::AssertionFailure()
         << "no error at " << where << " " << key_path << " '" << text << "' in:\n"
         << all;
}

TEST(ParsePlanet, DefaultsToWgs84WithJ2) {
  Parsed p = Parse("other: 1\n");
  EXPECT_EQ(p.planet.name, "earth");
  EXPECT_EQ(p.planet.shape, PlanetShape::kEllipsoid);
  EXPECT_EQ(p.planet.equatorial_radius, 6378137.0);
  EXPECT_EQ(p.planet.flattening, 1.0 / 298.257223563);
  EXPECT_EQ(p.planet.rotation_rate, 7.292115e-5);
  ASSERT_NE(p.planet.gravity, nullptr);
  EXPECT_EQ(p.planet.gravity->name(), "j2");
  const Vec3 r(6378137.0 + 9144.0, 0.0, 0.0);
  EXPECT_NEAR(p.planet.gravity->Acceleration(r).norm() / kFt, 32.1065359519, 3.3e-5);
  // `other` is not ours: only it is unknown.
  EXPECT_EQ(p.diag.size(), 1u) << p.diag.Format();
}

TEST(ParsePlanet, NescCase4RoundNonRotatingEarth) {
  Parsed p = Parse(
      "planet: {catalog: earth, shape: sphere, radius: 6371007.1809 m, rotation: false, "
      "gravity: {model: point_mass}}\n");
  ASSERT_TRUE(p.diag.empty()) << p.diag.Format();
  EXPECT_EQ(p.planet.shape, PlanetShape::kSphere);
  EXPECT_EQ(p.planet.equatorial_radius, 6371007.1809);
  EXPECT_EQ(p.planet.flattening, 0.0);
  EXPECT_EQ(p.planet.rotation_rate, 0.0);
  EXPECT_EQ(p.planet.gravity->name(), "point_mass");
  const Vec3 r(6371007.1809 + 9144.0, 0.0, 0.0);
  EXPECT_NEAR(p.planet.gravity->Acceleration(r).norm(), 3.986004418e14 / r.squaredNorm(), 1e-14);
}

TEST(ParsePlanet, FlatPlanetForDropTests) {
  Parsed p = Parse("planet: {shape: flat, gravity: {model: constant, g: 32.174 ft/s^2}}\n");
  ASSERT_TRUE(p.diag.empty()) << p.diag.Format();
  EXPECT_EQ(p.planet.shape, PlanetShape::kFlat);
  EXPECT_EQ(p.planet.equatorial_radius, 6378137.0);
  EXPECT_EQ(p.planet.rotation_rate, 0.0);
  EXPECT_NEAR(p.planet.gravity->Acceleration(Vec3(1, 2, 3)).z(), 32.174 * kFt, 1e-12);
  // Default g of a flat Earth is standard gravity.
  Parsed q = Parse("planet: {shape: flat}\n");
  ASSERT_TRUE(q.diag.empty()) << q.diag.Format();
  EXPECT_EQ(q.planet.gravity->Acceleration(Vec3::Zero()), Vec3(0, 0, 9.80665));
}

TEST(ParsePlanet, CatalogueEntriesAndOverrides) {
  Parsed m = Parse("planet:\n  catalog: mars\n");
  ASSERT_TRUE(m.diag.empty()) << m.diag.Format();
  EXPECT_EQ(m.planet.name, "mars");
  EXPECT_EQ(m.planet.shape, PlanetShape::kEllipsoid);
  EXPECT_NEAR(m.planet.flattening, (3396.19 - 3376.20) / 3396.19, 1e-15);
  EXPECT_EQ(m.planet.gm, 4.282837e13);

  Parsed t = Parse("planet:\n  catalog: titan\n  gravity:\n    model: harmonics\n");
  ASSERT_TRUE(t.diag.empty()) << t.diag.Format();
  EXPECT_EQ(t.planet.shape, PlanetShape::kSphere);
  EXPECT_NEAR(t.planet.rotation_rate, 4.5607e-6, 1e-10);
  ASSERT_EQ(t.planet.gravity->name(), "harmonics");
  const auto* sh = dynamic_cast<const SphericalHarmonicGravity*>(t.planet.gravity.get());
  ASSERT_NE(sh, nullptr);
  EXPECT_EQ(sh->degree(), 2);

  Parsed o = Parse(
      "planet:\n  radius: 6000 km\n  flattening: 0.003\n  rotation_rate: 360 deg/s\n"
      "  gravity: {model: j2, j2: 2e-3, gm: 4e14 m^3/s^2, reference_radius: 6000 km}\n");
  ASSERT_TRUE(o.diag.empty()) << o.diag.Format();
  EXPECT_EQ(o.planet.equatorial_radius, 6.0e6);
  EXPECT_EQ(o.planet.flattening, 0.003);
  EXPECT_NEAR(o.planet.rotation_rate, 2 * kPi, 1e-12);
  const auto* j2 = dynamic_cast<const J2Gravity*>(o.planet.gravity.get());
  ASSERT_NE(j2, nullptr);
  EXPECT_EQ(j2->j2(), 2e-3);
  EXPECT_EQ(j2->gm(), 4e14);
  EXPECT_EQ(j2->reference_radius(), 6.0e6);
}

TEST(ParsePlanet, HarmonicsFromFile) {
  const std::string dir =
      WriteCoefficients("c20.csv",
                        "# WGS-84 J2 as a normalised C20 = -J2/sqrt(5)\nn, m, C, S\n0, 0, 1, 0\n"
                        "2, 0, -0.00048416677439767226, 0\n2, 1, 0, 0\n3, 3, 1e-7, 2e-7\n");
  Parsed p = Parse(
      "planet:\n  gravity:\n    model: harmonics\n    file: c20.csv\n"
      "    gm: 3.986004418e14 m^3/s^2\n    reference_radius: 6378137 m\n    degree: 2\n",
      dir);
  ASSERT_TRUE(p.diag.empty()) << p.diag.Format();
  const auto* sh = dynamic_cast<const SphericalHarmonicGravity*>(p.planet.gravity.get());
  ASSERT_NE(sh, nullptr);
  EXPECT_EQ(sh->degree(), 2);
  const J2Gravity ref(3.986004418e14, 6378137.0, -std::sqrt(5.0) * sh->coefficients().C(2, 0));
  const Vec3 r(4e6, 3e6, 4e6);
  EXPECT_LE((sh->Acceleration(r) - ref.Acceleration(r)).norm(), 1e-12 * r.norm());
  EXPECT_NEAR(sh->coefficients().C(2, 0), -1.08262982e-3 / std::sqrt(5.0), 1e-19);
  // Without `degree` the file's full degree is used.
  Parsed q = Parse(
      "planet: {gravity: {model: harmonics, file: c20.csv, gm: 3.986004418e14 m^3/s^2, "
      "reference_radius: 6378137 m}}\n",
      dir);
  ASSERT_TRUE(q.diag.empty()) << q.diag.Format();
  EXPECT_EQ(dynamic_cast<const SphericalHarmonicGravity*>(q.planet.gravity.get())->degree(), 3);
}

// The shipped Titan file (data/gravity) equals the built-in Titan harmonics.
TEST(ParsePlanet, ShippedTitanFileMatchesCatalogue) {
  Parsed p = Parse(
      "planet:\n  catalog: titan\n  gravity:\n    model: harmonics\n"
      "    file: data/gravity/titan_iess2010_degree2.csv\n    gm: 8978.1383 km^3/s^2\n"
      "    reference_radius: 2575 km\n",
      DECEL_SOURCE_DIR);
  ASSERT_TRUE(p.diag.empty()) << p.diag.Format();
  const auto* sh = dynamic_cast<const SphericalHarmonicGravity*>(p.planet.gravity.get());
  ASSERT_NE(sh, nullptr);
  const HarmonicCoefficients& built_in = TitanConstants().harmonics;
  ASSERT_EQ(sh->degree(), built_in.degree);
  for (int n = 0; n <= 2; ++n) {
    for (int m = 0; m <= n; ++m) {
      EXPECT_NEAR(sh->coefficients().C(n, m), built_in.C(n, m), 1e-20) << n << " " << m;
      EXPECT_EQ(sh->coefficients().S(n, m), 0.0);
    }
  }
  EXPECT_NEAR(sh->gm(), TitanConstants().gm, 1e-3);
  EXPECT_EQ(sh->reference_radius(), TitanConstants().reference_radius);
}

TEST(ParsePlanet, ErrorsNameFileLineAndKey) {
  // Harmonics without a file (Earth has no built-in coefficients).
  Parsed p = Parse("planet:\n  catalog: earth\n  gravity:\n    model: harmonics\n");
  EXPECT_TRUE(HasError(p.diag, 4, "planet.gravity.file", "needs 'file'"));
  ASSERT_NE(p.planet.gravity, nullptr);  // usable placeholder

  // Degree above the file's.
  const std::string dir = WriteCoefficients("d2.csv", "n, m, C, S\n2, 0, -4.8e-4, 0\n");
  p = Parse(
      "planet:\n  gravity:\n    model: harmonics\n    file: d2.csv\n"
      "    gm: 3.986004418e14 m^3/s^2\n    reference_radius: 6378137 m\n    degree: 8\n",
      dir);
  EXPECT_TRUE(HasError(p.diag, 7, "planet.gravity.degree", "above the file's maximum degree 2"));

  // A bad row in the file is reported at the deck key with the file and row.
  const std::string dir2 =
      WriteCoefficients("bad.csv", "n, m, C, S\n2, 0, -4.8e-4, 0\n2, 3, 1, 0\n");
  p = Parse(
      "planet:\n  gravity:\n    model: harmonics\n    file: bad.csv\n"
      "    gm: 3.986004418e14 m^3/s^2\n    reference_radius: 6378137 m\n",
      dir2);
  EXPECT_TRUE(HasError(p.diag, 4, "planet.gravity.file", "bad.csv: data row 2"));

  // A file but no GM.
  p = Parse(
      "planet:\n  gravity:\n    model: harmonics\n    file: d2.csv\n"
      "    reference_radius: 6378137 m\n",
      dir);
  EXPECT_TRUE(HasError(p.diag, 3, "planet.gravity.gm", "missing required key"));

  // Flattening outside [0, 1), and on a sphere.
  p = Parse("planet:\n  flattening: 1.2\n");
  EXPECT_TRUE(HasError(p.diag, 2, "planet.flattening", "must be < 1"));
  p = Parse("planet:\n  flattening: -0.1\n");
  EXPECT_TRUE(HasError(p.diag, 2, "planet.flattening", "out of range"));
  p = Parse("planet:\n  shape: sphere\n  flattening: 0.01\n");
  EXPECT_TRUE(HasError(p.diag, 3, "planet.flattening", "ellipsoid only"));

  // Negative GM.
  p = Parse("planet:\n  gravity:\n    model: point_mass\n    gm: -3.9e14 m^3/s^2\n");
  EXPECT_TRUE(HasError(p.diag, 4, "planet.gravity.gm", "out of range"));

  // Flat with J2, constant on an ellipsoid.
  p = Parse("planet:\n  shape: flat\n  gravity: {model: j2}\n");
  EXPECT_TRUE(HasError(p.diag, 3, "planet.gravity.model", "shape flat needs gravity model"));
  EXPECT_EQ(p.planet.gravity->name(), "constant");
  p = Parse("planet:\n  gravity:\n    model: constant\n");
  EXPECT_TRUE(HasError(p.diag, 3, "planet.gravity.model", "needs shape flat"));

  // A flat planet does not rotate.
  p = Parse("planet:\n  shape: flat\n  rotation: true\n");
  EXPECT_TRUE(HasError(p.diag, 3, "planet.rotation", "cannot rotate"));
  p = Parse("planet:\n  rotation: false\n  rotation_rate: 1e-4 rad/s\n");
  EXPECT_TRUE(HasError(p.diag, 3, "planet.rotation_rate", "rotation is false"));

  // Keys another model would use, unknown keys, missing units, unknown catalogue.
  p = Parse("planet:\n  gravity:\n    model: point_mass\n    j2: 1e-3\n");
  EXPECT_TRUE(HasError(p.diag, 4, "planet.gravity.j2", "not used by gravity model 'point_mass'"));
  EXPECT_EQ(p.diag.size(), 1u) << p.diag.Format();
  p = Parse("planet:\n  gravity:\n    model: j2\n    jj2: 1e-3\n");
  EXPECT_TRUE(HasError(p.diag, 4, "planet.gravity.jj2", "did you mean 'j2'"));
  p = Parse("planet:\n  radius: 6371000\n");
  EXPECT_TRUE(HasError(p.diag, 2, "planet.radius"));
  p = Parse("planet:\n  catalog: venus\n");
  EXPECT_TRUE(HasError(p.diag, 2, "planet.catalog", "earth, mars, titan"));
}

}  // namespace
}  // namespace decel::env
