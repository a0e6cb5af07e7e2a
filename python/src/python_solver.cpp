// Riccati solvers written in Python (python_solver.hpp).
#include "python/src/python_solver.hpp"

#include <pybind11/eigen.h>

#include <memory>
#include <stdexcept>

#include "python/src/numpy_arrays.hpp"
#include "python/src/riccati_names.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace py = pybind11;

namespace qsddre::python {
namespace {

class PythonSolverTrampoline : public PythonSolverInterface {
 public:
  py::object solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                   const Eigen::MatrixXd& R, const Eigen::MatrixXd& F, double horizon_s) override {
    PYBIND11_OVERRIDE_PURE(py::object, PythonSolverInterface, solve, A, B, Q, R, F, horizon_s);
  }
  void reset() override { PYBIND11_OVERRIDE(void, PythonSolverInterface, reset, ); }
};

class PythonRiccatiSolver final : public riccati::DynamicRiccatiSolver {
 public:
  /// Called with the GIL held.
  PythonRiccatiSolver(std::string name, py::object instance)
      : name_(std::move(name)), instance_(std::move(instance)), solver_(instance_.cast<PythonSolverInterface*>()) {}
  ~PythonRiccatiSolver() override {
    // Destroyed by C++ code that may run without the GIL (the controller
    // inside fly()): the last reference to a Python object is dropped under it.
    py::gil_scoped_acquire gil;
    instance_ = py::object();
  }
  [[nodiscard]] std::string_view name() const override { return name_; }
  void reset() override {
    py::gil_scoped_acquire gil;
    solver_->reset();
  }

 protected:
  void do_solve(const Problem& problem, double horizon_s, Result& result) override {
    const Eigen::Index n = problem.A.rows();
    py::gil_scoped_acquire gil;
    py::object K;
    try {
      K = solver_->solve(problem.A, problem.B, problem.Q, problem.R, problem.F, horizon_s);
    } catch (py::error_already_set& e) {
      if (!e.matches(py::module_::import("qsddre._errors").attr("SolverFailure"))) throw;
      result.status =
          riccati_status_from_name(py::str(e.value().attr("status")).cast<std::string>(), "SolverFailure.status");
      if (result.status == riccati::RiccatiStatus::Success)
        throw std::invalid_argument("SolverFailure.status must name a failure, not 'success'");
      result.message = name_ + ": " + py::str(e.value().attr("message")).cast<std::string>();
      return;
    }
    const Eigen::MatrixXd value = matrix_argument(K, "K returned by Python solver '" + name_ + "'");
    if (value.rows() != n || value.cols() != n)
      throw ArrayConversionError("K returned by Python solver '" + name_ + "': is " + std::to_string(value.rows()) +
                                 "x" + std::to_string(value.cols()) + ", must be " + std::to_string(n) + "x" +
                                 std::to_string(n) + " (n x n, n from A)");
    result.K = value;
    result.status = riccati::RiccatiStatus::Success;
  }

 private:
  std::string name_;
  py::object instance_;
  PythonSolverInterface* solver_;
};

riccati::RiccatiSolverRegistry::Factory<riccati::DynamicRiccatiSolver> factory_for(const std::string& name,
                                                                                   const py::object* python_factory) {
  return
      [name, python_factory](const riccati::RiccatiSolverOptions&) -> std::unique_ptr<riccati::DynamicRiccatiSolver> {
        py::gil_scoped_acquire gil;
        py::object instance = (*python_factory)();
        if (!py::isinstance<PythonSolverInterface>(instance))
          throw std::invalid_argument("the factory of Python solver '" + name +
                                      "' must return a qsddre.riccati.Solver, got " +
                                      py::str(py::type::handle_of(instance).attr("__name__")).cast<std::string>());
        return std::make_unique<PythonRiccatiSolver>(name, std::move(instance));
      };
}

}  // namespace

void register_python_solver(const std::string& name, const std::string& description, py::object factory) {
  auto& registry = riccati::riccati_solver_registry();
  if (registry.contains(name)) throw std::invalid_argument(registry.kind() + " '" + name + "' is already registered");
  if (!PyCallable_Check(factory.ptr())) throw std::invalid_argument("register_solver: factory must be callable");
  // The registries are C++ statics that outlive the interpreter: the factory
  // is kept by a reference that is never dropped (dropping it after Python
  // has shut down would crash at exit).
  const auto* kept = new py::object(std::move(factory));
  // One dynamic-size registration: the SDDRE loop's 6 x 3 subsystems get it
  // through riccati::DynamicSizeAdapter, as any dynamic-size solver.
  registry.add(name, description, factory_for(name, kept));
}

void bind_python_solver(py::module_& m) {
  py::class_<PythonSolverInterface, PythonSolverTrampoline>(m, "Solver", R"doc(
Base class of Riccati solvers written in Python. Override
solve(self, A, B, Q, R, F, horizon_s) -> K (n x n) and optionally reset(self).
Raise qsddre.riccati.SolverFailure(status, message) to report a failure status.
Register with qsddre.riccati.register_solver(name, description, factory).)doc")
      .def(py::init<>())
      .def("solve", &PythonSolverInterface::solve, py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"), py::arg("F"),
           py::arg("horizon_s"))
      .def("reset", &PythonSolverInterface::reset);
  m.def("register_solver", &register_python_solver, py::arg("name"), py::arg("description"), py::arg("factory"),
        "Adds a Python solver factory to the Riccati solver registry (every size, the controller's 6 x 3 included).");
}

}  // namespace qsddre::python
