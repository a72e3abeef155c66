// Tables read from CSV files referenced by a deck (read with csv.h). The header names each
// column with its unit in brackets, e.g. `altitude [km], temperature [K], density [kg/m^3]`; a
// column without a bracket is dimensionless. Blank lines and lines starting with '#' are
// skipped; cells are not quoted; blanks around a cell (and a CR before the newline) are
// ignored. Values are converted to SI.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "decel/core/diagnostics.h"
#include "decel/core/units.h"

namespace decel::io {

struct DeckNode;

struct CsvColumn {
  std::string name;
  std::string unit;  ///< As written ("" if none).
  UnitConversion conversion;
  std::vector<double> values;     ///< SI
  std::vector<int> cell_columns;  ///< per data row, the 1-based column of its cell
  int header_column = 0;          ///< 1-based column of its header cell
};

class CsvTable {
 public:
  /// Reads `path`. Problems (missing file, bad header unit, a cell that is not a number, a
  /// ragged row) go to `diag` with the file, line and column; problems with the file itself
  /// (not a regular file, too large, unreadable) at `named_by`, the deck key that names it,
  /// when given.
  static CsvTable Read(const std::string& path, Diagnostics& diag,
                       const DeckNode* named_by = nullptr);

  const std::string& path() const { return path_; }
  size_t rows() const { return rows_; }
  const std::vector<CsvColumn>& columns() const { return columns_; }
  /// The file line of the header (0 if the file has none).
  int header_line() const { return header_line_; }
  /// The file line of data row `row` (0-based, in the order of the column values).
  int row_line(size_t row) const { return row < row_lines_.size() ? row_lines_[row] : 0; }
  bool Has(const std::string& name) const;
  /// The column named `name` in SI, checking that its unit has dimension `dim`. Reports a
  /// missing column or a wrong unit into diag and returns nullopt.
  std::optional<std::vector<double>> Column(const std::string& name, const Dimension& dim,
                                            Diagnostics& diag) const;
  /// A problem with the cell of column `name` in data row `row`, at FILE:LINE:COL of the cell.
  Diagnostic CellError(size_t row, const std::string& name, std::string message) const;

 private:
  std::string path_;
  size_t rows_ = 0;
  int header_line_ = 0;
  std::vector<int> row_lines_;
  std::vector<CsvColumn> columns_;
};

}  // namespace decel::io
