#include "decel/io/campaign.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "decel/io/campaign_histories.h"
#include "decel/io/checkpoint_file.h"
#include "decel/io/csv.h"
#include "decel/io/deck.h"
#include "decel/io/outputs.h"
#include "decel/mc/campaign_runner.h"
#include "decel/mc/random.h"
#include "decel/mc/sha256.h"
#include "decel/sim/checkpoint.h"
#include "decel/sim/run.h"

namespace decel::io {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

ojson OrderedJson(const DeckNode& n) {
  switch (n.kind) {
    case DeckNode::Kind::kNull:
      return nullptr;
    case DeckNode::Kind::kScalar:
      return n.scalar;
    case DeckNode::Kind::kSequence: {
      ojson a = ojson::array();
      for (const auto& i : n.items) a.push_back(OrderedJson(i));
      return a;
    }
    case DeckNode::Kind::kMap: {
      ojson o = ojson::object();
      for (const auto& [k, v] : n.entries) o[k] = OrderedJson(v);
      return o;
    }
  }
  return nullptr;
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Num(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

Campaign Finish(DeckNode tree, const std::string& deck_file, const std::string& name,
                Diagnostics& diag) {
  Campaign c;
  c.full = tree;
  c.deck_file = deck_file;
  c.name = name;
  DeckNode section = ExtractMonteCarlo(tree);
  if (!diag.empty()) throw InputError(diag);
  c.model = CompileModel(tree, name, diag);
  if (section.kind == DeckNode::Kind::kNull) {
    diag.Add(Diagnostic{deck_file, 1, 1, "monte_carlo",
                        "the deck has no monte_carlo section (decel run runs a deck without one)"});
  }
  if (c.model && section.kind != DeckNode::Kind::kNull) {
    c.spec = ParseCampaign(section, tree, *c.model, diag);
  }
  if (!diag.empty()) throw InputError(diag);
  c.plan = BindCampaign(c.spec, tree, c.model, name);
  c.deck = std::move(tree);
  return c;
}

struct ManifestInfo {
  std::string sha;
  uint64_t runs = 0, seed = 0;
};

// Campaign chaining in the manifest: the checkpoint request and the stage-1 folder (absolute),
// "" when not used (then not in the manifest, which stays as before).
struct ChainInfo {
  std::string checkpoint_at, restart_from;
};
ChainInfo ChainOf(const CampaignOptions& o) {
  ChainInfo i;
  if (o.checkpoint_at) i.checkpoint_at = o.checkpoint_at->Label();
  if (!o.restart_from.empty())
    i.restart_from = fs::absolute(o.restart_from).lexically_normal().string();
  return i;
}

ojson Manifest(const Campaign& c, uint64_t shard_index, uint64_t shard_count,
               const ChainInfo& chain = {}) {
  ojson m;
  const ojson deck = OrderedJson(c.full);
  m["decel_version"] = DECEL_VERSION_STRING;
  m["name"] = c.name;
  m["deck_file"] = c.deck_file.empty() ? "" : fs::absolute(c.deck_file).lexically_normal().string();
  m["deck_dir"] = c.deck_file.empty()
                      ? "."
                      : fs::absolute(c.deck_file).parent_path().lexically_normal().string();
  m["deck_sha256"] = mc::Sha256Hex(deck.dump());
  m["runs"] = c.spec.runs;
  m["seed"] = c.spec.seed;
  m["sampling"] =
      c.spec.sampling == mc::Sampling::kLatinHypercube ? "latin_hypercube" : "monte_carlo";
  m["generator"] = "SplitMix64 counter streams keyed by (seed, case, FNV-1a 64 of the deck path)";
  if (shard_count > 1) m["shard"] = fmt::format("{}/{}", shard_index, shard_count);
  ojson ens = ojson::object();
  for (const auto& d : c.spec.dispersions) {
    if (!d.choices.empty()) ens[d.path] = d.choices;
  }
  m["choices"] = ens;
  m["columns"] = CasesHeader(c.spec);
  if (!chain.checkpoint_at.empty()) m["checkpoint_at"] = chain.checkpoint_at;
  if (!chain.restart_from.empty()) m["restart_from"] = chain.restart_from;
  m["deck"] = deck;
  return m;
}

// cases.csv as csv.h reads it: quoted cells, nothing skipped or trimmed. A record is complete
// when it ends in a newline and has as many fields as the header.
constexpr CsvOptions kCasesCsv{.quotes = true};
size_t FieldCount(const std::string& line) { return SplitCsvLine(line, kCasesCsv).size(); }

// The case number that starts a record, if it is one: decimal digits that fit in 64 bits.
std::optional<uint64_t> ParseCase(const std::string& line) {
  const char* b = line.data();
  const char* e = b + line.find(',');
  uint64_t k = 0;
  const auto [ptr, ec] = std::from_chars(b, e, k);
  if (ec != std::errc() || ptr != e || e == b) return std::nullopt;
  return k;
}
// The case number of a record already checked (ScanRecords, RecordStream).
uint64_t RecordCase(const std::string& line) {
  return ParseCase(line).value_or(std::numeric_limits<uint64_t>::max());
}

// Streams cases.csv: checks the header, calls f(line, line_number) for each complete record
// and returns the bytes they span. A record is complete when it ends in a newline, has as many
// fields as the header and starts with a digit; the first line that is not (an interrupted
// write: only the last line can be one) ends the records, and it and anything after it are
// not records. A header of another campaign, or one with CRLF line ends, is an error.
template <class F>
size_t ScanRecords(const fs::path& p, const std::string& header, F&& f) {
  CsvReader in(p.string(), kCasesCsv);
  CsvRecord r;
  const std::string& line = r.text;
  size_t good = 0;
  const size_t fields = FieldCount(header);
  if (!in.Next(&r) || !r.terminated) return 0;
  if (line != header) {
    if (line == header + "\r") {
      throw std::runtime_error(fmt::format(
          "{}:1: the file has CRLF line ends (decel writes LF; was it edited or copied on "
          "Windows?): convert it back, e.g. with dos2unix, to resume",
          p.string()));
    }
    throw std::runtime_error(fmt::format(
        "{}:1: the header differs from this campaign's columns (another campaign's file, or "
        "an edited one)",
        p.string()));
  }
  good = line.size() + 1;
  while (in.Next(&r) && r.terminated) {
    if (r.cells.size() != fields || line.empty() || line.find_first_not_of("0123456789") == 0)
      break;
    f(line, r.line);
    good += line.size() + 1;
  }
  return good;
}

// Reads one shard's records in file order, one at a time (decel merge).
class RecordStream {
 public:
  RecordStream(const fs::path& p, const std::string& header)
      : in_(p.string(), kCasesCsv), fields_(FieldCount(header)), path_(p.string()) {
    if (!in_.Next(&rec_) || rec_.text != header) {
      throw std::runtime_error(fmt::format("'{}' is not a cases.csv of this campaign", path_));
    }
    Next();
  }
  bool valid() const { return valid_; }
  uint64_t key() const { return key_; }
  const std::string& line() const { return rec_.text; }
  void Next() {
    const uint64_t prev = key_;
    const bool had = valid_;
    valid_ = in_.Next(&rec_) && rec_.terminated && !rec_.text.empty() &&
             rec_.cells.size() == fields_ && rec_.text.find_first_not_of("0123456789") != 0;
    if (!valid_) return;
    key_ = RecordCase(rec_.text);
    if (had && key_ <= prev)
      throw std::runtime_error(fmt::format("'{}' is not in case order", path_));
  }

 private:
  CsvReader in_;
  CsvRecord rec_;
  size_t fields_;
  std::string path_;
  bool valid_ = false;
  uint64_t key_ = 0;
};

// The cases.csv record of one case: its number, seed, status, reason, the dispersed values
// (a numeric choice as its value) and the metrics.
std::string Record(const CampaignSpec& spec, const mc::CaseResult& r) {
  std::string line =
      fmt::format("{},{},{},{}", r.k, mc::CaseSeed(spec.seed, r.k), r.status, CsvQuote(r.reason));
  for (size_t i = 0; i < r.draws.size(); ++i) {
    const Dispersion& d = spec.dispersions[i];
    double v = r.draws[i];
    if (!std::isnan(v) && !d.numeric_choices.empty()) v = d.numeric_choices[static_cast<size_t>(v)];
    line += ',';
    line += Num(v);
  }
  for (double m : r.metrics) {
    line += ',';
    line += Num(m);
  }
  return line + "\n";
}

// The manifest.json of a folder to resume must be this campaign's. A missing or unreadable
// one is said so, and a different one names the first field that differs.
void CheckManifest(const fs::path& p, const std::string& expected) {
  if (!fs::exists(p)) {
    throw std::runtime_error(fmt::format(
        "'{}' is missing: the folder holds a cases.csv but no campaign manifest; nothing was "
        "resumed",
        p.string()));
  }
  const std::string text = ReadText(p);
  if (text == expected) return;
  ojson on_file;
  try {
    on_file = ojson::parse(text);
  } catch (const ojson::parse_error& e) {
    throw std::runtime_error(fmt::format(
        "'{}' is damaged (not valid JSON: {}); nothing was resumed", p.string(), e.what()));
  }
  const ojson want = ojson::parse(expected);
  if (!on_file.is_object()) {
    throw std::runtime_error(
        fmt::format("'{}' is damaged (not a JSON object); nothing was resumed", p.string()));
  }
  for (const auto& [key, value] : want.items()) {
    if (!on_file.contains(key)) {
      throw std::runtime_error(fmt::format(
          "'{}' is damaged or of another version (no '{}'); nothing was resumed", p.string(), key));
    }
    if (on_file[key] != value) {
      throw std::runtime_error(fmt::format(
          "'{}' does not match this campaign: its {} {}; nothing was resumed", p.string(), key,
          key == "deck"
              ? std::string("differs")
              : fmt::format("is {}, this campaign's {}", on_file[key].dump(), value.dump())));
    }
  }
  if (on_file != want) {
    throw std::runtime_error(fmt::format(
        "'{}' has fields this campaign's manifest has not; nothing was resumed", p.string()));
  }
  // The same JSON written differently (reformatted): the campaign is the same.
}

std::vector<char> ActiveMask(const CampaignSpec& s, const std::string& only) {
  std::vector<char> a(s.dispersions.size(), 1);
  if (only.empty()) return a;
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string g = s.dispersions[i].group.empty() ? "ungrouped" : s.dispersions[i].group;
    a[i] = g == only;
  }
  return a;
}

// A case's checkpoint file in a campaign's checkpoints/ folder.
fs::path CaseCheckpointPath(const fs::path& dir, uint64_t k) {
  return dir / "checkpoints" / fmt::format("case_{}.json", k);
}

std::string SamplingName(mc::Sampling s) {
  return s == mc::Sampling::kLatinHypercube ? "latin_hypercube" : "monte_carlo";
}

// The chaining hooks of a campaign run (docs/restart.md "Campaign chaining"): stage 1 writes
// case k's checkpoint with the campaign seed, the case and the metrics' states; stage 2 reads
// case k's from the stage-1 folder.
mc::CaseChain MakeChain(const Campaign& c, const CampaignOptions& o, const fs::path& out_dir) {
  mc::CaseChain chain;
  const uint64_t seed = c.spec.seed;
  if (o.checkpoint_at) {
    chain.checkpoint = {*o.checkpoint_at};
    CheckpointOrigin origin;
    origin.deck_name = c.name;
    origin.deck_file = c.deck_file;
    if (!c.deck_file.empty() && fs::exists(c.deck_file))
      origin.deck_sha256 = mc::Sha256Hex(ReadText(c.deck_file));
    chain.write = [origin, seed, out_dir](uint64_t k, const mc::CaseCheckpoint& cp) {
      CheckpointOrigin og = origin;
      CheckpointCampaign cc;
      cc.seed = seed;
      cc.case_index = k;
      for (const auto& m : cp.metrics) cc.metrics.push_back({m.name, m.definition, m.values});
      og.campaign = std::move(cc);
      const fs::path path = CaseCheckpointPath(out_dir, k);
      try {
        WriteCheckpointFile(path.string(), cp.run, og);
      } catch (const std::exception& e) {
        throw std::runtime_error(
            fmt::format("checkpoint '{}' not written: {}", path.string(), e.what()));
      }
    };
  }
  if (!o.restart_from.empty()) {
    const fs::path from_dir(o.restart_from);
    chain.restart = [from_dir, seed](uint64_t k, mc::CaseCheckpoint* from, std::string* why) {
      const fs::path path = CaseCheckpointPath(from_dir, k);
      if (!fs::exists(path)) {
        *why = fmt::format(
            "no stage-1 checkpoint ({} is missing: stage 1's case {} ended or failed before the "
            "checkpoint; its record in {} says why)",
            path.string(), k, (from_dir / "cases.csv").string());
        return false;
      }
      try {
        CheckpointOrigin og;
        from->run = ReadCheckpointFile(path.string(), &og);
        if (!og.campaign || og.campaign->seed != seed || og.campaign->case_index != k) {
          *why = fmt::format("{} is not the checkpoint of case {} of a campaign of seed {}",
                             path.string(), k, seed);
          return false;
        }
        from->metrics.clear();
        for (const auto& m : og.campaign->metrics)
          from->metrics.push_back({m.name, m.definition, m.values});
      } catch (const std::exception& e) {
        *why = e.what();
        return false;
      }
      return true;
    };
  }
  return chain;
}

}  // namespace

std::vector<std::string> CheckChain(const Campaign& c, const CampaignOptions& o) {
  std::vector<std::string> problems;
  const uint64_t runs = o.runs.value_or(c.spec.runs), seed = o.seed.value_or(c.spec.seed);
  double after = -std::numeric_limits<double>::infinity();
  if (!o.restart_from.empty()) {
    const fs::path dir(o.restart_from);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      problems.push_back(fmt::format("--restart-from '{}': no such folder", dir.string()));
      return problems;
    }
    if (!o.out_dir.empty() && fs::exists(o.out_dir, ec) && fs::equivalent(dir, o.out_dir, ec)) {
      problems.push_back(
          fmt::format("--restart-from '{}' is the output folder: stage 2 writes into another one",
                      dir.string()));
    }
    const fs::path mp = dir / "manifest.json";
    ojson m;
    try {
      if (!fs::exists(mp)) throw std::runtime_error("no manifest.json");
      m = ojson::parse(ReadText(mp));
      if (!m.is_object()) throw std::runtime_error("manifest.json is not a JSON object");
    } catch (const std::exception& e) {
      problems.push_back(
          fmt::format("--restart-from '{}' is not a campaign folder ({})", dir.string(), e.what()));
      return problems;
    }
    const uint64_t seed1 = m.value("seed", uint64_t{0}), runs1 = m.value("runs", uint64_t{0});
    const std::string sampling1 = m.value("sampling", ""), sampling = SamplingName(c.spec.sampling);
    if (seed != seed1) {
      problems.push_back(fmt::format(
          "the campaign seed is {}, stage 1's ({}) {}: the cases' draws would not be stage 1's",
          seed, mp.string(), seed1));
    }
    if (runs > runs1) {
      problems.push_back(fmt::format(
          "the campaign has {} runs, stage 1 ({}) ran {}: case k continues stage 1's case k", runs,
          mp.string(), runs1));
    }
    if (sampling != sampling1) {
      problems.push_back(fmt::format("the campaign's sampling is {}, stage 1's ({}) {}", sampling,
                                     mp.string(), sampling1));
    } else if (c.spec.sampling == mc::Sampling::kLatinHypercube && runs != runs1) {
      problems.push_back(fmt::format(
          "Latin hypercube strata depend on the run count: the campaign needs stage 1's {} runs "
          "({}), not {}",
          runs1, mp.string(), runs));
    }
    if (!fs::is_directory(dir / "checkpoints", ec)) {
      problems.push_back(fmt::format(
          "'{}' holds no checkpoints (run stage 1 with decel mc --checkpoint-at)", dir.string()));
      return problems;
    }
    // The first case checkpoint stands for all (the cases' models differ only in their
    // dispersed values); a case that still does not fit is invalid with the reason.
    uint64_t k = 0;
    while (k < runs && !fs::exists(CaseCheckpointPath(dir, k), ec)) ++k;
    if (k == runs) {
      problems.push_back(fmt::format("'{}' holds no checkpoint of cases 0 to {}",
                                     (dir / "checkpoints").string(), runs - 1));
      return problems;
    }
    const std::string path = CaseCheckpointPath(dir, k).string();
    try {
      CheckpointOrigin og;
      const sim::RunState st = ReadCheckpointFile(path, &og);
      if (!og.campaign) {
        problems.push_back(fmt::format(
            "{}: not a campaign case's checkpoint (no \"campaign\"; decel run's checkpoints "
            "restart with decel run --restart)",
            path));
      } else if (og.campaign->case_index != k) {
        problems.push_back(
            fmt::format("{}: the checkpoint of case {}, not {}", path, og.campaign->case_index, k));
      } else if (og.campaign->seed != seed && seed == seed1) {
        problems.push_back(
            fmt::format("{}: campaign seed {}, not {}", path, og.campaign->seed, seed));
      }
      for (const auto& p : sim::CheckRestart(*c.model, st))
        problems.push_back(fmt::format("{}: restart from {}: {}", c.deck_file, path, p));
      after = st.time;
    } catch (const CheckpointFileError& e) {
      problems.push_back(e.what());
    }
  }
  if (o.checkpoint_at) {
    for (const auto& p : sim::CheckRequests(*c.model, {*o.checkpoint_at}, after))
      problems.push_back(p);
  }
  return problems;
}

