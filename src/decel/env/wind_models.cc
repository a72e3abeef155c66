#include "decel/env/wind_models.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace decel::env {

Vec3 NoWind::VelocityNed(double /*altitude*/, double /*time*/, bool* /*out_of_range*/) const {
  return Vec3::Zero();
}

Vec3 ConstantWind::VelocityNed(double /*altitude*/, double /*time*/, bool* /*out_of_range*/) const {
  return v_ned_;
}

Vec3 LinearShearWind::VelocityNed(double altitude, double /*time*/, bool* /*out_of_range*/) const {
  // v(h) = v_ref + dv/dh (h - h_ref), per NED component.
  return v_ref_ + gradient_ * (altitude - h_ref_);
}

TableWind::TableWind(std::vector<double> altitude, std::vector<double> north,
                     std::vector<double> east, std::vector<double> down)
    : tables_(std::make_shared<const Tables>(
          Tables{Table1D(altitude, std::move(north)), Table1D(altitude, std::move(east)),
                 Table1D(std::move(altitude), std::move(down))})) {}

TableWind TableWind::FromZonal(std::vector<double> altitude, std::vector<double> zonal,
                               std::vector<double> meridional, std::vector<double> vertical) {
  // north = meridional, east = zonal, down = -vertical.
  for (double& w : vertical) w = -w;
  return TableWind(std::move(altitude), std::move(meridional), std::move(zonal),
                   std::move(vertical));
}

TableWind TableWind::WithScale(double factor) const {
  if (!(factor >= 0.0) || !std::isfinite(factor)) {
    throw std::invalid_argument("wind table: scale must be finite and >= 0");
  }
  TableWind out = *this;
  out.scale_ = factor;
  return out;
}

Vec3 TableWind::VelocityNed(double altitude, double /*time*/, bool* out_of_range) const {
  const Tables& t = *tables_;
  return Vec3(scale_ * t.north.Evaluate(altitude, out_of_range),
              scale_ * t.east.Evaluate(altitude, out_of_range),
              scale_ * t.down.Evaluate(altitude, out_of_range));
}

GroundTaperWind::GroundTaperWind(std::shared_ptr<const Wind> inner, double height)
    : inner_(std::move(inner)), height_(height) {
  if (!inner_) throw std::invalid_argument("ground taper: no wind");
  if (!(height > 0.0) || !std::isfinite(height)) {
    throw std::invalid_argument("ground taper: the height must be finite and > 0");
  }
}

Vec3 GroundTaperWind::VelocityNed(double altitude, double time, bool* out_of_range) const {
  Vec3 v = inner_->VelocityNed(altitude, time, out_of_range);
  if (altitude >= height_) return v;
  // min(1, max(h, 0)/H) times the wind.
  return altitude > 0.0 ? Vec3(v * (altitude / height_)) : Vec3(Vec3::Zero());
}

PowerLawWind::PowerLawWind(const PowerLawWindParams& p) : params_(p) {
  auto finite = [](double x) { return std::isfinite(x); };
  if (!(p.speed_at_reference >= 0.0) || !finite(p.speed_at_reference)) {
    throw std::invalid_argument("power-law wind: speed_at_reference must be finite and >= 0");
  }
  if (!(p.reference_altitude > 0.0) || !finite(p.reference_altitude)) {
    throw std::invalid_argument("power-law wind: reference_altitude must be finite and > 0");
  }
  if (!(p.exponent >= 0.0) || !finite(p.exponent)) {
    throw std::invalid_argument("power-law wind: exponent must be finite and >= 0");
  }
  if (!finite(p.direction_to)) {
    throw std::invalid_argument("power-law wind: the direction must be finite");
  }
  cos_psi_ = std::cos(p.direction_to);
  sin_psi_ = std::sin(p.direction_to);
}

double PowerLawWind::Speed(double altitude) const {
  // V(h) = V_ref (h/h_ref)^alpha above the ground, 0 at and below it.
  if (!(altitude > 0.0)) return 0.0;
  return params_.speed_at_reference *
         std::pow(altitude / params_.reference_altitude, params_.exponent);
}

Vec3 PowerLawWind::VelocityNed(double altitude, double /*time*/, bool* /*out_of_range*/) const {
  const double v = Speed(altitude);
  return Vec3(v * cos_psi_, v * sin_psi_, 0.0);
}

}  // namespace decel::env
