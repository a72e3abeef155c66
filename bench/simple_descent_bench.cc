// Issue 18's simple descent (bench/simple_descent/): 100 kg under CD·S = 20 m² from 3000 m at
// 60 m/s on a flat planet in the US 1976 atmosphere, to the ground. Whole runs of the four decks
// (point mass with CD, `deployed_at_start` simple parachute; default 0.1 s and sparse
// history; DOPRI5 at the defaults and DOP853) with a null sink and a MemoryHistory sink, and one
// point-mass derivative on the flat planet (target ≤ 50 ns), with the same derivative written out
// by hand beside it as the floor. Counters: steps, evaluations, rows.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "decel/env/us1976.h"
#include "decel/io/deck.h"
#include "decel/sim/memory_history.h"
#include "decel/sim/run.h"

namespace {

std::string DescentDeck(const char* name) {
  return std::string(DECEL_SOURCE_DIR) + "/bench/simple_descent/" + name;
}

const decel::io::CompiledDeck& Deck(int which) {
  static const decel::io::CompiledDeck decks[] = {
      decel::io::LoadDeck(DescentDeck("point_mass_cd.yaml")),
      decel::io::LoadDeck(DescentDeck("point_mass_cd_sparse.yaml")),
      decel::io::LoadDeck(DescentDeck("simple_chute.yaml")),
      decel::io::LoadDeck(DescentDeck("simple_chute_sparse.yaml")),
      decel::io::LoadDeck(DescentDeck("point_mass_cd_dop853.yaml")),
      decel::io::LoadDeck(DescentDeck("point_mass_cd_sparse_dop853.yaml")),
      decel::io::LoadDeck(DescentDeck("simple_chute_dop853.yaml")),
      decel::io::LoadDeck(DescentDeck("simple_chute_sparse_dop853.yaml"))};
  return decks[which];
}

// Arg 0: the deck (0 point mass, 1 point mass sparse, 2 simple chute, 3 simple chute sparse;
// 4–7 the same with DOP853 and max_step 1000 s, the *_dop853.yaml decks);
// arg 1: 0 null sink, 1 MemoryHistory.
void BM_SimpleDescent(benchmark::State& state) {
  const decel::sim::Model& m = *Deck(static_cast<int>(state.range(0))).model;
  const bool memory = state.range(1) != 0;
  decel::sim::RunResult r;
  long rows = 0;
  for (auto _ : state) {
    decel::sim::MemoryHistory h;
    r = decel::sim::Run(m, memory ? &h : nullptr);
    rows = static_cast<long>(h.rows());
    // Not r.time: Google Benchmark 1.7's DoNotOptimize on a non-const double lets g++ 12 pass
    // it through a general register and write back garbage (the time check below failed).
    benchmark::DoNotOptimize(r.steps);
  }
  // The reference impact time (bench/simple_descent/README.md), to 1e-6 s.
  if (r.status != decel::sim::RunStatus::kTerminated || !(std::abs(r.time - 312.796488) < 1e-6)) {
    state.SkipWithError("the run did not reach the ground at the reference time");
  }
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["evals"] = static_cast<double>(r.evaluations);
  state.counters["rows"] = static_cast<double>(rows);
}
BENCHMARK(BM_SimpleDescent)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6, 7}, {0, 1}})
    ->ArgNames({"deck", "memory"})
    ->Unit(benchmark::kMicrosecond);

// One derivative at the case's start (3000 m, 60 m/s, flat planet): deck 0, the point mass
// with CD; deck 2, the simple parachute deck (the canopy's drag as an element).
void BM_DerivativeFlat(benchmark::State& state) {
  const decel::sim::Model& m = *Deck(static_cast<int>(state.range(0))).model;
  const auto& sys = m.system;
  const auto d = sys.InitialDiscreteState(m.events.size());
  const std::vector<double> x = m.initial_state;
  std::vector<double> xdot(x.size());
  for (auto _ : state) {
    sys.Derivatives(m.start_time, x.data(), d, xdot.data());
    benchmark::DoNotOptimize(xdot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_DerivativeFlat)->Arg(0)->Arg(2)->ArgName("deck");

// The floor of BM_DerivativeFlat/deck:0: the point mass's derivative written out by hand (flat
// planet, NED axes, z down: ẋ = v, v̇ = g·ẑ − (ρ|v|·CD·S / 2m)·v), with the exact US 1976
// atmosphere of the engine (its pressure's pow), no engine around it. Each call starts from the
// last one's velocity derivative (times 0), so the calls do not overlap in the pipeline, as the
// stages of an integrator step do not.
void BM_PointMassHandKernel(benchmark::State& state) {
  const decel::env::Us1976Atmosphere atmosphere;
  constexpr double kG = 9.80665, kCdS = 20.0, kMass = 100.0;
  const auto hand = [&](const double* x, double* xdot) {
    const double rho = atmosphere.Evaluate(-x[2], nullptr).density;
    const double speed = std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5]);
    const double k = 0.5 * rho * speed * kCdS / kMass;
    for (int i = 0; i < 3; ++i) xdot[i] = x[3 + i];
    xdot[3] = -k * x[3];
    xdot[4] = -k * x[4];
    xdot[5] = kG - k * x[5];
  };
  // The same function as the engine's: its derivative of deck 0 at the start, to 1e-14.
  const decel::sim::Model& m = *Deck(0).model;
  const auto d = m.system.InitialDiscreteState(m.events.size());
  std::vector<double> x = m.initial_state, engine(x.size());
  m.system.Derivatives(m.start_time, x.data(), d, engine.data());
  double xdot[6] = {};
  hand(x.data(), xdot);
  for (int i = 0; i < 6; ++i) {
    if (std::abs(xdot[i] - engine[i]) > 1e-14 * (1.0 + std::abs(engine[i]))) {
      state.SkipWithError("the hand kernel differs from the engine's derivative");
      return;
    }
  }
  for (auto _ : state) {
    hand(x.data(), xdot);
    x[2] += 0.0 * xdot[5];  // a dependency on the result, not a change of the state
    benchmark::DoNotOptimize(xdot);
  }
}
BENCHMARK(BM_PointMassHandKernel);

}  // namespace