namespace {}  // namespace

std::string CasesHeader(const CampaignSpec& spec) {
  std::string h = "case,seed,status,reason";
  for (const auto& d : spec.dispersions) h += "," + d.column;
  for (const auto& m : spec.metrics) h += "," + m.name + (m.unit.empty() ? "" : "_" + m.unit);
  return h;
}

Campaign LoadCampaign(const std::string& deck_path) {
  Diagnostics diag;
  DeckNode tree = LoadDeckFile(deck_path, diag);
  return Finish(std::move(tree), deck_path, fs::path(deck_path).stem().string(), diag);
}

Campaign LoadCampaignFromManifest(const std::string& dir) {
  const fs::path mp = fs::path(dir) / "manifest.json";
  if (!fs::exists(mp)) throw std::runtime_error(fmt::format("no manifest.json in '{}'", dir));
  const ojson m = ojson::parse(ReadText(mp));
  Diagnostics diag;
  DeckNode tree;
  // The deck file itself when it is unchanged (its exact include folders), else the copy.
  const std::string file = m.value("deck_file", "");
  if (!file.empty() && fs::exists(file)) {
    Diagnostics d2;
    DeckNode t = LoadDeckFile(file, d2);
    if (d2.empty() && mc::Sha256Hex(OrderedJson(t).dump()) == m.value("deck_sha256", ""))
      tree = std::move(t);
  }
  if (tree.kind == DeckNode::Kind::kNull)
    tree = LoadDeckText(m["deck"].dump(), mp.string(), m.value("deck_dir", "."), diag);
  Campaign c = Finish(std::move(tree), file, m.value("name", "campaign"), diag);
  c.spec.runs = m.value("runs", c.spec.runs);
  c.spec.seed = m.value("seed", c.spec.seed);
  if (const std::string why = RunCountProblem(c.spec, c.spec.runs); !why.empty())
    throw std::runtime_error(fmt::format("'{}': {}", mp.string(), why));
  return c;
}

