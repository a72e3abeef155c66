// Run outputs (docs/outputs.md): history.csv, events.csv, summary.json in one folder.
// Files are written beside their final name and renamed into place when complete, so a
// folder never holds a half-written file under the final name. Every write, flush, close and
// rename is checked: a failure (a full disk, a file-size limit) throws std::runtime_error and
// removes the temporary file, so no file claims rows that are not on disk. One process at a
// time writes into a folder (OutputFolderLock).
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "decel/io/deck.h"
#include "decel/sim/run.h"

namespace decel::io {

/// An exclusive lock on an output folder, held while a run or campaign writes into it: two
/// processes writing one folder would share the temporary files and tear each other's
/// outputs. A non-blocking flock(2) on the folder itself (no lock file is left behind; the
/// kernel releases it when the process ends, however it ends).
class OutputFolderLock {
 public:
  /// Locks `dir` (which must exist). Throws OutputFolderBusy if another process holds it; a
  /// folder that cannot be opened for reading or a file system without flock goes unlocked.
  explicit OutputFolderLock(const std::string& dir);
  ~OutputFolderLock();
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// The folder is locked by another process: "output folder 'DIR' is in use by another decel
/// process".
class OutputFolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Streams history rows to CSV (shortest round-trip decimal form; NaN as an empty cell).
class CsvHistoryWriter final : public sim::HistorySink {
 public:
  /// Opens `path`.tmp; throws std::runtime_error if it cannot.
  explicit CsvHistoryWriter(std::string path);
  /// Removes `path`.tmp if End() was not reached or failed.
  ~CsvHistoryWriter() override;
  void Begin(const std::vector<std::string>& columns) override;
  /// Throws std::runtime_error when a write fails (sim::Run then ends the run, and End()
  /// throws the same error).
  void Row(const double* values, size_t n) override;
  /// Flushes, closes and renames into place; throws std::runtime_error (and removes the
  /// temporary file) if any write, the flush, the close or the rename failed.
  void End() override;

 private:
  void Flush();
  [[noreturn]] void Fail(const std::string& what);

  std::string path_;
  std::FILE* file_ = nullptr;
  fmt::memory_buffer buf_;
  std::string error_;  ///< the first write error, if any
};

/// JSON text of `j` for a file (`indent` as in nlohmann's dump). A string byte that is not UTF-8
/// (a folder or file name in another encoding, from the command line or the file system)
/// becomes U+FFFD, so the file is valid JSON and the write does not fail after the run.
template <class Json>
std::string JsonText(const Json& j, int indent) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

/// The deck tree as JSON (scalars as written, with their units).
nlohmann::json DeckToJson(const DeckNode& node);

/// summary.json content: status, reason, events, final state per body, range reports,
/// integrator statistics, resolved inputs and wall time.
nlohmann::json MakeSummary(const CompiledDeck& deck, const sim::RunResult& result);

/// Writes events.csv (name, time_s, trigger, actions).
void WriteEventsCsv(const std::string& path, const sim::RunResult& result);

/// Writes text to path atomically (temporary file, then rename); throws std::runtime_error,
/// leaving neither the temporary file nor a partial `path`, if a write, the close or the
/// rename fails.
void WriteFileAtomic(const std::string& path, const std::string& text);

}  // namespace decel::io
