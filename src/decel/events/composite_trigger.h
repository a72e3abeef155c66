// Composite triggers: a condition that holds when all (AND) or any (OR) of its children hold,
// as flight software combines its gates (Dragonfly POST2 paper §II and §III.H: the drogue
// smart trigger's window, the lander release logic). docs/events.md#composite-triggers.
//
// Each child trigger is turned into a witness h_k that is > 0 exactly when the child's
// condition holds: h = g for a rising child (holds when g > 0), h = −g for a falling one
// (holds when g < 0). The composite's witness is
//   all: w = min_k h_k,   any: w = max_k h_k,
// and it fires on the rising crossing of w (w goes from ≤ 0 to > 0): the first instant at
// which the combined condition holds. A child `after_event` is −∞ until its event fired, so an
// `all` is −∞ (never) and an `any` ignores that child until then. The children's witnesses
// have different units; only the sign of w carries meaning, and the crossing is located on w
// by the run loop's regula falsi like any other witness.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "decel/events/trigger.h"

namespace decel::events {

class CompositeTrigger final : public Trigger {
 public:
  enum class Kind { kAll, kAny };
  /// Throws std::invalid_argument for no children, a null child or a kEither child.
  CompositeTrigger(Kind kind, std::vector<std::shared_ptr<const Trigger>> children);
  double Witness(const dynamics::System& sys, double t, const double* x,
                 const dynamics::DiscreteState& d) const override;
  Crossing direction() const override { return Crossing::kRising; }
  /// e.g. "all(altitude of lander falls below 1000 m; ...)".
  std::string Describe() const override;

 private:
  Kind kind_;
  std::vector<std::shared_ptr<const Trigger>> children_;
};

}  // namespace decel::events
