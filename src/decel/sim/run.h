// The run loop (docs/architecture.md, "A single run"): integrate the model from start to end time,
// locating events in time, sampling the history, and ending with a status and a reason.
#pragma once

#include <string>
#include <vector>

#include "decel/dynamics/observer.h"
#include "decel/sim/integrator.h"
#include "decel/sim/model.h"
#include "decel/sim/recorder.h"

namespace decel::sim {

enum class RunStatus { kCompleted, kTerminated, kFailed };
const char* ToString(RunStatus s);

struct EventRecord {
  std::string name;
  double time = 0.0;  ///< s, located to IntegratorSettings::event_tolerance
  std::string trigger;
  std::vector<std::string> actions;
};

struct RunResult {
  RunStatus status = RunStatus::kCompleted;
  std::string reason;
  double time = 0.0;          ///< final time (the last good time when failed) [s]
  std::vector<double> state;  ///< state at `time` (the last good state when failed)
  dynamics::DiscreteState discrete;
  std::vector<EventRecord> events;
  long steps = 0;     ///< accepted steps
  long rejected = 0;  ///< rejected DOPRI5 steps
  long evaluations = 0;
  SolverStats solver;  ///< the implicit integrator's counters (zero for RK4 and DOPRI5)
  double wall_seconds = 0.0;
  std::vector<Recorder::RangeCounts> range;  ///< per body: rows evaluated out of range
  long rows = 0;
  /// Scalar results of the elements' step observers (dynamics/observer.h), in element order:
  /// a parachute's timeline and loads (docs/outputs.md "Parachute metrics"),
  /// `<chute>.<metric>_<unit>`; a metric that does not apply is NaN with its reason.
  dynamics::Metrics metrics;
};

/// Runs `model`, streaming rows to `sink` (may be null). Never throws for a numerical
/// problem: the result says failed and why.
RunResult Run(const Model& model, HistorySink* sink);

}  // namespace decel::sim
