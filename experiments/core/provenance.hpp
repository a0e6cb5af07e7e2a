#pragma once
// provenance.json (docs/architecture.md, section 5): what produced a result — git revision, build type,
// compiler, flags, command line, the plugins loaded (name, file, build id;
// solvers/common/plugin_loader.hpp), seed, date, the scenario file and its
// content hash, and the manifest: every file the run wrote into its output
// directory (experiment_output.hpp removes them before the next run of the
// same experiment writes there).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace qsddre::experiments {

struct Provenance {
  Provenance(std::string experiment_name, std::vector<std::string> command_line_words, std::uint64_t run_seed)
      : experiment(std::move(experiment_name)), command_line(std::move(command_line_words)), seed(run_seed) {}
  std::string experiment;
  std::vector<std::string> command_line;
  std::uint64_t seed = 0;
  std::string scenario_file;       ///< empty: the experiment loads no scenario file of the user's
  std::string scenario_fnv1a64;    ///< 64-bit FNV-1a of the scenario file's bytes, 16 hex digits
  std::vector<std::string> files;  ///< every file written, relative to the output directory
};

/// 64-bit FNV-1a of a file's bytes as 16 hex digits ("" if unreadable).
[[nodiscard]] std::string file_fnv1a64(const std::filesystem::path& path);

/// The manifest (`files`) and `experiment` of an existing provenance.json;
/// std::nullopt when there is none or it cannot be read.
struct PreviousRun {
  std::string experiment;
  std::vector<std::string> files;
  bool has_manifest = false;
};
[[nodiscard]] std::optional<PreviousRun> read_previous_run(const std::filesystem::path& directory);

/// The JSON text of provenance.json for this build and this invocation.
[[nodiscard]] std::string provenance_json(const Provenance& provenance);

}  // namespace qsddre::experiments
