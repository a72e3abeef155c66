// Tabulated functions with linear and multilinear interpolation. Leaving a table's range
// clamps to the edge AND reports it (the caller records that in the run summary); nothing is
// silently extrapolated.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace decel {

/// y(x) on strictly increasing breakpoints, linear between them.
class Table1D {
 public:
  Table1D() = default;
  /// Throws std::invalid_argument unless x is strictly increasing and sizes match (≥ 1 point).
  Table1D(std::vector<double> x, std::vector<double> y);

  /// Linear interpolation; outside [x_front, x_back] returns the edge value and sets
  /// *out_of_range (if given) to true. Never allocates.
  double Evaluate(double x, bool* out_of_range = nullptr) const;
  /// dy/dx of the segment holding x (0 outside the range).
  double Slope(double x) const;
  /// The segment i and fraction f of x, as Evaluate finds them (clamped, *out_of_range set
  /// outside the range), for tables that share this one's breakpoints: At(i, f) is then
  /// their Evaluate(x), bit for bit, with one search for all of them.
  size_t Locate(double x, double* frac, bool* out_of_range = nullptr) const;
  double At(size_t i, double frac) const {
    return y_.size() == 1 ? y_[0] : y_[i] + frac * (y_[i + 1] - y_[i]);
  }

  bool empty() const { return x_.empty(); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  size_t Segment(double x) const;
  void BuildIndex();
  std::vector<double> x_, y_;
  // Search index of a long table (measured atmospheres and winds have thousands of rows): the
  // range split into 2n equal cells, cell_start_[c] the last segment that begins at or before
  // the cell's lower edge. A lookup starts there and walks to its segment, which is then the
  // one the binary search finds, bit for bit (tests/core/table_test.cc). Empty for short
  // tables, which are searched directly.
  std::vector<uint32_t> cell_start_;
  double cells_per_unit_ = 0.0;
};

/// A function on a rectilinear grid of up to kMaxDims axes, multilinear interpolation.
/// Values are stored row-major: the last axis varies fastest.
class GridTable {
 public:
  static constexpr size_t kMaxDims = 4;

  GridTable() = default;
  /// Throws std::invalid_argument on non-increasing axes or a size mismatch.
  GridTable(std::vector<std::vector<double>> axes, std::vector<double> values);

  /// Multilinear interpolation at x[0..dims()-1]; clamps each coordinate to its axis and sets
  /// *out_of_range when any was outside. Never allocates.
  double Evaluate(const double* x, bool* out_of_range = nullptr) const;

  size_t dims() const { return axes_.size(); }
  const std::vector<std::vector<double>>& axes() const { return axes_; }
  const std::vector<double>& values() const { return values_; }

 private:
  template <size_t ND>
  double EvaluateDims(const double* x, bool* out_of_range) const;

  std::vector<std::vector<double>> axes_;
  std::vector<double> values_;
  std::array<size_t, kMaxDims> stride_{};
};

}  // namespace decel
