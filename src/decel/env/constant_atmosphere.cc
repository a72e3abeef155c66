#include "decel/env/constant_atmosphere.h"

#include <cmath>
#include <stdexcept>

namespace decel::env {
namespace {
// Molar gas constant [J/(mol K)], CODATA 2018 (exact since the 2019 SI).
constexpr double kMolarGasConstant = 8.314462618;

bool PositiveFinite(double x) { return x > 0.0 && std::isfinite(x); }
}  // namespace

double ConstantAtmosphere::GasLawPressure(const ConstantAtmosphereParams& p) {
  return p.density * (kMolarGasConstant / p.molar_mass) * p.temperature;
}

ConstantAtmosphere::ConstantAtmosphere(const ConstantAtmosphereParams& p) {
  if (!PositiveFinite(p.density)) {
    throw std::invalid_argument("constant atmosphere: density must be finite and > 0");
  }
  if (!PositiveFinite(p.temperature)) {
    throw std::invalid_argument("constant atmosphere: temperature must be finite and > 0");
  }
  if (!PositiveFinite(p.molar_mass)) {
    throw std::invalid_argument("constant atmosphere: molar_mass must be finite and > 0");
  }
  if (!(p.gamma > 1.0) || !std::isfinite(p.gamma)) {
    throw std::invalid_argument("constant atmosphere: gamma must be finite and > 1");
  }
  const double gas_law = GasLawPressure(p);
  if (p.pressure) {
    if (!PositiveFinite(*p.pressure)) {
      throw std::invalid_argument("constant atmosphere: pressure must be finite and > 0");
    }
    if (!(std::abs(*p.pressure - gas_law) <= kPressureTolerance * gas_law)) {
      throw std::invalid_argument(
          "constant atmosphere: the pressure departs from rho R T / M by more than 0.1 %");
    }
  }
  sample_.density = p.density;
  sample_.temperature = p.temperature;
  sample_.pressure = p.pressure ? *p.pressure : gas_law;
  // a = sqrt(gamma (R/M) T).
  sample_.speed_of_sound = std::sqrt(p.gamma * (kMolarGasConstant / p.molar_mass) * p.temperature);
}

AtmosphereSample ConstantAtmosphere::Evaluate(double /*altitude*/, bool* /*out_of_range*/) const {
  return sample_;
}

}  // namespace decel::env
