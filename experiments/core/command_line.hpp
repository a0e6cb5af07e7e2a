#pragma once
// One parse step for every experiment binary's CLI11 command line, so that
// every binary answers bad flags the same way (docs/architecture.md, section 5):
// --help prints and exits 0; an unknown flag, a missing required flag, a
// value that does not convert or fails its check prints CLI11's message
// (which names the flag, the value and the valid choices) and exits 2.
// CLI11's own exit codes (105-127) are never returned.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace qsddre::experiments {

/// Exit code of every experiment binary for unusable input (nothing is written).
inline constexpr int kExitBadInput = 2;

/// Parses argv into app. std::nullopt: parsed, go on. Otherwise the process
/// exit code: 0 after --help (printed to out), kExitBadInput after a parse
/// error ("<program>: <message>" and a --help hint on err).
[[nodiscard]] std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, std::string_view program,
                                                    std::ostream& out, std::ostream& err);

/// parse_command_line, then check_output_directory(out_dir) and, when the
/// run owns its directory, check_output_ownership (below): the complete
/// front door of an experiment binary with an --out DIR option. An owning
/// binary gets a --force flag here.
[[nodiscard]] std::optional<int> parse_experiment_command_line(CLI::App& app, int argc, char** argv,
                                                               std::string_view program,
                                                               const std::filesystem::path& out_dir, std::ostream& out,
                                                               std::ostream& err, bool owns_directory = true);

/// Each run owns its output directory: a directory that is empty, missing,
/// or holds only what the previous run of the same `experiment` wrote (its
/// provenance.json manifest) is fine (that run's files are replaced). Anything
/// else — another experiment's run, files no manifest lists — is refused
/// unless `force`. Empty if fine, else "--out DIR: <problem>".
[[nodiscard]] std::string check_output_ownership(const std::filesystem::path& directory, std::string_view experiment,
                                                 bool force);

/// --solver-option KEY=VALUE (repeatable) into `texts`: an option of
/// `which_solvers` ("the SDDRE solvers", ...), each of which must declare KEY
/// (riccati::apply_solver_option_texts checks it after the parse).
void add_solver_option_flag(CLI::App& app, std::vector<std::string>& texts, std::string_view which_solvers);

/// A finite number within [min, max], or a message naming the flag and the
/// value ("--horizon: must be a finite number >= 0, got nan"); empty if fine.
[[nodiscard]] std::string check_number(std::string_view flag, double value, double min, double max);

/// Checks before any work that `--out DIR` can be created and written: DIR
/// and its nearest existing ancestor must be writable directories. Empty if
/// fine, else "--out DIR: <problem>".
[[nodiscard]] std::string check_output_directory(const std::filesystem::path& directory);

/// The same for `--out FILE` (riccati_solve): FILE is not a directory and its
/// parent directory exists and is writable.
[[nodiscard]] std::string check_output_file(const std::filesystem::path& file);

}  // namespace qsddre::experiments
