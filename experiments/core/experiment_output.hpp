#pragma once
// Writing an experiment's results (docs/architecture.md, section 5) into its output
// directory: table.md, table.csv, the extra files, provenance.json, and the
// figures — every file atomically. Shared by every experiment binary.

#include <filesystem>
#include <iosfwd>

#include "experiments/core/experiment_cli.hpp"
#include "experiments/core/provenance.hpp"

namespace qsddre::experiments {

/// Writes everything in `output` under `directory`, then provenance.json
/// listing every file written (the manifest), then removes the files the
/// previous run's manifest lists that this run did not write. gnuplot
/// problems are reported on `warnings` (figures are optional, tables are
/// not). Throws std::runtime_error when a file cannot be written.
void write_experiment_output(const std::filesystem::path& directory, const ExperimentOutput& output,
                             const Provenance& provenance, bool draw_plots, std::ostream& warnings);

/// A manifest entry names a file directly inside the output directory (no
/// '/', not "." or ".."): nothing else is ever removed.
[[nodiscard]] bool is_plain_file_name(const std::string& name);

}  // namespace qsddre::experiments
