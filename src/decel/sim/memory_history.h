// A HistorySink that keeps every row in memory (tests, the Python package, small runs).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "decel/sim/recorder.h"

namespace decel::sim {

class MemoryHistory final : public HistorySink {
 public:
  /// Rows the first block holds. Growing the buffer row by row copies it at each doubling and
  /// touches fresh pages twice (bench/README.md "Simple descent": 60 % of a 3000-row run);
  /// reserved at once, a page is touched only when a row reaches it, so a short history costs
  /// no more than before.
  static constexpr size_t kFirstBlockRows = 4096;

  void Begin(const std::vector<std::string>& columns) override {
    columns_ = columns;
    data_.clear();
    data_.reserve(columns.size() * kFirstBlockRows);
  }
  void Row(const double* values, size_t n) override {
    data_.insert(data_.end(), values, values + n);
  }

  const std::vector<std::string>& columns() const { return columns_; }
  size_t rows() const { return columns_.empty() ? 0 : data_.size() / columns_.size(); }
  /// Index of a column; throws std::out_of_range naming it if absent.
  size_t Column(const std::string& name) const {
    for (size_t i = 0; i < columns_.size(); ++i) {
      if (columns_[i] == name) return i;
    }
    throw std::out_of_range("no history column '" + name + "'");
  }
  double at(size_t row, size_t col) const { return data_[row * columns_.size() + col]; }
  double at(size_t row, const std::string& col) const { return at(row, Column(col)); }
  /// The row whose time is within `tol` of t; throws if there is none.
  size_t RowAt(double t, double tol = 1e-9) const {
    for (size_t r = 0; r < rows(); ++r) {
      if (std::abs(at(r, 0) - t) <= tol) return r;
    }
    throw std::out_of_range("no history row at t = " + std::to_string(t));
  }
  std::vector<double> Series(const std::string& col) const {
    std::vector<double> s(rows());
    const size_t c = Column(col);
    for (size_t r = 0; r < rows(); ++r) s[r] = at(r, c);
    return s;
  }
  const std::vector<double>& data() const { return data_; }
  /// Moves the rows out (row-major), leaving the sink empty: a caller that keeps them (the
  /// Python package) saves a copy of the whole history.
  std::vector<double> TakeData() { return std::move(data_); }

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
};

}  // namespace decel::sim
