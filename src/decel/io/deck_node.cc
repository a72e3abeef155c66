#include "decel/io/deck_node.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <set>
#include <string_view>

namespace decel::io {
namespace fs = std::filesystem;

namespace {

struct LoadContext {
  Diagnostics* diag;
  std::vector<std::string> stack;  // files being loaded (cycle detection)
  size_t bytes = 0;                // text read so far, every file counted each time it is read
  size_t nodes = 0;                // nodes built so far, an alias counted at every use
  size_t files = 0;                // files read so far, every file counted each time it is read
  bool exceeded = false;           // a limit was hit: the tree is incomplete, stop building
};

DeckNode LoadFileImpl(const std::string& path, LoadContext& ctx, const SourceMark* from, int depth);

void ErrorAtMark(Diagnostics& diag, const SourceMark& m, const std::string& path,
                 const std::string& msg) {
  diag.Add(Diagnostic{m.file ? *m.file : std::string(), m.line, m.column, path, msg});
}

SourceMark MakeMark(const std::shared_ptr<const std::string>& file, const YAML::Mark& m) {
  return SourceMark{file, m.line + 1, m.column + 1};
}

// Deep merge: entries of `over` replace or (map into map) merge into `base`.
void MergeInto(DeckNode& base, DeckNode&& over) {
  if (!base.IsMap() || !over.IsMap()) {
    base = std::move(over);
    return;
  }
  for (size_t i = 0; i < over.entries.size(); ++i) {
    const std::string& key = over.entries[i].first;
    DeckNode& value = over.entries[i].second;
    auto it = std::find_if(base.entries.begin(), base.entries.end(),
                           [&](const auto& e) { return e.first == key; });
    if (it == base.entries.end()) {
      base.entries.emplace_back(key, std::move(value));
      base.key_marks.push_back(over.key_marks[i]);
    } else {
      MergeInto(it->second, std::move(value));
      base.key_marks[static_cast<size_t>(it - base.entries.begin())] = over.key_marks[i];
    }
  }
  base.mark = over.mark;
  base.base_dir = over.base_dir;
}

// Reports that a limit of deck_node.h is exceeded, once per load; the caller stops building.
void ExceedLimit(LoadContext& ctx, const SourceMark& at, const std::string& path,
                 const std::string& msg) {
  if (!ctx.exceeded) ErrorAtMark(*ctx.diag, at, path, msg);
  ctx.exceeded = true;
}

// `parent` is the mark of the key (or item) that holds y: yaml-cpp gives an empty value
// (`key:` with nothing after it) no position of its own.
DeckNode Convert(const YAML::Node& y, const std::shared_ptr<const std::string>& file,
                 const std::string& base_dir, LoadContext& ctx, const SourceMark& parent,
                 int depth) {
  DeckNode n;
  n.mark = y.Mark().is_null() ? parent : MakeMark(file, y.Mark());
  n.base_dir = base_dir;
  if (ctx.exceeded) return n;
  if (++ctx.nodes > kMaxDeckNodes) {
    ExceedLimit(ctx, n.mark, "",
                fmt::format("the deck has more than {} values (after expanding aliases and "
                            "includes); it is refused to bound the memory it takes",
                            kMaxDeckNodes));
    return n;
  }
  if (depth > kMaxDeckDepth && (y.IsMap() || y.IsSequence())) {
    ExceedLimit(ctx, n.mark, "",
                fmt::format("lists and maps nested more than {} deep", kMaxDeckDepth));
    return n;
  }
  switch (y.Type()) {
    case YAML::NodeType::Scalar:
      n.kind = DeckNode::Kind::kScalar;
      n.scalar = y.Scalar();
      break;
    case YAML::NodeType::Sequence:
      n.kind = DeckNode::Kind::kSequence;
      for (const auto& item : y) {
        if (ctx.exceeded) break;
        n.items.push_back(Convert(item, file, base_dir, ctx, n.mark, depth + 1));
      }
      break;
    case YAML::NodeType::Map: {
      n.kind = DeckNode::Kind::kMap;
      std::vector<std::string> includes;
      SourceMark include_mark;
      for (auto it = y.begin(); it != y.end() && !ctx.exceeded; ++it) {
        std::string key = it->first.Scalar();
        SourceMark km = MakeMark(file, it->first.Mark());
        if (std::any_of(n.entries.begin(), n.entries.end(),
                        [&](const auto& e) { return e.first == key; })) {
          ErrorAtMark(*ctx.diag, km, key, "duplicate key");
          continue;
        }
        if (key == "include") {
          include_mark = km;
          if (it->second.IsScalar()) {
            includes.push_back(it->second.Scalar());
          } else if (it->second.IsSequence()) {
            // A named copy: the iterator's `second` belongs to a temporary proxy, and a
            // range-for over it would outlive it.
            const YAML::Node list = it->second;
            for (const auto& s : list) {
              if (s.IsScalar())
                includes.push_back(s.Scalar());
              else
                ErrorAtMark(*ctx.diag, MakeMark(file, s.Mark()), "include", "expected a file name");
            }
          } else {
            ErrorAtMark(*ctx.diag, km, "include", "expected a file name or a list of them");
          }
          continue;
        }
        n.entries.emplace_back(key, Convert(it->second, file, base_dir, ctx, km, depth + 1));
        n.key_marks.push_back(km);
      }
      if (!includes.empty()) {
        DeckNode merged;
        merged.kind = DeckNode::Kind::kMap;
        for (const auto& inc : includes) {
          if (ctx.exceeded) break;
          fs::path p = fs::path(inc).is_absolute() ? fs::path(inc) : fs::path(base_dir) / inc;
          DeckNode sub = LoadFileImpl(p.lexically_normal().string(), ctx, &include_mark, depth + 1);
          if (sub.kind == DeckNode::Kind::kNull) continue;
          if (!sub.IsMap()) {
            ErrorAtMark(*ctx.diag, include_mark, "include",
                        fmt::format("included file '{}' is not a map of keys", inc));
            continue;
          }
          MergeInto(merged, std::move(sub));
        }
        MergeInto(merged, std::move(n));
        n = std::move(merged);
      }
      break;
    }
    default:
      n.kind = DeckNode::Kind::kNull;
  }
  return n;
}

void AssignPaths(DeckNode& n, const std::string& path) {
  n.path = path;
  if (n.IsMap()) {
    n.used.assign(n.entries.size(), false);
    for (auto& [k, v] : n.entries) AssignPaths(v, path.empty() ? k : path + "." + k);
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.items.size(); ++i) {
      AssignPaths(n.items[i], fmt::format("{}[{}]", path, i));
    }
  }
}

// Counts the values of a YAML tree into ctx.nodes, an alias at every use; true when the count
// passes kMaxDeckNodes or the depth passes kMaxDeckDepth, with *at the place. Nothing is
// allocated but the iterators, and the walk stops at the limit: a few hundred bytes of nested
// aliases cost a million steps at most.
bool CountNodes(const YAML::Node& y, LoadContext& ctx, int depth, YAML::Mark* at) {
  if (++ctx.nodes > kMaxDeckNodes || (depth > kMaxDeckDepth && (y.IsMap() || y.IsSequence()))) {
    *at = y.Mark();
    return true;
  }
  if (y.IsSequence()) {
    for (const auto& item : y) {
      if (CountNodes(item, ctx, depth + 1, at)) return true;
    }
  } else if (y.IsMap()) {
    for (auto it = y.begin(); it != y.end(); ++it) {
      if (CountNodes(it->second, ctx, depth + 1, at)) return true;
    }
  }
  return false;
}

// The offset of the first byte of `text` that is not well-formed UTF-8 (RFC 3629: no overlong
// forms, no surrogates, nothing past U+10FFFF), or npos.
size_t FirstInvalidUtf8(std::string_view text) {
  size_t i = 0;
  while (i < text.size()) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b < 0x80) {
      ++i;
      continue;
    }
    size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (b >= 0xC2 && b <= 0xDF) {
      len = 2;
    } else if (b >= 0xE0 && b <= 0xEF) {
      len = 3;
      if (b == 0xE0) lo = 0xA0;
      if (b == 0xED) hi = 0x9F;
    } else if (b >= 0xF0 && b <= 0xF4) {
      len = 4;
      if (b == 0xF0) lo = 0x90;
      if (b == 0xF4) hi = 0x8F;
    } else {
      return i;
    }
    if (i + len > text.size()) return i;
    for (size_t k = 1; k < len; ++k) {
      const auto c = static_cast<unsigned char>(text[i + k]);
      if (k == 1 ? (c < lo || c > hi) : (c < 0x80 || c > 0xBF)) return i;
    }
    i += len;
  }
  return std::string_view::npos;
}

