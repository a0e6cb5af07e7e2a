#pragma once
// The results of a campaign (or of a shard, or of merged shards), computed
// from its run records only, so that a merged campaign gives the same files
// as an unsharded one: runs.csv (sorted by case, then by the campaign's
// controller order), the per-controller table, histogram CSVs and their
// figures, and campaign.json (the campaign as run).
//
// Per controller: runs, successes, success rate with its Wilson 95 %
// interval, the count of each stop status, the final error (median, 90th
// percentile, max; completed runs; nearest-rank percentiles), median energy
// (completed runs), peak tilt (median, max; all runs), solver failures
// (total, runs with any).

#include <string>
#include <vector>

#include "experiments/core/experiment_cli.hpp"
#include "experiments/monte_carlo/campaign.hpp"
#include "experiments/monte_carlo/campaign_run.hpp"

namespace qsddre::experiments {

/// Sorts records by (case, controller order of the campaign); throws
/// InputError for a controller label the campaign does not fly or a
/// duplicated (case, controller).
void sort_records(const Campaign& campaign, std::vector<RunRecord>& records);

/// runs.csv text of sorted records (header + one line each).
[[nodiscard]] std::string runs_csv(const std::vector<RunRecord>& sorted);

/// Table, files and plots of sorted records.
[[nodiscard]] ExperimentOutput campaign_output(const Campaign& campaign, const std::vector<RunRecord>& sorted);

}  // namespace qsddre::experiments
