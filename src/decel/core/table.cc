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
  BuildIndex();
}

void Table1D::BuildIndex() {
  // Below this many breakpoints the binary search is as fast as the index (a few compares).
  constexpr size_t kIndexedFrom = 32;
  const size_t n = x_.size();
  if (n < kIndexedFrom || n > (size_t{1} << 30)) return;
  const size_t cells = 2 * n;
  cells_per_unit_ = static_cast<double>(cells) / (x_.back() - x_.front());
  if (!(cells_per_unit_ > 0.0 && cells_per_unit_ < 1e300)) {  // a range of subnormal width
    cells_per_unit_ = 0.0;
    return;
  }
  cell_start_.resize(cells + 1);
  size_t i = 0;
  for (size_t c = 0; c <= cells; ++c) {
    const double edge = x_.front() + static_cast<double>(c) / cells_per_unit_;
    while (i + 2 < n && x_[i + 1] <= edge) ++i;
    cell_start_[c] = static_cast<uint32_t>(i);
  }
}

size_t Table1D::Locate(double x, double* frac, bool* out_of_range) const {
  // Inside the range (not NaN) through the index; the edges, NaN and short tables as before.
  if (cell_start_.empty() || !(x >= x_.front() && x <= x_.back())) {
    return LocateOnAxis(x_, x, frac, out_of_range);
  }
  const size_t last = x_.size() - 2;  // the last segment
  const auto cell =
      std::min(static_cast<size_t>((x - x_.front()) * cells_per_unit_), cell_start_.size() - 1);
  size_t i = cell_start_[cell];
  // The cell's start is the segment of its lower edge; rounding of the cell number can put x
  // just below it. Then forward to the last segment that begins at or before x (upper_bound's,
  // clamped to `last`), by bisection if the cell holds many breakpoints.
  while (i > 0 && x_[i] > x) --i;
  for (int walked = 0; i < last && x_[i + 1] <= x; ++i) {
    if (++walked == 8) {
      const auto from = x_.begin() + static_cast<std::ptrdiff_t>(i + 1);
      i = std::min(static_cast<size_t>(std::upper_bound(from, x_.end(), x) - x_.begin()) - 1, last);
      break;
    }
  }
  *frac = (x - x_[i]) / (x_[i + 1] - x_[i]);
  return i;
}

size_t Table1D::Segment(double x) const {
  double f;
  return Locate(x, &f, nullptr);
}

double Table1D::Evaluate(double x, bool* out_of_range) const {
  if (x_.size() == 1) {
    if (x != x_[0] && out_of_range) *out_of_range = true;
    return y_[0];
  }
  double f;
  size_t i = Locate(x, &f, out_of_range);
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
