// Issue 4's speed benchmark: the whole Huygens descent from T0 to touchdown on one core, null
// sink (bench/README.md "Huygens multi-body"): the multi-body deck (CVODE BDF, rtol 1e-6) and
// the simple model of the same deck (DOPRI5). Counters: steps, touchdown time [s], impact
// speed [m/s], to compare with RK4 at a fixed 1 ms (8788.30034 s, 4.652148 m/s).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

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

// The Newton-matrix pieces at T0 + 1000 s under the stabiliser (33 active states): the
// analytic stiff Jacobian (System::StiffJacobian), the forward-difference quotient of the stiff
// part it replaced, and one full derivative for scale.
struct UnderStabiliser {
  std::unique_ptr<decel::io::CompiledDeck> deck;
  decel::sim::RunResult r;
  std::vector<int> compact;
  size_t k = 0;
};
const UnderStabiliser& AtT0Plus1000() {
  static const UnderStabiliser u = [] {
    UnderStabiliser o;
    o.deck = std::make_unique<decel::io::CompiledDeck>(
        decel::io::LoadDeck(std::string(DECEL_SOURCE_DIR) + "/examples/huygens/huygens.yaml"));
    decel::sim::Model m = *o.deck->model;
    m.end_time = 1000.0;
    o.r = decel::sim::Run(m, nullptr);
    const auto& sys = o.deck->model->system;
    o.compact.assign(sys.state_size(), -1);
    for (size_t j = 0; j < sys.state_size(); ++j) {
      if (!sys.StateInert(j, o.r.discrete)) o.compact[j] = static_cast<int>(o.k++);
    }
    return o;
  }();
  return u;
}

void BM_HuygensStiffJacobianAnalytic(benchmark::State& state) {
  const UnderStabiliser& u = AtT0Plus1000();
  const auto& sys = u.deck->model->system;
  std::vector<double> jac(u.k * u.k);
  for (auto _ : state) {
    benchmark::DoNotOptimize(sys.StiffJacobian(u.r.time, u.r.state.data(), u.r.discrete,
                                               u.compact.data(), u.k, jac.data()));
    benchmark::ClobberMemory();
  }
  state.counters["states"] = static_cast<double>(u.k);
}
BENCHMARK(BM_HuygensStiffJacobianAnalytic);

void BM_HuygensStiffJacobianQuotient(benchmark::State& state) {
  const UnderStabiliser& u = AtT0Plus1000();
  const auto& sys = u.deck->model->system;
  const size_t n = sys.state_size();
  std::vector<double> x = u.r.state, f0(n), f1(n), jac(u.k * u.k);
  for (auto _ : state) {
    sys.StiffDerivatives(u.r.time, x.data(), u.r.discrete, f0.data());
    for (size_t j = 0; j < n; ++j) {
      if (u.compact[j] < 0) continue;
      const double xj = x[j], inc = 1.5e-8 * std::max(1.0, std::min(std::abs(xj), 1e3));
      x[j] = xj + inc;
      sys.StiffDerivatives(u.r.time, x.data(), u.r.discrete, f1.data());
      x[j] = xj;
      double* col = jac.data() + static_cast<size_t>(u.compact[j]) * u.k;
      for (size_t i = 0; i < n; ++i) {
        if (u.compact[i] >= 0) col[u.compact[i]] = (f1[i] - f0[i]) / inc;
      }
    }
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_HuygensStiffJacobianQuotient);

void BM_HuygensDerivative(benchmark::State& state) {
  const UnderStabiliser& u = AtT0Plus1000();
  const auto& sys = u.deck->model->system;
  std::vector<double> f(sys.state_size());
  for (auto _ : state) {
    sys.Derivatives(u.r.time, u.r.state.data(), u.r.discrete, f.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_HuygensDerivative);

}  // namespace
