// decel: the command-line tool (thin: parse, load, call sim, write). Contracts (docs/outputs.md):
// exit status 0 success, 1 a run failed numerically, 2 bad input or usage.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string_view>
#include <vector>

#include "decel/decelerator/parachute_element.h"
#include "decel/io/checkpoint_file.h"
#include "decel/io/deck.h"
#include "decel/io/outputs.h"
#include "decel/sim/checkpoint.h"
#include "decel/sim/run.h"
#include "decel/special/connector.h"
#include "mc_command.h"
#include "report_command.h"
#include "study_command.h"

namespace fs = std::filesystem;

namespace {

constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;
constexpr int kExitBadInput = 2;

int PrintInputError(const decel::InputError& e) {
  for (const auto& d : e.diagnostics().items()) std::cerr << d.Format() << '\n';
  std::cerr << fmt::format("decel: {} problem{} found; nothing was run\n", e.diagnostics().size(),
                           e.diagnostics().size() == 1 ? "" : "s");
  return kExitBadInput;
}

// "a, b and c" for a list of names.
std::string NameList(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) {
    s += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return s;
}

std::string Count(size_t n, const char* one, const char* many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

// What the deck holds: its bodies, its parachutes (each also a body of the system, not counted
// as one of the deck's), its own events and the implicit ones, and a campaign's size.
std::string DeckSummary(const decel::io::CompiledDeck& d) {
  const decel::sim::Model& m = *d.model;
  const auto& sys = m.system;
  const auto chutes = decel::decelerator::ParachutesOf(sys);
  std::vector<std::string> bodies, parachutes, user, implicit;
  std::vector<bool> is_chute(sys.body_count(), false);
  for (const auto* c : chutes) {
    is_chute[c->parachute().body] = true;
    const auto model = c->parachute().model;
    parachutes.push_back(fmt::format("{} ({}, on {})", c->parachute().name,
                                     model == decel::decelerator::ParachuteModel::kSimple ? "simple"
                                     : model == decel::decelerator::ParachuteModel::kMultiBody
                                         ? "multibody"
                                         : "two_body",
                                     sys.body(c->parachute().vehicle).name));
  }
  for (size_t b = 0; b < sys.body_count(); ++b) {
    if (is_chute[b]) continue;
    const bool rigid = sys.body(b).kind == decel::dynamics::BodyKind::kRigid6Dof;
    bodies.push_back(fmt::format("{} ({})", sys.body(b).name, rigid ? "rigid_6dof" : "point_mass"));
  }
  // Connectors (docs/harness.md): listed only when the deck has some.
  std::vector<std::string> connectors;
  for (const auto& e : sys.elements()) {
    if (const auto* c = dynamic_cast<const decel::special::Connector*>(e.get())) {
      connectors.push_back(fmt::format("{} ({} to {})", c->name(), sys.body(c->spec().a.body).name,
                                       sys.body(c->spec().b.body).name));
    }
  }
  for (size_t k = 0; k < m.events.size(); ++k) {
    (k < m.user_events ? user : implicit).push_back(m.events[k].name);
  }
  auto line = [](size_t n, const char* one, const char* many, const char* what,
                 const std::vector<std::string>& names) {
    return fmt::format("  {}{}{}{}\n", Count(n, one, many), what, names.empty() ? "" : ": ",
                       NameList(names));
  };
  std::string s = line(bodies.size(), "body", "bodies", "", bodies);
  s += line(parachutes.size(), "parachute", "parachutes", "", parachutes);
  if (!connectors.empty()) s += line(connectors.size(), "connector", "connectors", "", connectors);
  s += line(user.size(), "event", "events", " of the deck's", user);
  s += line(implicit.size(), "event", "events",
            " implicit (element phases: parachutes, air delivery, crew escape; ground impact)",
            implicit);
  s += fmt::format("  end time {} s\n", m.end_time);
  if (d.campaign.present) {
    s += fmt::format("  campaign: {}, {} (`decel mc` runs it; `decel run` runs the nominal case)\n",
                     Count(d.campaign.runs, "run", "runs"),
                     Count(d.campaign.dispersions, "dispersion", "dispersions"));
  }
  return s;
}

int Check(const std::string& deck) {
  try {
    auto d = decel::io::LoadDeck(deck);
    std::cout << fmt::format("{}: ok\n{}", deck, DeckSummary(d));
    return kExitOk;
  } catch (const decel::InputError& e) {
    return PrintInputError(e);
  }
}

// The run subcommand's checkpoint options (docs/restart.md).
struct RunCheckpoints {
  std::vector<std::string> at;  ///< --checkpoint-at, as given
  std::string restart;          ///< --restart FILE
};

int Run(const std::string& deck, std::string out_dir, bool quiet, const RunCheckpoints& ck) {
  decel::io::CompiledDeck d;
  try {
    d = decel::io::LoadDeck(deck);
  } catch (const decel::InputError& e) {
    return PrintInputError(e);
  }
  // Checkpoint requests and the checkpoint to restart from, all checked before anything runs.
  decel::sim::RunOptions options;
  for (const auto& text : ck.at) {
    std::string why;
    const auto q = decel::io::ParseCheckpointRequest(text, &why);
    if (!q) {
      std::cerr << fmt::format("decel: {}; nothing was run\n", why);
      return kExitBadInput;
    }
    const bool repeated =
        std::any_of(options.checkpoints.begin(), options.checkpoints.end(), [&](const auto& o) {
          return o.event == q->event && (q->event.empty() ? o.time == q->time : true);
        });
    if (!repeated) options.checkpoints.push_back(*q);  // the same request twice: one file
  }
  decel::sim::RunState restart;
  decel::io::CheckpointOrigin restart_origin;
  std::vector<std::string> problems;
  if (!ck.restart.empty()) {
    try {
      restart = decel::io::ReadCheckpointFile(ck.restart, &restart_origin);
    } catch (const decel::io::CheckpointFileError& e) {
      std::cerr << fmt::format("decel: {}; nothing was run\n", e.what());
      return kExitBadInput;
    }
    for (const auto& p : decel::sim::CheckRestart(*d.model, restart)) {
      problems.push_back(fmt::format("{}: restart from {}: {}", deck, ck.restart, p));
    }
    options.restart = &restart;
  }
  for (const auto& p : decel::sim::CheckRequests(
           *d.model, options.checkpoints,
           options.restart ? restart.time : -std::numeric_limits<double>::infinity())) {
    problems.push_back(fmt::format("{}: {}", deck, p));
  }
  if (!problems.empty()) {
    for (const auto& p : problems) std::cerr << p << '\n';
    std::cerr << fmt::format("decel: {} problem{} found; nothing was run\n", problems.size(),
                             problems.size() == 1 ? "" : "s");
    return kExitBadInput;
  }
  if (d.campaign.present && !quiet) {
    std::cout << fmt::format(
        "{}: a campaign deck ({} runs): running its nominal case, without dispersions (`decel "
        "mc` runs the campaign)\n",
        deck, d.campaign.runs);
  }
  if (out_dir.empty()) out_dir = (fs::path("out") / d.model->name).string();
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << fmt::format("decel: cannot create output folder '{}': {}\n", out_dir,
                             ec.message());
    return kExitBadInput;
  }
  if (!options.checkpoints.empty()) {
    fs::create_directories(fs::path(out_dir) / "checkpoints", ec);
    if (ec) {
      std::cerr << fmt::format("decel: cannot create the checkpoint folder '{}/checkpoints': {}\n",
                               out_dir, ec.message());
      return kExitBadInput;
    }
  }
  decel::sim::RunResult r;
  std::vector<std::string> written;  // checkpoint files
  const decel::io::CheckpointOrigin origin = decel::io::OriginOf(d);
  const fs::path checkpoint_dir = fs::path(out_dir) / "checkpoints";
  if (!options.checkpoints.empty()) {
    options.on_checkpoint = [&](const decel::sim::RunState& st) {
      const bool at_time = st.request.rfind("t = ", 0) == 0;
      std::string name = decel::io::CheckpointFileName(st.request, st.time, at_time);
      // A second firing of the same event: its own file.
      for (int k = 2; std::find(written.begin(), written.end(), (checkpoint_dir / name).string()) !=
                      written.end();
           ++k) {
        name = decel::io::CheckpointFileName(fmt::format("{}_{}", st.request, k), st.time, false);
      }
      const std::string path = (checkpoint_dir / name).string();
      decel::io::WriteCheckpointFile(path, st, origin);
      written.push_back(path);
    };
  }
  try {
    const decel::io::OutputFolderLock lock(out_dir);  // held until the last file is in place
    decel::io::CsvHistoryWriter history((fs::path(out_dir) / "history.csv").string());
    r = decel::sim::Run(*d.model, &history, options);
    decel::io::WriteEventsCsv((fs::path(out_dir) / "events.csv").string(), r);
    decel::io::WriteFileAtomic((fs::path(out_dir) / "summary.json").string(),
                               decel::io::JsonText(decel::io::MakeSummary(d, r), 2) + "\n");
  } catch (const decel::io::OutputFolderBusy& e) {
    std::cerr << fmt::format("decel: {}; nothing was run\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << fmt::format("decel: cannot write outputs in '{}': {}\n", out_dir, e.what());
    return kExitBadInput;
  }
  if (!quiet && options.restart) {
    std::cout << fmt::format(
        "{}: restarted from {} (deck {}, {}, t = {:.9g} s){}\n", d.model->name, ck.restart,
        restart_origin.deck_name, restart.request, restart.time,
        restart_origin.deck_sha256 == origin.deck_sha256 ? "" : "; another deck: mapped by name");
  }
  if (!quiet) {
    std::cout << fmt::format("{}: {} at t = {:.6g} s ({}) in {:.3g} s wall\n", d.model->name,
                             decel::sim::ToString(r.status), r.time, r.reason, r.wall_seconds);
    for (const auto& e : r.events) {
      std::cout << fmt::format("  event {:<28} t = {:.9g} s  ({})\n", e.name, e.time, e.trigger);
    }
    for (const auto& m : r.metrics) {
      if (std::isfinite(m.value)) {
        std::cout << fmt::format("  {:<40} {:.6g}\n", m.name, m.value);
      } else {
        std::cout << fmt::format("  {:<40} n/a: {}\n", m.name, m.null_reason);
      }
    }
    std::cout << fmt::format("  outputs: {}/history.csv, events.csv, summary.json\n", out_dir);
    for (const auto& path : written) std::cout << fmt::format("  checkpoint: {}\n", path);
    if (written.size() < options.checkpoints.size()) {
      std::cout << fmt::format(
          "  {} of {} checkpoint request{} not reached (the run ended first, "
          "or the event did not fire)\n",
          options.checkpoints.size() - written.size(), options.checkpoints.size(),
          options.checkpoints.size() == 1 ? "" : "s");
    }
  }
  if (r.status == decel::sim::RunStatus::kFailed) {
    std::cerr << fmt::format("decel: run failed at t = {} s: {}\n", r.time, r.reason);
    return kExitRunFailed;
  }
  return kExitOk;
}

#ifdef DECEL_CLI_LEAN
// This executable loads neither MPI, HDF5 nor NLopt (start-up, CMakeLists.txt): the campaign
// commands and the design study run in DECEL_MC_EXECUTABLE beside it, which replaces this
// process with the same arguments. Returns only if that cannot start.
int ExecCampaignCommand(char** argv) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path mc =
      (ec ? fs::path(argv[0]).parent_path() : self.parent_path()) / DECEL_MC_EXECUTABLE;
  ::execv(mc.c_str(), argv);
  std::cerr << fmt::format("decel: cannot start {}: {}\n", mc.string(), std::strerror(errno));
  return kExitBadInput;
}
#endif

}  // namespace

