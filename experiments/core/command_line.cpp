// See command_line.hpp.
#include "experiments/core/command_line.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <set>
#include <system_error>
#include <vector>

#include "experiments/core/plugin_arguments.hpp"
#include "experiments/core/provenance.hpp"
#include "solvers/common/format.hpp"

namespace qsddre::experiments {

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, std::string_view program, std::ostream& out,
                                      std::ostream& err) {
  add_plugin_option(app);  // loaded before the app was built (load_plugins); accepted here
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    err << program << ": " << e.what() << "\n(run with --help for the options)\n";
    return kExitBadInput;
  }
  return std::nullopt;
}

std::optional<int> parse_experiment_command_line(CLI::App& app, int argc, char** argv, std::string_view program,
                                                 const std::filesystem::path& out_dir, std::ostream& out,
                                                 std::ostream& err, bool owns_directory) {
  bool force = false;
  if (owns_directory)
    app.add_flag("--force", force,
                 "write into --out even if it holds another experiment's run or files no run wrote (they are kept)");
  if (auto exit_code = parse_command_line(app, argc, argv, program, out, err)) return exit_code;
  std::string problem = check_output_directory(out_dir);
  if (problem.empty() && owns_directory) problem = check_output_ownership(out_dir, program, force);
  if (!problem.empty()) {
    err << program << ": " << problem << "\n";
    return kExitBadInput;
  }
  return std::nullopt;
}

std::string check_output_ownership(const std::filesystem::path& directory, std::string_view experiment, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (force || !fs::is_directory(directory, ec)) return {};
  const std::optional<PreviousRun> previous = read_previous_run(directory);
  std::set<std::string> listed;
  if (previous) listed.insert(previous->files.begin(), previous->files.end());
  listed.insert("provenance.json");
  std::vector<std::string> unknown;
  for (const auto& entry : fs::directory_iterator(directory, ec)) {
    const std::string name = entry.path().filename().string();
    if (!listed.contains(name)) unknown.push_back(name);
  }
  std::sort(unknown.begin(), unknown.end());
  const std::string where = "--out " + directory.string() + ": ";
  const std::string remedy = "; choose another --out, or pass --force (nothing is removed but the manifest's files)";
  if (previous && previous->experiment != experiment)
    return where + "holds a run of " + (previous->experiment.empty() ? "an unknown experiment" : previous->experiment) +
           ", not " + std::string(experiment) + remedy;
  if (!unknown.empty()) {
    std::string names;
    for (std::size_t i = 0; i < unknown.size() && i < 5; ++i) names += (i ? ", " : "") + unknown[i];
    if (unknown.size() > 5) names += ", ... (" + std::to_string(unknown.size()) + " in all)";
    return where + "holds files no run's manifest (provenance.json \"files\") lists: " + names + remedy;
  }
  return {};
}

void add_solver_option_flag(CLI::App& app, std::vector<std::string>& texts, std::string_view which_solvers) {
  app.add_option("--solver-option", texts,
                 "KEY=VALUE option of " + std::string(which_solvers) +
                     " (repeatable; each must declare KEY; solvers/riccati/solver_options.hpp)")
      ->type_name("KEY=VALUE");
}

std::string check_number(std::string_view flag, double value, double min, double max) {
  if (std::isfinite(value) && value >= min && value <= max) return {};
  std::string range;
  if (max == std::numeric_limits<double>::infinity())
    range = ">= " + format_number(min);
  else
    range = "in [" + format_number(min) + ", " + format_number(max) + "]";
  return std::string(flag) + ": must be a finite number " + range + ", got " + format_number(value);
}

namespace {

bool writable(const std::filesystem::path& directory) {
  return ::access(directory.c_str(), W_OK | X_OK) == 0;
}

}  // namespace

std::string check_output_directory(const std::filesystem::path& directory) {
  const std::string flag = "--out " + directory.string() + ": ";
  if (directory.empty()) return "--out: must not be empty";
  std::error_code ec;
  std::filesystem::path existing = std::filesystem::absolute(directory, ec);
  if (ec) return flag + ec.message();
  while (!std::filesystem::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!std::filesystem::is_directory(existing, ec))
    return flag + (existing == std::filesystem::absolute(directory) ? "exists and is not a directory"
                                                                    : existing.string() + " is not a directory");
  if (!writable(existing)) return flag + existing.string() + " is not writable";
  return {};
}

std::string check_output_file(const std::filesystem::path& file) {
  const std::string flag = "--out " + file.string() + ": ";
  if (file.empty()) return "--out: must not be empty";
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) return flag + "is a directory";
  const std::filesystem::path parent = std::filesystem::absolute(file, ec).parent_path();
  if (!std::filesystem::is_directory(parent, ec)) return flag + "directory " + parent.string() + " does not exist";
  if (!writable(parent)) return flag + "directory " + parent.string() + " is not writable";
  return {};
}

}  // namespace qsddre::experiments
