#include "decel/core/units.h"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

namespace decel {

namespace {
// Largest exponent of a unit term or of a dimension (m^64 is far beyond any physical unit).
constexpr int kMaxUnitExponent = 64;
}  // namespace
namespace {

struct UnitDef {
  std::string_view name;
  double scale;  // SI value of one unit
  Dimension dimension;
};

// Exact definitions: 1 ft = 0.3048 m, 1 lb = 0.45359237 kg, g0 = 9.80665 m/s^2 (NIST SP 811).
constexpr double kFt = 0.3048;
constexpr double kLbm = 0.45359237;
constexpr double kG0 = 9.80665;
constexpr double kLbf = kLbm * kG0;
constexpr double kSlug = kLbf / kFt;
constexpr double kDeg = std::numbers::pi / 180.0;

constexpr UnitDef kUnits[] = {
    {"m", 1.0, dim::kLength},
    {"km", 1000.0, dim::kLength},
    {"cm", 0.01, dim::kLength},
    {"mm", 0.001, dim::kLength},
    {"ft", kFt, dim::kLength},
    {"kft", 1000.0 * kFt, dim::kLength},
    {"in", 0.0254, dim::kLength},
    {"mi", 1609.344, dim::kLength},
    {"nmi", 1852.0, dim::kLength},
    {"s", 1.0, dim::kTime},
    {"ms", 1e-3, dim::kTime},
    {"min", 60.0, dim::kTime},
    {"h", 3600.0, dim::kTime},
    {"hr", 3600.0, dim::kTime},
    {"d", 86400.0, dim::kTime},
    {"kg", 1.0, dim::kMass},
    {"g", 1e-3, dim::kMass},
    {"t", 1000.0, dim::kMass},
    {"lbm", kLbm, dim::kMass},
    {"slug", kSlug, dim::kMass},
    {"N", 1.0, dim::kForce},
    {"kN", 1e3, dim::kForce},
    {"MN", 1e6, dim::kForce},
    {"lbf", kLbf, dim::kForce},
    {"klbf", 1e3 * kLbf, dim::kForce},
    {"kgf", kG0, dim::kForce},
    {"gee", kG0, dim::kAcceleration},  // standard gravity g0, for loads in Earth g (12 gee)
    {"Pa", 1.0, dim::kPressure},
    {"hPa", 100.0, dim::kPressure},
    {"kPa", 1e3, dim::kPressure},
    {"MPa", 1e6, dim::kPressure},
    {"bar", 1e5, dim::kPressure},
    {"mbar", 100.0, dim::kPressure},
    {"atm", 101325.0, dim::kPressure},
    {"psi", kLbf / (0.0254 * 0.0254), dim::kPressure},
    {"psf", kLbf / (kFt * kFt), dim::kPressure},
    {"J", 1.0, dim::kForce* dim::kLength},
    {"W", 1.0, dim::kForce* dim::kSpeed},
    {"K", 1.0, dim::kTemperature},
    {"degR", 5.0 / 9.0, dim::kTemperature},
    {"rad", 1.0, dim::kAngle},
    {"deg", kDeg, dim::kAngle},
    {"mrad", 1e-3, dim::kAngle},
    {"ppm", 1e-6, dim::kNone},  // parts per million (sensor scale-factor errors)
    {"rev", 2.0 * std::numbers::pi, dim::kAngle},
    {"rpm", 2.0 * std::numbers::pi / 60.0, dim::kAngularRate},
    {"mol", 1.0, dim::kAmount},
    {"kmol", 1e3, dim::kAmount},
};

const UnitDef* FindUnit(std::string_view name) {
  for (const auto& u : kUnits) {
    if (u.name == name) return &u;
  }
  return nullptr;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string Dimension::ToString() const {
  static constexpr std::string_view kBase[] = {"m", "kg", "s", "K", "rad", "mol"};
  std::string num, den;
  for (size_t i = 0; i < e.size(); ++i) {
    if (e[i] == 0) continue;
    std::string& side = e[i] > 0 ? num : den;
    if (!side.empty()) side += '*';
    side += kBase[i];
    int n = std::abs(e[i]);
    if (n != 1) side += fmt::format("^{}", n);
  }
  if (num.empty() && den.empty()) return "1";
  if (den.empty()) return num;
  return (num.empty() ? std::string(1, '1') : num) + "/" + den;
}

std::optional<double> ParseNumber(std::string_view text) {
  text = Trim(text);
  if (text.empty()) return std::nullopt;
  if (text.front() == '+') text.remove_prefix(1);
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

std::optional<UnitConversion> ParseUnit(std::string_view text, const Dimension& expected,
                                        std::string* error) {
  text = Trim(text);
  UnitConversion out;
  // Affine temperature units stand alone.
  if (text == "degC" || text == "C") return UnitConversion{1.0, 273.15, dim::kTemperature};
  if (text == "degF" || text == "F") {
    return UnitConversion{5.0 / 9.0, 273.15 - 32.0 * 5.0 / 9.0, dim::kTemperature};
  }
  // "lb" means pound-force where a force is expected, pound-mass otherwise.
  if (text == "lb") {
    if (expected == dim::kForce) return UnitConversion{kLbf, 0.0, dim::kForce};
    return UnitConversion{kLbm, 0.0, dim::kMass};
  }
  if (text.empty()) {
    if (error) *error = "empty unit";
    return std::nullopt;
  }
  // term (('*'|'/') term)*, term = name ('^' integer)? | "1"
  size_t i = 0;
  int sign = +1;
  bool expect_term = true;
  while (i < text.size()) {
    char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (!expect_term && (c == '*' || c == '/')) {
      sign = c == '*' ? +1 : -1;
      expect_term = true;
      ++i;
      continue;
    }
    if (!expect_term) {
      if (error) *error = fmt::format("unexpected '{}' in unit '{}'", c, text);
      return std::nullopt;
    }
    size_t start = i;
    while (i < text.size() &&
           (std::isalpha(static_cast<unsigned char>(text[i])) || text[i] == '1')) {
      ++i;
    }
    std::string_view name = text.substr(start, i - start);
    int power = 1;
    if (i < text.size() && text[i] == '^') {
      ++i;
      size_t ps = i;
      if (i < text.size() && text[i] == '-') ++i;
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
      std::string_view ptext = text.substr(ps, i - ps);
      auto [p, ec] = std::from_chars(ptext.data(), ptext.data() + ptext.size(), power);
      if (ec != std::errc() || p != ptext.data() + ptext.size()) {
        if (error) *error = fmt::format("bad exponent in unit '{}'", text);
        return std::nullopt;
      }
      // Compared without std::abs: std::abs(INT_MIN) is undefined and lets m^-2147483648 by.
      if (power > kMaxUnitExponent || power < -kMaxUnitExponent) {
        if (error) {
          *error = fmt::format("exponent {} in unit '{}' is out of range (at most ±{})", power,
                               text, kMaxUnitExponent);
        }
        return std::nullopt;
      }
    }
    if (name.empty()) {
      if (error) *error = fmt::format("malformed unit '{}'", text);
      return std::nullopt;
    }
    if (name != "1") {
      const UnitDef* u = name == "lb" ? FindUnit("lbm") : FindUnit(name);
      if (!u) {
        if (error) *error = fmt::format("unknown unit '{}' in '{}'", name, text);
        return std::nullopt;
      }
      out.scale *= std::pow(u->scale, sign * power);
      out.dimension = out.dimension * u->dimension.Pow(sign * power);
      // Bounded exponents keep the dimension arithmetic exact (no integer overflow) and the
      // scale a finite, non-zero number.
      for (int ex : out.dimension.e) {
        if (std::abs(ex) > kMaxUnitExponent) {
          if (error) *error = fmt::format("unit '{}' has an exponent out of range", text);
          return std::nullopt;
        }
      }
      if (!std::isfinite(out.scale) || out.scale == 0.0) {
        if (error) *error = fmt::format("unit '{}' is out of the range of numbers", text);
        return std::nullopt;
      }
    }
    expect_term = false;
  }
  if (expect_term) {
    if (error) *error = fmt::format("unit '{}' ends with an operator", text);
    return std::nullopt;
  }
  return out;
}

std::optional<double> ParseQuantity(std::string_view text, const Dimension& expected,
                                    std::string* error) {
  std::string_view s = Trim(text);
  // Split the leading number from the unit.
  size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  while (i < s.size() &&
         (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.' || s[i] == 'e' ||
          s[i] == 'E' ||
          ((s[i] == '-' || s[i] == '+') && i > 0 && (s[i - 1] == 'e' || s[i - 1] == 'E')))) {
    // Stop at an 'e' that does not start an exponent (e.g. a unit beginning with 'e').
    if ((s[i] == 'e' || s[i] == 'E') &&
        !(i + 1 < s.size() && (std::isdigit(static_cast<unsigned char>(s[i + 1])) ||
                               s[i + 1] == '-' || s[i + 1] == '+'))) {
      break;
    }
    ++i;
  }
  auto number = ParseNumber(s.substr(0, i));
  if (!number) {
    if (error) {
      *error = expected == dim::kNone ? fmt::format("expected a number, got '{}'", text)
                                      : fmt::format("expected a number with a unit of {}, got '{}'",
                                                    expected.ToString(), text);
    }
    return std::nullopt;
  }
  std::string_view unit = Trim(s.substr(i));
  if (unit.empty()) {
    if (expected == dim::kNone) return *number;
    if (error) {
      *error = fmt::format("missing unit: expected a quantity of {} (e.g. '{} {}'), got '{}'",
                           expected.ToString(), *number, expected.ToString(), text);
    }
    return std::nullopt;
  }
  std::string uerr;
  auto conv = ParseUnit(unit, expected, &uerr);
  if (!conv) {
    if (error) *error = uerr;
    return std::nullopt;
  }
  if (!(conv->dimension == expected)) {
    if (error) {
      *error = fmt::format("incompatible unit '{}': it is {}, expected {}", unit,
                           conv->dimension.ToString(), expected.ToString());
    }
    return std::nullopt;
  }
  const double si = conv->scale * *number + conv->offset;
  if (!std::isfinite(si)) {
    if (error) *error = fmt::format("'{}' is too large: not a finite number in SI units", text);
    return std::nullopt;
  }
  return si;
}

}  // namespace decel
