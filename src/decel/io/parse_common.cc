#include "decel/io/parse_common.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace decel::io {

using decelerator::ConnectorLaw;

double ParseTickPeriod(const MapReader& r, double start_time, double end_time) {
  const double period = r.Quantity("period", dim::kTime, std::nullopt, MapReader::Positive());
  const double span = std::max({1.0, std::abs(start_time), std::abs(end_time)});
  if (period > 0.0 && std::isfinite(span) && period < 1e-12 * span) {
    r.Error("period", fmt::format("{} s is finer than the run's clock resolves: at least {} s "
                                  "(1e-12 of the end time, and of 1 s)",
                                  period, 1e-12 * span));
    return 0.0;
  }
  return period;
}

Table1D ParseBreakpointTable(const MapReader& t, const char* x_key, const Dimension& x_dim,
                             const char* y_key, const Dimension& y_dim, bool need_two) {
  auto x = t.QuantityList(x_key, x_dim);
  auto y = t.QuantityList(y_key, y_dim);
  if (x.size() != y.size()) {
    t.Error(y_key, fmt::format("{} values for {} breakpoints", y.size(), x.size()));
    return Table1D();
  }
  if (x.empty()) return Table1D();
  if (x.size() < 2 && need_two) {
    t.Error(x_key, "a table needs at least two breakpoints");
    return Table1D();
  }
  try {
    return Table1D(std::move(x), std::move(y));
  } catch (const std::invalid_argument& e) {
    t.Error(x_key, e.what());
    return Table1D();
  }
}

ConnectorLaw ParseConnectorLaw(const MapReader& r, bool allow_zero_k) {
  ConnectorLaw c;
  const std::string law = r.Choice("law", {"linear", "three_region", "spring_damper"}, "linear");
  c.kind = law == "linear"         ? ConnectorLaw::Kind::kLinear
           : law == "three_region" ? ConnectorLaw::Kind::kThreeRegion
                                   : ConnectorLaw::Kind::kSpringDamper;
  c.k = r.Quantity("k", dim::kStiffness, std::nullopt,
                   allow_zero_k ? MapReader::NonNegative() : MapReader::Positive());
  c.damping = r.Quantity("damping", dim::kDamping, 0.0, MapReader::NonNegative());
  if (c.kind == ConnectorLaw::Kind::kThreeRegion) {
    c.k2 = r.Quantity("k2", dim::kStiffness, std::nullopt, MapReader::Positive());
    c.k3 = r.Quantity("k3", dim::kStiffness, std::nullopt, MapReader::Positive());
    c.break_elongation =
        r.Quantity("break_elongation", dim::kLength, std::nullopt, MapReader::Positive());
  }
  if (c.kind == ConnectorLaw::Kind::kLinear) c.tension_only = r.Bool("tension_only", true);
  return c;
}

}  // namespace decel::io
