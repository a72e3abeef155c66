#include "decel/io/parse_integrator.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

#include "decel/sim/cvode_integrator.h"
#include "decel/sim/recorder.h"

namespace decel::io {
namespace {
constexpr double kHalfPi = 1.5707963267948966;  // π/2

// A history bound exceeded: at output.interval if the deck sets it, else at end_time.
void HistoryBoundError(const MapReader& top, const std::string& why) {
  const MapReader outr = top.Map("output");
  if (outr.valid() && outr.Has("interval"))
    outr.Error("interval", why);
  else
    top.Error("end_time", why + " (set a longer output.interval)");
}
}  // namespace

void ParseIntegrator(const MapReader& top, sim::Model* model) {
  model->start_time = 0.0;
  model->end_time = top.Quantity("end_time", dim::kTime, std::nullopt, MapReader::Positive());
  MapReader ir = top.Map("integrator");
  sim::IntegratorSettings& is = model->integrator;
  if (ir.valid()) {
    const std::string method = ir.Choice("method", {"dopri5", "rk4", "bdf", "dop853"}, "dopri5");
    is.method = method == "rk4"      ? sim::Method::kRk4
                : method == "bdf"    ? sim::Method::kBdf
                : method == "dop853" ? sim::Method::kDop853
                                     : sim::Method::kDopri5;
    if (is.method == sim::Method::kBdf && !sim::HaveCvode()) {
      ir.Error("method",
               "this build of Decel has no SUNDIALS CVODE: bdf is not available "
               "(install libsundials-dev and rebuild)");
    }
    // Keys of the other method are accepted (a deck may include another and switch method)
    // and ignored; summary.json lists the settings the run used.
    is.step = ir.Quantity("step", dim::kTime, is.step, MapReader::Positive());
    is.rtol = ir.Number("rtol", is.rtol, {1e-15, 1.0});
    is.atol = ir.Number("atol", is.atol, {0.0, std::nullopt, true});
    // Absolute tolerances by kind of state, each with its unit (docs/integrators.md).
    const auto nan = std::numeric_limits<double>::quiet_NaN();
    is.atol_position =
        ir.OptionalQuantity("atol_position", dim::kLength, MapReader::Positive()).value_or(nan);
    is.atol_velocity =
        ir.OptionalQuantity("atol_velocity", dim::kSpeed, MapReader::Positive()).value_or(nan);
    is.atol_attitude = ir.Number("atol_attitude", nan, {0.0, std::nullopt, true});
    is.atol_rate =
        ir.OptionalQuantity("atol_rate", dim::kAngularRate, MapReader::Positive()).value_or(nan);
    is.max_step = ir.Quantity("max_step", dim::kTime, is.max_step, MapReader::Positive());
    is.initial_step = ir.Quantity("initial_step", dim::kTime, 0.0, MapReader::NonNegative());
    is.event_tolerance =
        ir.Quantity("event_tolerance", dim::kTime, is.event_tolerance, MapReader::Positive());
    is.max_steps = ir.Integer("max_steps", 50'000'000, 1, std::numeric_limits<int>::max());
    is.max_order = ir.Integer("max_order", 5, 1, 5);
  }
  MapReader outr = top.Map("output");
  if (outr.valid()) {
    model->output.interval =
        outr.Quantity("interval", dim::kTime, model->output.interval, MapReader::Positive());
    MapReader origin = outr.Map("origin");
    if (origin.valid()) {
      model->output.origin_given = true;
      model->output.origin_latitude =
          origin.Quantity("latitude", dim::kAngle, std::nullopt, {-kHalfPi, kHalfPi});
      model->output.origin_longitude = origin.Quantity("longitude", dim::kAngle);
    }
  }
  // A bound on the history, so that no deck can fill the disk: 1e8 rows of a few hundred bytes
  // each are tens of GB already.
  constexpr double kMaxRows = 1e8;
  const double rows = (model->end_time - model->start_time) / model->output.interval;
  if (std::isfinite(model->end_time) && !(rows <= kMaxRows)) {
    HistoryBoundError(
        top,
        fmt::format("{} s to the end time at {} s intervals is {:.3g} history rows; at most "
                    "{:.0e}",
                    model->end_time - model->start_time, model->output.interval, rows, kMaxRows));
  }
}

void BoundHistory(const MapReader& top, const sim::Model& model) {
  // Some 17-20 bytes a cell in the CSV (examples/first_drop.yaml: 751 bytes a row of 43): 1e9
  // cells are about 20 GB.
  constexpr double kMaxCells = 1e9;
  const double rows = std::floor((model.end_time - model.start_time) / model.output.interval) + 1;
  const double columns = static_cast<double>(sim::Recorder(model).columns().size());
  if (!(rows * columns <= kMaxCells)) {
    HistoryBoundError(
        top, fmt::format("{:.3g} history rows of {} columns are {:.3g} values; at most {:.0e}",
                         rows, columns, rows * columns, kMaxCells));
  }
}

}  // namespace decel::io
