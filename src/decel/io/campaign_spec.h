// The deck's `monte_carlo:` section (docs/monte_carlo.md): dispersions of deck inputs by their
// deck path, correlations, metrics, requirements and the footprint, validated against the
// deck they disperse before anything runs; and the application of one case's draws to a copy
// of the deck tree.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "decel/core/units.h"
#include "decel/io/deck_node.h"
#include "decel/mc/distributions.h"
#include "decel/mc/metric_sink.h"
#include "decel/mc/sampler.h"
#include "decel/sim/model.h"

namespace decel::io {

enum class DispersionMode {
  kValue,     ///< the number at `path` is replaced by the draw (SI)
  kMultiply,  ///< every number under `path` (a scalar, a list, a table) is multiplied
  kEnsemble,  ///< the file path at `path` is replaced by one of `choices`
  kText,      ///< the scalar at `path` is replaced by one of `choices` (a discrete choice)
};

struct Dispersion {
  std::string path;  ///< deck path, e.g. "bodies[0].mass"
  DispersionMode mode = DispersionMode::kValue;
  mc::Distribution dist;                ///< SI value, factor, or index into choices
  Dimension dim;                        ///< of the value (kValue)
  std::vector<std::string> choices;     ///< kEnsemble: absolute file paths; kText: scalars
  std::vector<double> numeric_choices;  ///< kValue with `choice:`: the SI values
  std::string group;                    ///< sensitivity group ("" → "ungrouped")
  std::string column;                   ///< cases.csv column, e.g. "bodies[0].mass_kg"
  std::vector<size_t> where;            ///< child indices from the root to the node
};

struct Requirement {
  std::string metric;
  bool below = true;       ///< the metric must be below (true) or above the limit
  bool inclusive = false;  ///< ≤ / ≥ instead of < / >
  double limit = 0.0;      ///< in the metric's unit (the cases.csv column unit)
  double percentile = 99;  ///< 0..100; 100 = the maximum, 0 = the minimum
  std::string text;        ///< as written, for the report
};

struct Footprint {
  std::string latitude, longitude;                  ///< metric names (degrees)
  std::optional<std::pair<double, double>> origin;  ///< lat, lon [deg]; default: the mean
  std::vector<std::pair<double, double>> polygon;   ///< target region, east/north [m]
  double required_percent = 0.0;                    ///< 0: no requirement
  /// `through_time`: the instants [s] after the start (or after `times_after`), and for each
  /// the indices in CampaignSpec::metrics of its generated latitude and longitude metrics.
  std::vector<double> times;
  std::string times_after;
  std::vector<size_t> time_latitude, time_longitude;
};

/// Bounds on what a campaign holds before its first case (docs/monte_carlo.md "Limits"):
/// at most kMaxRuns cases (deck `runs` and `--runs`: resume keeps one bit per case, the reports
/// a metric column, 8 bytes a case); Latin hypercube sampling keeps every input's strata,
/// 4 bytes a case and input, so runs x sampled inputs at most kMaxStrata (400 MB); a study's
/// campaign keeps each case's metrics at a point, so at most kMaxStudyRuns cases; at most
/// kMaxThreads worker threads.
inline constexpr uint64_t kMaxRuns = 100000000;
inline constexpr uint64_t kMaxStrata = 100000000;
inline constexpr uint64_t kMaxStudyRuns = 1000000;
inline constexpr int kMaxThreads = 1024;

struct CampaignSpec;
/// Why a campaign of `spec` cannot have `runs` cases (the limits above); empty if it can.
std::string RunCountProblem(const CampaignSpec& spec, uint64_t runs);

struct CampaignSpec {
  uint64_t runs = 100;
  uint64_t seed = 1;
  mc::Sampling sampling = mc::Sampling::kMonteCarlo;
  int bootstrap = 1000;
  std::vector<Dispersion> dispersions;
  std::vector<mc::CorrelationSet> correlations;
  std::vector<mc::MetricDef> metrics;
  std::vector<Requirement> requirements;
  std::optional<Footprint> footprint;

  std::vector<std::string> Groups() const;  ///< in order of first appearance
  /// The sampler's inputs (stream key = path).
  std::vector<mc::SampledInput> Inputs() const;
};

/// A study's campaign (a deck with both sections) runs at most kMaxStudyRuns cases a point:
/// an error at `monte_carlo.runs` if it has more.
void CheckStudyCampaign(const DeckNode& section, const CampaignSpec& spec, Diagnostics& diag);

/// The node at deck path `path` ("bodies[0].mass") in `root`, with the child indices that lead
/// to it in *where; null if the deck has no such input.
const DeckNode* FindDeckPath(const DeckNode& root, const std::string& path,
                             std::vector<size_t>* where);

/// Splits off the `monte_carlo` entry of a deck's root map: returns it (kNull if absent) and
/// leaves `root` without it, ready for CompileModel.
DeckNode ExtractMonteCarlo(DeckNode& root);

/// Parses and validates the section against `deck` (the root without monte_carlo) and its
/// compiled `model` (history columns, event names). Reports into diag (and unknown keys).
CampaignSpec ParseCampaign(const DeckNode& section, const DeckNode& deck, const sim::Model& model,
                           Diagnostics& diag);

/// One entry of a `metrics:` list (of monte_carlo or study), checked against the model and its
/// history `columns` (sim::Recorder(model).columns()).
mc::MetricDef ParseMetricEntry(const MapReader& r, const sim::Model& model,
                               const std::vector<std::string>& columns, Diagnostics& diag);

/// Writes the draws `v` (one per dispersion; NaN = leave nominal) into `tree` (a copy of the
/// deck root the spec was parsed against).
void ApplyCase(const CampaignSpec& spec, const std::vector<double>& v, DeckNode* tree);
/// Writes one draw `v` of `d` (not NaN) into `node`, the node at d.path in a copy of the deck:
/// the value as "<SI value> <SI unit>", every number under it multiplied, or the choice.
void ApplyDraw(const Dispersion& d, double v, DeckNode* node);

/// "<value> <SI unit>" that ParseQuantity reads back exactly (shortest round-trip digits).
std::string FormatSi(double v, const Dimension& d);
/// Column-name suffix of a dimension: "m", "m_s", "kg_m3", "rad", … ("" dimensionless).
std::string UnitSuffix(const Dimension& d);
/// The dimension of a metric's unit suffix ("m_s" → speed, "deg" → angle, "" → none).
Dimension UnitDimension(const std::string& unit);
/// SI value and dimension of a scalar "<number> [unit]"; nullopt if it is not a quantity.
std::optional<std::pair<double, Dimension>> ParseAnyQuantity(const std::string& text);

}  // namespace decel::io
