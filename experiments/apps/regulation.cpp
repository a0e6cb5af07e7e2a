// regulation: paper Section 7.1 / Table I. PD and SMC on the Euler-angle
// model, SDDRE (and the SDRE baseline) on the quaternion model, from rest at
// the origin to (-2, 3, 1.5) m in tf = 10 s. Thin: the plumbing is in
// experiments/core (experiment_cli, flight, metrics, plots).
#include <iostream>

#include "experiments/core/experiment_cli.hpp"
#include "experiments/core/flight.hpp"
#include "experiments/core/paper_numbers.hpp"

namespace qe = qsddre::experiments;

namespace {

std::string paper(const std::string& controller, double qe::paper::TableIRow::*field) {
  const auto row = qe::paper::table_i(controller);
  return row ? qe::Table::number((*row).*field, 6) : "";
}

qe::PlotLine line(const std::string& controller, const std::string& columns) {
  return {"regulation_" + controller + ".csv", columns, "lines", controller, ""};
}

qe::ExperimentOutput run(const qe::Scenario& scenario, const qe::ExperimentOptions& options) {
  // The paper's numbers and figure numbers only beside a run of the paper's own scenario.
  const bool paper_run = options.paper_scenario;
  const auto fig = [&](const std::string& title, const std::string& figure) {
    return paper_run ? title + " (paper " + figure + ")" : title;
  };
  std::vector<std::string> columns = {"controller", "plant", "status", "position_error_mm"};
  if (paper_run) columns.push_back("paper_position_error_mm");
  columns.push_back("energy");
  if (paper_run) columns.push_back("paper_energy");
  for (const char* c : {"max_overshoot_mm", "settle_time_s", "solver_failures", "wall_time_s"}) columns.push_back(c);
  qe::Table table(columns);
  qe::ExperimentOutput out(table);
  std::vector<qe::Plot> plots(7);
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    plots[i] = {std::string("position_") + axes[i] + ".png",
                fig(std::string(axes[i]) + "-axis regulation", "Figs. 2-4"),
                "t (s)",
                std::string(axes[i]) + " (m)",
                "",
                false,
                false,
                {}};
  plots[3] = {"roll.png", fig("roll angle", "Fig. 5"), "t (s)", "roll (deg)", "", false, false, {}};
  plots[4] = {"pitch.png", fig("pitch angle", "Fig. 6"), "t (s)", "pitch (deg)", "", false, false, {}};
  plots[5] = {"input_norm.png",
              fig("input norm ||[T_B, tau_B]||", "Fig. 7"),
              "t (s)",
              "||[T_B (N), tau_B (N m)]|| (N and N m as numbers)",
              "",
              false,
              false,
              {}};
  plots[6] = {"trajectory_3d.png", fig("trajectories", "Fig. 8"), "x (m)", "y (m)", "z (m)", true, false, {}};
  for (const auto& name : scenario.controllers) {
    const qe::FlightOutcome f = qe::fly(scenario, name);
    const auto metric = [&](double value, int digits) { return qe::reported_metric(f, value, digits); };
    std::vector<std::string> row = {name, f.plant == qsddre::control::PlantKind::Quaternion ? "quaternion" : "euler",
                                    qe::reported_status(f), qe::reported_position_error(f, 4)};
    if (paper_run) row.push_back(paper(name, &qe::paper::TableIRow::position_error_mm));
    row.push_back(metric(f.metrics.energy, 6));
    if (paper_run) row.push_back(paper(name, &qe::paper::TableIRow::energy));
    for (auto cell : {metric(f.metrics.max_overshoot_mm, 4), metric(f.metrics.settle_time_s, 4),
                      std::to_string(f.solver_failures), qe::Table::number(f.wall_time_s, 3)})
      row.push_back(std::move(cell));
    out.table.add_row(std::move(row));
    if (!f.message.empty()) out.notes.push_back(name + ": stopped: " + f.message);
    if (!f.last_solver_failure.empty()) out.notes.push_back(name + ": last solver failure: " + f.last_solver_failure);
    out.files.emplace_back("regulation_" + name + ".csv", f.series.to_csv());
    for (int i = 0; i < 3; ++i) plots[i].lines.push_back(line(name, std::string("\"t_s\":\"") + axes[i] + "_m\""));
    plots[3].lines.push_back(line(name, "\"t_s\":\"roll_deg\""));
    plots[4].lines.push_back(line(name, "\"t_s\":\"pitch_deg\""));
    plots[5].lines.push_back(line(name, "\"t_s\":\"input_norm\""));
    plots[6].lines.push_back(line(name, "\"x_m\":\"y_m\":\"z_m\""));
  }
  // Target lines on the position plots; start and target on the 3-D plot.
  for (int i = 0; i < 3; ++i)
    plots[i].lines.push_back({"", qe::Table::number(scenario.target.position_m(i), 17), "lines", "target", ""});
  const Eigen::Vector3d& start = scenario.initial.position_m;
  const Eigen::Vector3d& goal = scenario.target.position_m;
  plots[6].markers = {{"start", start.x(), start.y(), start.z()}, {"target", goal.x(), goal.y(), goal.z()}};
  out.plots = std::move(plots);
  out.notes.push_back(
      "position error: ||p(tf) - p_target||; energy: trapezoid integral of ||[T_B, tau_B]|| over [0, tf] "
      "(experiments/core/metrics.hpp); settle band 2 % of the start-target distance.");
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const qe::ExperimentSpec spec{"regulation",
                                "Paper Section 7.1 / Table I: PD, SMC, SDDRE, SDRE regulation to (-2, 3, 1.5) m",
                                qe::quarter_rate_quick, ""};
  return qe::run_experiment_main(argc, argv, spec, run, std::cout, std::cerr);
}
