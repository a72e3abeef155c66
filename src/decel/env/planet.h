// A planet as data: reference shape, rotation and gravitation (docs/planets.md).
// Frames (docs/notation.md): I planet-centred inertial, F planet-fixed (coincides with I at
// t = 0, rotates about +z at rotation_rate), N local north-east-down.
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "decel/core/rotation.h"
#include "decel/env/gravity.h"

namespace decel::env {

enum class PlanetShape {
  kFlat,       ///< F is the NED frame of the origin; x north, y east, z down; no rotation.
  kSphere,     ///< radius = equatorial_radius
  kEllipsoid,  ///< oblate spheroid (equatorial_radius, flattening)
};

/// Geodetic coordinates: latitude and longitude [rad], geometric height above the reference
/// surface [m] (for a flat planet: latitude = north/R, longitude = east/R, R the equatorial
/// radius, for reporting only).
struct Geodetic {
  double latitude = 0.0;
  double longitude = 0.0;
  double altitude = 0.0;
};

struct Planet {
  std::string name;
  PlanetShape shape = PlanetShape::kEllipsoid;
  double equatorial_radius = 0.0;  ///< m
  double flattening = 0.0;         ///< f = (a - b)/a; 0 for a sphere
  double rotation_rate = 0.0;      ///< rad/s about +z of I
  double gm = 0.0;                 ///< m^3/s^2 (informative; gravity holds its own)
  std::shared_ptr<const Gravity> gravity;

  /// Planet-fixed position [m] of a geodetic point.
  Vec3 GeodeticToFixed(const Geodetic& g) const;
  /// Geodetic coordinates of a planet-fixed position (exact to < 1e-9 m on the ellipsoid).
  Geodetic FixedToGeodetic(const Vec3& p_F) const;
  /// FixedToGeodetic(p_F) and R_FN there (NedToFixedAt(p_F, FixedToGeodetic(p_F))), bit for
  /// bit, from one inversion. `angles = false` leaves the latitude and longitude NaN (two atan2
  /// calls fewer; the height and R_FN are the same): what the derivative needs.
  Geodetic FixedToGeodeticAndNed(const Vec3& p_F, Mat3* R_FN, bool angles = true) const;
  /// On a sphere, the height |p_F| − radius: FixedToGeodetic(p_F).altitude without the
  /// latitude and longitude (two atan2 calls), bit for bit.
  double SphereAltitude(const Vec3& p_F) const {
    return std::sqrt(p_F.x() * p_F.x() + p_F.y() * p_F.y() + p_F.z() * p_F.z()) - equatorial_radius;
  }
  /// R_FN: maps local NED components at (lat, lon) to planet-fixed components.
  Mat3 NedToFixed(double latitude, double longitude) const;
  /// The same R_FN at the planet-fixed point p_F whose geodetic coordinates are `g`
  /// (= FixedToGeodetic(p_F)), without trigonometric calls: the sines and cosines of the
  /// longitude are ratios of p_F's components, those of the latitude too on a sphere
  /// (geodetic = geocentric) and, on an ellipsoid, those the inversion of p_F gives.
  Mat3 NedToFixedAt(const Vec3& p_F, const Geodetic& g) const;
  /// R_IF at time t [s]: maps planet-fixed components to inertial ones.
  Mat3 FixedToInertial(double t) const;
  /// Angular velocity of F relative to I, in I (and F) components: (0, 0, rotation_rate).
  Vec3 AngularVelocity() const { return Vec3(0.0, 0.0, rotation_rate); }
};

}  // namespace decel::env