CampaignOutcome RunCampaign(const Campaign& c0, const CampaignOptions& o) {
  Campaign c = c0;
  if (o.runs) c.spec.runs = *o.runs;
  if (o.seed) c.spec.seed = *o.seed;
  if (o.shard_count == 0 || o.shard_index >= o.shard_count) throw std::runtime_error("bad shard");
  if (const std::string why = RunCountProblem(c.spec, c.spec.runs); !why.empty())
    throw std::runtime_error(why + "; nothing was run");
  if (const auto problems = CheckChain(c0, o); !problems.empty()) {
    std::string all;
    for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
    throw std::runtime_error(all + "; nothing was run");
  }
  fs::create_directories(o.out_dir);
  const OutputFolderLock lock(o.out_dir);
  const fs::path dir(o.out_dir);
  const std::string manifest =
      JsonText(Manifest(c, o.shard_index, o.shard_count, ChainOf(o)), 2) + "\n";
  const std::string header = CasesHeader(c.spec);
  const fs::path cases = dir / "cases.csv";
  CampaignOutcome out;
  // Cases already on file: one bit per case, so memory does not grow with records.
  std::vector<bool> done(c.spec.runs, false);
  if (o.resume && fs::exists(cases)) {
    CheckManifest(dir / "manifest.json", manifest);
    // Every record is checked before anything runs: its case number in [0, runs), its seed
    // the campaign's for that case, and no case twice (decel never writes one twice: a
    // second record means an edited or concatenated file).
    const size_t keep = ScanRecords(cases, header, [&](const std::string& r, int line) {
      const std::optional<uint64_t> k = ParseCase(r);
      const std::string at = fmt::format("{}:{}", cases.string(), line);
      if (!k || *k >= done.size()) {
        throw std::runtime_error(fmt::format(
            "{}: case number '{}' is not one of this campaign's 0 to {}; nothing was resumed", at,
            r.substr(0, r.find(',')), c.spec.runs - 1));
      }
      const size_t a = r.find(',') + 1;
      const std::string seed = r.substr(a, r.find(',', a) - a);
      if (seed != std::to_string(mc::CaseSeed(c.spec.seed, *k))) {
        throw std::runtime_error(
            fmt::format("{}: case {} has seed {}, not this campaign's {}; nothing was resumed", at,
                        *k, seed, mc::CaseSeed(c.spec.seed, *k)));
      }
      if (done[*k]) {
        throw std::runtime_error(fmt::format(
            "{}: case {} is recorded a second time (remove one of its records); nothing was "
            "resumed",
            at, *k));
      }
      done[*k] = true;
      ++out.skipped;
    });
    fs::resize_file(cases, keep);  // drop an interrupted last line
    if (keep == 0) WriteFileAtomic(cases.string(), header + "\n");
  } else {
    WriteFileAtomic((dir / "manifest.json").string(), manifest);
    WriteFileAtomic(cases.string(), header + "\n");
    for (const char* f : {"summary.json", "summary.md", "convergence.csv"}) fs::remove(dir / f);
    if (o.only_group.empty()) {  // a previous campaign's
      fs::remove_all(dir / "sensitivity");
      fs::remove_all(dir / "checkpoints");
    }
  }
  if (o.checkpoint_at) fs::create_directories(dir / "checkpoints");
  const mc::CaseChain chain = MakeChain(c, o, dir);
  uint64_t n_todo = 0;
  for (uint64_t k = o.shard_index; k < c.spec.runs; k += o.shard_count) n_todo += !done[k];
  const mc::Sampler sampler(c.spec.Inputs(), c.spec.correlations, c.spec.seed, c.spec.runs,
                            c.spec.sampling);
  const std::vector<char> active = ActiveMask(c.spec, o.only_group);
  std::FILE* f = std::fopen(cases.string().c_str(), "ab");
  if (!f) throw std::runtime_error(fmt::format("cannot append to '{}'", cases.string()));
  using H = CampaignOptions::Histories;
  std::unique_ptr<HistoryFile> histories;
  if (o.histories != H::kNone) {
    histories = std::make_unique<HistoryFile>((dir / "histories.h5").string(), o.resume);
  } else if (!o.resume) {
    fs::remove(dir / "histories.h5");
  }
  mc::RunPlan plan;
  plan.runs = c.spec.runs;
  plan.shard_index = o.shard_index;
  plan.shard_count = o.shard_count;
  plan.threads = o.threads;
  plan.decimate = o.decimate;
  plan.keep_failed = o.histories == H::kFailed;
  plan.skip = [&](uint64_t k) { return static_cast<bool>(done[k]); };
  plan.keep = [&](uint64_t k) {
    return o.histories == H::kAll ||
           (o.histories == H::kList &&
            std::binary_search(o.history_cases.begin(), o.history_cases.end(), k));
  };
  if (o.checkpoint_at || !o.restart_from.empty()) plan.chain = &chain;
  uint64_t n_done = 0;
  try {
    mc::RunCases(
        *c.plan.models, sampler, c.spec.metrics, active, plan,
        [&](const mc::CaseResult& r) { return Record(c.spec, r); },
        [&](uint64_t k, mc::CaseOutput&& rec) {
          // The history first: a case in cases.csv has its history on file.
          if (histories && !rec.columns.empty()) {
            histories->Write(k, mc::CaseSeed(c.spec.seed, k), rec.status, rec.columns, rec.history);
          }
          if (std::fwrite(rec.record.data(), 1, rec.record.size(), f) != rec.record.size() ||
              std::fflush(f) != 0) {
            throw std::runtime_error("cannot write cases.csv");
          }
          ++n_done;
          if (o.progress) o.progress(n_done, n_todo);
        });
  } catch (...) {
    std::fclose(f);
    throw;
  }
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write cases.csv");
  histories.reset();
  out.run = n_done;
  // Records are in case order unless a resume found a non-prefix set of cases on file; then
  // (only then) they are sorted in memory and rewritten.
  bool sorted = true;
  uint64_t prev = 0;
  ScanRecords(cases, header, [&](const std::string& r, int) {
    const uint64_t k = RecordCase(r);
    if (out.records > 0 && k <= prev) sorted = false;
    prev = k;
    ++out.records;
    const size_t a = r.find(',', r.find(',') + 1) + 1;
    const std::string st = r.substr(a, r.find(',', a) - a);
    out.failed += st == "failed" || st == "invalid";
    out.not_run += st == "not_run";
  });
  if (!sorted) {
    std::vector<std::string> recs;
    ScanRecords(cases, header, [&](const std::string& r, int) { recs.push_back(r); });
    std::stable_sort(recs.begin(), recs.end(), [](const std::string& x, const std::string& y) {
      return RecordCase(x) < RecordCase(y);
    });
    std::string text = header + "\n";
    for (const auto& r : recs) text += r + "\n";
    WriteFileAtomic(cases.string(), text);
  }
  if (o.shard_count == 1) WriteReports(c, o.out_dir);
  return out;
}

