#include "experiments/core/experiment_output.hpp"

#include <ostream>

#include "experiments/core/output_files.hpp"

namespace qsddre::experiments {

void write_experiment_output(const std::filesystem::path& dir, const ExperimentOutput& output,
                             const Provenance& provenance, bool draw_plots, std::ostream& warnings) {
  write_file_atomically(dir / "table.md", output.table.markdown());
  write_file_atomically(dir / "table.csv", output.table.csv());
  for (const auto& [name, contents] : output.files) write_file_atomically(dir / name, contents);
  write_file_atomically(dir / "provenance.json", provenance_json(provenance));
  if (draw_plots && !output.plots.empty()) {
    const PlotOutcome plotted = write_plots(dir, "figures.gp", output.plots);
    if (!plotted.ran) warnings << provenance.experiment << ": warning: " << plotted.warning << "\n";
  }
}

}  // namespace qsddre::experiments
