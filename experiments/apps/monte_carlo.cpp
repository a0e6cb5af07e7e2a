// monte_carlo: Monte Carlo campaigns (experiments/campaigns/README.md). A campaign file (default
// experiments/campaigns/standard.json) is a scenario plus distributions of
// initial state, model mismatch, gusts and sensor noise; every case is flown
// by every controller of the campaign, in parallel, and each finished run is
// appended to OUT/runs.csv at once. At the end: the per-controller table
// (stdout, table.md, table.csv), histograms, campaign.json, provenance.json.
//
//   monte_carlo [--campaign FILE] [--runs N] [--threads N] [--shard K/N]
//               [--resume] [--replay INDEX] [--quick] [--tf S] [--out DIR]
//               [--controller sddre/<solver> | sdre | pd | smc]...
//   monte_carlo merge [--out DIR] [--partial] PART...   (PART: a shard's output dir)
//
// --resume with nothing to resume in OUT starts afresh (so a requeued Slurm
// job can always pass it); a runs.csv without its campaign.json, or of
// another campaign, is refused. merge refuses parts of different campaigns,
// a run present in two parts (overlapping shards) and, unless --partial, a
// missing run (a shard missing or unfinished).
//
// Exit codes: 0 done, 1 the run failed, 2 bad input (nothing written).
#include <sys/ioctl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "experiments/core/command_line.hpp"
#include "experiments/core/experiment_output.hpp"
#include "experiments/core/output_files.hpp"
#include "experiments/core/plugin_arguments.hpp"
#include "experiments/monte_carlo/campaign.hpp"
#include "experiments/monte_carlo/campaign_executor.hpp"
#include "experiments/monte_carlo/campaign_journal.hpp"
#include "experiments/monte_carlo/campaign_summary.hpp"

namespace qe = qsddre::experiments;
namespace fs = std::filesystem;

