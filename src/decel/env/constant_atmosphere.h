// An atmosphere of constant properties (docs/atmosphere.md, "Constant"): the same air at
// every altitude, for analytic checks (terminal speed, exponential decay of a drag-only body)
// and wind-tunnel-like cases. Density and temperature are given; the pressure is either given
// and then checked against the ideal gas law p = rho R T / M, or derived from it.
#pragma once

#include <optional>
#include <string>

#include "decel/env/atmosphere.h"

namespace decel::env {

/// Parameters of a constant atmosphere, SI.
struct ConstantAtmosphereParams {
  double density = 1.225;          ///< rho [kg/m^3], > 0
  double temperature = 288.15;     ///< T [K], > 0
  std::optional<double> pressure;  ///< p [Pa], > 0; absent: rho R T / M
  double molar_mass = 0.0289644;   ///< M [kg/mol], > 0 (default: Earth air, US 1976 M0)
  double gamma = 1.4;              ///< ratio of specific heats, > 1
};

/// rho, T constant; p as given (within kPressureTolerance of the gas law) or rho R T / M;
/// a = sqrt(gamma R T / M); R = 8.314462618 J/(mol K) (CODATA 2018, exact in SI 2019).
/// Defined at every altitude (out_of_range is never set). Never allocates.
class ConstantAtmosphere final : public Atmosphere {
 public:
  /// Largest accepted |p - rho R T/M| / (rho R T/M) for a given pressure: 0.1 %, looser
  /// than the rounding of four-significant-figure inputs (<= 0.015 % for the three), tight
  /// enough to catch a wrong unit, molar mass or temperature scale.
  static constexpr double kPressureTolerance = 1e-3;

  /// Throws std::invalid_argument if a parameter is out of range or not finite, or a given
  /// pressure departs from the gas law by more than kPressureTolerance.
  explicit ConstantAtmosphere(const ConstantAtmosphereParams& params);

  /// rho R T / M [Pa] of the parameters (the pressure a deck may omit).
  static double GasLawPressure(const ConstantAtmosphereParams& params);

  AtmosphereSample Evaluate(double altitude, bool* out_of_range = nullptr) const override;
  std::string name() const override { return "constant"; }

 private:
  AtmosphereSample sample_;
};

}  // namespace decel::env