DeckNode FromText(const std::string& text, const std::string& name, const std::string& base_dir,
                  LoadContext& ctx, const SourceMark& from, int depth) {
  auto file = std::make_shared<const std::string>(name);
  ctx.bytes += text.size();
  if (ctx.bytes > kMaxDeckBytes) {
    ExceedLimit(ctx, from.file ? from : SourceMark{file, 1, 1}, "",
                fmt::format("the deck and its includes exceed {} MiB", kMaxDeckBytes >> 20));
    return DeckNode{};
  }
  // A deck is UTF-8 text (as YAML is): a stray byte would pass the YAML reader, run, and fail
  // only when summary.json, which is UTF-8 JSON, holds the deck.
  if (const size_t bad = FirstInvalidUtf8(text); bad != std::string_view::npos) {
    const auto begin = text.begin();
    const auto line = std::count(begin, begin + static_cast<std::ptrdiff_t>(bad), '\n') + 1;
    const size_t nl = bad == 0 ? std::string::npos : text.rfind('\n', bad - 1);
    const size_t column = bad - (nl == std::string::npos ? 0 : nl + 1) + 1;
    ErrorAtMark(*ctx.diag, SourceMark{file, static_cast<int>(line), static_cast<int>(column)}, "",
                fmt::format("byte 0x{:02x} is not UTF-8 text (a deck is UTF-8)",
                            static_cast<unsigned char>(text[bad])));
    return DeckNode{};
  }
  YAML::Node y;
  const size_t nodes_before = ctx.nodes;
  try {
    y = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    ErrorAtMark(*ctx.diag, MakeMark(file, e.mark), "", fmt::format("malformed YAML: {}", e.msg));
    return DeckNode{};
  }
  // Counted before anything is built: a tree at the limit would itself take hundreds of MB.
  if (YAML::Mark at; CountNodes(y, ctx, depth, &at)) {
    const SourceMark m = at.is_null() ? SourceMark{file, 1, 1} : MakeMark(file, at);
    if (ctx.nodes > kMaxDeckNodes) {
      ExceedLimit(ctx, m, "",
                  fmt::format("the deck has more than {} values (after expanding aliases); it is "
                              "refused to bound the memory it takes",
                              kMaxDeckNodes));
    } else {
      ExceedLimit(ctx, m, "",
                  fmt::format("lists and maps nested more than {} deep", kMaxDeckDepth));
    }
    return DeckNode{};
  }
  ctx.nodes = nodes_before;
  return Convert(y, file, base_dir, ctx, SourceMark{file, 1, 1}, depth);
}

