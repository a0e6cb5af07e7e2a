#pragma once
// Flies a campaign's runs on std::threads: a shared queue of (case,
// controller) items, each worker flying the next one and handing its record
// to the journal (appended and flushed as soon as it finishes). Results do
// not depend on the thread count or the order: each run depends only on the
// campaign and its (case, controller).
//
// Sharding: shard K of N owns cases K, K + N, K + 2N, ... (with every
// controller), so N machines (a Slurm array, GNU parallel) share a campaign
// and `monte_carlo merge` joins their parts.
//
// Progress on a stream: a bar with rate and time left, redrawn in place (a
// carriage return, then spaces over what a longer previous draw left) four
// times a second and fitted to the terminal's width, when it is a terminal;
// otherwise a plain line every few seconds. Both end with a final state
// (DONE/TOTAL) and a newline.

#include <cstddef>
#include <iosfwd>
#include <vector>

#include "experiments/monte_carlo/campaign.hpp"
#include "experiments/monte_carlo/campaign_journal.hpp"

namespace qsddre::experiments {

struct WorkItem {
  long case_index = 0;
  std::size_t controller = 0;
  friend bool operator==(const WorkItem&, const WorkItem&) = default;
};

struct Shard {
  long index = 0;  ///< K in [0, count)
  long count = 1;  ///< N >= 1
};

/// The items of one shard, by case then controller; those already in
/// `done` (resumed records) are left out.
[[nodiscard]] std::vector<WorkItem> shard_items(const Campaign& campaign, const Shard& shard,
                                                const std::vector<RunRecord>& done = {});

struct ProgressOptions {
  std::ostream* stream = nullptr;  ///< none when null
  bool terminal = false;           ///< bar (true) or lines (false)
  double line_interval_s = 5.0;    ///< non-terminal: seconds between lines
  unsigned terminal_columns = 80;  ///< terminal: the bar's line stays shorter than this
};

/// Flies every item on `threads` threads (>= 1), appending each record to
/// journal; returns the new records (completion order). A run that throws
/// stops the others and the exception is rethrown here.
std::vector<RunRecord> execute_campaign(const Campaign& campaign, const std::vector<WorkItem>& items, unsigned threads,
                                        CampaignJournal& journal, const ProgressOptions& progress);

}  // namespace qsddre::experiments