void MergeShards(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw std::runtime_error("no shard folders given");
  Campaign c = LoadCampaignFromManifest(dirs.front());
  const std::string header = CasesHeader(c.spec);
  std::string sha;
  std::vector<std::unique_ptr<RecordStream>> in;
  for (const auto& d : dirs) {
    const ojson m = ojson::parse(ReadText(fs::path(d) / "manifest.json"));
    if (sha.empty()) sha = m.value("deck_sha256", "");
    if (m.value("deck_sha256", "") != sha || m.value("seed", uint64_t{0}) != c.spec.seed ||
        m.value("runs", uint64_t{0}) != c.spec.runs) {
      throw std::runtime_error(fmt::format("'{}' is a shard of another campaign", d));
    }
    in.push_back(std::make_unique<RecordStream>(fs::path(d) / "cases.csv", header));
  }
  // A k-way merge of the shards' (case-ordered) records, streamed to a temporary file.
  fs::create_directories(out_dir);
  const OutputFolderLock lock(out_dir);
  const std::string cases = (fs::path(out_dir) / "cases.csv").string();
  std::ofstream out(cases + ".tmp", std::ios::binary);
  out << header << '\n';
  uint64_t missing = 0, first_missing = 0;
  for (uint64_t k = 0; k < c.spec.runs; ++k) {
    const std::string* rec = nullptr;
    for (auto& s : in) {
      if (!s->valid() || s->key() != k) continue;
      if (rec && *rec != s->line())
        throw std::runtime_error(fmt::format("case {} differs between shards", k));
      if (!rec) {
        out << s->line() << '\n';
        rec = &s->line();
      }
    }
    if (!rec && missing++ == 0) first_missing = k;
    for (auto& s : in) {
      if (s->valid() && s->key() == k) s->Next();
    }
  }
  out.close();
  if (missing > 0) {
    fs::remove(cases + ".tmp");
    throw std::runtime_error(
        fmt::format("{} case(s) missing, first {}: run the remaining shards or --resume them",
                    missing, first_missing));
  }
  if (!out) {
    fs::remove(cases + ".tmp");
    throw std::runtime_error(fmt::format("cannot write '{}'", cases));
  }
  // The shards' chaining options (the same in every shard) and their case checkpoints.
  const ojson m0 = ojson::parse(ReadText(fs::path(dirs.front()) / "manifest.json"));
  const ChainInfo chain{m0.value("checkpoint_at", ""), m0.value("restart_from", "")};
  WriteFileAtomic((fs::path(out_dir) / "manifest.json").string(),
                  JsonText(Manifest(c, 0, 1, chain), 2) + "\n");
  fs::remove_all(fs::path(out_dir) / "checkpoints");
  for (const auto& d : dirs) {
    if (!fs::is_directory(fs::path(d) / "checkpoints")) continue;
    fs::create_directories(fs::path(out_dir) / "checkpoints");
    for (const auto& e : fs::directory_iterator(fs::path(d) / "checkpoints")) {
      fs::copy_file(e.path(), fs::path(out_dir) / "checkpoints" / e.path().filename(),
                    fs::copy_options::overwrite_existing);
    }
  }
  if (std::error_code ec; fs::rename(cases + ".tmp", cases, ec), ec) {
    fs::remove(cases + ".tmp", ec);
    throw std::runtime_error(fmt::format("cannot rename {}.tmp into place", cases));
  }
  std::vector<std::string> h5;
  for (const auto& d : dirs) h5.push_back((fs::path(d) / "histories.h5").string());
  if (!MergeHistoryFiles(h5, c.spec.runs, (fs::path(out_dir) / "histories.h5").string())) {
    fs::remove(fs::path(out_dir) / "histories.h5");
  }
  WriteReports(c, out_dir);
}