// Reads a deck file of at most kMaxDeckBytes. A folder, a device (/dev/zero), a FIFO or an
// oversized file is refused before anything is read: reading it would not end, or not fit.
std::optional<std::string> ReadDeckFile(const std::string& path, LoadContext& ctx,
                                        const SourceMark* from) {
  const auto fail = [&](const std::string& msg) {
    if (from) {
      ErrorAtMark(*ctx.diag, *from, "include", fmt::format("'{}': {}", path, msg));
    } else {
      ctx.diag->Add(Diagnostic{path, 0, 0, "", msg});
    }
    return std::nullopt;
  };
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return fail(from ? "cannot open" : "cannot open the deck file");
  if (!fs::is_regular_file(st)) return fail("not a regular file (a deck is a YAML text file)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return fail("cannot open");
  if (size > kMaxDeckBytes - std::min(ctx.bytes, kMaxDeckBytes)) {
    ExceedLimit(ctx, from ? *from : SourceMark{std::make_shared<const std::string>(path), 0, 0},
                from ? "include" : "",
                fmt::format("'{}' is {} bytes: the deck and its includes may hold at most {} MiB",
                            path, size, kMaxDeckBytes >> 20));
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(from ? "cannot open" : "cannot open the deck file");
  // Read to the end but never past the limit: a file may hold more than its size says (a
  // /proc file says 0) or grow meanwhile.
  const size_t room = kMaxDeckBytes - std::min(ctx.bytes, kMaxDeckBytes);
  std::string text;
  std::array<char, 65536> chunk;
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
    text.append(chunk.data(), static_cast<size_t>(in.gcount()));
    if (text.size() > room) {
      ExceedLimit(ctx, from ? *from : SourceMark{std::make_shared<const std::string>(path), 0, 0},
                  from ? "include" : "",
                  fmt::format("'{}' holds more than {} bytes: the deck and its includes may hold "
                              "at most {} MiB",
                              path, room, kMaxDeckBytes >> 20));
      return std::nullopt;
    }
  }
  if (in.bad()) return fail("read error");
  return text;
}

DeckNode LoadFileImpl(const std::string& path, LoadContext& ctx, const SourceMark* from,
                      int depth) {
  if (std::find(ctx.stack.begin(), ctx.stack.end(), path) != ctx.stack.end()) {
    ErrorAtMark(*ctx.diag, from ? *from : SourceMark{}, "include",
                fmt::format("include cycle: '{}' includes itself", path));
    return DeckNode{};
  }
  if (++ctx.files > kMaxDeckFiles) {
    ExceedLimit(ctx, from ? *from : SourceMark{}, from ? "include" : "",
                fmt::format("the deck reads more than {} files (each include counted every time "
                            "it is read)",
                            kMaxDeckFiles));
    return DeckNode{};
  }
  std::optional<std::string> text = ReadDeckFile(path, ctx, from);
  if (!text) return DeckNode{};
  ctx.stack.push_back(path);
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  DeckNode n = FromText(*text, path, dir, ctx, from ? *from : SourceMark{}, depth);
  ctx.stack.pop_back();
  return n;
}

// The whole deck must be a map of keys; an empty file (or only comments) is said so at its
// first line rather than by every section it lacks.
void CheckRoot(const DeckNode& n, const std::string& name, LoadContext& ctx) {
  if (!ctx.diag->empty() || n.IsMap()) return;
  if (n.kind == DeckNode::Kind::kNull) {
    ctx.diag->Add(Diagnostic{name, 1, 1, "", "the deck is empty: expected a map of keys"});
  } else {
    ErrorAtMark(
        *ctx.diag, n.mark, "",
        fmt::format("a deck is a map of keys, not {}", n.IsScalar() ? "a single value" : "a list"));
  }
}

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string KindName(DeckNode::Kind k) {
  switch (k) {
    case DeckNode::Kind::kNull:
      return "nothing";
    case DeckNode::Kind::kScalar:
      return "a scalar";
    case DeckNode::Kind::kSequence:
      return "a list";
    case DeckNode::Kind::kMap:
      return "a map";
  }
  return "?";
}

}  // namespace

