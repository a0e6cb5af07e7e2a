// integrator_study (papers/solver-study/): RK4 at several steps and CVODE (BDF, Adams) at
// several tolerances on the plant (open loop, spinning hover, closed loop) and
// on the backward-integration Riccati solvers. Writes plant.csv, riccati.csv,
// the work-precision figures, and prints the plant table.
#include "experiments/study/integrator_study.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "experiments/core/command_line.hpp"
#include "experiments/core/experiment_output.hpp"
#include "experiments/core/plugin_arguments.hpp"
#include "experiments/core/scenario.hpp"
#include "experiments/study/open_loop_manoeuvre.hpp"
#include "experiments/study/quadrotor_problems.hpp"
#include "models/control/controller_registry.hpp"
#include "models/control/hover_controller.hpp"
#include "models/quadrotor/quaternion_plant.hpp"

namespace qe = qsddre::experiments;
namespace qq = qsddre::quadrotor;
namespace qc = qsddre::control;

namespace {

std::vector<qe::FlightCase> flight_cases(bool quick) {
  std::vector<qe::FlightCase> cases;
  const qq::QuadrotorParameters plant;
  auto make_plant = [plant] { return std::make_unique<qq::QuaternionPlant>(plant); };
  const Eigen::VectorXd rest = qq::QuaternionPlant(plant).rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());

  qe::FlightCase tumble{
      "open_loop_tumble", make_plant, [plant] { return std::make_unique<qe::OpenLoopManoeuvre>(plant); }, {}, rest, {}};
  tumble.options.final_time_s = quick ? 1.0 : 4.0;
  // 10 Hz zero-order hold of the open-loop schedule: RK4 steps of 100 ms down
  // to 12.5 ms, where its truncation error (~1e-6 .. 1e-10) stands above the
  // reference floor and the observed order is measurable. At 1 kHz every step
  // the runner allows (<= the control interval) is at the round-off floor.
  tumble.options.control_rate_hz = 10.0;
  cases.push_back(tumble);

  qe::FlightCase spin{"spinning_hover",
                      make_plant,
                      [plant] { return std::make_unique<qc::HoverController>(plant, qc::PlantKind::Quaternion); },
                      {},
                      rest,
                      {}};
  spin.initial_state.segment<3>(qq::quaternion_state::kBodyRate) << 3.0, -2.0, 5.0;
  spin.options.final_time_s = quick ? 10.0 : 100.0;
  spin.options.log_rate_hz = 10.0;
  // Constant input, so the control rate only sets the longest RK4 step (and
  // how often the quaternion is renormalised): 50 Hz, steps 20 .. 2.5 ms.
  spin.options.control_rate_hz = 50.0;
  cases.push_back(spin);

  if (qc::controller_registry().contains("sddre")) {
    const qe::Scenario scenario = qe::load_scenario(qe::builtin_scenario_directory() / "regulation.json");
    qc::ControllerOptions controller_options = scenario.controller;
    qe::FlightCase regulation{
        "closed_loop_regulation_sddre",
        make_plant,
        [controller_options] { return qc::controller_registry().create("sddre", controller_options); },
        {},
        rest,
        scenario.target};
    regulation.options.final_time_s = quick ? 2.0 : scenario.final_time_s;
    regulation.options.control_rate_hz = scenario.control_rate_hz;
    cases.push_back(regulation);
    // The paper's 1 kHz leaves RK4 at the round-off floor (no order to
    // measure); the same loop at 20 Hz puts its steps (50 .. 6.25 ms) in the
    // asymptotic range.
    qe::FlightCase coarse = regulation;
    coarse.name = "closed_loop_regulation_sddre_20hz";
    coarse.options.control_rate_hz = 20.0;
    cases.push_back(coarse);
  }
  return cases;
}

qe::Plot work_precision_plot(const std::string& png, const std::string& title, const std::string& csv,
                             const std::vector<std::pair<std::string, std::string>>& series_filters,
                             const std::string& x_column, const std::string& y_column) {
  qe::Plot plot{png, title, x_column, y_column, "", false, false, {}};
  for (const auto& [title_part, filter] : series_filters)
    plot.lines.push_back(
        {csv, "(" + filter + " ? column(\"" + x_column + "\") : NaN):\"" + y_column + "\"", "points", title_part, ""});
  plot.log_x = plot.log_y = true;
  return plot;
}

}  // namespace

