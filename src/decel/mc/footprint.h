// Landing (or release) footprints: points in a local east/north frame, the 95 % confidence
// ellipse of their scatter, and the share inside a target polygon (Dragonfly POST2 paper,
// Fig. 18: major and minor axes, clock angle, percent inside the box).
//
// The ellipse is the bivariate-normal probability contour of the sample covariance S: the
// semi-axes are √(χ²₂(p) λ) with λ the eigenvalues of S and χ²₂(p) = −2 ln(1 − p)
// (5.991 for p = 0.95); the clock angle is the major axis direction measured from north
// towards east, in [0°, 180°).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "decel/env/planet.h"

namespace decel::mc {

struct Ellipse {
  double center_east = 0.0, center_north = 0.0;  ///< m
  double semi_major = 0.0, semi_minor = 0.0;     ///< m
  double clock_angle_deg = 0.0;                  ///< major axis from north towards east
  double sigma_east = 0.0, sigma_north = 0.0, correlation = 0.0;
  std::size_t n = 0;
};

/// The `probability` contour ellipse of the points (east[i], north[i]) [m].
Ellipse ConfidenceEllipse(const std::vector<double>& east, const std::vector<double>& north,
                          double probability = 0.95);

/// The same from the sample moments of n points: means [m] and sample (co)variances (n − 1
/// denominators) [m²].
Ellipse EllipseFromMoments(std::size_t n, double mean_east, double mean_north, double var_east,
                           double var_north, double cov_en, double probability = 0.95);

/// The running mean of geodetic points [deg], each longitude taken within 180° of the first
/// one, so points on both sides of the ±180° meridian average to a point between them.
class MeanPoint {
 public:
  void Add(double lat_deg, double lon_deg);
  size_t count() const { return k_; }
  double latitude_deg() const { return lat_; }
  double longitude_deg() const;  ///< in (−180°, 180°]

 private:
  size_t k_ = 0;
  double lat_ = 0.0, lon_ = 0.0, first_ = 0.0;
};

/// East/north [m] of geodetic points in the tangent (north/east) frame of the planet's
/// ellipsoid at an origin on its surface.
class TangentFrame {
 public:
  TangentFrame(const env::Planet& planet, double lat0_deg, double lon0_deg);
  std::pair<double, double> EastNorth(double lat_deg, double lon_deg) const;

 private:
  const env::Planet& planet_;
  Vec3 p0_;
  Mat3 r_fn_;
};

/// True if (e, n) is inside the polygon (vertices in order, east/north in m), by the even–odd
/// crossing rule; a point on an edge counts as inside.
bool InsidePolygon(const std::vector<std::pair<double, double>>& polygon, double e, double n);

}  // namespace decel::mc
