#include "mc_command.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#ifdef DECEL_HAVE_MPI
#include <mpi.h>
#endif

#include "decel/io/campaign.h"
#include "decel/io/campaign_histories.h"
#include "decel/io/checkpoint_file.h"

namespace decel::app {
namespace fs = std::filesystem;

namespace {
struct Args {
  std::string deck, out, shard, cases_dir, save_histories, checkpoint_at, restart_from;
  uint64_t decimate = 1;
  std::optional<uint64_t> runs, seed;  // unset: the deck's (0 is a seed; 0 runs is refused)
  uint64_t replay_case = 0;
  int threads = 0;
  bool resume = false, sensitivity = false, quiet = false;
  std::vector<std::string> dirs;
};
Args& A() {
  static Args a;  // the parsed command line (main only)
  return a;
}

int PrintInputError(const InputError& e) {
  for (const auto& d : e.diagnostics().items()) std::cerr << d.Format() << '\n';
  std::cerr << fmt::format("decel: {} problem{} found; nothing was run\n", e.diagnostics().size(),
                           e.diagnostics().size() == 1 ? "" : "s");
  return 2;
}

// Progress on stderr: a bar with rate and ETA when stderr is a terminal, else nothing until
// the final line.
std::function<void(uint64_t, uint64_t)> Progress(const std::string& label) {
  const bool tty = isatty(2) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(t0);
  return [=](uint64_t done, uint64_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (!tty || (done != total && now - *last < std::chrono::milliseconds(200))) return;
    *last = now;
    const double el = std::chrono::duration<double>(now - t0).count();
    const double rate = el > 0 ? static_cast<double>(done) / el : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
    const int w = 30, fill = total ? static_cast<int>(w * done / total) : w;
    std::cerr << fmt::format("\r{} [{}{}] {}/{} {:.1f} cases/s ETA {:.0f} s ", label,
                             std::string(static_cast<size_t>(fill), '#'),
                             std::string(static_cast<size_t>(w - fill), '.'), done, total, rate,
                             eta)
              << (done == total ? "\n" : "") << std::flush;
  };
}

// MPI ranks when launched by mpirun with more than one process (OpenMPI sets
// OMPI_COMM_WORLD_SIZE, other launchers PMI_SIZE); otherwise one process and no MPI at all.
struct Ranks {
  int rank = 0, size = 1;
  bool mpi = false;
};
Ranks StartRanks() {
  Ranks r;
#ifdef DECEL_HAVE_MPI
  int n = 1;
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (const char* s = std::getenv(v)) n = std::max(n, std::atoi(s));
  }
  if (n > 1) {
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &r.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &r.size);
    r.mpi = true;
  }
#endif
  return r;
}
// All ranks agree: true only if every rank passes ok (also a barrier).
bool AllRanks(const Ranks& r, bool ok) {
#ifdef DECEL_HAVE_MPI
  if (r.mpi) {
    int mine = ok ? 1 : 0, all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return all == 1;
  }
#endif
  (void)r;
  return ok;
}
void StopRanks(const Ranks& r) {
#ifdef DECEL_HAVE_MPI
  if (r.mpi) MPI_Finalize();
#endif
  (void)r;
}

int RunMcRanks(const Ranks& ranks);

int RunMc() {
  const Ranks ranks = StartRanks();
  const int rc = RunMcRanks(ranks);
  StopRanks(ranks);
  return rc;
}

