#include "decel/io/csv_table.h"

#include <fmt/format.h>

#include <filesystem>

#include "decel/io/csv.h"
#include "decel/io/deck_node.h"

namespace decel::io {
namespace {

std::string Trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

}  // namespace

CsvTable CsvTable::Read(const std::string& path, Diagnostics& diag, const DeckNode* named_by) {
  CsvTable t;
  t.path_ = path;
  auto file_error = [&](const std::string& message) {
    if (named_by) {
      AddError(diag, *named_by, fmt::format("table file '{}': {}", path, message));
    } else {
      diag.Add(Diagnostic{path, 0, 0, "", message});
    }
  };
  // A device (/dev/zero), a folder or a FIFO would be read forever; an oversized file would
  // not fit. Both are refused before reading (the deck's own limit, deck_node.h).
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    file_error("not a regular file (a table is a CSV text file)");
    return t;
  }
  if (!ec && std::filesystem::is_regular_file(st) &&
      std::filesystem::file_size(path, ec) > kMaxDeckBytes) {
    file_error(fmt::format("the table file is larger than {} MiB", kMaxDeckBytes >> 20));
    return t;
  }
  CsvReader in(path, {.skip_blank_and_comments = true, .quotes = false, .trim = true});
  if (!in.is_open()) {
    file_error("cannot open the table file");
    return t;
  }
  CsvRecord rec;
  bool have_header = false;
  while (in.Next(&rec)) {
    const int lineno = rec.line;
    if (!have_header) {
      have_header = true;
      t.header_line_ = lineno;
      for (auto& [cell, col] : rec.cells) {
        CsvColumn c;
        c.header_column = col;
        size_t lb = cell.find('[');
        if (lb != std::string::npos) {
          size_t rb = cell.find(']', lb);
          if (rb == std::string::npos) {
            diag.Add(Diagnostic{path, lineno, col, cell, "unclosed '[' in column header"});
            continue;
          }
          c.name = Trim(cell.substr(0, lb));
          c.unit = Trim(cell.substr(lb + 1, rb - lb - 1));
          std::string err;
          auto conv = ParseUnit(c.unit, dim::kNone, &err);
          if (!conv) {
            diag.Add(Diagnostic{path, lineno, col, c.name, err});
            continue;
          }
          c.conversion = *conv;
        } else {
          c.name = cell;
        }
        if (c.name.empty()) {
          diag.Add(Diagnostic{path, lineno, col, "", "empty column name"});
        }
        t.columns_.push_back(std::move(c));
      }
      continue;
    }
    const auto& cells = rec.cells;
    if (cells.size() != t.columns_.size()) {
      // At the first cell too many, or where the first missing one would start.
      const int col =
          cells.size() > t.columns_.size() ? cells[t.columns_.size()].column : rec.end_column();
      diag.Add(Diagnostic{path, lineno, col, "",
                          fmt::format("row has {} cells, the header has {} columns", cells.size(),
                                      t.columns_.size())});
      continue;
    }
    for (size_t i = 0; i < cells.size(); ++i) {
      CsvColumn& c = t.columns_[i];
      c.cell_columns.push_back(cells[i].column);
      auto v = ParseNumber(cells[i].text);
      if (!v) {
        diag.Add(Diagnostic{path, lineno, cells[i].column, c.name,
                            fmt::format("expected a number, got '{}'", cells[i].text)});
        c.values.push_back(0.0);
        continue;
      }
      c.values.push_back(c.conversion.scale * *v + c.conversion.offset);
    }
    t.row_lines_.push_back(lineno);
    ++t.rows_;
  }
  // No line to point at: at the deck key that names the file (an empty file, or one such as
  // /proc/self/mem that is regular but reads as nothing).
  if (!have_header) file_error("the table file has no header row");
  return t;
}

bool CsvTable::Has(const std::string& name) const {
  for (const auto& c : columns_) {
    if (c.name == name) return true;
  }
  return false;
}

std::optional<std::vector<double>> CsvTable::Column(const std::string& name, const Dimension& dim,
                                                    Diagnostics& diag) const {
  for (const auto& c : columns_) {
    if (c.name != name) continue;
    if (!(c.conversion.dimension == dim)) {
      diag.Add(Diagnostic{path_, header_line_, c.header_column, name,
                          fmt::format("column unit '{}' is {}, expected {}", c.unit,
                                      c.conversion.dimension.ToString(), dim.ToString())});
      return std::nullopt;
    }
    return c.values;
  }
  std::string list;
  for (const auto& c : columns_) list += (list.empty() ? "" : ", ") + c.name;
  diag.Add(Diagnostic{path_, header_line_, 1, name,
                      fmt::format("missing column '{}' (columns: {})", name, list)});
  return std::nullopt;
}

Diagnostic CsvTable::CellError(size_t row, const std::string& name, std::string message) const {
  int column = 0;
  for (const auto& c : columns_) {
    if (c.name != name) continue;
    if (row < c.cell_columns.size()) column = c.cell_columns[row];
    break;
  }
  return Diagnostic{path_, row_line(row), column, name, std::move(message)};
}

}  // namespace decel::io