namespace {

struct Options {
  fs::path campaign_file = qe::builtin_campaign_directory() / "standard.json";
  fs::path out_dir = "results/monte_carlo";
  qe::CampaignOverrides overrides;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::string shard_text;
  qe::Shard shard;
  bool resume = false;
  long replay = -1;
  bool no_plots = false;
  double progress_interval_s = 5.0;
  std::vector<fs::path> parts;  ///< merge
  bool partial = false;         ///< merge: missing runs are a warning, not an error
};

/// Bad input: exit code 2, nothing written.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

qe::Shard parse_shard(const std::string& text) {
  long k = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%ld %c %ld %c", &k, &slash, &n, &extra) != 3 || slash != '/' || n < 1 || k < 0 ||
      k >= n)
    throw BadInput("--shard: \"" + text + "\" is not K/N with 0 <= K < N");
  return {k, n};
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(path.string() + ": cannot be read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A run record read back (resume, merge) must be a run of this campaign;
/// `where` names the file in the message.
void check_record(const qe::Campaign& campaign, const qe::RunRecord& r, const std::string& where) {
  if (r.case_index < 0 || r.case_index >= campaign.runs)
    throw BadInput(where + " holds case " + std::to_string(r.case_index) + ", outside [0, " +
                   std::to_string(campaign.runs) + ") of campaign " + campaign.name);
  if (std::none_of(campaign.controllers.begin(), campaign.controllers.end(),
                   [&](const qe::CampaignController& c) { return c.label == r.controller; }))
    throw BadInput(where + " holds a run of controller \"" + r.controller + "\", which campaign " + campaign.name +
                   " does not fly");
}

void finish(const qe::Campaign& campaign, std::vector<qe::RunRecord> records, const Options& o,
            const std::vector<std::string>& command_line) {
  qe::sort_records(campaign, records);
  const qe::ExperimentOutput output = qe::campaign_output(campaign, records);
  std::cout << output.table.markdown();
  for (const auto& note : output.notes) std::cout << "\n" << note << "\n";
  qe::write_experiment_output(o.out_dir, output, {"monte_carlo", command_line, campaign.seed}, !o.no_plots, std::cerr);
  std::cerr << "monte_carlo: results in " << o.out_dir.string() << "/\n";
}

int replay(const qe::Campaign& campaign, const Options& o) {
  if (o.replay >= campaign.runs)
    throw BadInput("--replay: case " + std::to_string(o.replay) + " is outside [0, " + std::to_string(campaign.runs) +
                   ")");
  const fs::path dir = o.out_dir / ("replay_" + std::to_string(o.replay));
  std::string lines = qe::run_csv_header() + "\n";
  std::vector<std::pair<std::string, std::string>> series;
  for (std::size_t k = 0; k < campaign.controllers.size(); ++k) {
    qe::FlightOutcome flight;
    const qe::RunRecord r = qe::fly_case(campaign, o.replay, k, &flight);
    lines += qe::format_run(r) + "\n";
    std::string file = "series_" + r.controller + ".csv";
    std::replace(file.begin(), file.end(), '/', '_');
    series.emplace_back(file, flight.series.to_csv());
    if (!flight.message.empty()) std::cerr << "monte_carlo: " << r.controller << ": " << flight.message << "\n";
  }
  std::cout << lines;
  qe::write_file_atomically(dir / "runs.csv", lines);
  qe::write_file_atomically(dir / "campaign.json", campaign.resolved_json);
  for (const auto& [file, text] : series) qe::write_file_atomically(dir / file, text);
  std::cerr << "monte_carlo: case " << o.replay << " in " << dir.string() << "/\n";
  return 0;
}

/// The width of the terminal on stderr (80 when it cannot be told).
unsigned terminal_columns() {
  winsize size{};
  if (ioctl(fileno(stderr), TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
  return 80;
}

int run(const qe::Campaign& campaign, const Options& o, const std::vector<std::string>& command_line) {
  const fs::path runs_file = o.out_dir / "runs.csv";
  const fs::path campaign_file = o.out_dir / "campaign.json";
  if (o.resume && fs::exists(campaign_file) && read_text(campaign_file) != campaign.resolved_json)
    throw BadInput("--resume: " + campaign_file.string() +
                   " is another campaign than this one (seed, runs, scenario or distributions differ)");
  if (o.resume && fs::exists(runs_file) && !fs::exists(campaign_file))
    throw BadInput("--resume: " + runs_file.string() + " has no " + campaign_file.string() +
                   " beside it: cannot tell which campaign it belongs to");
  if (o.resume && !fs::exists(runs_file))
    std::cerr << "monte_carlo: --resume: nothing to resume in " << o.out_dir.string() << ", starting afresh\n";
  std::vector<qe::RunRecord> records;
  {
    if (o.resume && fs::exists(runs_file)) {  // validated before anything is written
      std::set<std::pair<long, std::string>> seen;
      for (const auto& r : qe::read_resumable_runs(runs_file)) {
        check_record(campaign, r, "--resume: " + runs_file.string());
        if (r.case_index % o.shard.count != o.shard.index)
          throw BadInput("--resume: " + runs_file.string() + " holds case " + std::to_string(r.case_index) +
                         ", which is not in shard " + std::to_string(o.shard.index) + "/" +
                         std::to_string(o.shard.count) + " of " + std::to_string(campaign.runs) + " runs");
        if (!seen.emplace(r.case_index, r.controller).second)
          throw BadInput("--resume: " + runs_file.string() + " holds case " + std::to_string(r.case_index) +
                         " with controller " + r.controller + " twice");
      }
    }
    fs::create_directories(o.out_dir);
    qe::write_file_atomically(campaign_file, campaign.resolved_json);
    qe::CampaignJournal journal(runs_file, o.resume);
    if (journal.dropped_truncated_line())
      std::cerr << "monte_carlo: --resume: dropped a truncated last line of " << runs_file.string() << "\n";
    records = journal.resumed();
    const std::vector<qe::WorkItem> items = qe::shard_items(campaign, o.shard, records);
    std::cerr << "monte_carlo: campaign " << campaign.name << " seed " << campaign.seed << ", " << campaign.runs
              << " cases x " << campaign.controllers.size() << " controllers; shard " << o.shard.index << "/"
              << o.shard.count << ": " << items.size() << " runs to fly (" << records.size() << " resumed) on "
              << o.threads << " threads\n";
    const qe::ProgressOptions progress{&std::cerr, isatty(fileno(stderr)) == 1, o.progress_interval_s,
                                       terminal_columns()};
    std::vector<qe::RunRecord> flown = qe::execute_campaign(campaign, items, o.threads, journal, progress);
    records.insert(records.end(), flown.begin(), flown.end());
  }
  finish(campaign, std::move(records), o, command_line);
  return 0;
}

int merge(const Options& o, const std::vector<std::string>& command_line) {
  std::string resolved;
  std::vector<qe::RunRecord> records;
  std::vector<std::size_t> record_part;  ///< index into o.parts of each record
  fs::path first;
  for (const auto& part : o.parts) {
    const fs::path dir = fs::is_directory(part) ? part : part.parent_path();
    const fs::path runs = fs::is_directory(part) ? part / "runs.csv" : part;
    if (!fs::exists(dir / "campaign.json"))
      throw BadInput("merge: " + part.string() + ": no campaign.json in " + dir.string() +
                     " (not the --out directory of a monte_carlo run?)");
    const std::string text = read_text(dir / "campaign.json");
    if (resolved.empty())
      resolved = text, first = dir;
    else if (text != resolved)
      throw BadInput("merge: " + (dir / "campaign.json").string() + " is another campaign than " +
                     (first / "campaign.json").string());
    const std::vector<qe::RunRecord> part_records = qe::read_runs_file(runs);
    records.insert(records.end(), part_records.begin(), part_records.end());
    record_part.resize(records.size(), static_cast<std::size_t>(&part - o.parts.data()));
  }
  const qe::Campaign campaign = qe::parse_campaign(resolved, (first / "campaign.json").string(), first);
  std::map<std::pair<long, std::string>, std::size_t> seen;  // (case, controller) -> part
  for (std::size_t i = 0; i < records.size(); ++i) {
    const qe::RunRecord& r = records[i];
    const std::string part = o.parts[record_part[i]].string();
    check_record(campaign, r, "merge: " + part);
    const auto [at, fresh] = seen.emplace(std::pair{r.case_index, r.controller}, record_part[i]);
    if (!fresh)
      throw BadInput("merge: case " + std::to_string(r.case_index) + " with controller " + r.controller +
                     " is in both " + o.parts[at->second].string() + " and " + part + " (overlapping shards?)");
  }
  const std::size_t expected = static_cast<std::size_t>(campaign.runs) * campaign.controllers.size();
  if (records.size() != expected) {
    const std::vector<qe::WorkItem> missing = qe::shard_items(campaign, qe::Shard{}, records);
    const std::string what = std::to_string(missing.size()) + " of " + std::to_string(expected) +
                             " runs missing, the first case " + std::to_string(missing.front().case_index) +
                             " with controller " + campaign.controllers[missing.front().controller].label +
                             " (a shard missing or unfinished?)";
    if (!o.partial) throw BadInput("merge: " + what + "; --partial merges what is there");
    std::cerr << "monte_carlo: merge: warning: " << what << "\n";
  }
  qe::sort_records(campaign, records);
  fs::create_directories(o.out_dir);
  finish(campaign, std::move(records), o, command_line);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (const auto exit_code = qe::load_plugins(argc, argv, "monte_carlo", std::cerr)) return *exit_code;
  Options o;
  CLI::App app(
      "Monte Carlo campaigns: success rate, final error, energy, peak tilt and solver failures per "
      "controller over sampled initial states, model mismatch, gusts and sensor noise",
      "monte_carlo");
  app.add_option("--campaign", o.campaign_file, "campaign JSON file")->capture_default_str();
  app.add_option("--out", o.out_dir, "output directory")->capture_default_str();
  app.add_option("--runs", o.overrides.runs, "number of cases (default: the campaign's)")
      ->check(CLI::Range(1L, 100'000'000L));
  app.add_option("--tf", o.overrides.tf_s, "final time, s (default: the scenario's)");
  app.add_option("--threads", o.threads, "worker threads")->capture_default_str()->check(CLI::Range(1u, 4096u));
  app.add_option("--shard", o.shard_text, "K/N: fly cases K, K+N, K+2N, ... (merge the parts with `merge`)");
  app.add_flag("--resume", o.resume, "continue OUT/runs.csv: skip the runs it holds");
  app.add_option("--replay", o.replay, "fly case INDEX alone, print its rows, write OUT/replay_INDEX/");
  app.add_option("--controller", o.overrides.controllers,
                 "fly only this controller (repeatable): sddre/<solver>, sddre, sdre, pd, smc");
  qe::add_solver_option_flag(app, o.overrides.solver_options,
                             "every sddre/<solver> the campaign flies (set in its solver_options)");
  app.add_flag("--quick", o.overrides.quick, "250 Hz control, 50 Hz log (CI)");
  app.add_flag("--no-plots", o.no_plots, "do not run gnuplot");
  app.add_option("--progress-interval", o.progress_interval_s, "seconds between progress lines (not a terminal)")
      ->capture_default_str();
  CLI::App* merge_command = app.add_subcommand("merge", "combine shard outputs into the campaign's result");
  merge_command->add_option("parts", o.parts, "shard output directories (or their runs.csv)")
      ->required()
      ->check(CLI::ExistingPath);
  merge_command->add_option("--out", o.out_dir, "output directory")->capture_default_str();
  merge_command->add_flag("--no-plots", o.no_plots, "do not run gnuplot");
  merge_command->add_flag("--partial", o.partial, "merge even when runs are missing (a warning, not an error)");
  app.footer(
      "A campaign names its controllers and SDDRE solvers in its keys \"controllers\" and \"sddre_solvers\""
      " (experiments/campaigns/README.md).\n" +
      qe::registered_plugins_help(false));
  // The directory is the campaign's resumable journal (runs.csv, campaign.json, replay_*/): not run-owned.
  if (auto exit_code = qe::parse_experiment_command_line(app, argc, argv, "monte_carlo", o.out_dir, std::cout,
                                                         std::cerr, /*owns_directory=*/false))
    return *exit_code;
  const std::vector<std::string> command_line(argv, argv + argc);
  qe::Campaign campaign;
  try {
    constexpr double kUnbounded = std::numeric_limits<double>::infinity();
    for (const std::string& problem :
         {app.count("--tf") ? qe::check_number("--tf", o.overrides.tf_s, 1e-9, kUnbounded) : std::string(),
          qe::check_number("--progress-interval", o.progress_interval_s, 1e-3, kUnbounded)})
      if (!problem.empty()) throw BadInput(problem);
    if (merge_command->parsed()) return merge(o, command_line);
    if (app.count("--replay") && o.replay < 0)
      throw BadInput("--replay: must be a case index >= 0, got " + std::to_string(o.replay));
    const bool sharded = app.count("--shard") > 0;  // an empty value is given, and malformed
    if (sharded) o.shard = parse_shard(o.shard_text);
    if (o.replay >= 0 && (o.resume || sharded)) throw BadInput("--replay runs one case: no --resume, no --shard");
    campaign = qe::load_campaign(o.campaign_file, o.overrides);
    if (o.replay >= 0) return replay(campaign, o);
    return run(campaign, o, command_line);
  } catch (const BadInput& e) {
    std::cerr << "monte_carlo: " << e.what() << "\n";
    return qe::kExitBadInput;
  } catch (const qe::InputError& e) {
    std::cerr << "monte_carlo: " << e.what() << "\n";
    return qe::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "monte_carlo: run failed: " << e.what() << "\n";
    return 1;
  }
}
