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
#include "decel/io/csv.h"
#include "decel/io/deck.h"
#include "decel/io/outputs.h"
#include "decel/mc/campaign_runner.h"
#include "decel/mc/random.h"
#include "decel/mc/sha256.h"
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

std::string Quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"')
      o += "\"\"";
    else if (c == '\n' || c == '\r')
      o += ' ';
    else
      o += c;
  }
  return o + "\"";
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

ojson Manifest(const Campaign& c, uint64_t shard_index, uint64_t shard_count) {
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
      fmt::format("{},{},{},{}", r.k, mc::CaseSeed(spec.seed, r.k), r.status, Quote(r.reason));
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

}  // namespace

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
  return c;
}

CampaignOutcome RunCampaign(const Campaign& c0, const CampaignOptions& o) {
  Campaign c = c0;
  if (o.runs) c.spec.runs = *o.runs;
  if (o.seed) c.spec.seed = *o.seed;
  if (o.shard_count == 0 || o.shard_index >= o.shard_count) throw std::runtime_error("bad shard");
  fs::create_directories(o.out_dir);
  const OutputFolderLock lock(o.out_dir);
  const fs::path dir(o.out_dir);
  const std::string manifest = Manifest(c, o.shard_index, o.shard_count).dump(2) + "\n";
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
    if (o.only_group.empty()) fs::remove_all(dir / "sensitivity");  // a previous campaign's
  }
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
  WriteFileAtomic((fs::path(out_dir) / "manifest.json").string(), Manifest(c, 0, 1).dump(2) + "\n");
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
  mc::CaseWorker worker(*c.plan.models, sampler, c.spec.metrics, active);
  const std::string fresh = Record(c.spec, worker.Run(k));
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
  CsvHistoryWriter history((fs::path(out_dir) / "history.csv").string());
  const sim::RunResult r = sim::Run(*cd.model, &history);
  WriteEventsCsv((fs::path(out_dir) / "events.csv").string(), r);
  WriteFileAtomic((fs::path(out_dir) / "summary.json").string(), MakeSummary(cd, r).dump(2) + "\n");
  return {fresh, on_file};
}

}  // namespace decel::io
