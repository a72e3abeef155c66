// The deck as a tree that remembers where each value came from (file, line, column), with
// `include:` resolved, and a strict reader over it. Every key a parser asks for is marked; the
// keys nobody asked for are reported as unknown at the end (ReportUnknownKeys). All problems
// are collected into Diagnostics so the user sees every one at once.
#pragma once

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "decel/core/diagnostics.h"
#include "decel/core/units.h"

namespace decel::io {

/// Where a node came from. `file` is shared by every node of one file.
struct SourceMark {
  std::shared_ptr<const std::string> file;
  int line = 0;    ///< 1-based
  int column = 0;  ///< 1-based
};

/// One node of a deck: null, scalar, sequence or map (keys in file order).
struct DeckNode {
  enum class Kind { kNull, kScalar, kSequence, kMap };
  Kind kind = Kind::kNull;
  std::string scalar;
  std::vector<DeckNode> items;                            ///< kSequence
  std::vector<std::pair<std::string, DeckNode>> entries;  ///< kMap
  std::vector<SourceMark> key_marks;                      ///< kMap: mark of each key
  SourceMark mark;
  std::string path;      ///< Key path from the root, e.g. "bodies[0].mass".
  std::string base_dir;  ///< Folder of the file this node came from (for relative paths).
  // Reader bookkeeping (not part of the deck's meaning).
  mutable std::vector<bool> used;               ///< kMap: entry i was read
  mutable std::vector<std::string> known_keys;  ///< kMap: every key a parser asked for

  // Declared here and defaulted in deck_node.cc, where DeckNode is complete: the member
  // vector of pairs holding a DeckNode needs the complete type when they are instantiated
  // (g++ accepts them inline, clang with libstdc++ does not).
  DeckNode();
  DeckNode(const DeckNode&);
  DeckNode(DeckNode&&) noexcept;
  DeckNode& operator=(const DeckNode&);
  DeckNode& operator=(DeckNode&&) noexcept;
  ~DeckNode();

  const DeckNode* Find(const std::string& key) const;
  bool IsScalar() const { return kind == Kind::kScalar; }
  bool IsMap() const { return kind == Kind::kMap; }
  bool IsSequence() const { return kind == Kind::kSequence; }
};

/// Limits on what a deck may hold, so that no input exhausts the machine (docs/deck.md,
/// "Limits"). Each exceeded limit is one located error and nothing is built from the deck.
/// Text read: the deck file and every file it includes, each counted every time it is read.
inline constexpr size_t kMaxDeckBytes = size_t{64} << 20;
/// Values (scalars, lists, maps) after expanding YAML aliases and includes: an alias is
/// counted at every place it is used (a few hundred bytes of nested aliases would otherwise
/// expand to billions of values).
inline constexpr size_t kMaxDeckNodes = 1'000'000;
/// Files read: the deck and its includes, each counted every time it is read. A list of
/// 100,000 includes of one small file stays under the byte and value limits yet took seconds
/// to parse (and nested include lists multiply).
inline constexpr size_t kMaxDeckFiles = 1000;
/// Depth of nested lists and maps, includes counting as one level.
inline constexpr int kMaxDeckDepth = 64;
/// Items of a list of maps read by MapReader::MapList (bodies, parachutes, events, ...),
/// unless the caller sets its own limit.
inline constexpr size_t kMaxListItems = 1000;
/// Bodies and parachutes (each parachute adds a body): the integrators' dense Jacobian grows
/// with the square of the state size (13 states per 6-DOF body).
inline constexpr size_t kMaxBodies = 100;
inline constexpr size_t kMaxParachutes = 100;

/// Loads a YAML deck file into a tree, resolving includes:
/// - a map with `include: FILE` (or a list of files) takes the included files' maps as
///   defaults; its own keys override (maps merge key by key, other values replace);
/// - paths are relative to the file that names them.
/// Malformed YAML, missing files, include cycles, files that are not regular files (a device,
/// a folder), a deck that is not a map of keys and the limits above are reported into `diag`.
DeckNode LoadDeckFile(const std::string& path, Diagnostics& diag);

/// Same, from YAML text (`name` is used as the file name in diagnostics; includes are
/// resolved relative to `base_dir`).
DeckNode LoadDeckText(const std::string& text, const std::string& name, const std::string& base_dir,
                      Diagnostics& diag);

/// Adds an "unknown key" diagnostic for every map entry that no parser read (with the keys
/// that are known at that place, and a suggestion for a near miss).
void ReportUnknownKeys(const DeckNode& root, Diagnostics& diag);
/// Marks every key at and below `n` as read: a section that is not compiled because an error
/// elsewhere makes it meaningless (events without bodies) then adds no unknown-key errors.
void MarkAllRead(const DeckNode& n);

/// Adds a diagnostic located at `node`.
void AddError(Diagnostics& diag, const DeckNode& node, const std::string& message);

/// Limits on a value, in SI. `min_exclusive` makes the lower bound strict.
struct QuantityRange {
  std::optional<double> min, max;
  bool min_exclusive = false;
};

/// A strict reader over one map node. Missing required keys, wrong types, bad units and
/// out-of-range values become diagnostics; the getters then return a harmless default so that
/// parsing can continue and report further problems.
class MapReader {
 public:
  /// `node` may be null (an absent optional section: every Has() is false). If `node` is not
  /// a map, one diagnostic says so.
  MapReader(const DeckNode* node, Diagnostics* diag);

