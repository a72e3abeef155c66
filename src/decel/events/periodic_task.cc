#include "decel/events/periodic_task.h"

#include <cmath>
#include <limits>

namespace decel::events {

double PeriodicTask::NextTick(double t) const {
  const double p = period();
  double k = std::floor(t / p) + 1.0;
  double tk = k * p;
  // Rounding: make sure the tick is strictly after t. Past 2^53 (a period finer than t's
  // last bits, which the deck refuses) k + 1 == k; the next instant the clock can hold is the
  // tick then, not an endless loop.
  while (!(tk > t)) {
    if (k + 1.0 == k) return std::nextafter(t, std::numeric_limits<double>::infinity());
    tk = (++k) * p;
  }
  return tk;
}

}  // namespace decel::events
