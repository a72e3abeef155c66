// Per-case scalar metrics computed while the run streams its history, in one pass (no history
// is kept, so memory does not grow with run length): peaks and minima of a quantity over the
// whole run or between two events, a quantity at an event or at a time, the final value, event
// times and the time between two events.
//
// The run calls HistorySink::Event(name, t) for each firing event just before the event's row
// (sim/run.cc, Runner::Fire). A quantity at an event is the history row at the event time,
// before the event's actions apply: the next row, or — when a row at exactly that time was
// already written (an event on an output time, or a second event at the same instant) and the
// run writes no second one — the last row. A window between events includes the rows at both
// event times.
//
// A quantity at a time (kAtTime) is its value at `time` after the run's start, or after the
// first firing of `event`, linearly interpolated between the two history rows that bracket
// that instant (exact when a row falls on it, as when the time is a multiple of the output
// interval); a longitude is interpolated along the short way across ±180°. It is undefined
// (NaN) when the run ends, or the event never fires, before that instant.
#pragma once

#include <string>
#include <vector>

#include "decel/sim/model.h"
#include "decel/sim/recorder.h"
#include "decel/sim/run.h"

namespace decel::mc {

enum class MetricKind {
  kEventTime,
  kTimeBetween,
  kPeak,
  kMinimum,
  kAtEvent,
  kFinal,
  kRunMetric,  ///< a metric of the run's summary (e.g. "main.steady_descent_rate_m_s")
  kAtTime,     ///< a quantity at a time after the start or an event (interpolated)
};

struct MetricDef {
  std::string name;
  MetricKind kind = MetricKind::kFinal;
  std::string quantity;  ///< history column, e.g. "probe.qbar_Pa" (not for event times);
                         ///< kRunMetric: the run metric's name
  std::string event;     ///< kEventTime, kAtEvent: the event; kTimeBetween: the first;
                         ///< kAtTime: the event the time counts from ("" = the run's start)
  std::string event_to;  ///< kTimeBetween: the second event
  std::string from, to;  ///< kPeak/kMinimum window events ("" = start / end of the run)
  std::string unit;      ///< unit suffix of the value ("s", "Pa", "deg", "" …)
  double time = 0.0;     ///< kAtTime: seconds after the start or `event`
  bool listed = true;    ///< false: generated for a report section (the footprint through
                         ///< time), kept out of the metric tables
};

/// The unit suffix of a history column name ("probe.qbar_Pa" → "Pa", "probe.mach" → "").
std::string ColumnUnit(const std::string& column);

class MetricSink final : public sim::HistorySink {
 public:
  /// `defs` must outlive the sink.
  explicit MetricSink(const std::vector<MetricDef>& defs);

  /// Prepares a pass over a run (call before each sim::Run).
  void Reset();

  void Begin(const std::vector<std::string>& columns) override;
  void Row(const double* values, size_t n) override;
  void Event(const std::string& name, double t) override;

  /// Metric values in the order of defs (NaN when undefined, e.g. an event that never fired).
  std::vector<double> Values(const sim::RunResult& r) const;
  /// Set when a quantity named by a metric is not a history column.
  const std::string& error() const { return error_; }

  /// Campaign chaining (docs/restart.md): metric i's running state (its value, window,
  /// window end, pending and seen flags: kStateSize numbers) when a case's checkpoint is
  /// taken, and putting it back in the case's restart (after Begin).
  static constexpr size_t kStateSize = 5;
  std::vector<double> SaveState(size_t i) const;
  void RestoreState(size_t i, const std::vector<double>& s);
  /// The next row only becomes the last row, not taken: a restart's first row repeats the
  /// checkpoint's time, whose row the first stage has already taken.
  void SkipNextRow() { skip_next_ = true; }

 private:
  enum class Window { kBefore, kOpen, kClosing, kClosed };
  void Take(size_t i, const double* v);
  void TakeAtTime(size_t i, const double* v);

  const std::vector<MetricDef>& defs_;
  std::vector<long> col_;         ///< per def: column index or -1
  std::vector<double> acc_;       ///< per def: running peak/min/final/at-event
  std::vector<Window> window_;    ///< per def: state of a peak/minimum window
  std::vector<double> close_at_;  ///< per def: time of the `to` event (kClosing)
  std::vector<char> pending_;     ///< per def: at-event value comes with the next row
  std::vector<char> seen_;        ///< per def: its event (at-event) has fired
  std::vector<double> last_;      ///< the last row (all columns), for events on a written row
  bool have_last_ = false;
  bool skip_next_ = false;
  std::string error_;
};

}  // namespace decel::mc
