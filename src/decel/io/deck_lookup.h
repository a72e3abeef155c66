// Name → index lookups for the references between deck sections (a body named by an event, an
// action or a flight-software component).
#pragma once

#include <fmt/format.h>

#include <string>

#include "decel/dynamics/system.h"
#include "decel/io/deck_node.h"

namespace decel::io {

/// Index of the body named by `key` of `r` (0, the first body, when the key is absent). An
/// unknown name is a diagnostic at the key listing the bodies, and gives 0.
inline size_t ResolveBody(const MapReader& r, const dynamics::System& sys, const char* key) {
  if (!r.Has(key)) return 0;
  const std::string name = r.String(key);
  const int i = sys.FindBody(name);
  if (i < 0) {
    std::string list;
    for (const auto& b : sys.bodies()) list += (list.empty() ? "" : ", ") + b.name;
    r.Error(key, fmt::format("no body named '{}' (bodies: {})", name, list));
    return 0;
  }
  return static_cast<size_t>(i);
}

}  // namespace decel::io
