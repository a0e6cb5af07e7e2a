// cobra: paper Section 7.2, Pugachev's Cobra in forward flight. The SDDRE
// (and SDRE) on the quaternion model fly to (5, 1, 1.25) m in tf = 10 s with
// theta_des = pi/2 on [1, 1.35] s in place of Eq. (26); PD and SMC fly the
// same manoeuvre on the Euler-angle model, which has a singularity at
// pitch = 90 deg. Thin: plumbing in experiments/core.
#include <iostream>

#include "experiments/core/experiment_cli.hpp"
#include "experiments/core/flight.hpp"
#include "experiments/core/paper_numbers.hpp"

namespace qe = qsddre::experiments;

namespace {

qe::PlotLine line(const std::string& controller, const std::string& columns, const std::string& title) {
  return {"cobra_" + controller + ".csv", columns, "lines", title, ""};
}

qe::ExperimentOutput run(const qe::Scenario& scenario, const qe::ExperimentOptions& options) {
  // The paper's number and figure numbers only beside a run of the paper's own scenario.
  const bool paper_run = options.paper_scenario;
  const auto fig = [&](const std::string& title, const std::string& figure) {
    return paper_run ? title + " (paper " + figure + ")" : title;
  };
  std::vector<std::string> columns = {"controller", "plant", "status", "stop_time_s", "position_error_mm"};
  if (paper_run) columns.push_back("paper_position_error_mm");
  for (const char* c : {"peak_pitch_deg", "min_altitude_m", "altitude_loss_m", "peak_thrust_n", "peak_torque_nm",
                        "solver_failures", "wall_time_s"})
    columns.push_back(c);
  qe::Table table(columns);
  qe::ExperimentOutput out(table);
  const std::string primary = scenario.controllers.front();
  std::vector<qe::Plot> plots;
  plots.push_back({"position.png",
                   fig("position, " + primary, "Fig. 10"),
                   "t (s)",
                   "position (m)",
                   "",
                   false,
                   false,
                   {line(primary, "\"t_s\":\"x_m\"", "x"), line(primary, "\"t_s\":\"y_m\"", "y"),
                    line(primary, "\"t_s\":\"z_m\"", "z")}});
  plots.push_back({"euler_angles.png",
                   fig("Euler angles, " + primary, "Fig. 11"),
                   "t (s)",
                   "angle (deg)",
                   "",
                   false,
                   false,
                   {line(primary, "\"t_s\":\"roll_deg\"", "roll"),
                    line(primary, "\"t_s\":\"pitch_deg\"", "pitch (asin, Eq. 5 inverse)"),
                    line(primary, "\"t_s\":\"yaw_deg\"", "yaw"),
                    line(primary, "\"t_s\":\"pitch_heading_deg\"", "pitch in heading plane (atan2)")}});
  plots.push_back({"quaternion.png",
                   fig("quaternion, " + primary, "Fig. 13"),
                   "t (s)",
                   "component (unit quaternion, dimensionless)",
                   "",
                   false,
                   false,
                   {line(primary, "\"t_s\":\"qw\"", "q0"), line(primary, "\"t_s\":\"qx\"", "q1"),
                    line(primary, "\"t_s\":\"qy\"", "q2"), line(primary, "\"t_s\":\"qz\"", "q3")}});
  qe::Plot trajectory{"trajectory_3d.png",
                      fig("Cobra trajectory with body z axis markers", "Fig. 12"),
                      "x (m)",
                      "y (m)",
                      "z (m)",
                      true,
                      false,
                      {}};
  qe::Plot altitude{"altitude.png", "altitude of every controller", "t (s)", "z (m)", "", false, false, {}};
  qe::Plot pitch{
      "pitch_all.png", "pitch in the heading plane, every controller", "t (s)", "pitch (deg)", "", false, false, {}};
  qe::Plot thrust{"thrust.png", fig("thrust", "Fig. 14"), "t (s)", "T_B (N)", "", false, false, {}};
  plots.push_back(
      {"torques.png",
       fig("torques, " + primary, "Fig. 15"),
       "t (s)",
       "torque (N m)",
       "",
       false,
       false,
       {line(primary, "\"t_s\":\"torque_x_nm\"", "tau_x"), line(primary, "\"t_s\":\"torque_y_nm\"", "tau_y"),
        line(primary, "\"t_s\":\"torque_z_nm\"", "tau_z")}});
  for (const auto& name : scenario.controllers) {
    const qe::FlightOutcome f = qe::fly(scenario, name);
    const auto& m = f.metrics;
    const auto metric = [&](double value) { return qe::reported_metric(f, value, 4); };
    std::vector<std::string> row = {name, f.plant == qsddre::control::PlantKind::Quaternion ? "quaternion" : "euler",
                                    qe::reported_status(f), qe::Table::number(f.stop_time_s, 4),
                                    qe::reported_position_error(f, 4)};
    if (paper_run) row.push_back(name == "sddre" ? qe::Table::number(qe::paper::kCobraSddrePositionErrorMm, 3) : "");
    for (auto cell :
         {metric(m.peak_pitch_deg), metric(m.min_altitude_m), metric(m.altitude_loss_m), metric(m.peak_thrust_n),
          metric(m.peak_torque_nm), std::to_string(f.solver_failures), qe::Table::number(f.wall_time_s, 3)})
      row.push_back(std::move(cell));
    out.table.add_row(std::move(row));
    if (!f.message.empty()) out.notes.push_back(name + ": stopped: " + f.message);
    if (!f.last_solver_failure.empty()) out.notes.push_back(name + ": last solver failure: " + f.last_solver_failure);
    out.files.emplace_back("cobra_" + name + ".csv", f.series.to_csv());
    trajectory.lines.push_back(line(name, "\"x_m\":\"y_m\":\"z_m\"", name));
    altitude.lines.push_back(line(name, "\"t_s\":\"z_m\"", name));
    pitch.lines.push_back(line(name, "\"t_s\":\"pitch_heading_deg\"", name));
    thrust.lines.push_back(line(name, "\"t_s\":\"thrust_n\"", name));
  }
  // Attitude markers: the body z (thrust) axis, 0.4 m long, every 0.1 s of the primary flight.
  trajectory.lines.push_back(
      {"cobra_" + primary + ".csv",
       "\"x_m\":\"y_m\":\"z_m\":(0.4*column(\"body_z_x\")):(0.4*column(\"body_z_y\")):(0.4*column(\"body_z_z\"))",
       "vectors", primary + " body z axis", "10"});
  const Eigen::Vector3d& start = scenario.initial.position_m;
  const Eigen::Vector3d& goal = scenario.target.position_m;
  trajectory.markers = {{"start", start.x(), start.y(), start.z()}, {"target", goal.x(), goal.y(), goal.z()}};
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    plots[0].lines.push_back({"", qe::Table::number(goal(i), 17), "lines", std::string("target ") + axes[i], ""});
  altitude.lines.push_back({"", qe::Table::number(goal.z(), 17), "lines", "target z", ""});
  plots.push_back(std::move(trajectory));
  plots.push_back(std::move(altitude));
  plots.push_back(std::move(pitch));
  plots.push_back(std::move(thrust));
  out.plots = std::move(plots);
  out.notes.push_back(
      "peak_pitch_deg: largest |atan2(-x_b . e3, x_b . h)| (body x axis in the heading plane; can exceed "
      "90 deg); altitude_loss_m: largest drop of z below its running maximum.");
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const qe::ExperimentSpec spec{"cobra",
                                "Paper Section 7.2: Pugachev's Cobra, SDDRE on quaternions vs PD/SMC on Euler angles",
                                qe::quarter_rate_quick, ""};
  return qe::run_experiment_main(argc, argv, spec, run, std::cout, std::cerr);
}
