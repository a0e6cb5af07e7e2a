#pragma once
// Figures through gnuplot, driven from the experiment's CSV files so a user
// can restyle them: write_plots() writes one .gp script next to the CSVs
// (plain gnuplot, columns addressed by their CSV header names) and runs
// gnuplot on it to produce PNGs. A missing or failing gnuplot is reported in
// the returned outcome (the caller prints a warning); tables are unaffected.

#include <filesystem>
#include <string>
#include <vector>

namespace qsddre::experiments {

struct PlotLine {
  std::string csv_file;         ///< file name relative to the output directory; empty: `columns` is a constant
                                ///< (a gnuplot expression, e.g. a target line "-2")
  std::string columns;          ///< gnuplot `using` spec with header names, e.g. "\"t_s\":\"x_m\""
  std::string style = "lines";  ///< gnuplot `with` spec
  std::string title;
  std::string every;  ///< optional gnuplot `every` spec, e.g. "100"
};

/// A labelled point of a 3-D plot (start, target).
struct PlotMarker {
  std::string title;
  double x = 0.0, y = 0.0, z = 0.0;
};

/// Lines drawn "with lines" / "with linespoints" get distinct dash patterns
/// (dt 1, 2, 3, ... in order), so that coinciding curves stay visible.
struct Plot {
  std::string png_file;  ///< output file name relative to the output directory
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string z_label;      ///< 3-D plots only
  bool three_d = false;     ///< splot instead of plot
  bool equal_axes = false;  ///< 3-D: `set view equal xyz`
  std::vector<PlotLine> lines;
  bool log_x = false;                 ///< logarithmic x axis
  bool log_y = false;                 ///< logarithmic y axis
  std::vector<PlotMarker> markers{};  ///< 3-D plots: points drawn on top of the lines
  bool rotate_x_tics = false;         ///< category labels (xtic()) rotated to fit
};

struct PlotOutcome {
  bool ran = false;     ///< gnuplot ran and returned 0
  std::string warning;  ///< why not, when !ran
  std::filesystem::path script;
};

/// The gnuplot script text for these plots (pngcairo terminal).
[[nodiscard]] std::string gnuplot_script(const std::vector<Plot>& plots);

/// Writes directory/script_name and runs gnuplot in directory.
PlotOutcome write_plots(const std::filesystem::path& directory, const std::string& script_name,
                        const std::vector<Plot>& plots);

}  // namespace qsddre::experiments
