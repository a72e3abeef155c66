// A deck, compiled: YAML file → validated tree → sim::Model (docs/architecture.md).
// Every problem in the deck is collected; nothing runs unless the deck is clean.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "decel/io/deck_node.h"
#include "decel/sim/model.h"

namespace decel::io {

struct CompiledDeck {
  std::shared_ptr<const sim::Model> model;  ///< null when the deck has errors
  DeckNode tree;                            ///< the deck with includes resolved
  std::string path;                         ///< deck file ("" for text)
  /// A campaign deck (with a `monte_carlo:` section, validated): its size. The model is the
  /// nominal case, without dispersions.
  struct CampaignInfo {
    bool present = false;
    uint64_t runs = 0;
    size_t dispersions = 0;
  } campaign;
};

/// Builds the model from a loaded tree; every problem goes to `diag` (which then holds at
/// least one diagnostic and the returned model is null). Reports unknown keys too.
std::shared_ptr<const sim::Model> CompileModel(const DeckNode& root,
                                               const std::string& default_name, Diagnostics& diag);

/// Loads and compiles a deck file. Throws InputError with every diagnostic if it is bad.
CompiledDeck LoadDeck(const std::string& path);

/// Same from YAML text; `name` stands for the file in diagnostics, `base_dir` resolves paths.
CompiledDeck LoadDeckFromText(const std::string& text, const std::string& name,
                              const std::string& base_dir = ".");

}  // namespace decel::io
