// carex_table: the CARE driver (solvers/riccati/care/care_driver.hpp) on
// every CAREX example against SLICOT's SB02MD and SB02OD and the references
// (the collection's analytic X, else a binary128-refined root), with our
// condition number and forward error bound beside SLICOT's SB02QD estimates
// for the same root (tests/common/carex_evaluation.hpp computes each row).
//
//   carex_table [--out results/carex_table] [--quick]
//
// Writes table.csv / table.md (one row per example), matrices.json (A, B, Q,
// R and the reference root of every example that has one, %.17g, for peers
// outside this binary: scripts/carex_scipy.py runs SciPy on them) and
// provenance.json.
// --quick leaves out Example 4.4 (n = 421, ~1 min here for the binary128 reference).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "experiments/core/command_line.hpp"
#include "experiments/core/experiment_output.hpp"
#include "experiments/core/plugin_arguments.hpp"
#include "experiments/core/table.hpp"
#include "tests/common/carex_evaluation.hpp"

namespace qe = qsddre::experiments;
namespace qt = qsddre::testing;

namespace {

/// A matrix as JSON rows, every double round-tripping.
std::string json_matrix(const Eigen::MatrixXd& M) {
  std::string text = "[";
  char entry[32];
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    text += i == 0 ? "[" : ", [";
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      std::snprintf(entry, sizeof entry, "%s%.17g", j == 0 ? "" : ", ", M(i, j));
      text += entry;
    }
    text += "]";
  }
  return text + "]";
}

std::string number(double value) {
  if (!(value == value)) return "nan";
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", value);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  if (const auto exit_code = qe::load_plugins(argc, argv, "carex_table", std::cerr)) return *exit_code;
  std::filesystem::path out_dir = "results/carex_table";
  bool quick = false;
  CLI::App app("CAREX: the CARE driver against SLICOT SB02MD / SB02OD and the reference roots", "carex_table");
  app.add_option("--out", out_dir, "output directory")->capture_default_str();
  app.add_flag("--quick", quick, "leave out Example 4.4 (n = 421)");
  if (const auto exit_code =
          qe::parse_experiment_command_line(app, argc, argv, "carex_table", out_dir, std::cout, std::cerr))
    return *exit_code;
  try {
    qe::Table table({"example", "n", "m", "reference", "method", "status", "our_error", "ferr", "sb02qd_ferr",
                     "condition", "sb02qd_condition", "relative_residual", "sb02md_error", "sb02od_error",
                     "within_10x_best_peer", "error_over_ferr", "message"});
    int with_reference = 0, within = 0, success_above_bound = 0;
    std::string matrices = "[\n";
    for (const auto& example : qt::carex_collection(!quick)) {
      std::cerr << "carex_table: " << example.id << " (n = " << example.A.rows() << ")\n";
      const qt::CarexRow row = qt::evaluate_carex(example);
      if (row.X_ref.size() > 0)
        matrices += std::string(matrices.size() > 2 ? ",\n" : "") + "{\"example\": \"" + row.id +
                    "\", \"A\": " + json_matrix(example.A) + ", \"B\": " + json_matrix(example.B) +
                    ", \"Q\": " + json_matrix(example.Q) + ", \"R\": " + json_matrix(example.R) +
                    ", \"X_ref\": " + json_matrix(row.X_ref) + "}";
      const bool has_reference = row.reference != "none";
      const bool within_row = has_reference && row.our_error <= 10.0 * std::max(row.best_peer_error(), 1e-15);
      with_reference += has_reference;
      within += within_row;
      const double over = row.our_error / std::max(row.ferr, 1e-16);
      if (row.ok && has_reference && over > 100.0) ++success_above_bound;
      auto peer = [](double error, int info) { return info != 0 ? "info=" + std::to_string(info) : number(error); };
      table.add_row({row.id, std::to_string(row.n), std::to_string(row.m), row.reference, row.method, row.status,
                     number(row.our_error), number(row.ferr), number(row.slicot_ferr), number(row.condition),
                     number(row.slicot_condition), number(row.residual), peer(row.sb02md_error, row.sb02md_info),
                     peer(row.sb02od_error, row.sb02od_info),
                     has_reference ? (within_row ? "yes" : "no") : "no reference",
                     has_reference && row.ok ? number(over) : "", row.message});
    }
    qe::ExperimentOutput output(table);
    char summary[256];
    std::snprintf(summary, sizeof summary,
                  "%d of %d examples with a reference within 10x of the best peer; %d successes above 100 x FERR\n",
                  within, with_reference, success_above_bound);
    output.files.emplace_back("summary.txt", summary);
    output.files.emplace_back("matrices.json", matrices + "\n]\n");
    std::cout << table.markdown() << "\n" << summary;
    qe::write_experiment_output(out_dir, output, {"carex_table", std::vector<std::string>(argv, argv + argc), 0}, false,
                                std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "carex_table: run failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