DeckNode::DeckNode() = default;
DeckNode::DeckNode(const DeckNode&) = default;
DeckNode::DeckNode(DeckNode&&) noexcept = default;
DeckNode& DeckNode::operator=(const DeckNode&) = default;
DeckNode& DeckNode::operator=(DeckNode&&) noexcept = default;
DeckNode::~DeckNode() = default;

const DeckNode* DeckNode::Find(const std::string& key) const {
  for (size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].first == key) return &entries[i].second;
  }
  return nullptr;
}

DeckNode LoadDeckFile(const std::string& path, Diagnostics& diag) {
  LoadContext ctx{&diag, {}};
  DeckNode n = LoadFileImpl(path, ctx, nullptr, 0);
  if (ctx.exceeded) return DeckNode{};  // incomplete: nothing else is reported about it
  CheckRoot(n, path, ctx);
  AssignPaths(n, "");
  return n;
}

DeckNode LoadDeckText(const std::string& text, const std::string& name, const std::string& base_dir,
                      Diagnostics& diag) {
  LoadContext ctx{&diag, {}};
  DeckNode n = FromText(text, name, base_dir, ctx, SourceMark{}, 0);
  if (ctx.exceeded) return DeckNode{};
  CheckRoot(n, name, ctx);
  AssignPaths(n, "");
  return n;
}

