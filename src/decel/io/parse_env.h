// Deck sections for the environment: `planet`, `atmosphere`, `wind` (docs/deck.md).
#pragma once

#include <memory>

#include "decel/env/atmosphere.h"
#include "decel/env/planet.h"
#include "decel/env/wind.h"
#include "decel/io/deck_node.h"

namespace decel::io {

/// `planet:` — catalogue entry plus overrides (shape, radii, rotation, gravity model).
/// Problems go to section.diag(); the returned planet is then a usable placeholder.
env::Planet ParsePlanet(const MapReader& section);

/// `atmosphere:` — us1976, exponential, mil_std_210a, table, constant (never null).
std::shared_ptr<const env::Atmosphere> ParseAtmosphere(const MapReader& section,
                                                       const env::Planet& planet);

/// `wind:` — none, constant, table, linear_shear, power_law, each with an optional `gust`
/// (never null; absent section = no wind).
std::shared_ptr<const env::Wind> ParseWind(const MapReader& section);

}  // namespace decel::io
