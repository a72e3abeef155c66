// Issue 4's speed benchmark: the whole Huygens descent from T0 to touchdown on one core, null
// sink (bench/README.md "Huygens multi-body"): the multi-body deck (CVODE BDF, rtol 1e-6) and
// the simple model of the same deck (DOPRI5). Counters: steps, touchdown time [s], impact
// speed [m/s], to compare with RK4 at a fixed 1 ms (8788.30034 s, 4.652148 m/s).
#include <benchmark/benchmark.h>

#include <string>

#include "decel/io/deck.h"
#include "decel/sim/cvode_integrator.h"
#include "decel/sim/run.h"

namespace {

void RunDescent(benchmark::State& state, const std::string& deck) {
  const decel::io::CompiledDeck compiled =
      decel::io::LoadDeck(std::string(DECEL_SOURCE_DIR) + "/examples/huygens/" + deck);
  decel::sim::RunResult r;
  for (auto _ : state) {
    r = decel::sim::Run(*compiled.model, nullptr);
    // (Not DoNotOptimize(r.time): with Debian's benchmark 1.7.1 and g++ 12 its "+r" constraint
    // on a double left r.time zero afterwards.)
    benchmark::DoNotOptimize(r.steps);
  }
  const auto& sys = compiled.model->system;
  const size_t probe = static_cast<size_t>(sys.FindBody("probe"));
  decel::dynamics::BodySample s;
  sys.Sample(probe, r.time, r.state.data(), r.discrete, &s);
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["touchdown_s"] = r.time;
  state.counters["impact_m_s"] = s.aero_in.speed;
}

void BM_HuygensMultiBodyDescent(benchmark::State& state) {
  if (!decel::sim::HaveCvode()) {
    state.SkipWithError("built without SUNDIALS");
    return;
  }
  RunDescent(state, "huygens.yaml");
}
BENCHMARK(BM_HuygensMultiBodyDescent)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_HuygensSimpleDescent(benchmark::State& state) { RunDescent(state, "huygens_simple.yaml"); }
BENCHMARK(BM_HuygensSimpleDescent)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