void AddError(Diagnostics& diag, const DeckNode& node, const std::string& message) {
  ErrorAtMark(diag, node.mark, node.path, message);
}

void MarkAllRead(const DeckNode& n) {
  if (n.IsMap()) {
    n.used.assign(n.entries.size(), true);
    for (const auto& e : n.entries) MarkAllRead(e.second);
  } else if (n.IsSequence()) {
    for (const auto& item : n.items) MarkAllRead(item);
  }
}

void ReportUnknownKeys(const DeckNode& n, Diagnostics& diag) {
  if (n.IsMap()) {
    for (size_t i = 0; i < n.entries.size(); ++i) {
      const auto& [key, value] = n.entries[i];
      if (i < n.used.size() && n.used[i]) {
        ReportUnknownKeys(value, diag);
        continue;
      }
      std::set<std::string> known(n.known_keys.begin(), n.known_keys.end());
      std::string msg = fmt::format("unknown key '{}'", key);
      std::string best;
      size_t best_d = 3;
      for (const auto& k : known) {
        size_t d = EditDistance(key, k);
        if (d < best_d) best_d = d, best = k;
      }
      if (!best.empty()) msg += fmt::format(" (did you mean '{}'?)", best);
      if (!known.empty()) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        msg += fmt::format("; expected one of: {}", list);
      }
      ErrorAtMark(diag, n.key_marks[i], value.path, msg);
    }
  } else if (n.IsSequence()) {
    for (const auto& item : n.items) ReportUnknownKeys(item, diag);
  }
}

std::optional<double> ScalarQuantity(const DeckNode& node, const Dimension& dim,
                                     Diagnostics& diag) {
  if (!node.IsScalar()) {
    AddError(diag, node,
             fmt::format("expected a {} but found {}",
                         dim == dim::kNone ? std::string("number")
                                           : "quantity with a unit of " + dim.ToString(),
                         KindName(node.kind)));
    return std::nullopt;
  }
  std::string err;
  auto v = ParseQuantity(node.scalar, dim, &err);
  if (!v) AddError(diag, node, err);
  return v;
}

// ---- MapReader ------------------------------------------------------------------------------

MapReader::MapReader(const DeckNode* node, Diagnostics* diag) : node_(node), diag_(diag) {
  if (node_ && !node_->IsMap()) {
    AddError(*diag_, *node_,
             fmt::format("expected a map of keys but found {}", KindName(node_->kind)));
    node_ = nullptr;
    reported_ = true;
  }
}

void MapReader::MissingInAbsentMap(const std::string& key) const {
  if (reported_) return;
  if (parent_) {
    const std::string map_path = parent_->path.empty() ? key_ : parent_->path + "." + key_;
    ErrorAtMark(*diag_, parent_->mark, map_path + "." + key,
                fmt::format("missing required key (the map '{}' is absent)", key_));
  } else {
    diag_->Add(Diagnostic{"", 0, 0, key, "missing required key"});
  }
}

std::string MapReader::path() const { return node_ ? node_->path : std::string(); }

bool MapReader::Has(const std::string& key) const {
  if (!node_) return false;
  node_->known_keys.push_back(key);
  return node_->Find(key) != nullptr;
}

const DeckNode* MapReader::Get(const std::string& key, bool required) const {
  if (!node_) {
    return nullptr;
  }
  node_->known_keys.push_back(key);
  for (size_t i = 0; i < node_->entries.size(); ++i) {
    if (node_->entries[i].first == key) {
      node_->used[i] = true;
      return &node_->entries[i].second;
    }
  }
  if (required) {
    ErrorAtMark(*diag_, node_->mark, node_->path.empty() ? key : node_->path + "." + key,
                "missing required key");
  }
  return nullptr;
}