int RunMcRanks(const Ranks& ranks) {
  const Args& a = A();
  io::Campaign c;
  try {
    c = io::LoadCampaign(a.deck);
  } catch (const InputError& e) {
    return PrintInputError(e);
  }
  // How the cases' models are made; a fallback to recompiling is always said.
  if (ranks.rank == 0 && (!a.quiet || !c.plan.bound)) {
    std::cerr << "decel mc: " << c.plan.Describe() << "\n";
  }
  io::CampaignOptions o;
  o.out_dir = a.out.empty() ? (fs::path("out") / (c.name + "_mc")).string() : a.out;
  o.runs = a.runs;
  o.seed = a.seed;
  if (o.runs) {
    if (const std::string why = io::RunCountProblem(c.spec, *o.runs); !why.empty()) {
      std::cerr << "decel: --runs " << *o.runs << ": " << why << "; nothing was run\n";
      return 2;
    }
  }
  // Default: all cores, shared among the ranks.
  o.threads =
      a.threads > 0
          ? a.threads
          : std::max(1, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) /
                            ranks.size);
  o.resume = a.resume;
  if (!a.save_histories.empty()) {
    using H = io::CampaignOptions::Histories;
    if (a.save_histories == "all") {
      o.histories = H::kAll;
    } else if (a.save_histories == "failed") {
      o.histories = H::kFailed;
    } else {
      o.histories = H::kList;
      std::stringstream ss(a.save_histories);
      for (std::string item; std::getline(ss, item, ',');) {
        try {
          size_t used = 0;
          const auto dash = item.find('-');
          const uint64_t lo = std::stoull(item.substr(0, dash), &used);
          const uint64_t hi = dash == std::string::npos ? lo : std::stoull(item.substr(dash + 1));
          if (hi < lo || hi - lo > 10000000) throw std::invalid_argument(item);
          for (uint64_t k = lo; k <= hi; ++k) o.history_cases.push_back(k);
        } catch (const std::exception&) {
          std::cerr
              << "decel: --save-histories wants all, failed or a list of cases like 3,7,10-19; "
                 "found '"
              << item << "'\n";
          return 2;
        }
      }
      std::sort(o.history_cases.begin(), o.history_cases.end());
    }
    if (!io::HistoriesAvailable()) {
      std::cerr << "decel: --save-histories needs HDF5; this decel was built without it "
                   "(-DDECEL_HDF5=ON with libhdf5-dev)\n";
      return 2;
    }
  }
  if (a.decimate == 0) {
    std::cerr << "decel: --decimate wants N >= 1\n";
    return 2;
  }
  o.decimate = a.decimate;
  if (!a.shard.empty()) {
    const auto slash = a.shard.find('/');
    try {
      o.shard_index = std::stoull(a.shard.substr(0, slash));
      o.shard_count = std::stoull(a.shard.substr(slash + 1));
    } catch (...) {
      o.shard_count = 0;
    }
    if (slash == std::string::npos || o.shard_count == 0 || o.shard_index >= o.shard_count) {
      std::cerr << "decel: --shard wants K/N with 0 <= K < N\n";
      return 2;
    }
  }
  // Campaign chaining (docs/restart.md), checked before anything is written.
  if (!a.checkpoint_at.empty()) {
    std::string why;
    o.checkpoint_at = io::ParseCheckpointRequest(a.checkpoint_at, &why);
    if (!o.checkpoint_at) {
      std::cerr << "decel: " << why << "; nothing was run\n";
      return 2;
    }
  }
  o.restart_from = a.restart_from;
  if (o.checkpoint_at || !o.restart_from.empty()) {
    const auto problems = io::CheckChain(c, o);
    for (const auto& p : problems) std::cerr << "decel mc: " << p << '\n';
    if (!problems.empty()) {
      std::cerr << fmt::format("decel: {} problem{} found; nothing was run\n", problems.size(),
                               problems.size() == 1 ? "" : "s");
      return 2;
    }
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    auto run_one = [&](io::CampaignOptions opt, const std::string& label) {
      if (!a.quiet && ranks.rank == 0) opt.progress = Progress(label);
      if (ranks.size == 1) {
        const auto r = io::RunCampaign(c, opt);
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cerr << fmt::format(
            "decel mc: {}: {} cases run, {} already done, {} records, {} failed{}; "
            "{:.2f} s wall; outputs in {}\n",
            label, r.run, r.skipped, r.records, r.failed,
            r.not_run ? fmt::format(", {} not run (no stage-1 checkpoint)", r.not_run) : "", el,
            opt.out_dir);
        return;
      }
      // MPI: rank r runs shard r/N into DIR/.rank_r; once every rank has finished, rank 0
      // merges them into DIR (the bytes of a one-process run) and removes the rank folders.
      std::vector<std::string> dirs;
      for (int k = 0; k < ranks.size; ++k)
        dirs.push_back((fs::path(opt.out_dir) / fmt::format(".rank_{}", k)).string());
      io::CampaignOptions ro = opt;
      ro.out_dir = dirs[static_cast<size_t>(ranks.rank)];
      ro.shard_index = static_cast<uint64_t>(ranks.rank);
      ro.shard_count = static_cast<uint64_t>(ranks.size);
      bool ok = true;
      try {
        const auto r = io::RunCampaign(c, ro);
        std::cerr << fmt::format(
            "decel mc: {} [rank {}/{}]: {} cases run, {} already done, {} failed\n", label,
            ranks.rank, ranks.size, r.run, r.skipped, r.failed);
      } catch (const std::exception& e) {
        std::cerr << fmt::format("decel mc [rank {}]: {}\n", ranks.rank, e.what());
        ok = false;
      }
      if (!AllRanks(ranks, ok))
        throw std::runtime_error("a rank failed; nothing was merged (rerun with --resume)");
      if (ranks.rank == 0) {
        try {
          io::MergeShards(dirs, opt.out_dir);
          for (const auto& d : dirs) fs::remove_all(d);
        } catch (const std::exception& e) {
          std::cerr << "decel mc: merging the ranks: " << e.what() << '\n';
          ok = false;
        }
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (ok)
          std::cerr << fmt::format("decel mc: {}: {} ranks merged; {:.2f} s wall; outputs in {}\n",
                                   label, ranks.size, el, opt.out_dir);
      }
      if (!AllRanks(ranks, ok)) throw std::runtime_error("the merge failed");
    };
    if (ranks.size > 1 && o.shard_count > 1) {
      std::cerr << "decel: --shard and mpirun do not mix (each rank already runs a shard)\n";
      return 2;
    }
    run_one(o, c.name);
    if (a.sensitivity) {
      // One group dispersed at a time (others at their deck values).
      for (const auto& g : c.spec.Groups()) {
        io::CampaignOptions og = o;
        og.out_dir = (fs::path(o.out_dir) / "sensitivity" / g).string();
        og.only_group = g;
        og.histories = io::CampaignOptions::Histories::kNone;
        og.checkpoint_at.reset();  // the campaign's own cases write the checkpoints
        run_one(og, c.name + " [" + g + " only]");
      }
      // The full campaign's summary again, now with the one-at-a-time shares beside the
      // regression shares.
      io::Campaign cr = c;
      if (o.runs) cr.spec.runs = *o.runs;
      if (o.seed) cr.spec.seed = *o.seed;
      if (ranks.rank == 0) io::WriteReports(cr, o.out_dir);
    }
  } catch (const InputError& e) {
    return PrintInputError(e);
  } catch (const std::exception& e) {
    std::cerr << "decel mc: " << e.what() << '\n';
    return 2;
  }
  return 0;
}