std::pair<std::string, std::string> ReplayCase(const std::string& dir, uint64_t k,
                                               const std::string& out_dir) {
  Campaign c = LoadCampaignFromManifest(dir);
  if (k >= c.spec.runs)
    throw std::runtime_error(
        fmt::format("case {} is not in a campaign of {} runs", k, c.spec.runs));
  const mc::Sampler sampler(c.spec.Inputs(), c.spec.correlations, c.spec.seed, c.spec.runs,
                            c.spec.sampling);
  const std::vector<char> active = ActiveMask(c.spec, "");
  // A chained campaign's case restarts from its stage-1 checkpoint, and takes its own
  // checkpoint (not written: a checkpoint at a time shortens a step) as the campaign did.
  CampaignOptions chained;
  {
    const ojson m = ojson::parse(ReadText(fs::path(dir) / "manifest.json"));
    chained.restart_from = m.value("restart_from", "");
    if (const std::string at = m.value("checkpoint_at", ""); !at.empty()) {
      std::string why;
      chained.checkpoint_at =
          ParseCheckpointRequest(at.rfind("t = ", 0) == 0 ? at.substr(4) : at, &why);
    }
  }
  mc::CaseChain chain = MakeChain(c, chained, fs::path(out_dir));
  chain.write = nullptr;
  mc::CaseWorker worker(*c.plan.models, sampler, c.spec.metrics, active);
  const std::string fresh = Record(c.spec, worker.Run(k, false, false, 1, &chain));
  std::string on_file;
  if (fs::exists(fs::path(dir) / "cases.csv")) {
    ScanRecords(fs::path(dir) / "cases.csv", CasesHeader(c.spec), [&](const std::string& r, int) {
      if (RecordCase(r) == k) on_file = r + "\n";
    });
  }
  // The case's full history: the same model and run as in the campaign (the summary shows the
  // deck tree with the case's draws written in).
  std::vector<double> v(c.spec.dispersions.size());
  sampler.Draw(k, v.data());
  DeckNode tree = c.deck;
  ApplyCase(c.spec, v, &tree);
  CompiledDeck cd;
  std::string reason;
  cd.model = c.plan.models->Build(v, &reason);
  if (!cd.model) {
    Diagnostics diag;
    CompileModel(tree, c.name, diag);  // the compiler's diagnostics of the invalid case
    throw InputError(diag);
  }
  cd.tree = tree;
  cd.path = c.deck_file;
  fs::create_directories(out_dir);
  const OutputFolderLock lock(out_dir);
  sim::RunOptions options;
  options.noise_case_set = true;  // the case's sensor noise, as in the campaign
  options.noise_seed = c.spec.seed;
  options.noise_case = k;
  mc::CaseCheckpoint from;
  if (chain.restart) {
    std::string why;
    if (!chain.restart(k, &from, &why)) throw std::runtime_error(why);
    options.restart = &from.run;
  }
  options.checkpoints = chain.checkpoint;
  options.on_checkpoint = [](const sim::RunState&) {};
  CsvHistoryWriter history((fs::path(out_dir) / "history.csv").string());
  const sim::RunResult r = sim::Run(*cd.model, &history, options);
  WriteEventsCsv((fs::path(out_dir) / "events.csv").string(), r);
  WriteFileAtomic((fs::path(out_dir) / "summary.json").string(),
                  JsonText(MakeSummary(cd, r), 2) + "\n");
  return {fresh, on_file};
}

}  // namespace decel::io
