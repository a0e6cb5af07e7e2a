// qsddre._qsddre.experiments: a closed-loop flight of a scenario (file or the
// same keys as a dict) and the Riccati accuracy study's table for chosen
// solvers. Scenarios go through the library's parser and name checks, so a
// bad one raises InputError with the text the experiment binaries print.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

#include "experiments/core/flight.hpp"
#include "experiments/study/riccati_accuracy.hpp"
#include "python/src/bindings.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace py = pybind11;
namespace qe = qsddre::experiments;

namespace qsddre::python {
namespace {

/// A path (str or os.PathLike) is loaded; a dict is the scenario JSON's keys.
qe::Scenario scenario_from(const py::handle& scenario) {
  if (py::isinstance<py::dict>(scenario)) {
    const std::string text = py::module_::import("json").attr("dumps")(scenario).cast<std::string>();
    return qe::parse_scenario(text, "dict");
  }
  const std::string path = py::str(py::module_::import("os").attr("fspath")(scenario)).cast<std::string>();
  return qe::load_scenario(path);
}

py::dict metrics_dict(const qe::FlightMetrics& m) {
  py::dict d;
  d["position_error_mm"] = m.position_error_mm;
  d["energy"] = m.energy;
  d["max_overshoot_mm"] = m.max_overshoot_mm;
  d["settle_time_s"] = m.settle_time_s;
  d["peak_pitch_deg"] = m.peak_pitch_deg;
  d["min_altitude_m"] = m.min_altitude_m;
  d["altitude_loss_m"] = m.altitude_loss_m;
  d["peak_thrust_n"] = m.peak_thrust_n;
  d["peak_torque_nm"] = m.peak_torque_nm;
  return d;
}

py::dict fly(const py::handle& scenario_argument, const std::string& controller,
             const std::optional<std::string>& solver, const std::optional<std::string>& translation_solver,
             const std::optional<std::string>& orientation_solver, const std::optional<std::string>& integrator,
             bool csv) {
  qe::Scenario scenario = scenario_from(scenario_argument);
  if (solver) scenario.controller.sddre.translation_solver = scenario.controller.sddre.orientation_solver = *solver;
  if (translation_solver) scenario.controller.sddre.translation_solver = *translation_solver;
  if (orientation_solver) scenario.controller.sddre.orientation_solver = *orientation_solver;
  if (integrator) scenario.integrator = *integrator;
  scenario.controllers = {controller};
  qe::validate_names(scenario, "fly()");
  qe::FlightOutcome outcome;
  {
    py::gil_scoped_release release;
    outcome = qe::fly(scenario, controller);
  }
  py::dict columns;
  const qe::TimeSeries& series = outcome.series;
  const std::size_t rows = series.row_count(), width = series.columns().size();
  for (std::size_t c = 0; c < width; ++c) {
    py::array_t<double> column(static_cast<py::ssize_t>(rows));
    auto view = column.mutable_unchecked<1>();
    for (std::size_t r = 0; r < rows; ++r) view(static_cast<py::ssize_t>(r)) = series.value(r, c);
    columns[py::str(series.columns()[c])] = column;
  }
  py::dict out;
  out["controller"] = outcome.controller;
  out["plant"] = outcome.plant == control::PlantKind::Quaternion ? "quaternion" : "euler";
  out["status"] = std::string(qe::to_string(outcome.status));
  out["message"] = outcome.message;
  out["stop_time_s"] = outcome.stop_time_s;
  out["metrics"] = metrics_dict(outcome.metrics);
  out["wall_time_s"] = outcome.wall_time_s;
  out["solver_failures"] = outcome.solver_failures;
  out["solver_warm_starts"] = outcome.solver_warm_starts;
  out["solver_fallbacks"] = outcome.solver_fallbacks;
  out["longest_solver_failure_streak"] = outcome.longest_solver_failure_streak;
  out["last_solver_failure"] = outcome.last_solver_failure;
  out["control_steps"] = outcome.counters.control_steps;
  out["columns"] = columns;
  out["csv"] = csv ? py::cast(series.to_csv()) : py::none();
  return out;
}

py::dict riccati_accuracy(const std::vector<std::string>& solvers, bool quick) {
  const auto& registry = riccati::riccati_solver_registry();
  for (const auto& name : solvers) (void)registry.description(name);  // UnknownNameError naming the valid ones
  std::vector<qe::AccuracyRow> rows;
  std::vector<qe::AccuracySummary> summary;
  {
    py::gil_scoped_release release;
    const auto problems = qe::accuracy_problem_set(quick);
    rows = qe::run_accuracy_study(problems, solvers, qe::log_horizon_grid(quick ? 1 : 3));
    summary = qe::summarise_accuracy(rows);
  }
  py::list row_list;
  for (const auto& r : rows)
    row_list.append(py::dict(
        py::arg("solver") = r.solver, py::arg("problem") = r.problem, py::arg("horizon_s") = r.horizon_s,
        py::arg("relative_error") = r.relative_error, py::arg("status") = r.status, py::arg("symmetric") = r.symmetric,
        py::arg("positive_definite") = r.positive_definite, py::arg("solve_time_s") = r.solve_time_s));
  py::dict out;
  out["rows"] = row_list;
  out["summary_markdown"] = qe::accuracy_summary_table(summary).markdown();
  out["table_csv"] = qe::accuracy_table(rows).csv();
  return out;
}

}  // namespace

void bind_experiments(py::module_& m) {
  m.def("fly", &fly, py::arg("scenario"), py::arg("controller"), py::arg("solver"), py::arg("translation_solver"),
        py::arg("orientation_solver"), py::arg("integrator"), py::arg("csv"));
  m.def("riccati_accuracy", &riccati_accuracy, py::arg("solvers"), py::arg("quick"));
  m.def("builtin_scenario_directory", [] { return qe::builtin_scenario_directory().string(); });
}

}  // namespace qsddre::python