int main(int argc, char** argv) {
#ifdef DECEL_CLI_LEAN
  if (argc > 1) {
    const std::string_view command = argv[1];
    if (command == "mc" || command == "merge" || command == "replay" || command == "study") {
      return ExecCampaignCommand(argv);
    }
  }
#endif
  CLI::App app{"Decel: parachute and entry-descent-landing trajectory simulation"};
  app.set_version_flag("--version", std::string("decel ") + DECEL_VERSION);
  app.require_subcommand(1);

  std::string deck, out_dir;
  bool quiet = false;
  auto* run =
      app.add_subcommand("run", "Run a deck and write history.csv, events.csv, summary.json");
  run->add_option("deck", deck, "Deck file (YAML)")->required();
  run->add_option("-o,--output", out_dir, "Output folder (default out/<deck name>)");
  run->add_flag("-q,--quiet", quiet, "Print nothing on success");
  RunCheckpoints checkpoints;
  run->add_option("--checkpoint-at", checkpoints.at,
                  "Write a checkpoint after this event fires, or at this time with its unit "
                  "('120 s'), in OUTPUT/checkpoints/ (repeatable; docs/restart.md)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run->add_option("--restart", checkpoints.restart,
                  "Continue from this checkpoint file (the deck is checked against it)");

  auto* check = app.add_subcommand("check", "Validate a deck without running it");
  check->add_option("deck", deck, "Deck file (YAML)")->required();

  decel::app::ReportCommand report;
  decel::app::AddReportCommand(app, &report);

  const auto mc = decel::app::AddMcCommands(app);

  decel::app::StudyCommand study;
  decel::app::AddStudyCommand(app, &study);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }
  if (*run) return Run(deck, out_dir, quiet, checkpoints);
  if (*check) return Check(deck);
  if (const int rc = decel::app::RunMcCommands(mc); rc >= 0) return rc;
  if (*report.command) return decel::app::RunReportCommand(report);
#ifndef DECEL_CLI_LEAN
  if (*study.command) return decel::app::RunStudyCommand(study);
#endif
  return kExitBadInput;
}