void MapReader::Error(const std::string& key, const std::string& message) const {
  const DeckNode* n = node_ ? node_->Find(key) : nullptr;
  if (n) {
    AddError(*diag_, *n, message);
  } else if (node_) {
    ErrorAtMark(*diag_, node_->mark, node_->path.empty() ? key : node_->path + "." + key, message);
  } else if (reported_ && !parent_) {
    // Not a map (the constructor said so), or inside one that is not: nothing in it can be
    // read, and what the caller finds missing follows from that one diagnostic.
  } else if (parent_) {
    // An absent map: located at the map that lacks it.
    const std::string map_path = parent_->path.empty() ? key_ : parent_->path + "." + key_;
    ErrorAtMark(*diag_, parent_->mark, key.empty() ? map_path : map_path + "." + key, message);
  } else {
    diag_->Add(Diagnostic{"", 0, 0, key, message});
  }
}

namespace {
bool CheckRange(const DeckNode& n, double v, const MapReader::Range& r, const Dimension& dim,
                Diagnostics& diag) {
  std::string unit = dim == dim::kNone ? "" : " " + dim.ToString();
  if (r.min && (r.min_exclusive ? !(v > *r.min) : !(v >= *r.min))) {
    AddError(diag, n,
             fmt::format("value {}{} is out of range: must be {} {}{}", v, unit,
                         r.min_exclusive ? ">" : ">=", *r.min, unit));
    return false;
  }
  if (r.max && !(v <= *r.max)) {
    AddError(diag, n,
             fmt::format("value {}{} is out of range: must be <= {}{}", v, unit, *r.max, unit));
    return false;
  }
  return true;
}
}  // namespace

std::optional<double> MapReader::OptionalQuantity(const std::string& key, const Dimension& dim,
                                                  Range range) const {
  const DeckNode* n = Get(key, false);
  if (!n) return std::nullopt;
  auto v = ScalarQuantity(*n, dim, *diag_);
  if (v && !CheckRange(*n, *v, range, dim, *diag_)) return std::nullopt;
  return v;
}

double MapReader::Quantity(const std::string& key, const Dimension& dim,
                           std::optional<double> fallback, Range range) const {
  const DeckNode* n = Get(key, !fallback.has_value() && node_ != nullptr);
  if (!node_ && !fallback) MissingInAbsentMap(key);
  if (!n) return fallback.value_or(0.0);
  auto v = ScalarQuantity(*n, dim, *diag_);
  if (!v) return fallback.value_or(0.0);
  if (!CheckRange(*n, *v, range, dim, *diag_)) return fallback.value_or(*v);
  return *v;
}

double MapReader::Number(const std::string& key, std::optional<double> fallback,
                         Range range) const {
  return Quantity(key, dim::kNone, fallback, range);
}

int MapReader::Integer(const std::string& key, std::optional<int> fallback, int min,
                       int max) const {
  const DeckNode* n = Get(key, !fallback.has_value());
  if (!n) return fallback.value_or(0);
  int v = 0;
  try {
    size_t pos = 0;
    v = n->IsScalar() ? std::stoi(n->scalar, &pos) : 0;
    if (!n->IsScalar() || pos != n->scalar.size()) throw std::invalid_argument("x");
  } catch (const std::exception&) {
    AddError(*diag_, *n, fmt::format("expected an integer, got '{}'", n->scalar));
    return fallback.value_or(0);
  }
  if (v < min || v > max) {
    AddError(*diag_, *n, fmt::format("value {} is out of range [{}, {}]", v, min, max));
    return fallback.value_or(min);
  }
  return v;
}

bool MapReader::Bool(const std::string& key, std::optional<bool> fallback) const {
  const DeckNode* n = Get(key, !fallback.has_value());
  if (!n) return fallback.value_or(false);
  if (n->IsScalar()) {
    if (n->scalar == "true" || n->scalar == "yes" || n->scalar == "on") return true;
    if (n->scalar == "false" || n->scalar == "no" || n->scalar == "off") return false;
  }
  AddError(*diag_, *n, fmt::format("expected true or false, got '{}'", n->scalar));
  return fallback.value_or(false);
}

