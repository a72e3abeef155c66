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
