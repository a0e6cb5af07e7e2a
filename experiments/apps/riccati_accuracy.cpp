// riccati_accuracy (papers/solver-study/): every registered finite-horizon Riccati solver
// on the study's problem set over a log grid of horizons, against the long
// double reference. Prints the per-solver, per-problem summary; writes the
// full table (table.csv), the summary (summary.csv, summary.md), one error
// curve file per problem and the figures. With --stress: the stress family
// (experiments/study/stress_family.hpp) against the multiprecision oracle
// instead: every point (table.csv), the summary per solver (summary.csv,
// summary.md), per class and solver (summary_by_class.csv) and the breakdown
// theory's prediction against the measurement per problem (breakdown.csv).
#include "experiments/study/riccati_accuracy.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "experiments/core/command_line.hpp"
#include "experiments/core/experiment_output.hpp"
#include "experiments/core/plugin_arguments.hpp"
#include "experiments/study/quadrotor_problems.hpp"
#include "experiments/study/stress_study.hpp"
#include "solvers/riccati/multiprecision/riccati_oracle.hpp"
#include "solvers/riccati/solver_options.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qe = qsddre::experiments;

namespace {

// errors_<problem>.csv: horizon_s, then one relative-error column per solver.
std::string error_curves_csv(const std::vector<qe::AccuracyRow>& rows, const std::string& problem,
                             const std::vector<std::string>& solvers, const std::vector<double>& horizons) {
  std::string out = "horizon_s";
  for (const auto& s : solvers) out += "," + s;
  out += "\n";
  for (double h : horizons) {
    out += qe::Table::number(h, 6);
    for (const auto& s : solvers) {
      std::string cell = "nan";
      for (const auto& r : rows)
        if (r.problem == problem && r.solver == s && r.horizon_s == h && r.status == "success")
          cell = qe::Table::number(std::max(r.relative_error, 1e-18), 4);
      out += "," + cell;
    }
    out += "\n";
  }
  return out;
}

std::vector<Eigen::MatrixXd> oracle_reference(const qsddre::riccati::DynamicProblem& p,
                                              const std::vector<double>& horizons_s) {
  std::vector<Eigen::MatrixXd> out;
  for (const auto& s : qsddre::riccati::multiprecision::oracle_riccati_solutions(p, horizons_s))
    out.push_back(s.ok ? s.K : Eigen::MatrixXd());
  return out;
}

int run_stress(const std::filesystem::path& out_dir, std::vector<std::string> solvers, int problems_per_class,
               qsddre::riccati::Verification verification, bool quick, int argc, char** argv) {
  qe::StressFamilyOptions family_options;
  family_options.problems_per_class = quick ? 2 : problems_per_class;
  const auto family = qe::stress_family(family_options);
  std::erase(solvers, std::string(qe::kInfiniteHorizonBaseline));  // it does not claim K(tau)
  auto options = qe::study_solver_options();
  options.verification = verification;
  std::cerr << "riccati_accuracy --stress: " << solvers.size() << " solvers x " << family.size() << " problems x "
            << qe::stress_horizons_s().size() << " horizons, out=" << out_dir.string() << "\n";
  const auto points = qe::run_stress_study(family, solvers, qe::stress_horizons_s(), oracle_reference, options);
  qe::ExperimentOutput output(qe::stress_points_table(points));
  const qe::Table summary = qe::stress_summary_table(points, false);
  output.files.emplace_back("summary.csv", summary.csv());
  output.files.emplace_back("summary.md", summary.markdown());
  output.files.emplace_back("summary_by_class.csv", qe::stress_summary_table(points, true).csv());
  output.files.emplace_back("breakdown.csv", qe::stress_breakdown_table(family, points, options).csv());
  std::cout << summary.markdown();
  qe::write_experiment_output(out_dir, output, {"riccati_accuracy", std::vector<std::string>(argv, argv + argc), 0},
                              false, std::cerr);
  std::cerr << "riccati_accuracy: results in " << out_dir.string() << "/\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (const auto exit_code = qe::load_plugins(argc, argv, "riccati_accuracy", std::cerr)) return *exit_code;
  auto& registry = qsddre::riccati::riccati_solver_registry();
  std::filesystem::path out_dir = "results/riccati_accuracy";
  bool quick = false, no_plots = false, stress = false;
  int problems_per_class = 8;
  std::string verification = "auto";
  std::vector<std::string> solvers;
  CLI::App app("Accuracy of every finite-horizon Riccati solver against a long double reference", "riccati_accuracy");
  app.add_option("--out", out_dir, "output directory")->capture_default_str();
  app.add_option("--solver", solvers, "solver to study (repeatable; default: every registered one)");
  std::vector<std::string> solver_option_texts;
  qe::add_solver_option_flag(app, solver_option_texts, "every studied solver (choose them with --solver)");
  app.add_flag("--quick", quick, "smaller grid (1 horizon per decade, fewer problems), used in CI");
  app.add_flag("--no-plots", no_plots, "do not run gnuplot");
  app.add_flag("--stress", stress,
               "the stress family against the multiprecision oracle (default out: results/riccati_stress)");
  app.add_option("--problems-per-class", problems_per_class, "--stress: problems of each class")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--verification", verification, "--stress: the solvers' perturbation check")
      ->check(CLI::IsMember({"auto", "always", "off"}))
      ->capture_default_str();
  app.footer("Registered finite-horizon Riccati solvers:\n  " + registry.joined_names("\n  "));
  if (const auto exit_code =
          qe::parse_experiment_command_line(app, argc, argv, "riccati_accuracy", out_dir, std::cout, std::cerr))
    return *exit_code;
  for (const auto& name : solvers)
    if (!registry.contains(name)) {
      std::cerr << "riccati_accuracy: --solver: " << registry.unknown_name_message(name) << "\n";
      return qe::kExitBadInput;
    }
  if (solvers.empty()) solvers = registry.names();
  // On top of the study's own options (study_solver_options()).
  qsddre::riccati::RiccatiSolverOptions solver_options = qe::study_solver_options();
  try {
    qsddre::riccati::apply_solver_option_texts(solver_options, solver_option_texts, solvers);
  } catch (const std::invalid_argument& e) {
    std::cerr << "riccati_accuracy: --solver-option: " << e.what() << "\n";
    return qe::kExitBadInput;
  }
  if (stress) {
    if (app.get_option("--out")->count() == 0) out_dir = "results/riccati_stress";
    const auto mode = verification == "always" ? qsddre::riccati::Verification::Always
                      : verification == "off"  ? qsddre::riccati::Verification::Off
                                               : qsddre::riccati::Verification::Auto;
    try {
      return run_stress(out_dir, solvers, problems_per_class, mode, quick, argc, argv);
    } catch (const std::exception& e) {
      std::cerr << "riccati_accuracy: run failed: " << e.what() << "\n";
      return 1;
    }
  }

  const auto horizons = qe::log_horizon_grid(quick ? 1 : 3);
  const auto problems = qe::accuracy_problem_set(quick);
  std::cerr << "riccati_accuracy: " << solvers.size() << " solvers x " << problems.size() << " problems x "
            << horizons.size() << " horizons (1e-3 .. 1e4 s), out=" << out_dir.string() << (quick ? " quick" : "")
            << "\n";
  try {
    const auto rows = qe::run_accuracy_study(problems, solvers, horizons, solver_options);
    auto summary = qe::summarise_accuracy(rows);
    qe::add_breakdown_predictions(summary, problems, solver_options);  // the options the solvers ran with
    qe::ExperimentOutput output(qe::accuracy_table(rows));
    const qe::Table summary_table = qe::accuracy_summary_table(summary);
    output.files.emplace_back("summary.csv", summary_table.csv());
    output.files.emplace_back("summary.md", summary_table.markdown());
    output.files.emplace_back("problems.csv", qe::problem_table(problems).csv());
    for (const auto& p : problems) {
      const std::string csv = "errors_" + p.name + ".csv";
      output.files.emplace_back(csv, error_curves_csv(rows, p.name, solvers, horizons));
      qe::Plot plot{"errors_" + p.name + ".png",
                    "Relative error of K against the reference: " + p.name,
                    "horizon (s)",
                    "relative error",
                    "",
                    false,
                    false,
                    {}};
      for (size_t i = 0; i < solvers.size(); ++i)
        plot.lines.push_back({csv, "1:" + std::to_string(i + 2), "linespoints", solvers[i], ""});
      plot.log_x = plot.log_y = true;
      output.plots.push_back(std::move(plot));
    }
    std::cout << summary_table.markdown();
    qe::write_experiment_output(out_dir, output, {"riccati_accuracy", std::vector<std::string>(argv, argv + argc), 0},
                                !no_plots, std::cerr);
    std::cerr << "riccati_accuracy: results in " << out_dir.string() << "/\n";
  } catch (const std::exception& e) {
    std::cerr << "riccati_accuracy: run failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
