#include "decel/events/composite_trigger.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace decel::events {
namespace {

// The witness of `child` as "> 0 when it holds" (−g for a falling trigger).
double HoldsWitness(const Trigger& child, const dynamics::System& sys, double t, const double* x,
                    const dynamics::DiscreteState& d) {
  const double g = child.Witness(sys, t, x, d);
  return child.direction() == Crossing::kFalling ? -g : g;
}

}  // namespace

CompositeTrigger::CompositeTrigger(Kind kind, std::vector<std::shared_ptr<const Trigger>> children)
    : kind_(kind), children_(std::move(children)) {
  if (children_.empty()) throw std::invalid_argument("a composite trigger needs a condition");
  for (const auto& c : children_) {
    if (!c) throw std::invalid_argument("a composite trigger's condition is null");
    if (c->direction() == Crossing::kEither) {
      throw std::invalid_argument("a composite trigger's condition needs a direction");
    }
  }
}

double CompositeTrigger::Witness(const dynamics::System& sys, double t, const double* x,
                                 const dynamics::DiscreteState& d) const {
  // AND = min, OR = max of the children's "holds" witnesses.
  const bool all = kind_ == Kind::kAll;
  double w =
      all ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (const auto& c : children_) {
    const double h = HoldsWitness(*c, sys, t, x, d);
    w = all ? std::min(w, h) : std::max(w, h);
    if (all && w == -std::numeric_limits<double>::infinity()) break;
  }
  return w;
}

std::string CompositeTrigger::Describe() const {
  std::string s = kind_ == Kind::kAll ? "all(" : "any(";
  for (size_t i = 0; i < children_.size(); ++i) {
    s += (i ? "; " : "") + children_[i]->Describe();
  }
  return s + ")";
}

}  // namespace decel::events
