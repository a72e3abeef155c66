// Deck keys for how a run is integrated and written: `end_time`, `integrator:` and `output:`
// (docs/deck.md, docs/integrators.md).
#pragma once

#include "decel/io/deck_node.h"
#include "decel/sim/model.h"

namespace decel::io {

/// Sets model->start_time (0), end_time, integrator and output from `top`. Problems go to
/// top.diag().
void ParseIntegrator(const MapReader& top, sim::Model* model);

/// At most 1e9 history cells (rows, from the end time and output interval, times columns): the
/// row bound alone let a deck of 281 columns ask for 1e8 rows, some 450 GB of history. Called
/// on the complete model (its columns are the Recorder's); the error is at output.interval, or
/// at end_time without one.
void BoundHistory(const MapReader& top, const sim::Model& model);

}  // namespace decel::io
