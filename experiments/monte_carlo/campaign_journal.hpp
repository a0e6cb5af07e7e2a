#pragma once
// runs.csv while a campaign runs: one line appended and flushed per finished
// run (in the order runs finish), so a killed campaign loses nothing already
// flown. Opened for resume, the file's complete lines are kept and a
// truncated last line (no newline: the process died mid-write) is dropped;
// the file is rewritten with what was kept before new lines are appended.

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "experiments/monte_carlo/campaign_run.hpp"

namespace qsddre::experiments {

class CampaignJournal {
 public:
  /// Fresh: creates (truncates) path with the header. Resume: reads it (a
  /// missing file is an empty journal). Throws InputError for a file of
  /// another format (header or a complete line not a run record), naming the
  /// line; std::runtime_error when the file cannot be written.
  CampaignJournal(std::filesystem::path path, bool resume);
  ~CampaignJournal();
  CampaignJournal(const CampaignJournal&) = delete;
  CampaignJournal& operator=(const CampaignJournal&) = delete;

  /// Records read back on resume (file order).
  [[nodiscard]] const std::vector<RunRecord>& resumed() const { return resumed_; }
  /// True when resume dropped a truncated last line.
  [[nodiscard]] bool dropped_truncated_line() const { return dropped_truncated_; }

  /// Appends one record and flushes; safe to call from several threads.
  void append(const RunRecord& record);

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
  std::vector<RunRecord> resumed_;
  bool dropped_truncated_ = false;
};

/// The records CampaignJournal(path, true) would resume from (a truncated last
/// line dropped); throws like it. Reads only: lets a caller validate first.
[[nodiscard]] std::vector<RunRecord> read_resumable_runs(const std::filesystem::path& path);

/// The records of a finished runs.csv (merge): every line must be complete.
[[nodiscard]] std::vector<RunRecord> read_runs_file(const std::filesystem::path& path);

}  // namespace qsddre::experiments
