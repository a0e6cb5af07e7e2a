#include "experiments/core/experiment_output.hpp"

#include <ostream>
#include <set>

#include "experiments/core/output_files.hpp"

namespace qsddre::experiments {

bool is_plain_file_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\\') == std::string::npos;
}

void write_experiment_output(const std::filesystem::path& dir, const ExperimentOutput& output,
                             const Provenance& provenance, bool draw_plots, std::ostream& warnings) {
  namespace fs = std::filesystem;
  const std::optional<PreviousRun> previous = read_previous_run(dir);
  Provenance manifest = provenance;
  const auto write = [&](const std::string& name, std::string_view contents) {
    write_file_atomically(dir / name, contents);
    manifest.files.push_back(name);
  };
  write("table.md", output.table.markdown());
  write("table.csv", output.table.csv());
  for (const auto& [name, contents] : output.files) write(name, contents);
  if (draw_plots && !output.plots.empty()) {
    const PlotOutcome plotted = write_plots(dir, "figures.gp", output.plots);
    if (!plotted.ran) warnings << provenance.experiment << ": warning: " << plotted.warning << "\n";
    std::error_code ec;
    for (const char* name : {"figures.gp", "gnuplot.log"})
      if (fs::exists(dir / name, ec)) manifest.files.push_back(name);
    for (const auto& plot : output.plots)
      if (fs::exists(dir / plot.png_file, ec)) manifest.files.push_back(plot.png_file);
  }
  write_file_atomically(dir / "provenance.json", provenance_json(manifest));
  // What the previous run wrote and this one did not: removed, so that the
  // directory holds one run (checked by check_output_ownership before the run).
  if (previous) {
    const std::set<std::string> written(manifest.files.begin(), manifest.files.end());
    for (const auto& name : previous->files) {
      std::error_code ec;
      if (is_plain_file_name(name) && !written.contains(name)) fs::remove(dir / name, ec);
    }
  }
}

}  // namespace qsddre::experiments
