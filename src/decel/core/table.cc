#include "decel/core/table.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace decel {
namespace {

void CheckIncreasing(const std::vector<double>& x, const char* what) {
  if (x.empty()) throw std::invalid_argument(fmt::format("{}: no breakpoints", what));
  for (size_t i = 1; i < x.size(); ++i) {
    if (!(x[i] > x[i - 1])) {
      throw std::invalid_argument(
          fmt::format("{}: breakpoints must be strictly increasing (entry {} = {} after {})", what,
                      i, x[i], x[i - 1]));
    }
  }
}

// Index i with axis[i] <= x < axis[i+1] (clamped to a valid segment), and the fraction.
inline size_t LocateOnAxis(const std::vector<double>& axis, double x, double* frac, bool* out) {
  const size_t n = axis.size();
  if (n == 1) {
    *frac = 0.0;
    if (x != axis[0] && out) *out = true;
    return 0;
  }
  if (x < axis.front()) {
    if (out) *out = true;
    *frac = 0.0;
    return 0;
  }
  if (x > axis.back()) {
    if (out) *out = true;
    *frac = 1.0;
    return n - 2;
  }
  size_t i = static_cast<size_t>(std::upper_bound(axis.begin(), axis.end(), x) - axis.begin());
  i = std::clamp<size_t>(i, 1, n - 1) - 1;
  *frac = (x - axis[i]) / (axis[i + 1] - axis[i]);
  return i;
}

}  // namespace

Table1D::Table1D(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  if (x_.size() != y_.size()) {
    throw std::invalid_argument(
        fmt::format("table: {} breakpoints but {} values", x_.size(), y_.size()));
  }
  CheckIncreasing(x_, "table");
}

size_t Table1D::Locate(double x, double* frac, bool* out_of_range) const {
  return LocateOnAxis(x_, x, frac, out_of_range);
}

size_t Table1D::Segment(double x) const {
  double f;
  return LocateOnAxis(x_, x, &f, nullptr);
}

double Table1D::Evaluate(double x, bool* out_of_range) const {
  if (x_.size() == 1) {
    if (x != x_[0] && out_of_range) *out_of_range = true;
    return y_[0];
  }
  double f;
  size_t i = LocateOnAxis(x_, x, &f, out_of_range);
  return y_[i] + f * (y_[i + 1] - y_[i]);
}

double Table1D::Slope(double x) const {
  if (x_.size() < 2 || x < x_.front() || x > x_.back()) return 0.0;
  size_t i = Segment(x);
  return (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
}

GridTable::GridTable(std::vector<std::vector<double>> axes, std::vector<double> values)
    : axes_(std::move(axes)), values_(std::move(values)) {
  if (axes_.empty() || axes_.size() > kMaxDims) {
    throw std::invalid_argument(
        fmt::format("grid table: {} axes given, 1 to {} supported", axes_.size(), kMaxDims));
  }
  size_t n = 1;
  for (size_t d = 0; d < axes_.size(); ++d) {
    CheckIncreasing(axes_[d], "grid table axis");
    n *= axes_[d].size();
  }
  if (n != values_.size()) {
    throw std::invalid_argument(
        fmt::format("grid table: axes need {} values, {} given", n, values_.size()));
  }
  size_t s = 1;
  for (size_t d = axes_.size(); d-- > 0;) {
    stride_[d] = s;
    s *= axes_[d].size();
  }
}

// The interpolation with the number of axes ND a compile-time constant: the loops unroll and
// the index and weight arrays stay in registers. The operations and their order are those of the
// general loop, so the result is the same bit for bit whatever ND.
template <size_t ND>
double GridTable::EvaluateDims(const double* x, bool* out_of_range) const {
  std::array<size_t, kMaxDims> idx{};
  std::array<double, kMaxDims> frac{};
  std::array<size_t, kMaxDims> step{};
  for (size_t d = 0; d < ND; ++d) {
    idx[d] = LocateOnAxis(axes_[d], x[d], &frac[d], out_of_range);
    step[d] = axes_[d].size() > 1 ? stride_[d] : 0;
  }
  size_t base = 0;
  for (size_t d = 0; d < ND; ++d) base += idx[d] * stride_[d];
  // Sum over the 2^ND corners of the cell.
  double sum = 0.0;
  constexpr size_t corners = size_t{1} << ND;
  for (size_t c = 0; c < corners; ++c) {
    double w = 1.0;
    size_t off = base;
    for (size_t d = 0; d < ND; ++d) {
      if (c & (size_t{1} << d)) {
        w *= frac[d];
        off += step[d];
      } else {
        w *= 1.0 - frac[d];
      }
    }
    if (w != 0.0) sum += w * values_[off];
  }
  return sum;
}

double GridTable::Evaluate(const double* x, bool* out_of_range) const {
  static_assert(kMaxDims == 4);
  switch (axes_.size()) {
    case 1:
      return EvaluateDims<1>(x, out_of_range);
    case 2:
      return EvaluateDims<2>(x, out_of_range);
    case 3:
      return EvaluateDims<3>(x, out_of_range);
    default:
      return EvaluateDims<4>(x, out_of_range);
  }
}

}  // namespace decel
