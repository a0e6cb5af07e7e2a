#include "experiments/monte_carlo/campaign_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace qsddre::experiments {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Nearest-rank percentile of sorted values (NaN when empty).
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

/// Wilson score interval for k successes in n trials at z = 1.96 (95 %).
std::pair<double, double> wilson(long k, long n) {
  if (n == 0) return {kNaN, kNaN};
  const double z = 1.96;
  const double p = static_cast<double>(k) / static_cast<double>(n);
  const double nn = static_cast<double>(n);
  const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

struct Histogram {
  std::string file;
  std::string x_label;
  double lo, hi;
  int bins;
};

/// One CSV: bin_center, then a count column per controller.
std::string histogram_csv(const Histogram& h, const std::vector<std::string>& labels,
                          const std::map<std::string, std::vector<double>>& values) {
  std::vector<std::vector<long>> counts(labels.size(), std::vector<long>(static_cast<std::size_t>(h.bins), 0));
  const double width = (h.hi - h.lo) / h.bins;
  for (std::size_t c = 0; c < labels.size(); ++c) {
    const auto it = values.find(labels[c]);
    if (it == values.end()) continue;
    for (const double v : it->second) {
      if (!std::isfinite(v)) continue;
      const int bin =
          std::clamp(static_cast<int>(std::floor((v - h.lo) / width)), 0, h.bins - 1);  // ends collect the tails
      ++counts[c][static_cast<std::size_t>(bin)];
    }
  }
  std::string out = "bin_center";
  for (const auto& label : labels) out += "," + label;
  out += "\n";
  for (int b = 0; b < h.bins; ++b) {
    out += Table::number(h.lo + (b + 0.5) * width, 6);
    for (std::size_t c = 0; c < labels.size(); ++c) out += "," + std::to_string(counts[c][static_cast<std::size_t>(b)]);
    out += "\n";
  }
  return out;
}

}  // namespace

void sort_records(const Campaign& campaign, std::vector<RunRecord>& records) {
  std::map<std::string, std::size_t> order;
  for (std::size_t i = 0; i < campaign.controllers.size(); ++i) order[campaign.controllers[i].label] = i;
  for (const auto& r : records)
    if (order.count(r.controller) == 0)
      throw InputError("run of case " + std::to_string(r.case_index) + ": controller \"" + r.controller +
                       "\" is not flown by campaign " + campaign.name);
  std::sort(records.begin(), records.end(), [&](const RunRecord& a, const RunRecord& b) {
    return a.case_index != b.case_index ? a.case_index < b.case_index : order[a.controller] < order[b.controller];
  });
  for (std::size_t i = 1; i < records.size(); ++i)
    if (records[i].case_index == records[i - 1].case_index && records[i].controller == records[i - 1].controller)
      throw InputError("case " + std::to_string(records[i].case_index) + " with controller " + records[i].controller +
                       " appears twice");
}

std::string runs_csv(const std::vector<RunRecord>& sorted) {
  std::string out = run_csv_header() + "\n";
  for (const auto& r : sorted) out += format_run(r) + "\n";
  return out;
}

