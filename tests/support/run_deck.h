// Helpers shared by the tests: run a deck given as text, and look up a run's metrics and
// events by name (a missing name is a test failure).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "decel/core/diagnostics.h"
#include "decel/io/deck.h"
#include "decel/sim/memory_history.h"
#include "decel/sim/run.h"

namespace decel::test_support {

struct DeckRun {
  sim::RunResult r;
  sim::MemoryHistory h;
};

/// A point mass (2 kg) in vacuum over a flat planet with g = 9.80665 m/s² (air of density
/// 1e-30 kg/m³), from 1000 m at 3 m/s north and 20 m/s up, with the given `integrator:` value,
/// rows every 0.25 s, to 100 s; `extra` is appended to the deck (events, say). Its ground
/// impact is at t = (20 + √(400 + 2g·1000))/g.
inline std::string VacuumDropDeck(const std::string& integrator, const std::string& extra = "") {
  return R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: exponential, surface_density: 1e-30 kg/m^3, scale_height: 7000 m}
bodies:
  - name: ball
    type: point_mass
    mass: 2 kg
    initial: {altitude: 1000 m, velocity_ned: [3 m/s, 0 m/s, -20 m/s]}
integrator: )yaml" +
         integrator + R"yaml(
output: {interval: 0.25 s}
end_time: 100 s
)yaml" + extra;
}

/// A number for a deck written in a test: every digit of the double (%.17g reads back exact).
inline std::string DeckNumber(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

/// Compiles YAML text (diagnostics name `name`) and runs it into memory.
inline DeckRun RunDeckText(const std::string& text, const std::string& name = "test.yaml") {
  auto deck = io::LoadDeckFromText(text, name);
  DeckRun o;
  o.r = sim::Run(*deck.model, &o.h);
  return o;
}

/// The diagnostics of a deck that does not compile, as one text ("" if it compiles); `name`
/// stands for the file in the messages, `base_dir` resolves its paths.
inline std::string DeckErrors(const std::string& text, const std::string& name = "test.yaml",
                              const std::string& base_dir = ".") {
  try {
    io::LoadDeckFromText(text, name, base_dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

inline double Metric(const sim::RunResult& r, const std::string& name) {
  for (const auto& m : r.metrics) {
    if (m.name == name) return m.value;
  }
  ADD_FAILURE() << "no metric " << name;
  return std::nan("");
}

/// Why a metric is null ("" when it is a number).
inline std::string MetricNullReason(const sim::RunResult& r, const std::string& name) {
  for (const auto& m : r.metrics) {
    if (m.name == name) return m.null_reason;
  }
  ADD_FAILURE() << "no metric " << name;
  return "";
}

inline double EventTime(const sim::RunResult& r, const std::string& name) {
  for (const auto& e : r.events) {
    if (e.name == name) return e.time;
  }
  ADD_FAILURE() << "no event " << name;
  return std::nan("");
}

}  // namespace decel::test_support
