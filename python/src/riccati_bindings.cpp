// qsddre._qsddre.riccati: finite-horizon solves, the CARE, the solver list.
// The checks are the library's (validate_problem, the registries), so a bad
// input gets the text the command-line tools print; the GIL is released
// while C++ solves.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <Eigen/Cholesky>
#include <optional>

#include "python/src/bindings.hpp"
#include "python/src/numpy_arrays.hpp"
#include "python/src/python_solver.hpp"
#include "python/src/riccati_names.hpp"
#include "solvers/riccati/care/care_condition.hpp"
#include "solvers/riccati/care/care_driver.hpp"
#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace py = pybind11;
namespace rc = qsddre::riccati;

namespace qsddre::python {
namespace {

py::dict status_entries(rc::RiccatiStatus status, const std::string& message) {
  py::dict d;
  d["status"] = std::string(rc::to_string(status));
  d["ok"] = status == rc::RiccatiStatus::Success;
  d["input_error"] = rc::is_input_status(status);
  d["message"] = message;
  return d;
}

/// A CARE kernel's status: its data were validated before it ran, so never an input error.
py::dict status_entries(rc::CareStatus status, const std::string& message) {
  py::dict d;
  d["status"] = std::string(rc::to_string(status));
  d["ok"] = status == rc::CareStatus::Success;
  d["input_error"] = false;
  d["message"] = message;
  return d;
}

rc::DynamicProblem problem_from(const py::handle& A, const py::handle& B, const py::handle& Q, const py::handle& R,
                                const py::handle& F) {
  rc::DynamicProblem p;
  p.A = matrix_argument(A, "A");
  p.B = matrix_argument(B, "B");
  p.Q = matrix_argument(Q, "Q");
  p.R = matrix_argument(R, "R");
  p.F = F.is_none() ? Eigen::MatrixXd::Zero(p.A.rows(), p.A.rows()) : matrix_argument(F, "F");
  return p;
}

py::dict solve(const py::handle& A, const py::handle& B, const py::handle& Q, const py::handle& R, const py::handle& F,
               std::optional<double> horizon_s, const std::string& solver_name, const py::dict& options) {
  const rc::RiccatiSolverOptions solver_options = solver_options_from_dict(options);
  std::unique_ptr<rc::DynamicRiccatiSolver> solver =
      rc::riccati_solver_registry().create<rc::DynamicRiccatiSolver>(solver_name, solver_options);
  if (!horizon_s && solver_name != "steady-state")
    throw std::invalid_argument("horizon is required for the finite-horizon solver '" + solver_name + "'");
  const rc::DynamicProblem problem = problem_from(A, B, Q, R, F);
  rc::RiccatiResult<Eigen::Dynamic> result;
  {
    py::gil_scoped_release release;
    result = solver->solve(problem, horizon_s.value_or(0.0));
  }
  py::dict report = status_entries(result.status, result.message);
  report["solver"] = std::string(solver->name());
  report["horizon_s"] = horizon_s.value_or(0.0);
  const rc::RiccatiDiagnostics& d = result.diagnostics;
  report["relative_residual"] = d.relative_residual;
  report["care_relative_residual"] = d.care_relative_residual;
  report["rcond_u11"] = d.rcond_u11;
  report["closed_loop_spectral_abscissa"] = d.closed_loop_spectral_abscissa;
  report["exponential_norm"] = d.exponential_norm;
  report["error_estimate"] = d.error_estimate;
  report["iterations"] = d.iterations;
  report["rhs_evaluations"] = d.rhs_evaluations;
  report["warm_started"] = d.warm_started;
  report["fell_back"] = d.fell_back;
  const rc::RiccatiCounters& c = solver->counters();
  report["counters"] = py::dict(py::arg("calls") = c.calls, py::arg("failures") = c.failures,
                                py::arg("warm_starts") = c.warm_starts, py::arg("fallbacks") = c.fallbacks);
  py::dict out;
  out["K"] = result.ok() ? py::cast(Eigen::MatrixXd(result.K)) : py::none();
  out["report"] = report;
  return out;
}

/// The root's condition number and forward error bound (CareConditionEstimator,
/// SB02QD's quantities), the fields every CARE report carries.
void add_condition(const rc::CareConditionReport& c, py::dict& report) {
  report["condition_number"] = 1.0 / c.reciprocal_condition;
  report["forward_error_bound"] = c.forward_error_bound;
  report["sep"] = c.sep;
}

void add_kernel_report(const rc::CareReport& r, py::dict& report) {
  report["relative_residual"] = r.relative_residual;
  report["rcond_u11"] = r.rcond_u11;
  report["decoupled_groups"] = r.decoupled_groups;
  report["repeated_groups"] = r.repeated_groups;
  report["closed_loop_spectral_abscissa"] = r.closed_loop_spectral_abscissa;
  report["iterations"] = r.iterations;
  report["refinement_steps"] = r.refinement_steps;
  report["fell_back"] = r.fell_back;
  report["warm_started"] = r.warm_started;
}

/// The CARE driver (auto | schur | pencil | sign): riccati_solve's CARE path.
/// Q and R need only be symmetric (R nonsingular); bad data come back as an
/// input-error report with the driver's message.
py::dict care_by_driver(const rc::DynamicProblem& problem, rc::CareAlgorithm method, rc::RootSign root,
                        Eigen::MatrixXd& X) {
  rc::CareDriverOptions options;
  options.algorithm = method;
  options.root = root;
  rc::CareSolution solution;
  std::string input_error;
  {
    py::gil_scoped_release release;
    try {
      rc::CareDriver driver;
      solution = driver.solve(problem.A, problem.B, problem.Q, problem.R, options);
    } catch (const std::invalid_argument& e) {
      input_error = e.what();
    }
  }
  if (!input_error.empty()) {  // the driver's data check: shapes, finite entries, symmetric Q and R
    py::dict report;
    report["status"] = "invalid-input";
    report["ok"] = false;
    report["input_error"] = true;
    report["message"] = input_error;
    return report;
  }
  py::dict report = status_entries(solution.report.status, solution.report.message);
  add_kernel_report(solution.report, report);
  add_condition(solution.condition, report);
  report["method"] = std::string(rc::to_string(solution.method));
  report["tried_both"] = solution.tried_both;
  report["rcond_r"] = solution.rcond_r;
  if (solution.ok()) X = solution.X;
  return report;
}

/// Newton-Kleinman from X0 (falls back to the Schur method), on a problem
/// validated like a finite-horizon one (R > 0, Q >= 0), with the root's
/// condition number and FERR estimated afterwards.
py::dict care_by_newton(const rc::DynamicProblem& problem, rc::RootSign root, const Eigen::MatrixXd& start,
                        Eigen::MatrixXd& X) {
  rc::RiccatiResult<Eigen::Dynamic> checked;
  if (!rc::validate_problem(problem, 0.0, checked)) return status_entries(checked.status, checked.message);
  if (start.rows() != X.rows() || start.cols() != X.cols())
    throw ArrayConversionError("X0: is " + std::to_string(start.rows()) + "x" + std::to_string(start.cols()) +
                               ", must be n x n (n = " + std::to_string(X.rows()) + " from A)");
  rc::CareOptions options;
  options.root = root;
  rc::CareReport r;
  rc::CareConditionReport condition;
  {
    py::gil_scoped_release release;
    const Eigen::MatrixXd S = problem.B * problem.R.llt().solve(problem.B.transpose());  // R > 0 checked above
    rc::CareSolver solver(problem.A.rows());
    r = solver.solve_newton(problem.A, S, problem.Q, start, options, X);
    if (r.ok()) condition = rc::CareConditionEstimator().estimate(problem.A, S, problem.Q, X);
  }
  py::dict report = status_entries(r.status, r.message);
  add_kernel_report(r, report);
  add_condition(condition, report);
  report["method"] = "newton";
  return report;
}

py::dict care(const py::handle& A, const py::handle& B, const py::handle& Q, const py::handle& R,
              const std::string& method, const std::string& root, const py::handle& X0) {
  const std::optional<rc::CareAlgorithm> algorithm = rc::care_algorithm_from_string(method);
  if (!algorithm && method != "newton")
    throw std::invalid_argument("method: unknown CARE method '" + method +
                                "'; valid choices: auto, newton, pencil, schur, sign");
  if (root != "stabilizing" && root != "anti-stabilizing")
    throw std::invalid_argument("root: unknown root '" + root + "'; valid choices: anti-stabilizing, stabilizing");
  if (method == "newton" && X0.is_none())
    throw std::invalid_argument("method 'newton' needs X0, a start whose closed loop A - S X0 has the requested sign");
  const rc::DynamicProblem problem = problem_from(A, B, Q, R, py::none());
  const rc::RootSign sign = root == "stabilizing" ? rc::RootSign::Stabilizing : rc::RootSign::AntiStabilizing;
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(problem.A.rows(), problem.A.rows());
  py::dict report = algorithm ? care_by_driver(problem, *algorithm, sign, X)
                              : care_by_newton(problem, sign, matrix_argument(X0, "X0"), X);
  report["requested_method"] = method;
  report["root"] = root;
  const bool ok = report["ok"].cast<bool>() && X.allFinite();
  return py::dict(py::arg("X") = ok ? py::cast(X) : py::none(), py::arg("report") = report);
}

py::list solvers() {
  // One registration serves every size (solvers/riccati/solver_registry.hpp),
  // so every registered solver can fly in the controller: "controller" is
  // true for each, kept so that callers checking it keep working.
  const auto& registry = rc::riccati_solver_registry();
  py::list out;
  for (const auto& name : registry.names())
    out.append(py::dict(py::arg("name") = name, py::arg("description") = registry.description(name),
                        py::arg("controller") = true));
  return out;
}

}  // namespace

void bind_riccati(py::module_& m) {
  m.def("solve", &solve, py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"), py::arg("F"), py::arg("horizon_s"),
        py::arg("solver"), py::arg("options"));
  m.def("care", &care, py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"), py::arg("method"), py::arg("root"),
        py::arg("X0"));
  m.def("solvers", &solvers);
  bind_python_solver(m);
}

}  // namespace qsddre::python
