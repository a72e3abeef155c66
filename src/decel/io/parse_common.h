// Readers shared by several deck sections: a breakpoint table and a connector law.
#pragma once

#include "decel/core/table.h"
#include "decel/core/units.h"
#include "decel/decelerator/connector_law.h"
#include "decel/io/deck_node.h"

namespace decel::io {

/// The table {<x_key>: [...], <y_key>: [...]} of map `t`, with the given dimensions. Reports
/// a length mismatch (at y_key), a single breakpoint if `need_two` (at x_key) and breakpoints
/// Table1D rejects (at x_key), and returns an empty table then; no breakpoints at all is an
/// empty table without a report (the caller decides whether that is allowed).
Table1D ParseBreakpointTable(const MapReader& t, const char* x_key, const Dimension& x_dim,
                             const char* y_key, const Dimension& y_dim, bool need_two = false);

/// The connector law `{law, k, k2, k3, break_elongation, damping, tension_only}`
/// (docs/decelerator.md §5). `k` must be > 0, or ≥ 0 if `allow_zero_k` (a pure damper line).
decelerator::ConnectorLaw ParseConnectorLaw(const MapReader& r, bool allow_zero_k = false);

/// The `period` [s] of a despin controller, a sensor or a flight-software function: positive
/// and at least 1e-12·max(1 s, |start_time|, |end_time|). The run loop takes ticks within
/// 1e-12·max(1 s, |t|) of each other for one instant (sim/run.cc, TickSlack), so a finer grid
/// cannot be kept; far finer, k·period no longer resolves t in double precision (a period of
/// 1e-18 s looped forever looking for its next tick). Returns 0 after reporting an error.
double ParseTickPeriod(const MapReader& r, double start_time, double end_time);

}  // namespace decel::io
