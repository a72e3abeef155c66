// `aero:` deck section → CoefficientAeroModel (syntax: docs/aerodynamics.md, "Deck keys").
#include "decel/io/parse_aero.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "decel/aero/coefficient.h"
#include "decel/aero/coefficient_model.h"
#include "decel/core/table.h"
#include "decel/io/csv_table.h"

namespace decel::io {
namespace {

using aero::Coefficient;
using aero::FlowVariable;

constexpr Dimension kPerAngle = dim::kNone / dim::kAngle;
constexpr const char* kVariableList = "mach, alpha, beta, alpha_total";

std::optional<FlowVariable> VariableFromName(const std::string& name) {
  for (FlowVariable v : {FlowVariable::kMach, FlowVariable::kAlpha, FlowVariable::kBeta,
                         FlowVariable::kAlphaTotal}) {
    if (aero::FlowVariableName(v) == name) return v;
  }
  return std::nullopt;
}

Dimension AxisDimension(FlowVariable v) { return aero::IsAngle(v) ? dim::kAngle : dim::kNone; }

// A breakpoint for messages: angles in degrees, Mach as is.
std::string FormatBreakpoint(FlowVariable v, double x) {
  if (aero::IsAngle(v))
    return fmt::format("{} = {:g} deg", aero::FlowVariableName(v), x * 180.0 / std::numbers::pi);
  return fmt::format("{} = {:g}", aero::FlowVariableName(v), x);
}

// Values of an inline table, nested with the first axis outermost; each leaf is a number that
// is multiplied by `scale` (the SI factor of the table's unit). Returns false on a problem
// (already reported at the offending node).
bool ReadNestedValues(const DeckNode& node, const std::vector<std::vector<double>>& axes,
                      const std::vector<FlowVariable>& vars, size_t level, double scale,
                      Diagnostics& diag, std::vector<double>* out) {
  if (level == axes.size()) {
    auto v = ScalarQuantity(node, dim::kNone, diag);
    if (!v) return false;
    out->push_back(*v * scale);
    return true;
  }
  const std::string axis = std::string(aero::FlowVariableName(vars[level]));
  if (!node.IsSequence()) {
    AddError(diag, node,
             fmt::format("expected a list of {} values along '{}' (axis {} of {})",
                         axes[level].size(), axis, level + 1, axes.size()));
    return false;
  }
  if (node.items.size() != axes[level].size()) {
    AddError(diag, node,
             fmt::format("wrong number of values: '{}' has {} breakpoints but {} values are "
                         "given along it (axis {} of {})",
                         axis, axes[level].size(), node.items.size(), level + 1, axes.size()));
    return false;
  }
  bool ok = true;
  for (const auto& item : node.items) {
    ok = ReadNestedValues(item, axes, vars, level + 1, scale, diag, out) && ok;
  }
  return ok;
}

// The SI factor of `unit:` in a damping-derivative table (e.g. 1/deg → 180/π).
std::optional<double> TableUnitScale(const MapReader& m, bool per_angle) {
  if (!per_angle) return 1.0;
  const DeckNode* n = m.Get("unit", false);
  if (!n) {
    m.Error("table", "a damping-derivative table needs 'unit: 1/rad' or 'unit: 1/deg'");
    return std::nullopt;
  }
  std::string err;
  auto conv = n->IsScalar() ? ParseUnit(n->scalar, kPerAngle, &err) : std::nullopt;
  if (!conv || !(conv->dimension == kPerAngle)) {
    AddError(
        m.diag(), *n,
        fmt::format("expected a per-angle unit (1/rad or 1/deg){}", err.empty() ? "" : ": " + err));
    return std::nullopt;
  }
  return conv->scale;
}

Coefficient MakeTable(const DeckNode& at, std::vector<FlowVariable> vars,
                      std::vector<std::vector<double>> axes, std::vector<double> values,
                      Diagnostics& diag) {
  try {
    return Coefficient(std::move(vars), GridTable(std::move(axes), std::move(values)));
  } catch (const std::invalid_argument& e) {
    AddError(diag, at, e.what());
    return Coefficient();
  }
}

// `{table: {AXIS: [breakpoints], ..., values: [...]}}`.
Coefficient ParseInlineTable(const MapReader& m, bool per_angle) {
  Diagnostics& diag = m.diag();
  const auto scale = TableUnitScale(m, per_angle);
  const MapReader t = m.Map("table");
  if (!t.valid()) return Coefficient();
  bool ok = scale.has_value();
  std::vector<FlowVariable> vars;
  std::vector<std::vector<double>> axes;
  for (const auto& [key, value] : t.node()->entries) {
    if (key == "values") continue;
    const DeckNode* an = t.Get(key);
    const auto var = VariableFromName(key);
    if (!var) {
      AddError(diag, *an,
               fmt::format("unknown table axis '{}'; expected one of: {}", key, kVariableList));
      ok = false;
      continue;
    }
    const size_t before = diag.size();
    std::vector<double> x = t.QuantityList(key, AxisDimension(*var));
    if (diag.size() != before) {
      ok = false;
      continue;
    }
    for (size_t i = 1; i < x.size(); ++i) {
      if (!(x[i] > x[i - 1])) {
        AddError(diag, an->items[i],
                 fmt::format("breakpoints must be strictly increasing: '{}' (entry {}) after "
                             "'{}'",
                             an->items[i].scalar, i, an->items[i - 1].scalar));
        ok = false;
        break;
      }
    }
    if (x.empty()) {
      AddError(diag, *an, fmt::format("axis '{}' has no breakpoints", key));
      ok = false;
    }
    vars.push_back(*var);
    axes.push_back(std::move(x));
  }
  if (vars.empty() && ok) {
    AddError(diag, *t.node(),
             fmt::format("a table needs one to {} axes ({}) besides 'values'",
                         Coefficient::kMaxVariables, kVariableList));
    ok = false;
  }
  if (vars.size() > Coefficient::kMaxVariables) {
    AddError(diag, *t.node(),
             fmt::format("a table has at most {} axes, {} given", Coefficient::kMaxVariables,
                         vars.size()));
    ok = false;
  }
  const DeckNode* vn = t.Get("values", true);
  if (!ok || !vn) return Coefficient();
  std::vector<double> values;
  if (!ReadNestedValues(*vn, axes, vars, 0, *scale, diag, &values)) return Coefficient();
  return MakeTable(*t.node(), std::move(vars), std::move(axes), std::move(values), diag);
}

// `{file: F.csv, axes: [AXIS, ...], column: NAME}`: a long-format CSV, one column per axis and
// one for the coefficient, the rows forming a full grid in any order.
Coefficient ParseCsv(const MapReader& m, const std::string& symbol, bool per_angle) {
  Diagnostics& diag = m.diag();
  const std::string path = m.Path("file", true, true);
  const DeckNode* file_node = m.Get("file");
  const std::string column = m.String("column", symbol);
  const DeckNode* an = m.Get("axes", true);
  bool ok = !path.empty() && std::filesystem::exists(path);
  std::vector<FlowVariable> vars;
  if (an && !an->IsSequence()) {
    AddError(diag, *an, fmt::format("expected a list of axis names ({})", kVariableList));
    ok = false;
  } else if (an) {
    for (const auto& item : an->items) {
      const auto var = item.IsScalar() ? VariableFromName(item.scalar) : std::nullopt;
      if (!var) {
        AddError(diag, item,
                 fmt::format("unknown table axis '{}'; expected one of: {}",
                             item.IsScalar() ? item.scalar : "?", kVariableList));
        ok = false;
      } else if (std::find(vars.begin(), vars.end(), *var) != vars.end()) {
        AddError(diag, item, fmt::format("axis '{}' given twice", item.scalar));
        ok = false;
      } else {
        vars.push_back(*var);
      }
    }
    if (an->items.empty() || an->items.size() > Coefficient::kMaxVariables) {
      AddError(diag, *an,
               fmt::format("a table has one to {} axes, {} given", Coefficient::kMaxVariables,
                           an->items.size()));
      ok = false;
    }
  } else {
    ok = false;
  }
  if (!ok || !file_node) return Coefficient();

  const CsvTable csv = CsvTable::Read(path, diag, file_node);
  std::vector<std::vector<double>> cols;
  for (FlowVariable v : vars) {
    auto c = csv.Column(std::string(aero::FlowVariableName(v)), AxisDimension(v), diag);
    if (!c) return Coefficient();
    cols.push_back(std::move(*c));
  }
  const auto y = csv.Column(column, per_angle ? kPerAngle : dim::kNone, diag);
  if (!y) return Coefficient();
  if (y->empty()) {
    AddError(diag, *file_node, fmt::format("'{}' has no data rows", path));
    return Coefficient();
  }

  // Breakpoints: the distinct values of each axis column.
  std::vector<std::vector<double>> axes;
  size_t points = 1;
  std::string sizes;
  for (size_t d = 0; d < vars.size(); ++d) {
    std::vector<double> x = cols[d];
    std::sort(x.begin(), x.end());
    x.erase(std::unique(x.begin(), x.end()), x.end());
    points *= x.size();
    sizes += fmt::format("{}{} {}", d ? " x " : "", x.size(), aero::FlowVariableName(vars[d]));
    axes.push_back(std::move(x));
  }
  if (points != y->size()) {
    AddError(diag, *file_node,
             fmt::format("'{}': incomplete grid: {} rows, but the distinct breakpoints ({}) "
                         "make {} grid points",
                         path, y->size(), sizes, points));
    return Coefficient();
  }
  // Place each row; with as many rows as grid points, no duplicate means a full grid.
  std::vector<double> values(points, 0.0);
  std::vector<bool> filled(points, false);
  for (size_t row = 0; row < y->size(); ++row) {
    size_t index = 0;
    for (size_t d = 0; d < vars.size(); ++d) {
      const auto it = std::lower_bound(axes[d].begin(), axes[d].end(), cols[d][row]);
      index = index * axes[d].size() + static_cast<size_t>(it - axes[d].begin());
    }
    if (filled[index]) {
      std::string where;
      for (size_t d = 0; d < vars.size(); ++d) {
        where += (d ? ", " : "") + FormatBreakpoint(vars[d], cols[d][row]);
      }
      AddError(
          diag, *file_node,
          fmt::format("'{}': incomplete grid: data row {} (line {}) repeats the grid point ({})",
                      path, row + 1, csv.row_line(row), where));
      return Coefficient();
    }
    filled[index] = true;
    values[index] = (*y)[row];
  }
  return MakeTable(*file_node, std::move(vars), std::move(axes), std::move(values), diag);
}

// One coefficient: a number (with a per-angle unit for damping derivatives), an inline table or
// a CSV file. Absent → the constant 0.
Coefficient ParseCoefficient(const MapReader& section, const std::string& key, bool per_angle) {
  const DeckNode* n = section.Get(key);
  if (!n) return Coefficient();
  Diagnostics& diag = section.diag();
  if (n->IsScalar()) {
    auto v = ScalarQuantity(*n, per_angle ? kPerAngle : dim::kNone, diag);
    return Coefficient(v.value_or(0.0));
  }
  const char* forms = per_angle
                          ? "a value with a per-angle unit (e.g. '-1 1/rad'), {table: ..., unit: "
                            "1/rad} or {file: F.csv, axes: [...]}"
                          : "a number, {table: ...} or {file: F.csv, axes: [...]}";
  if (!n->IsMap()) {
    AddError(diag, *n, fmt::format("expected {}", forms));
    return Coefficient();
  }
  const MapReader m(n, &diag);
  const bool has_table = m.Has("table");
  const bool has_file = m.Has("file");
  if (has_table == has_file) {
    AddError(diag, *n, fmt::format("give exactly one of 'table' or 'file': expected {}", forms));
    return Coefficient();
  }
  return has_table ? ParseInlineTable(m, per_angle) : ParseCsv(m, key, per_angle);
}

}  // namespace

std::shared_ptr<const aero::AeroModel> ParseAero(const MapReader& section) {
  using aero::CoefficientAeroModel;
  using aero::CoefficientSet;
  if (!section.valid()) return std::make_shared<CoefficientAeroModel>(CoefficientSet{});
  Diagnostics& diag = section.diag();
  const size_t errors_before = diag.size();

  section.Choice("model", {"coefficients"}, "coefficients");
  CoefficientSet set;
  // Force set: explicit `axes`, else inferred from the keys present (CA/CN → body).
  const bool has_body = section.Has("CA") || section.Has("CN");
  const bool has_wind = section.Has("CD") || section.Has("CL");
  const std::string axes =
      section.Choice("axes", {"body", "wind"}, has_body && !has_wind ? "body" : "wind");
  set.axes = axes == "body" ? aero::ForceAxes::kBody : aero::ForceAxes::kWind;
  set.symmetry = section.Choice("symmetry", {"none", "axisymmetric"}, "none") == "axisymmetric"
                     ? aero::Symmetry::kAxisymmetric
                     : aero::Symmetry::kNone;
  const bool axisymmetric = set.symmetry == aero::Symmetry::kAxisymmetric;

  struct Slot {
    const char* key;
    Coefficient* target;
    bool per_angle;
    bool allowed;
    const char* why;
  };
  const bool body = set.axes == aero::ForceAxes::kBody;
  const char* kMixBody =
      "is a wind-axis coefficient, but this section uses body axes (CA, CY, "
      "CN); mixing body and wind force coefficients is an error";
  const char* kMixWind =
      "is a body-axis coefficient, but this section uses wind axes (CD, CY, "
      "CL); mixing body and wind force coefficients is an error (set 'axes: "
      "body' for CA, CN)";
  const char* kAxi =
      "is not used with 'symmetry: axisymmetric': the normal force and Cm act in "
      "the plane of the total angle of attack";
  const Slot slots[] = {
      {"CA", &set.axial, false, body, kMixWind},     {"CN", &set.normal, false, body, kMixWind},
      {"CD", &set.drag, false, !body, kMixBody},     {"CL", &set.lift, false, !body, kMixBody},
      {"CY", &set.side, false, !axisymmetric, kAxi}, {"Cl", &set.roll, false, true, ""},
      {"Cm", &set.pitch, false, true, ""},           {"Cn", &set.yaw, false, !axisymmetric, kAxi},
      {"Clp", &set.roll_damping, true, true, ""},    {"Cmq", &set.pitch_damping, true, true, ""},
      {"Cnr", &set.yaw_damping, true, true, ""},
  };
  for (const Slot& s : slots) {
    Coefficient c = ParseCoefficient(section, s.key, s.per_angle);
    if (!section.Has(s.key)) continue;
    if (!s.allowed) {
      section.Error(s.key, fmt::format("{} {}", s.key, s.why));
      continue;
    }
    if (axisymmetric) {
      bool bad = false;
      for (size_t i = 0; i < c.num_variables(); ++i) {
        const FlowVariable v = c.variable(i);
        if (v == FlowVariable::kAlpha || v == FlowVariable::kBeta) bad = true;
      }
      if (bad) {
        section.Error(s.key,
                      "with 'symmetry: axisymmetric' a table may depend only on mach and "
                      "alpha_total");
        continue;
      }
    }
    *s.target = std::move(c);
  }

  set.min_speed = section.Quantity("min_speed", dim::kSpeed, set.min_speed, MapReader::Positive());
  const std::vector<double> r = section.QuantityList("moment_reference", dim::kLength, 3, false);
  if (r.size() == 3) set.moment_reference_B = Vec3(r[0], r[1], r[2]);

  if (diag.size() != errors_before) {
    return std::make_shared<CoefficientAeroModel>(CoefficientSet{});
  }
  try {
    return std::make_shared<CoefficientAeroModel>(std::move(set));
  } catch (const std::invalid_argument& e) {
    AddError(diag, *section.node(), e.what());
    return std::make_shared<CoefficientAeroModel>(CoefficientSet{});
  }
}

}  // namespace decel::io
