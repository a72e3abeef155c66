// Uses the installed library: loads the deck given on the command line (tests/install/drop.yaml),
// runs it into memory and compares the fall with the closed form h0 - g t^2 / 2 of a drag-free
// point mass released from rest at h0 = 1000 m under constant g = 9.80665 m/s^2 (509.6675 m
// after 10 s). Exit 0 when the run matches to 1e-6 m, 1 when not, 2 for a bad deck.
#include <cmath>
#include <cstdio>

#include "decel/core/diagnostics.h"
#include "decel/io/deck.h"
#include "decel/sim/memory_history.h"
#include "decel/sim/run.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer DECK\n");
    return 2;
  }
  decel::io::CompiledDeck compiled;
  try {
    compiled = decel::io::LoadDeck(argv[1]);
  } catch (const decel::InputError& e) {
    for (const auto& d : e.diagnostics().items()) std::fprintf(stderr, "%s\n", d.Format().c_str());
    return 2;
  }
  decel::sim::MemoryHistory history;
  const decel::sim::RunResult result = decel::sim::Run(*compiled.model, &history);
  const size_t last = history.rows() - 1;
  const double t = history.at(last, "time_s");
  const double h = history.at(last, "ball.altitude_m");
  const double expected = 1000.0 - 0.5 * 9.80665 * t * t;
  std::printf("consumer: %s at t = %.9g s, altitude %.9f m (closed form %.9f m)\n",
              decel::sim::ToString(result.status), t, h, expected);
  const bool ok = std::abs(t - 10.0) < 1e-12 && std::abs(h - expected) < 1e-6;
  return ok ? 0 : 1;
}
