#pragma once
// Riccati solvers written in Python, flown by the C++ code.
//
// A Python class subclasses qsddre.riccati.Solver (PythonSolverInterface
// below, with a pybind11 trampoline) and implements
//     solve(self, A, B, Q, R, F, horizon_s) -> K      (numpy in, numpy out)
// register_python_solver() adds a factory of such objects to the Riccati
// solver registry (solvers/riccati/solver_registry.hpp) as a dynamic-size
// solver: riccati_solve-style calls and the riccati_accuracy study use it as
// is, and the SDDRE controller's 6 x 3 subsystems get it through
// riccati::DynamicSizeAdapter like any dynamic-size solver. PythonRiccatiSolver
// takes the GIL (the C++ loop runs with it released), calls the Python method,
// and copies K back (checked by the library like any solver's K: finite,
// symmetric, PSD).
//
// A Python solver reports a failure by raising qsddre.riccati.SolverFailure
// (status name, message): the adapter turns it into that status, so the
// controller's failure policy applies. Any other Python exception propagates
// out of the C++ call that asked for the solve (riccati.solve, fly) unchanged.

#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>

namespace qsddre::python {

class PythonSolverInterface {
 public:
  virtual ~PythonSolverInterface() = default;
  /// K(tf - horizon_s) of the problem, any object numpy converts to n x n.
  virtual pybind11::object solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                 const Eigen::MatrixXd& R, const Eigen::MatrixXd& F, double horizon_s) = 0;
  /// Forgets warm-start state (default: nothing to forget).
  virtual void reset() {}
};

/// Adds name to the Riccati solver registry (every size); factory() must
/// return a PythonSolverInterface instance. Throws std::invalid_argument when
/// the name is taken (the registry is not changed then).
void register_python_solver(const std::string& name, const std::string& description, pybind11::object factory);

/// Binds Solver, register_solver and SolverFailure's handling into m.
void bind_python_solver(pybind11::module_& m);

}  // namespace qsddre::python