ExperimentOutput campaign_output(const Campaign& campaign, const std::vector<RunRecord>& sorted) {
  const std::vector<std::string> statuses{"completed",         "ground-crash",  "non-finite-state",
                                          "euler-singularity", "envelope-exit", "solver-failure-limit"};
  std::vector<std::string> columns{
      "controller", "runs", "successes", "success_rate", "success_rate_ci95_low", "success_rate_ci95_high"};
  for (const auto& s : statuses) {
    std::string c = s;
    std::replace(c.begin(), c.end(), '-', '_');
    columns.push_back(c);
  }
  for (const char* c :
       {"other_stops", "final_error_median_m", "final_error_p90_m", "final_error_max_m", "energy_median",
        "peak_tilt_median_deg", "peak_tilt_max_deg", "solver_failures", "runs_with_solver_failures"})
    columns.emplace_back(c);
  ExperimentOutput out{Table(columns)};

  std::vector<std::string> labels;
  for (const auto& c : campaign.controllers) labels.push_back(c.label);
  std::map<std::string, std::vector<double>> log_errors, energies, tilts;
  for (const auto& label : labels) {
    long runs = 0, successes = 0, other = 0, failures = 0, runs_with_failures = 0;
    std::map<std::string, long> by_status;
    std::vector<double> errors, energy, tilt;
    for (const auto& r : sorted) {
      if (r.controller != label) continue;
      ++runs;
      successes += r.success;
      failures += r.solver_failures;
      runs_with_failures += r.solver_failures > 0;
      if (std::find(statuses.begin(), statuses.end(), r.status) != statuses.end())
        ++by_status[r.status];
      else
        ++other;
      tilt.push_back(r.peak_tilt_deg);
      if (r.status == "completed") {
        errors.push_back(r.final_error_m);
        energy.push_back(r.energy);
        log_errors[label].push_back(std::log10(std::max(r.final_error_m, 1e-300)));
        energies[label].push_back(r.energy);
      }
      tilts[label].push_back(r.peak_tilt_deg);
    }
    std::sort(errors.begin(), errors.end());
    std::sort(energy.begin(), energy.end());
    std::sort(tilt.begin(), tilt.end());
    const auto [ci_low, ci_high] = wilson(successes, runs);
    std::vector<std::string> row{
        label,
        std::to_string(runs),
        std::to_string(successes),
        Table::number(runs ? static_cast<double>(successes) / static_cast<double>(runs) : kNaN, 4),
        Table::number(ci_low, 4),
        Table::number(ci_high, 4)};
    for (const auto& s : statuses) row.push_back(std::to_string(by_status[s]));
    row.push_back(std::to_string(other));
    for (const double v : {percentile(errors, 0.5), percentile(errors, 0.9), errors.empty() ? kNaN : errors.back(),
                           percentile(energy, 0.5), percentile(tilt, 0.5), tilt.empty() ? kNaN : tilt.back()})
      row.push_back(Table::number(v, 4));
    row.push_back(std::to_string(failures));
    row.push_back(std::to_string(runs_with_failures));
    out.table.add_row(std::move(row));
  }

  double energy_lo = std::numeric_limits<double>::infinity(), energy_hi = -energy_lo;
  for (const auto& [label, values] : energies)
    for (const double v : values) energy_lo = std::min(energy_lo, v), energy_hi = std::max(energy_hi, v);
  if (!(energy_hi > energy_lo)) energy_lo = 0.0, energy_hi = std::max(1.0, 2.0 * energy_hi);
  const std::vector<std::pair<Histogram, const std::map<std::string, std::vector<double>>*>> histograms{
      {{"histogram_final_error.csv", "log10(final error / m), completed runs", -4.0, 3.0, 28}, &log_errors},
      {{"histogram_energy.csv", "energy (integral of ||[T_B, tau_B]||), completed runs", energy_lo, energy_hi, 30},
       &energies},
      {{"histogram_peak_tilt.csv", "peak tilt (deg), all runs", 0.0, 180.0, 18}, &tilts}};
  out.files.emplace_back("runs.csv", runs_csv(sorted));
  out.files.emplace_back("campaign.json", campaign.resolved_json);
  for (const auto& [h, values] : histograms) {
    out.files.emplace_back(h.file, histogram_csv(h, labels, *values));
    Plot plot{h.file.substr(0, h.file.size() - 4) + ".png",
              campaign.name + ": " + h.x_label,
              h.x_label,
              "runs",
              "",
              false,
              false,
              {}};
    for (std::size_t c = 0; c < labels.size(); ++c)
      plot.lines.push_back({h.file, "1:" + std::to_string(c + 2), "histeps lw 2", labels[c], ""});
    out.plots.push_back(std::move(plot));
  }
  out.notes.push_back("success: completed (no ground crash at z < " + Table::number(campaign.envelope.ground_z_m, 4) +
                      " m, no non-finite state, no envelope exit or solver failure limit) and within " +
                      Table::number(campaign.success_radius_m, 4) + " m of the target at tf = " +
                      Table::number(campaign.scenario.final_time_s, 4) + " s; " + std::to_string(sorted.size()) +
                      " runs of campaign " + campaign.name + " (seed " + std::to_string(campaign.seed) + ").");
  return out;
}

}  // namespace qsddre::experiments
