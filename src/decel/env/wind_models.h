// Wind models (docs/atmosphere.md, "Winds"): the velocity of the air relative to the
// planet-fixed frame F, in local north-east-down (N) components, as a function of geometric
// altitude [m]. None of these depends on time. All are immutable; VelocityNed never allocates.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "decel/core/table.h"
#include "decel/env/wind.h"

namespace decel::env {

/// Still air: v = 0.
class NoWind final : public Wind {
 public:
  Vec3 VelocityNed(double altitude, double time, bool* out_of_range = nullptr) const override;
  std::string name() const override { return "none"; }
};

/// A uniform, steady wind v_N [m/s] (north, east, down). A wind "from the west" blowing
/// toward the east has a positive east component (NESC case 7: east = +20 ft/s).
class ConstantWind final : public Wind {
 public:
  explicit ConstantWind(const Vec3& v_ned) : v_ned_(v_ned) {}
  Vec3 VelocityNed(double altitude, double time, bool* out_of_range = nullptr) const override;
  std::string name() const override { return "constant"; }

 private:
  Vec3 v_ned_;
};

/// Linear shear, per component: v_N(h) = v_ref + gradient (h - h_ref), with v_ref [m/s],
/// gradient [1/s] (m/s per m) and h_ref [m]. Not clamped: defined at every altitude.
/// NESC case 8: east = (0.003 h - 20) ft/s with h in ft, i.e. v_ref east = -20 ft/s at
/// h_ref = 0 and gradient east = 0.003 1/s.
class LinearShearWind final : public Wind {
 public:
  LinearShearWind(const Vec3& v_ref_ned, const Vec3& gradient_ned, double reference_altitude)
      : v_ref_(v_ref_ned), gradient_(gradient_ned), h_ref_(reference_altitude) {}
  Vec3 VelocityNed(double altitude, double time, bool* out_of_range = nullptr) const override;
  std::string name() const override { return "linear_shear"; }

 private:
  Vec3 v_ref_, gradient_;
  double h_ref_;
};

/// A wind profile tabulated against geometric altitude [m], NED components [m/s], linear
/// between the altitudes, times a factor `scale` (1 unless given); outside the altitudes the
/// edge value is held and out_of_range is set. v(h) = scale * interpolated(h), per component,
/// so the factor multiplies the tabulated wind exactly (a dispersible wind magnitude).
class TableWind final : public Wind {
 public:
  /// Throws std::invalid_argument unless `altitude` is strictly increasing and every
  /// component has one value per altitude.
  TableWind(std::vector<double> altitude, std::vector<double> north, std::vector<double> east,
            std::vector<double> down);
  /// From meteorological components: zonal u (positive toward the east), meridional v
  /// (positive toward the north), vertical w (positive up). NED = (v, u, -w).
  static TableWind FromZonal(std::vector<double> altitude, std::vector<double> zonal,
                             std::vector<double> meridional, std::vector<double> vertical);

  Vec3 VelocityNed(double altitude, double time, bool* out_of_range = nullptr) const override;
  std::string name() const override { return "table"; }

  /// The factor on the tabulated components.
  double scale() const { return scale_; }
  /// The same table (shared, not copied) with factor `factor`. Throws std::invalid_argument
  /// unless factor is finite and >= 0.
  TableWind WithScale(double factor) const;

 private:
  struct Tables {
    Table1D north, east, down;
  };
  std::shared_ptr<const Tables> tables_;
  double scale_ = 1.0;
};

/// Any wind brought linearly to zero at the ground over the lowest `height` metres (no slip):
///   v(h) = min(1, max(h, 0) / height) * inner(h).
/// It is what a sounding tabulated with a zero row at the ground and its next row at `height`
/// does under linear interpolation; applied after the gust, it tapers the gust too.
class GroundTaperWind final : public Wind {
 public:
  /// Throws std::invalid_argument on a null inner wind or a height that is not finite and > 0.
  GroundTaperWind(std::shared_ptr<const Wind> inner, double height);
  Vec3 VelocityNed(double altitude, double time, bool* out_of_range = nullptr) const override;
  std::string name() const override { return inner_->name(); }
  const std::shared_ptr<const Wind>& inner() const { return inner_; }
  double height() const { return height_; }

 private:
  std::shared_ptr<const Wind> inner_;
  double height_;
};

/// Parameters of a power-law wind profile, SI.
struct PowerLawWindParams {
  double speed_at_reference = 0.0;     ///< V_ref [m/s] at reference_altitude, >= 0
  double reference_altitude = 1000.0;  ///< h_ref [m], > 0
  double exponent = 1.0 / 7.0;         ///< alpha, >= 0 (1/7: neutral surface layer)
  double direction_to = 0.0;           ///< psi [rad], where the wind blows toward,
                                       ///< clockwise from north (pi/2: toward the east)
};

/// A horizontal wind of constant direction whose speed follows the power law of the
/// atmospheric surface layer (Hellmann 1916; the 1/7 exponent of neutral stability, e.g.
/// Peterson & Hennessey, J. Appl. Meteor. 17, 1978):
///   V(h) = V_ref (h / h_ref)^alpha for h > 0, V(h) = 0 for h <= 0 (no slip at the ground),
///   v_N = V(h) (cos psi, sin psi, 0).
/// Defined at every altitude (out_of_range is never set). Turbulence is the `gust` field
/// (gust_model.h) added on top.
class PowerLawWind final : public Wind {
 public:
  /// Throws std::invalid_argument if a parameter is out of its range or not finite.
  explicit PowerLawWind(const PowerLawWindParams& params);
  Vec3 VelocityNed(double altitude, double time, bool* out_of_range = nullptr) const override;
  std::string name() const override { return "power_law"; }
  const PowerLawWindParams& params() const { return params_; }
  /// The speed V(h) [m/s].
  double Speed(double altitude) const;

 private:
  PowerLawWindParams params_;
  double cos_psi_ = 1.0, sin_psi_ = 0.0;
};

}  // namespace decel::env
