#pragma once
// Shared plumbing of every experiment binary (docs/architecture.md,
// section 5): parse the common options with CLI11, load and
// validate the scenario, apply the command-line overrides, echo what will run,
// run the experiment, then print its Markdown table and write table.md,
// table.csv, the time-series CSVs, provenance.json and the figures into the
// output directory. Bad input (unknown option, unreadable or invalid
// scenario, unknown solver / integrator / controller name) prints a message
// naming the problem, exits with code 2 and writes nothing.
//
// Common options: --out DIR (default results/<experiment>/), --scenario FILE
// (default experiments/scenarios/<experiment>.json), --solver (both SDDRE
// subsystems), --translation-solver, --orientation-solver, --integrator,
// --controller NAME (repeatable; default: the scenario's list), --variant NAME
// (repeatable: a reading of the paper, readings.hpp), --solver-option KEY=VALUE
// (repeatable; the SDDRE solvers' options, checked against what they declare),
// --plugin PATH (repeatable), --quick, --no-plots, --force (command_line.hpp:
// output directory ownership). --help lists the registered solvers,
// integrators and controllers.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "experiments/core/plots.hpp"
#include "experiments/core/scenario.hpp"
#include "experiments/core/table.hpp"

namespace qsddre::experiments {

struct ExperimentOptions {
  std::filesystem::path out_dir;
  std::filesystem::path scenario_file;
  std::string solver;              ///< empty = the scenario's
  std::string translation_solver;  ///< empty = --solver or the scenario's
  std::string orientation_solver;
  std::string integrator;
  std::vector<std::string> controllers;
  std::vector<std::string> variants;  ///< --variant: readings of the paper (readings.hpp) on top of the scenario's
  std::vector<std::string> solver_options;  ///< --solver-option KEY=VALUE, in order
  bool quick = false;
  bool plots = true;
  /// The scenario file is one of the paper's (regulation.json or cobra.json, byte for byte):
  /// only then do tables print the paper's numbers and figures carry its figure numbers.
  bool paper_scenario = false;
};

/// What an experiment hands back to the plumbing to print and write.
struct ExperimentOutput {
  explicit ExperimentOutput(Table t) : table(std::move(t)) {}
  Table table;
  std::vector<std::pair<std::string, std::string>> files;  ///< file name -> contents (time-series CSVs)
  std::vector<Plot> plots;                                 ///< drawn after the files are written
  std::vector<std::string> notes;                          ///< printed under the table
};

struct ExperimentSpec {
  std::string name;         ///< e.g. "regulation": default --out results/<name>, default scenario <name>.json
  std::string description;  ///< one line for --help
  /// Makes the scenario cheaper for --quick (CI); applied after loading.
  std::function<void(Scenario&)> make_quick;
  /// Default --scenario file name in experiments/scenarios (empty: <name>.json).
  std::string default_scenario;
};

/// The flight experiments' --quick (ExperimentSpec::make_quick): 4 ms control
/// steps (250 Hz) and a 50 Hz log: the same dynamics, a quarter of the work.
void quarter_rate_quick(Scenario& scenario);

using ExperimentRun = std::function<ExperimentOutput(const Scenario& scenario, const ExperimentOptions& options)>;

/// The whole main() of an experiment binary; returns the process exit code
/// (0 ok, 1 the run itself failed, 2 bad input).
int run_experiment_main(int argc, char** argv, const ExperimentSpec& spec, const ExperimentRun& run, std::ostream& out,
                        std::ostream& err);

/// The --help footer listing the registered solvers, integrators and
/// controllers; with `experiment_flags` each heading names the common
/// options that select them (binaries without those options pass false).
[[nodiscard]] std::string registered_plugins_help(bool experiment_flags = true);

/// Applies --solver / --translation-solver / --orientation-solver /
/// --integrator / --controller / --variant / --solver-option to a scenario and
/// re-validates the names and the solver options (InputError on an unknown one).
void apply_overrides(const ExperimentOptions& options, Scenario& scenario);

}  // namespace qsddre::experiments
