// regulation: paper Section 7.1 / Table I. PD and SMC on the Euler-angle
// model, SDDRE (and the SDRE baseline) on the quaternion model, from rest at
// the origin to (-2, 3, 1.5) m in tf = 10 s. Thin: the plumbing is in
// experiments/core (experiment_cli, flight, metrics, plots).
#include <iostream>
#include <map>

#include "experiments/core/experiment_cli.hpp"
#include "experiments/core/flight.hpp"

namespace qe = qsddre::experiments;

namespace {

struct PaperRow {
  double position_error_mm;
  double energy;
};
// Table I of the paper.
const std::map<std::string, PaperRow> kPaper = {
    {"pd", {35.99, 46.3504}}, {"smc", {12.26, 46.4512}}, {"sddre", {4.69, 46.3102}}};

std::string paper(const std::string& controller, double PaperRow::*field) {
  const auto it = kPaper.find(controller);
  return it == kPaper.end() ? "" : qe::Table::number(it->second.*field, 6);
}

qe::PlotLine line(const std::string& controller, const std::string& columns) {
  return {"regulation_" + controller + ".csv", columns, "lines", controller, ""};
}

qe::ExperimentOutput run(const qe::Scenario& scenario, const qe::ExperimentOptions&) {
  qe::Table table({"controller", "plant", "status", "position_error_mm", "paper_position_error_mm", "energy",
                   "paper_energy", "max_overshoot_mm", "settle_time_s", "solver_failures", "wall_time_s"});
  qe::ExperimentOutput out(table);
  std::vector<qe::Plot> plots(7);
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    plots[i] = {std::string("position_") + axes[i] + ".png",
                std::string(axes[i]) + "-axis regulation (paper Figs. 2-4)",
                "t (s)",
                std::string(axes[i]) + " (m)",
                "",
                false,
                false,
                {}};
  plots[3] = {"roll.png", "roll angle (paper Fig. 5)", "t (s)", "roll (deg)", "", false, false, {}};
  plots[4] = {"pitch.png", "pitch angle (paper Fig. 6)", "t (s)", "pitch (deg)", "", false, false, {}};
  plots[5] = {"input_norm.png", "input norm ||[T_B, tau_B]|| (paper Fig. 7)", "t (s)", "norm", "", false, false, {}};
  plots[6] = {"trajectory_3d.png", "trajectories (paper Fig. 8)", "x (m)", "y (m)", "z (m)", true, false, {}};
  for (const auto& name : scenario.controllers) {
    const qe::FlightOutcome f = qe::fly(scenario, name);
    out.table.add_row({name, f.plant == qsddre::control::PlantKind::Quaternion ? "quaternion" : "euler",
                       std::string(qe::to_string(f.status)), qe::Table::number(f.metrics.position_error_mm, 4),
                       paper(name, &PaperRow::position_error_mm), qe::Table::number(f.metrics.energy, 6),
                       paper(name, &PaperRow::energy), qe::Table::number(f.metrics.max_overshoot_mm, 4),
                       qe::Table::number(f.metrics.settle_time_s, 4), std::to_string(f.solver_failures),
                       qe::Table::number(f.wall_time_s, 3)});
    if (!f.message.empty()) out.notes.push_back(name + ": stopped: " + f.message);
    if (!f.last_solver_failure.empty()) out.notes.push_back(name + ": last solver failure: " + f.last_solver_failure);
    out.files.emplace_back("regulation_" + name + ".csv", f.series.to_csv());
    for (int i = 0; i < 3; ++i) plots[i].lines.push_back(line(name, std::string("\"t_s\":\"") + axes[i] + "_m\""));
    plots[3].lines.push_back(line(name, "\"t_s\":\"roll_deg\""));
    plots[4].lines.push_back(line(name, "\"t_s\":\"pitch_deg\""));
    plots[5].lines.push_back(line(name, "\"t_s\":\"input_norm\""));
    plots[6].lines.push_back(line(name, "\"x_m\":\"y_m\":\"z_m\""));
  }
  out.plots = std::move(plots);
  out.notes.push_back(
      "position error: ||p(tf) - p_target||; energy: trapezoid integral of ||[T_B, tau_B]|| over [0, tf] "
      "(experiments/core/metrics.hpp); settle band 2 % of the start-target distance.");
  return out;
}

void make_quick(qe::Scenario& s) {
  s.control_rate_hz = 250.0;  // 4 ms control steps: same dynamics, a quarter of the work
  s.log_rate_hz = 50.0;
}

}  // namespace

int main(int argc, char** argv) {
  const qe::ExperimentSpec spec{
      "regulation", "Paper Section 7.1 / Table I: PD, SMC, SDDRE, SDRE regulation to (-2, 3, 1.5) m", make_quick, ""};
  return qe::run_experiment_main(argc, argv, spec, run, std::cout, std::cerr);
}