std::string MapReader::String(const std::string& key, std::optional<std::string> fallback) const {
  const DeckNode* n = Get(key, !fallback.has_value());
  if (!n) return fallback.value_or("");
  if (!n->IsScalar()) {
    AddError(*diag_, *n, fmt::format("expected a string but found {}", KindName(n->kind)));
    return fallback.value_or("");
  }
  return n->scalar;
}

std::string MapReader::Choice(const std::string& key, std::initializer_list<const char*> choices,
                              std::optional<std::string> fallback) const {
  const DeckNode* n = Get(key, !fallback.has_value());
  if (!n) return fallback.value_or(choices.size() ? *choices.begin() : "");
  std::string list;
  for (const char* c : choices) {
    if (n->IsScalar() && n->scalar == c) return n->scalar;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  AddError(*diag_, *n,
           fmt::format("expected one of: {}; got '{}'", list, n->IsScalar() ? n->scalar : "?"));
  return fallback.value_or(*choices.begin());
}

std::vector<double> MapReader::QuantityList(const std::string& key, const Dimension& dim,
                                            size_t count, bool required) const {
  const DeckNode* n = Get(key, required);
  std::vector<double> out;
  if (!n) return out;
  if (!n->IsSequence()) {
    AddError(*diag_, *n, fmt::format("expected a list but found {}", KindName(n->kind)));
    return out;
  }
  if (count > 0 && n->items.size() != count) {
    AddError(*diag_, *n, fmt::format("expected {} values, got {}", count, n->items.size()));
    return out;
  }
  for (const auto& item : n->items) {
    auto v = ScalarQuantity(item, dim, *diag_);
    out.push_back(v.value_or(0.0));
  }
  return out;
}

std::vector<double> MapReader::NumberList(const std::string& key, size_t count,
                                          bool required) const {
  return QuantityList(key, dim::kNone, count, required);
}

std::string MapReader::Path(const std::string& key, bool required, bool must_exist) const {
  const DeckNode* n = Get(key, required);
  if (!n) return "";
  if (!n->IsScalar()) {
    AddError(*diag_, *n, "expected a file path");
    return "";
  }
  fs::path p(n->scalar);
  if (!p.is_absolute()) p = fs::path(n->base_dir) / p;
  std::string s = p.lexically_normal().string();
  if (must_exist && !fs::exists(s)) AddError(*diag_, *n, fmt::format("file not found: '{}'", s));
  return s;
}

MapReader MapReader::Map(const std::string& key, bool required) const {
  MapReader m(Get(key, required), diag_);
  if (!m.node_ && !m.reported_) {
    // Absent: a required map was just reported (its keys add nothing); an optional one that
    // is read anyway locates its missing keys here. A map absent because this one is
    // absent inherits its state.
    m.parent_ = node_ ? node_ : parent_;
    m.key_ = node_ ? key : key_ + "." + key;
    m.reported_ = reported_ || (required && node_ != nullptr);
  }
  return m;
}

std::vector<MapReader> MapReader::MapList(const std::string& key, bool required,
                                          size_t max_items) const {
  std::vector<MapReader> out;
  const DeckNode* n = Get(key, required);
  if (!n) return out;
  if (!n->IsSequence()) {
    AddError(*diag_, *n, fmt::format("expected a list but found {}", KindName(n->kind)));
    return out;
  }
  if (n->items.size() > max_items) {
    // The first max_items are still read (names the rest of the deck refers to then resolve
    // as far as they can); the deck fails on this error.
    AddError(*diag_, *n,
             fmt::format("{} items: at most {} are allowed here", n->items.size(), max_items));
    MarkAllRead(*n);
  }
  const size_t count = std::min(n->items.size(), max_items);
  for (size_t i = 0; i < count; ++i) out.emplace_back(&n->items[i], diag_);
  return out;
}

}  // namespace decel::io
