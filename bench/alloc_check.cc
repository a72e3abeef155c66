// Heap-allocation check (bench/README.md): replaces the global operator new/delete of this
// executable with counting versions and reports
//   - allocations during System::Derivatives calls (must be 0),
//   - allocations of a whole run of 1 s and of the full simulated time with a null sink (must be
//     equal: nothing is allocated per step, only at set-up). Each pair is preceded by one
//     unmeasured run so that function-local statics built on first use are not counted,
//   - for information, the same with a MemoryHistory sink (grows its buffer geometrically).
// Exit status 0 if both conditions hold, 1 otherwise.
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "bench_decks.h"
#include "decel/io/deck.h"
#include "decel/sim/cvode_integrator.h"
#include "decel/sim/memory_history.h"
#include "decel/sim/run.h"

namespace {
// Counters of this program only (single-threaded).
long g_allocations = 0;
long g_bytes = 0;

void* Allocate(std::size_t n) {
  ++g_allocations;
  g_bytes += static_cast<long>(n);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* AllocateAligned(std::size_t n, std::align_val_t al) {
  ++g_allocations;
  g_bytes += static_cast<long>(n);
  const auto a = static_cast<std::size_t>(al);
  if (void* p = std::aligned_alloc(a, (n + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return Allocate(n); }
void* operator new[](std::size_t n) { return Allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return Allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return Allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t n, std::align_val_t a) { return AllocateAligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return AllocateAligned(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace {

using decel::io::CompiledDeck;

struct Count {
  long allocations;
  long bytes;
};

template <class F>
Count Measure(F f) {
  const long a0 = g_allocations, b0 = g_bytes;
  f();
  return {g_allocations - a0, g_bytes - b0};
}

bool g_ok = true;

void CheckDerivatives(const char* label, const CompiledDeck& deck, int calls) {
  const auto& m = *deck.model;
  const auto d = m.system.InitialDiscreteState(m.events.size());
  std::vector<double> x = m.initial_state, xdot(x.size());
  m.system.Derivatives(m.start_time, x.data(), d, xdot.data());  // warm-up
  const Count c = Measure([&] {
    for (int i = 0; i < calls; ++i) {
      x[0] += 1e-3;  // move slightly so nothing can be hoisted
      m.system.Derivatives(m.start_time + 1e-3 * i, x.data(), d, xdot.data());
    }
  });
  std::printf("%-44s %8d calls  %8ld allocations  %10ld bytes  %s\n", label, calls, c.allocations,
              c.bytes, c.allocations == 0 ? "ok" : "FAIL (must be 0)");
  if (c.allocations != 0) g_ok = false;
}

// Allocations of one Run of the deck `text`; with DOPRI5 (DOP853 if `dop853`) at rtol
// (atol = 100·rtol) if rtol > 0.
Count RunCount(const std::string& text, double rtol, bool memory, long* steps,
               bool dop853 = false) {
  const CompiledDeck deck =
      decel::io::LoadDeckFromText(text, "alloc_check.yaml", decel::bench::NescDir());
  decel::sim::Model m =
      rtol > 0.0 ? decel::bench::WithDopri5(*deck.model, rtol, 100.0 * rtol) : *deck.model;
  if (dop853) m.integrator.method = decel::sim::Method::kDop853;
  decel::sim::RunResult r;
  const Count c = Measure([&] {
    if (memory) {
      decel::sim::MemoryHistory h;
      r = decel::sim::Run(m, &h);
    } else {
      r = decel::sim::Run(m, nullptr);
    }
  });
  if (r.status != decel::sim::RunStatus::kCompleted) {
    std::printf("run failed: %s\n", r.reason.c_str());
    g_ok = false;
  }
  *steps = r.steps;
  return c;
}

// A deck for end time t [s].
using DeckAt = std::string (*)(double t);
std::string EndTime(double t) { return "end_time: " + std::to_string(t) + " s\n"; }

// Runs the deck to end times t1 and t2 and compares the allocations of the two runs.
void CheckRun(const char* label, DeckAt deck_at, double t1, double t2, bool memory,
              double rtol = 0.0, bool dop853 = false) {
  long s1 = 0, s2 = 0;
  // warm-up: first-use statics (column names) are set-up
  RunCount(deck_at(t1), rtol, memory, &s1, dop853);
  const Count c1 = RunCount(deck_at(t1), rtol, memory, &s1, dop853);
  const Count c2 = RunCount(deck_at(t2), rtol, memory, &s2, dop853);
  const bool equal = c1.allocations == c2.allocations;
  std::printf(
      "%-44s %4g s: %6ld steps %6ld allocs %9ld B | %4g s: %6ld steps %6ld allocs %9ld B"
      "  %s\n",
      label, t1, s1, c1.allocations, c1.bytes, t2, s2, c2.allocations, c2.bytes,
      memory ? "(sink grows: informative)" : (equal ? "ok" : "FAIL (must be equal)"));
  if (!memory && !equal) g_ok = false;
}

}  // namespace

int main() {
  using decel::bench::NescOverride;
  const CompiledDeck capsule =
      decel::io::LoadDeckFromText(decel::bench::TableAeroDeck(), "capsule_tables.yaml");
  const CompiledDeck case6 = decel::io::LoadDeck(decel::bench::NescDir() + "atmos_06.yaml");

  std::printf("System::Derivatives\n");
  CheckDerivatives("capsule, tabulated aero, US 1976, WGS-84", capsule, 10000);
  CheckDerivatives("NESC case 6 sphere", case6, 10000);

  std::printf("\nsim::Run, null sink (set-up only: the two counts must be equal)\n");
  const DeckAt case6_rk4 = [](double t) { return NescOverride("06", EndTime(t)); };
  CheckRun("NESC case 6, RK4 0.01 s", case6_rk4, 1.0, 30.0, false);
  CheckRun("NESC case 6, DOPRI5 rtol 1e-12 atol 1e-10", case6_rk4, 1.0, 30.0, false, 1e-12);
  CheckRun("NESC case 6, DOPRI5 rtol 1e-9 atol 1e-7", case6_rk4, 1.0, 30.0, false, 1e-9);
  CheckRun(
      "NESC case 3 (brick, damping), RK4", [](double t) { return NescOverride("03", EndTime(t)); },
      1.0, 30.0, false);
  CheckRun(
      "NESC case 8 (wind shear), RK4", [](double t) { return NescOverride("08", EndTime(t)); }, 1.0,
      30.0, false);
  CheckRun(
      "capsule, tabulated aero, DOPRI5",
      [](double t) { return decel::bench::TableAeroDeck(std::to_string(t) + " s"); }, 1.0, 10.0,
      false);

  // Air delivery: the container sliding on the floor (1 s to 4 s), and tipping off the ramp
  // edge (between its exit at 4.145 s and its clearance at 4.355 s).
  const DeckAt gravity_drop = [](double t) {
    return "include: " + std::string(DECEL_SOURCE_DIR) +
           "/examples/air_delivery/gravity_drop.yaml\n" + EndTime(t);
  };
  CheckRun("air delivery, container on the floor, DOPRI5", gravity_drop, 1.0, 4.0, false);
  CheckRun("air delivery, container tipping off, DOPRI5", gravity_drop, 4.16, 4.34, false);

  if (decel::sim::HaveCvode()) {
    // CVODE BDF with the split Jacobian, after every event of the Huygens sequence (the
    // stabiliser is open from T0 + 903.4 s): nothing may be allocated per step.
    CheckRun(
        "Huygens multi-body, CVODE BDF (after 903 s)",
        [](double t) {
          return "include: " + std::string(DECEL_SOURCE_DIR) + "/examples/huygens/huygens.yaml\n" +
                 EndTime(t);
        },
        1000.0, 3000.0, false);
    // The three-body harness (docs/harness.md): connectors, a released leg and a damper
    // channel, after both events (4 s and 14 s).
    CheckRun(
        "three-body harness, 6-DOF, CVODE BDF",
        [](double t) {
          return "include: " + std::string(DECEL_SOURCE_DIR) +
                 "/examples/harness/reorientation_6dof.yaml\n" + EndTime(t);
        },
        15.0, 20.0, false);
  }
  CheckRun(
      "three-body harness, planar, DOPRI5",
      [](double t) {
        return "include: " + std::string(DECEL_SOURCE_DIR) +
               "/examples/harness/reorientation.yaml\n" + EndTime(t);
      },
      15.0, 20.0, false, 1e-8);

  // Canopy clusters: the equivalent canopy and the three-body cluster with its canopy contact
  // and observers, after every event of the sequence (the mains are full open at 31 s).
  CheckRun(
      "cluster, equivalent canopy, DOPRI5 (after 31 s)",
      [](double t) {
        return "include: " + std::string(DECEL_SOURCE_DIR) +
               "/examples/clusters/equivalent.yaml\n" + EndTime(t);
      },
      60.0, 150.0, false);
  CheckRun(
      "cluster, three canopy bodies, DOPRI5 (after 31 s)",
      [](double t) {
        return "include: " + std::string(DECEL_SOURCE_DIR) + "/examples/clusters/multibody.yaml\n" +
               EndTime(t);
      },
      60.0, 150.0, false);

  // The crew-escape ejection after its last event but the ground impact (full open at 1.9 s)
  // and its steady descent (3.5 s, so that both runs have the same metrics): the exposure's
  // oscillators and observer, the burnt-out motor, the freed catapult.
  CheckRun(
      "crew escape ejection, DOPRI5 (after 5 s)",
      [](double t) {
        return "include: " + std::string(DECEL_SOURCE_DIR) +
               "/examples/crew_escape/low_altitude_ejection.yaml\n" + EndTime(t);
      },
      5.0, 11.0, false);

  // DOP853 (its dense output's extra stages are evaluated on demand, into scratch allocated
  // at construction): NESC case 6, and issue 18's simple descents before the ground.
  CheckRun("NESC case 6, DOP853 rtol 1e-12 atol 1e-10", case6_rk4, 1.0, 30.0, false, 1e-12, true);
  CheckRun(
      "simple descent, point mass, DOP853",
      [](double t) {
        return "include: " + std::string(DECEL_SOURCE_DIR) +
               "/bench/simple_descent/point_mass_cd_dop853.yaml\n" + EndTime(t);
      },
      20.0, 300.0, false);
  CheckRun(
      "simple descent, simple parachute, DOP853",
      [](double t) {
        return "include: " + std::string(DECEL_SOURCE_DIR) +
               "/bench/simple_descent/simple_chute_dop853.yaml\n" + EndTime(t);
      },
      20.0, 300.0, false);

  std::printf("\nsim::Run, MemoryHistory sink (informative)\n");
  CheckRun("NESC case 6, RK4 0.01 s", case6_rk4, 1.0, 30.0, true);

  std::printf("\n%s\n", g_ok ? "PASS: no allocation per step" : "FAIL");
  return g_ok ? 0 : 1;
}