int main(int argc, char** argv) {
  if (const auto exit_code = qe::load_plugins(argc, argv, "integrator_study", std::cerr)) return *exit_code;
  std::filesystem::path out_dir = "results/integrator_study";
  bool quick = false, no_plots = false;
  CLI::App app("RK4 and CVODE on the plant and on the backward-integration Riccati solvers", "integrator_study");
  app.add_option("--out", out_dir, "output directory")->capture_default_str();
  app.add_flag("--quick", quick, "fewer settings and shorter flights, used in CI");
  app.add_flag("--no-plots", no_plots, "do not run gnuplot");
  if (const auto exit_code =
          qe::parse_experiment_command_line(app, argc, argv, "integrator_study", out_dir, std::cout, std::cerr))
    return *exit_code;
  try {
    std::vector<std::string> notes;
    const auto cases = flight_cases(quick);
    const auto settings = qe::plant_integrator_settings(quick);
    std::cerr << "integrator_study: " << cases.size() << " flights x " << settings.size()
              << " integrator settings x 2 renormalisation policies, out=" << out_dir.string()
              << (quick ? " quick" : "") << "\n";
    const auto plant_rows = qe::run_plant_integrator_study(cases, settings, notes);

    auto problems = qe::cobra_peak_pitch_problems();
    problems.push_back(qe::stiff_problem());
    const auto riccati_rows = qe::run_riccati_integration_study(
        problems, quick ? std::vector<double>{1.0} : std::vector<double>{1.0, 10.0}, quick);

    qe::ExperimentOutput output(qe::plant_study_table(plant_rows));
    const qe::Table riccati_table = qe::riccati_integration_table(riccati_rows);
    output.files.emplace_back("plant.csv", output.table.csv());
    output.files.emplace_back("riccati.csv", riccati_table.csv());
    output.files.emplace_back("riccati.md", riccati_table.markdown());
    for (const auto& c : cases)
      output.plots.push_back(work_precision_plot(
          "work_precision_" + c.name + ".png", "Work-precision, " + c.name + " (no renormalisation)", "plant.csv",
          {{"rk4", "strcol(\"flight\") eq \"" + c.name +
                       "\" && strcol(\"integrator\") eq \"rk4\" && strcol(\"renormalisation\") eq \"none\""},
           {"cvode-bdf",
            "strcol(\"flight\") eq \"" + c.name +
                "\" && strstrt(strcol(\"setting\"), \"bdf\") > 0 && strcol(\"renormalisation\") eq \"none\""},
           {"cvode-adams",
            "strcol(\"flight\") eq \"" + c.name +
                "\" && strstrt(strcol(\"setting\"), \"adams\") > 0 && strcol(\"renormalisation\") eq \"none\""}},
          "rhs_evaluations_per_s", "final_state_error"));
    output.plots.push_back(work_precision_plot("work_precision_riccati.png",
                                               "Work-precision, backward-integration Riccati solvers", "riccati.csv",
                                               {{"backward-rk4", "strcol(\"solver\") eq \"backward-rk4\""},
                                                {"backward-cvode", "strcol(\"solver\") eq \"backward-cvode\""}},
                                               "rhs_evaluations", "relative_error"));
    output.notes = notes;
    std::string notes_md = "# Reference checks per flight\n";
    for (const auto& n : notes) notes_md += "\n- " + n + "\n";
    output.files.emplace_back("notes.md", notes_md);
    std::cout << output.table.markdown() << "\n" << riccati_table.markdown();
    for (const auto& n : notes) std::cout << "\n" << n << "\n";
    qe::write_experiment_output(out_dir, output, {"integrator_study", std::vector<std::string>(argv, argv + argc), 0},
                                !no_plots, std::cerr);
    std::cerr << "integrator_study: results in " << out_dir.string() << "/\n";
  } catch (const std::exception& e) {
    std::cerr << "integrator_study: run failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