  bool valid() const { return node_ != nullptr && node_->IsMap(); }
  const DeckNode* node() const { return node_; }
  Diagnostics& diag() const { return *diag_; }
  /// Path of this map in the deck ("" for the root).
  std::string path() const;

  /// True if the key is present (and marks it as known, but not yet read).
  bool Has(const std::string& key) const;
  /// The raw node of a key (marked read), or null if absent. Reports if `required`.
  const DeckNode* Get(const std::string& key, bool required = false) const;

  /// A dimensional value "<number> <unit>" converted to SI. Without `fallback` the key is
  /// required. Range limits are in SI; `min_exclusive` makes the lower bound strict.
  using Range = QuantityRange;
  static Range Positive() { return Range{0.0, std::nullopt, true}; }
  static Range NonNegative() { return Range{0.0, std::nullopt, false}; }
  double Quantity(const std::string& key, const Dimension& dim,
                  std::optional<double> fallback = std::nullopt, Range range = {}) const;
  std::optional<double> OptionalQuantity(const std::string& key, const Dimension& dim,
                                         Range range = {}) const;
  /// A plain (dimensionless) number.
  double Number(const std::string& key, std::optional<double> fallback = std::nullopt,
                Range range = {}) const;
  int Integer(const std::string& key, std::optional<int> fallback = std::nullopt, int min = 0,
              int max = 1 << 30) const;
  bool Bool(const std::string& key, std::optional<bool> fallback = std::nullopt) const;
  std::string String(const std::string& key,
                     std::optional<std::string> fallback = std::nullopt) const;
  /// One of `choices`; anything else is an error listing them.
  std::string Choice(const std::string& key, std::initializer_list<const char*> choices,
                     std::optional<std::string> fallback = std::nullopt) const;
  /// A list of dimensional values, e.g. "[0 m, 10 m]"; `count` > 0 demands that many.
  std::vector<double> QuantityList(const std::string& key, const Dimension& dim, size_t count = 0,
                                   bool required = true) const;
  std::vector<double> NumberList(const std::string& key, size_t count = 0,
                                 bool required = true) const;
  /// A file path, resolved relative to the deck file that holds it. Reports if it is missing
  /// on disk when `must_exist`.
  std::string Path(const std::string& key, bool required = true, bool must_exist = true) const;
  /// A nested map (null reader if absent and not required).
  MapReader Map(const std::string& key, bool required = false) const;
  /// The items of a sequence of maps; more than `max_items` is an error (and only the first
  /// `max_items` are returned).
  std::vector<MapReader> MapList(const std::string& key, bool required = false,
                                 size_t max_items = kMaxListItems) const;

  /// Adds an error located at key (or at this map if the key is absent, or at the enclosing
  /// map if this one is absent; an empty key names the map itself).
  void Error(const std::string& key, const std::string& message) const;

 private:
  // A required key read from an absent map: nothing when the map's absence (or its wrong
  // kind) was already reported; otherwise one error located at the enclosing map.
  void MissingInAbsentMap(const std::string& key) const;

  const DeckNode* node_;
  Diagnostics* diag_;
  const DeckNode* parent_ = nullptr;  // the map that lacks this one (Map() of an absent key)
  std::string key_;                   // this map's key in parent_
  bool reported_ = false;             // this map's absence or kind is already a diagnostic
};

/// Converts a scalar node to SI; reports into diag and returns nullopt on failure.
std::optional<double> ScalarQuantity(const DeckNode& node, const Dimension& dim, Diagnostics& diag);

}  // namespace decel::io
