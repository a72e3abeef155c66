#include "decel/mc/footprint.h"

#include <cmath>
#include <numbers>

namespace decel::mc {

Ellipse ConfidenceEllipse(const std::vector<double>& east, const std::vector<double>& north,
                          double probability) {
  Ellipse el;
  const size_t n = std::min(east.size(), north.size());
  el.n = n;
  if (n < 2) return el;
  double me = 0.0, mn = 0.0;
  for (size_t i = 0; i < n; ++i) {
    me += east[i];
    mn += north[i];
  }
  me /= static_cast<double>(n);
  mn /= static_cast<double>(n);
  double see = 0.0, snn = 0.0, sen = 0.0;
  for (size_t i = 0; i < n; ++i) {
    see += (east[i] - me) * (east[i] - me);
    snn += (north[i] - mn) * (north[i] - mn);
    sen += (east[i] - me) * (north[i] - mn);
  }
  const double d = static_cast<double>(n - 1);
  return EllipseFromMoments(n, me, mn, see / d, snn / d, sen / d, probability);
}

Ellipse EllipseFromMoments(size_t n, double me, double mn, double see, double snn, double sen,
                           double probability) {
  Ellipse el;
  el.n = n;
  if (n < 2) return el;
  // Eigenvalues of the symmetric 2×2 covariance [[snn, sen], [sen, see]] (north, east axes).
  const double tr = 0.5 * (snn + see);
  const double disc = std::sqrt(0.25 * (snn - see) * (snn - see) + sen * sen);
  const double l1 = tr + disc, l2 = std::max(tr - disc, 0.0);
  const double k2 = -2.0 * std::log(1.0 - probability);
  el.center_east = me;
  el.center_north = mn;
  el.semi_major = std::sqrt(k2 * l1);
  el.semi_minor = std::sqrt(k2 * l2);
  // Major axis direction: angle θ from north towards east with tan 2θ = 2 s_en / (s_nn − s_ee).
  double theta = 0.5 * std::atan2(2.0 * sen, snn - see);
  double deg = theta * 180.0 / std::numbers::pi;
  if (deg < 0.0) deg += 180.0;
  if (deg >= 180.0) deg -= 180.0;
  el.clock_angle_deg = deg;
  el.sigma_east = std::sqrt(see);
  el.sigma_north = std::sqrt(snn);
  el.correlation = see > 0.0 && snn > 0.0 ? sen / std::sqrt(see * snn) : 0.0;
  return el;
}

bool InsidePolygon(const std::vector<std::pair<double, double>>& poly, double e, double n) {
  bool inside = false;
  const size_t m = poly.size();
  for (size_t i = 0, j = m - 1; i < m; j = i++) {
    const auto [ei, ni] = poly[i];
    const auto [ej, nj] = poly[j];
    // On the edge (collinear and within its bounding box).
    const double cross = (ej - ei) * (n - ni) - (nj - ni) * (e - ei);
    if (std::abs(cross) <= 1e-12 * (1.0 + std::abs(ej - ei) + std::abs(nj - ni)) &&
        e >= std::min(ei, ej) && e <= std::max(ei, ej) && n >= std::min(ni, nj) &&
        n <= std::max(ni, nj)) {
      return true;
    }
    if ((ni > n) != (nj > n) && e < (ej - ei) * (n - ni) / (nj - ni) + ei) inside = !inside;
  }
  return inside;
}

void MeanPoint::Add(double lat_deg, double lon_deg) {
  if (k_ == 0) first_ = lon_deg;
  if (lon_deg - first_ > 180.0) lon_deg -= 360.0;
  if (lon_deg - first_ < -180.0) lon_deg += 360.0;
  ++k_;
  lat_ += (lat_deg - lat_) / static_cast<double>(k_);
  lon_ += (lon_deg - lon_) / static_cast<double>(k_);
}

double MeanPoint::longitude_deg() const {
  double lon = lon_;
  if (lon > 180.0) lon -= 360.0;
  if (lon <= -180.0) lon += 360.0;
  return lon;
}

TangentFrame::TangentFrame(const env::Planet& planet, double lat0_deg, double lon0_deg)
    : planet_(planet) {
  const double d2r = std::numbers::pi / 180.0;
  p0_ = planet_.GeodeticToFixed({lat0_deg * d2r, lon0_deg * d2r, 0.0});
  r_fn_ = planet_.NedToFixed(lat0_deg * d2r, lon0_deg * d2r);
}

std::pair<double, double> TangentFrame::EastNorth(double lat_deg, double lon_deg) const {
  const double d2r = std::numbers::pi / 180.0;
  const Vec3 d =
      r_fn_.transpose() * (planet_.GeodeticToFixed({lat_deg * d2r, lon_deg * d2r, 0.0}) - p0_);
  return {d.y(), d.x()};
}

}  // namespace decel::mc