int RunMerge() {
  try {
    io::MergeShards(A().dirs, A().out);
  } catch (const InputError& e) {
    return PrintInputError(e);
  } catch (const std::exception& e) {
    std::cerr << "decel merge: " << e.what() << '\n';
    return 2;
  }
  std::cerr << fmt::format("decel merge: {} shards merged into {}\n", A().dirs.size(), A().out);
  return 0;
}

int RunReplay() {
  const Args& a = A();
  const std::string out =
      a.out.empty() ? (fs::path(a.cases_dir) / fmt::format("replay_{}", a.replay_case)).string()
                    : a.out;
  try {
    const auto [fresh, on_file] = io::ReplayCase(a.cases_dir, a.replay_case, out);
    if (on_file.empty()) {
      std::cerr << fmt::format(
          "decel replay: case {} written to {} (no record on file to compare)\n", a.replay_case,
          out);
      return 0;
    }
    if (fresh != on_file) {
      std::cerr << fmt::format(
          "decel replay: case {} differs from its record!\n  on file: {}  replay:  {}",
          a.replay_case, on_file, fresh);
      return 1;
    }
    std::cerr << fmt::format("decel replay: case {} reproduced bit for bit; history in {}\n",
                             a.replay_case, out);
  } catch (const InputError& e) {
    return PrintInputError(e);
  } catch (const std::exception& e) {
    std::cerr << "decel replay: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
}  // namespace

McCommands AddMcCommands(CLI::App& app) {
  Args& a = A();
  McCommands c;
  c.mc = app.add_subcommand("mc", "Run a Monte Carlo campaign (the deck's monte_carlo section)");
  c.mc->add_option("deck", a.deck, "Deck file (YAML) with a monte_carlo section")->required();
  c.mc->add_option("-o,--output", a.out, "Output folder (default out/<name>_mc)");
  c.mc->add_option("--runs", a.runs, "Number of cases (overrides the deck)");
  c.mc->add_option("--seed", a.seed, "Campaign seed (overrides the deck)");
  c.mc->add_option("--threads", a.threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(1, io::kMaxThreads));
  c.mc->add_flag("--resume", a.resume, "Complete an interrupted campaign in the output folder");
  c.mc->add_option("--shard", a.shard,
                   "Run only cases K, K+N, ... (K/N); combine with decel merge");
  c.mc->add_flag("--sensitivity", a.sensitivity,
                 "Also run once per dispersion group with only that group dispersed");
  c.mc->add_flag("-q,--quiet", a.quiet, "No progress bar");
  c.mc->add_option(
      "--save-histories", a.save_histories,
      "Per-case histories into DIR/histories.h5: all, failed, or cases like 3,7,10-19");
  c.mc->add_option("--decimate", a.decimate, "Keep every N-th history row (and the last)");
  c.mc->add_option("--checkpoint-at", a.checkpoint_at,
                   "Each case writes a checkpoint after this event, or at this time ('120 s'), "
                   "in OUTPUT/checkpoints/case_<k>.json (docs/restart.md)");
  c.mc->add_option("--restart-from", a.restart_from,
                   "Run each case k from case k's checkpoint in this stage-1 campaign folder");
  c.merge = app.add_subcommand("merge", "Merge shard folders into one campaign");
  c.merge->add_option("dirs", a.dirs, "Shard output folders")->required();
  c.merge->add_option("-o,--output", a.out, "Merged output folder")->required();
  c.replay =
      app.add_subcommand("replay", "Re-run one case of a campaign and write its full history");
  c.replay->add_option("dir", a.cases_dir, "Campaign output folder")->required();
  c.replay->add_option("--case", a.replay_case, "Case index")->required();
  c.replay->add_option("-o,--output", a.out, "Output folder (default DIR/replay_K)");
  return c;
}

int RunMcCommands(const McCommands& c) {
  if (c.mc && *c.mc) return RunMc();
  if (c.merge && *c.merge) return RunMerge();
  if (c.replay && *c.replay) return RunReplay();
  return -1;
}

}  // namespace decel::app
