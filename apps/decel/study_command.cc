#include "study_command.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include "decel/io/outputs.h"
#include "decel/io/study.h"

namespace decel::app {
namespace fs = std::filesystem;

void AddStudyCommand(CLI::App& app, StudyCommand* c) {
  c->command = app.add_subcommand(
      "study", "Run a deck's study section: a design of experiments and/or an optimisation");
  c->command->add_option("deck", c->deck, "Deck file (YAML) with a study section")->required();
  c->command->add_option("-o,--output", c->out, "Output folder (default out/<name>_study)");
  c->command->add_option("--threads", c->threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(1, io::kMaxThreads));
  c->command->add_flag("-q,--quiet", c->quiet, "Print only the result");
}

#ifndef DECEL_CLI_LEAN
// Not in the lean `decel` (main.cc: `study` runs in decel-mc), which so links without NLopt.
int RunStudyCommand(const StudyCommand& c) {
  io::Study st;
  try {
    st = io::LoadStudy(c.deck);
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics().items()) std::cerr << d.Format() << '\n';
    std::cerr << fmt::format("decel: {} problem{} found; nothing was run\n", e.diagnostics().size(),
                             e.diagnostics().size() == 1 ? "" : "s");
    return 2;
  }
  if (!c.quiet || !st.plan.bound) {
    std::cerr << "decel study: "
              << (st.plan.bound ? "the model is compiled once; every input is bound to its "
                                  "parameter"
                                : st.plan.Describe())
              << "\n";
  }
  io::StudyOptions o;
  o.out_dir = c.out.empty() ? (fs::path("out") / (st.name + "_study")).string() : c.out;
  o.threads = c.threads > 0 ? c.threads
                            : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!c.quiet && isatty(2) != 0) {
    o.progress = [](const std::string& line) { std::cerr << "\r" << line << "   " << std::flush; };
  }
  const auto t0 = std::chrono::steady_clock::now();
  io::StudyOutcome r;
  try {
    r = io::RunStudy(st, o);
  } catch (const io::OutputFolderBusy& e) {
    std::cerr << fmt::format("decel study: {}; nothing was run\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "decel study: " << e.what() << '\n';
    return 2;
  }
  if (o.progress) std::cerr << "\n";
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << fmt::format("{}: {} design points, {} optimiser evaluations, {} failed\n", st.name,
                           r.design_points, r.evaluations, r.failed)
            << r.console
            << fmt::format("  {:.2f} s wall; outputs: {}/study.csv, summary.json\n", el, o.out_dir);
  return r.optimum_status == "failed" ? 1 : 0;
}
#endif

}  // namespace decel::app
