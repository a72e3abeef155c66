#include "decel/env/planet.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

namespace decel::env {

namespace {

// The working precision of FixedToGeodetic: x87 extended precision where the platform has it
// (the closed form loses about 3 ulps of |p| in double, ~3e-9 m at the surface; in extended
// precision the result is limited by rounding the outputs to double), double elsewhere.
using GeoReal =
    std::conditional_t<std::numeric_limits<long double>::digits == 64, long double, double>;

// Planet-fixed to geodetic on an oblate ellipsoid: closed form of Vermeille (2002, J. Geodesy
// 76:451–454, "Direct transformation from geocentric coordinates to geodetic coordinates"), in
// the arrangement of Karney's GeographicLib (Geocentric::IntReverse; C. F. F. Karney 2011,
// arXiv:1102.1215, appendix B) that avoids cancellation and extends it inside the evolute (within
// a·e² of the centre) with the trigonometric root of the cubic. R = √(x² + y²), Z = z.
template <typename T>
void VermeilleInverse(T R, T Z, T a, T f, T* sphi, T* cphi, T* h) {
  const T e2 = f * (T(2) - f);  // e²
  const T e2m = T(1) - e2;      // (1 − f)²
  const T e4 = e2 * e2;
  // Vermeille (2002): p = R²/a², q = (1 − e²)Z²/a², r = (p + q − e⁴)/6.
  const T p = (R / a) * (R / a);
  const T q = e2m * (Z / a) * (Z / a);
  const T r = (p + q - e4) / T(6);
  if (!(e4 * q == T(0) && r <= T(0))) {
    const T S = e4 * p * q / T(4);  // r³·s
    const T r2 = r * r, r3 = r * r2;
    const T disc = S * (T(2) * r3 + S);
    T u = r;
    if (disc >= T(0)) {
      // Real root of the cubic; the sign of the square root maximises |T³|.
      T T3 = S + r3;
      T3 += T3 < T(0) ? -std::sqrt(disc) : std::sqrt(disc);
      const T t = std::cbrt(T3);
      u += t + (t != T(0) ? r2 / t : T(0));
    } else {
      // Inside the evolute: three real roots; take the one that avoids cancellation.
      const T ang = std::atan2(std::sqrt(-disc), -(S + r3));
      u += T(2) * r * std::cos(ang / T(3));
    }
    const T v = std::sqrt(u * u + e4 * q);
    const T uv = u < T(0) ? e4 * q / (v - u) : u + v;  // u + v without cancellation
    const T w = std::max(T(0), e2 * (uv - q) / (T(2) * v));
    const T k = uv / (std::sqrt(uv + w * w) + w);
    const T k2 = k + e2;
    const T d = k * R / k2;
    const T H = std::hypot(Z / k, R / k2);
    *sphi = (Z / k) / H;
    *cphi = (R / k2) / H;
    *h = (T(1) - e2m / k) * std::hypot(d, Z);
  } else {
    // Equatorial plane inside the evolute (Z = 0, R < a·e²): the limit k → 0; the nearest
    // surface points lie off the plane, the northern one is chosen.
    const T zz = std::sqrt((e4 - p) / e2m);
    const T xx = std::sqrt(p);
    const T H = std::hypot(zz, xx);
    *sphi = Z < T(0) ? -zz / H : zz / H;
    *cphi = xx / H;
    *h = -a * e2m * H / e2;
  }
}

// Largest flattening and smallest |p|/a for which two Bowring iterations reach the latitude to
// a few 1e-16 rad (measured against an extended-precision foot point: ≤ 2e-15 rad at
// f = 1/150 and |p| = 0.6a, ≤ 3e-16 rad on WGS-84 for |p| ≥ 0.6a; one iteration leaves
// 5e-13 rad at the surface; tests/env/planet_test.cc asserts 1e-14 rad everywhere). Deeper
// points and flatter ellipsoids take the closed form.
constexpr double kBowringMaxFlattening = 1.0 / 150.0;
constexpr double kBowringMinRadius = 0.6;  // × a

// sin φ, cos φ (geodetic) and height of the planet-fixed point (X, Y, Z) on the ellipsoid
// (a, f), f > 0; R = √(X² + Y²) is returned too (> 0 off the axis).
//
// Away from the centre (|p| ≥ 0.6a, f ≤ 1/150): the iteration of B. R. Bowring (1976),
// "Transformation from spatial to geographical coordinates", Survey Review 23(181):323–327, on
// the parametric latitude β (tan β = (1 − f) tan φ), started from tan β₀ = aZ/(bR):
//   tan φ = (Z + e'² b sin³β)/(R − e² a cos³β),   e'² = e²/(1 − e²), b = a(1 − f),
// twice, in double, without trigonometric calls (sin β, cos β by normalising (aZ, bR), then
// ((1 − f)·num, den)). The height is the distance along the normal of the point from the
// surface point with that normal,
//   h = R cos φ + Z sin φ − √(a² cos²φ + b² sin²φ),
// stationary in φ at the solution (a latitude error δ changes it by O(h δ², a e² δ²)), evaluated
// in GeoReal: its terms are |p|-sized and cancel, so in double it would lose about an ulp of
// |p| (≈ 1 nm at the surface). (cos φ, sin φ) as rounded to double are not quite a unit
// vector; the expression is homogeneous of degree 1 in them and is divided by their norm.
// Elsewhere: VermeilleInverse in GeoReal.
double EllipsoidInverse(double X, double Y, double Z, double a, double f, double* sphi,
                        double* cphi, double* h) {
  const double R = std::sqrt(X * X + Y * Y);
  const double e2 = f * (2.0 - f);
  // Exact special cases: on the rotation axis, and in the equatorial plane outside the evolute.
  // The heights are differences of |p|-sized numbers, taken in GeoReal.
  using T = GeoReal;
  if (R == 0.0) {
    *sphi = Z < 0.0 ? -1.0 : 1.0;
    *cphi = 0.0;
    *h = static_cast<double>(T(std::abs(Z)) - (T(a) - T(a) * T(f)));
    return R;
  }
  if (Z == 0.0 && R >= a * e2) {
    *sphi = 0.0;
    *cphi = 1.0;
    *h = static_cast<double>(std::sqrt(T(X) * T(X) + T(Y) * T(Y)) - T(a));
    return R;
  }
  const double az = std::abs(Z);
  if (f <= kBowringMaxFlattening &&
      R * R + Z * Z >= (kBowringMinRadius * a) * (kBowringMinRadius * a)) {
    const double b = a * (1.0 - f);
    const double ep2b = e2 / (1.0 - e2) * b, e2a = e2 * a;
    double sb = a * az, cb = b * R;  // ∝ (sin β, cos β)
    double num = 0.0, den = 0.0;     // ∝ (sin φ, cos φ)
    for (int i = 0; i < 2; ++i) {
      const double il = 1.0 / std::sqrt(sb * sb + cb * cb);
      const double s = sb * il, c = cb * il;
      num = az + ep2b * (s * s * s);
      den = R - e2a * (c * c * c);
      sb = (1.0 - f) * num;
      cb = den;
    }
    const double il = 1.0 / std::sqrt(num * num + den * den);
    const double s = num * il, c = den * il;
    *sphi = Z < 0.0 ? -s : s;
    *cphi = c;
    const T Xl = X, Yl = Y, al = a, fl = f;
    const T b2 = al * al * (T(1) - fl * (T(2) - fl));
    const T sl = s, cl = c;
    const T w = std::sqrt(al * al * (cl * cl) + b2 * (sl * sl));
    const T hl =
        (std::sqrt(Xl * Xl + Yl * Yl) * cl + T(az) * sl - w) / std::sqrt(cl * cl + sl * sl);
    *h = static_cast<double>(hl);
    return R;
  }
  GeoReal sl = 0, cl = 1, hl = 0;
  const GeoReal Rl = std::hypot(static_cast<GeoReal>(X), static_cast<GeoReal>(Y));
  VermeilleInverse<GeoReal>(Rl, Z, a, f, &sl, &cl, &hl);
  *sphi = static_cast<double>(sl);
  *cphi = static_cast<double>(cl);
  *h = static_cast<double>(hl);
  return R;
}

// R_FN from the sines and cosines of the latitude and longitude (columns north, east, down).
Mat3 NedFrame(double sphi, double cphi, double slam, double clam) {
  Mat3 M;
  M << -sphi * clam, -slam, -cphi * clam,  //
      -sphi * slam, clam, -cphi * slam,    //
      cphi, 0.0, -sphi;
  return M;
}

}  // namespace

// Geodetic to planet-fixed: prime-vertical radius N = a/√(1 − e²sin²φ) (e.g. NIMA TR8350.2,
// eq. 4-14), evaluated in GeoReal so that the result is rounded once. A sphere is the case
// e = 0; a flat planet maps (lat, lon, h) to NED of the origin.
Vec3 Planet::GeodeticToFixed(const Geodetic& g) const {
  const double a = equatorial_radius;
  if (shape == PlanetShape::kFlat) {
    return Vec3(g.latitude * a, g.longitude * a, -g.altitude);
  }
  using T = GeoReal;
  const T f = shape == PlanetShape::kSphere ? 0.0 : flattening;
  const T e2 = f * (T(2) - f);
  const T lat = g.latitude, lon = g.longitude, h = g.altitude;
  const T sphi = std::sin(lat), cphi = std::cos(lat);
  const T n = T(a) / std::sqrt(T(1) - e2 * sphi * sphi);
  const T rxy = (n + h) * cphi;
  return Vec3(static_cast<double>(rxy * std::cos(lon)), static_cast<double>(rxy * std::sin(lon)),
              static_cast<double>((n * (T(1) - e2) + h) * sphi));
}

Geodetic Planet::FixedToGeodetic(const Vec3& p_F) const {
  Geodetic out;
  const double a = equatorial_radius;
  if (shape == PlanetShape::kFlat) {
    out.latitude = p_F.x() / a;
    out.longitude = p_F.y() / a;
    out.altitude = -p_F.z();
    return out;
  }
  const double X = p_F.x(), Y = p_F.y(), Z = p_F.z();
  const double f = shape == PlanetShape::kSphere ? 0.0 : flattening;
  if (f == 0.0) {
    // Sphere: geodetic = geocentric; the centre maps to the north pole at h = −a. Plain square
    // roots (no overflow or underflow at planetary scales; hypot costs ≈ 4× as much), the
    // same expressions as SphereAltitude and NedToFixedAt.
    const double R = std::sqrt(X * X + Y * Y);
    out.longitude = R != 0.0 ? std::atan2(Y, X) : 0.0;
    out.latitude = R == 0.0 && Z == 0.0 ? std::numbers::pi / 2 : std::atan2(Z, R);
    out.altitude = SphereAltitude(p_F);
    return out;
  }
  double sphi = 0.0, cphi = 1.0;
  const double R = EllipsoidInverse(X, Y, Z, a, f, &sphi, &cphi, &out.altitude);
  out.longitude = R != 0.0 ? std::atan2(Y, X) : 0.0;
  out.latitude = std::atan2(sphi, cphi);
  return out;
}

Geodetic Planet::FixedToGeodeticAndNed(const Vec3& p_F, Mat3* R_FN, bool angles) const {
  if (shape != PlanetShape::kEllipsoid || flattening == 0.0) {
    Geodetic g = FixedToGeodetic(p_F);
    *R_FN = NedToFixedAt(p_F, g);
    return g;
  }
  Geodetic out;
  const double X = p_F.x(), Y = p_F.y(), Z = p_F.z();
  double sphi = 0.0, cphi = 1.0;
  const double R =
      EllipsoidInverse(X, Y, Z, equatorial_radius, flattening, &sphi, &cphi, &out.altitude);
  const double slam = R != 0.0 ? Y / R : 0.0, clam = R != 0.0 ? X / R : 1.0;
  *R_FN = NedFrame(sphi, cphi, slam, clam);
  if (angles) {
    out.longitude = R != 0.0 ? std::atan2(Y, X) : 0.0;
    out.latitude = std::atan2(sphi, cphi);
  } else {
    out.latitude = out.longitude = std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

// R_FN: columns are north, east, down at (φ, λ) in planet-fixed axes (geodetic normal).
Mat3 Planet::NedToFixed(double latitude, double longitude) const {
  if (shape == PlanetShape::kFlat) return Mat3::Identity();
  const double sphi = std::sin(latitude), cphi = std::cos(latitude);
  const double slam = std::sin(longitude), clam = std::cos(longitude);
  Mat3 R;
  R << -sphi * clam, -slam, -cphi * clam,  //
      -sphi * slam, clam, -cphi * slam,    //
      cphi, 0.0, -sphi;
  return R;
}

Mat3 Planet::NedToFixedAt(const Vec3& p_F, const Geodetic& g) const {
  if (shape == PlanetShape::kSphere) {
    const double X = p_F.x(), Y = p_F.y(), Z = p_F.z();
    const double R = std::sqrt(X * X + Y * Y);
    const double r = std::sqrt(X * X + Y * Y + Z * Z);
    if (R > 0.0) {
      // sin φ = Z/r, cos φ = R/r, sin λ = Y/R, cos λ = X/R (same frame as NedToFixed).
      const double sphi = p_F.z() / r, cphi = R / r;
      const double slam = p_F.y() / R, clam = p_F.x() / R;
      Mat3 M;
      M << -sphi * clam, -slam, -cphi * clam,  //
          -sphi * slam, clam, -cphi * slam,    //
          cphi, 0.0, -sphi;
      return M;
    }
  }
  if (shape == PlanetShape::kEllipsoid && flattening != 0.0) {
    Mat3 M;
    FixedToGeodeticAndNed(p_F, &M, false);
    return M;
  }
  return NedToFixed(g.latitude, g.longitude);
}

// R_IF = Rz(ω·t): F and I coincide at t = 0 and F turns about +z at ω.
Mat3 Planet::FixedToInertial(double t) const {
  if (shape == PlanetShape::kFlat) return Mat3::Identity();
  return RotZ(rotation_rate * t);
}

}  // namespace decel::env
