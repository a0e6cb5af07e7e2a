// closed_loop_matrix (papers/solver-study/): the SDDRE cascade with every registered
// Riccati solver x every integrator on the regulation and Cobra scenarios.
#include "experiments/study/closed_loop_matrix.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "experiments/core/command_line.hpp"
#include "experiments/core/experiment_output.hpp"
#include "experiments/core/plugin_arguments.hpp"
#include "solvers/ode/integrator.hpp"
#include "solvers/riccati/solver_options.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qe = qsddre::experiments;

int main(int argc, char** argv) {
  if (const auto exit_code = qe::load_plugins(argc, argv, "closed_loop_matrix", std::cerr)) return *exit_code;
  auto& solvers = qsddre::riccati::riccati_solver_registry();
  std::filesystem::path out_dir = "results/closed_loop_matrix";
  bool quick = false;
  qe::MatrixOptions options;
  options.solvers = solvers.names();
  options.integrators = qsddre::ode::integrator_registry().names();
  CLI::App app("SDDRE closed loop with every Riccati solver x every integrator", "closed_loop_matrix");
  app.add_option("--out", out_dir, "output directory")->capture_default_str();
  bool no_plots = false;
  app.add_flag("--no-plots", no_plots, "do not run gnuplot");
  app.add_flag("--quick", quick, "0.5 s flights (every solver and integrator still flies), for CI");
  app.add_option("--gain-samples", options.gain_samples, "states sampled along each trajectory for the gain check")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  std::vector<std::string> chosen_solvers, chosen_integrators;
  app.add_option("--solver", chosen_solvers,
                 "fly only this Riccati solver (repeatable; default: every registered one)");
  app.add_option("--integrator", chosen_integrators, "fly only this integrator (repeatable; default: every one)");
  std::vector<std::string> solver_option_texts;
  qe::add_solver_option_flag(app, solver_option_texts, "every flown solver (choose them with --solver)");
  app.footer("Solvers: " + solvers.joined_names() +
             "\nIntegrators: " + qsddre::ode::integrator_registry().joined_names());
  if (const auto exit_code =
          qe::parse_experiment_command_line(app, argc, argv, "closed_loop_matrix", out_dir, std::cout, std::cerr))
    return *exit_code;
  for (const auto& s : chosen_solvers)
    if (!solvers.contains(s)) {
      std::cerr << "closed_loop_matrix: --solver: " << solvers.unknown_name_message(s) << "\n";
      return qe::kExitBadInput;
    }
  for (const auto& i : chosen_integrators)
    if (!qsddre::ode::integrator_registry().contains(i)) {
      std::cerr << "closed_loop_matrix: --integrator: " << qsddre::ode::integrator_registry().unknown_name_message(i)
                << "\n";
      return qe::kExitBadInput;
    }
  if (!chosen_solvers.empty()) options.solvers = chosen_solvers;
  if (!chosen_integrators.empty()) options.integrators = chosen_integrators;
  // Checked before any flight; applied after the matrix's own max_step_s below.
  try {
    qsddre::riccati::RiccatiSolverOptions checked;
    qsddre::riccati::apply_solver_option_texts(checked, solver_option_texts, options.solvers);
  } catch (const std::invalid_argument& e) {
    std::cerr << "closed_loop_matrix: --solver-option: " << e.what() << "\n";
    return qe::kExitBadInput;
  }
  try {
    std::vector<qe::MatrixRow> rows;
    for (const char* name : {"regulation", "cobra"}) {
      qe::Scenario scenario = qe::load_scenario(qe::builtin_scenario_directory() / (std::string(name) + ".json"));
      // 100 Hz control (the paper flies 1 kHz): the backward-integration
      // solvers cost 1e4 RK4 steps or a CVODE run per control step, and at
      // 1 kHz the matrix would take most of an hour. Every solver flies the
      // same loop, so the comparison is fair; the paper's setup is flown by
      // the regulation and cobra experiments.
      scenario.control_rate_hz = 100.0;
      // Every control step logged: solver_failure_detail reads each solve's status.
      scenario.log_rate_hz = scenario.control_rate_hz;
      // backward-rk4 at 1 ms steps (its default is 0.1 ms): its own
      // step-doubling estimate still vouches for every K it returns.
      scenario.controller.sddre.solver_options.backward.max_step_s = 1e-3;
      qsddre::riccati::apply_solver_option_texts(scenario.controller.sddre.solver_options, solver_option_texts,
                                                 options.solvers);
      if (quick) {
        scenario.final_time_s = 0.5;
        scenario.controller.sddre.final_time_s = 0.5;
        options.gain_samples = std::min(options.gain_samples, 5);
      }
      std::cerr << "closed_loop_matrix: " << name << ": " << options.solvers.size() << " solvers x "
                << options.integrators.size() << " integrators" << (quick ? " (quick)" : "") << "\n";
      for (auto& r : qe::run_closed_loop_matrix(scenario, options)) rows.push_back(std::move(r));
    }
    qe::ExperimentOutput output(qe::closed_loop_matrix_table(rows));
    // Why each failing flight's solver refused: its last failure message.
    std::string failures = "# Solver failures: the last failure message of each flight that had any\n";
    for (const auto& r : rows)
      if (r.solver_failures > 0)
        failures += "\n- " + r.scenario + ", " + r.solver + ", " + r.integrator + ": " +
                    std::to_string(r.solver_failures) + " failed solves (" + r.solver_failure_detail +
                    "); last: " + r.last_solver_failure + "\n";
    output.files.emplace_back("failures.md", failures);
    // One point per flight (rows of table.csv), one series per scenario; labels solver / integrator.
    const auto series = [](const std::string& scenario, const std::string& column, const std::string& title) {
      return qe::PlotLine{"table.csv",
                          "(column(0)):(strcol(\"scenario\") eq \"" + scenario + "\" ? column(\"" + column +
                              "\") : NaN):xtic(strcol(\"solver\").\" / \".strcol(\"integrator\"))",
                          "points pt 7 ps 1.5", title, ""};
    };
    qe::Plot error{"position_error.png",
                   "final position error of each flight",
                   "flight (solver / integrator)",
                   "position error at tf (mm)",
                   "",
                   false,
                   false,
                   {}};
    error.lines = {series("regulation", "position_error_mm", "regulation"),
                   series("cobra", "position_error_mm", "cobra")};
    error.log_y = true;
    error.rotate_x_tics = true;
    qe::Plot gains{"gain_difference.png",
                   "largest gain difference to the long double reference along each flight",
                   "flight (solver / integrator)",
                   "||G - G_ref||_F / ||G_ref||_F (dimensionless)",
                   "",
                   false,
                   false,
                   {}};
    gains.lines = {series("regulation", "max_translation_gain_difference", "regulation, translation"),
                   series("regulation", "max_orientation_gain_difference", "regulation, orientation"),
                   series("cobra", "max_translation_gain_difference", "cobra, translation"),
                   series("cobra", "max_orientation_gain_difference", "cobra, orientation")};
    gains.log_y = true;
    gains.rotate_x_tics = true;
    output.plots = {error, gains};
    std::cout << output.table.markdown() << "\n" << failures;
    qe::write_experiment_output(out_dir, output, {"closed_loop_matrix", std::vector<std::string>(argv, argv + argc), 0},
                                !no_plots, std::cerr);
    std::cerr << "closed_loop_matrix: results in " << out_dir.string() << "/\n";
  } catch (const std::exception& e) {
    std::cerr << "closed_loop_matrix: run failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
