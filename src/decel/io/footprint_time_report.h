// The footprint through time of a campaign (Dragonfly POST2 paper, Figs. 19-20: the
// sensitivity of the lander-separation footprint's major and minor axes to each dispersion
// group as a function of time). For each instant of `footprint.through_time` the horizontal
// positions of the cases at that instant (the generated at_time metrics, mc/metric_sink.h) give
// a 95 % ellipse about their mean point; each case's position is projected on the ellipse's
// major and minor axes, and the variance of each projection is shared among the groups by the
// first-order index (mc/first_order.h, ensembles included) and, when `decel mc --sensitivity`
// ran, one group at a time (the group's variance along the full campaign's axes over the full
// campaign's). docs/monte_carlo.md, "Footprint through time".
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "decel/io/campaign.h"

namespace decel::io {

/// Adds "footprint_through_time" to `summary`, its section to `md`, and writes
/// DIR/footprint_through_time.csv. Holds the 2·T generated columns and the dispersed inputs
/// of cases.csv in memory (T ≤ 200 instants). Does nothing without `through_time`.
void WriteFootprintThroughTime(const Campaign& c, const std::filesystem::path& dir,
                               nlohmann::ordered_json* summary, std::string* md);

}  // namespace decel::io
