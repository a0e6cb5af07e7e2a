#pragma once
// Riccati solvers written in Python, flown by the C++ code.
//
// A Python class subclasses qsddre.riccati.Solver (PythonSolverInterface
// below, with a pybind11 trampoline) and implements
//     solve(self, A, B, Q, R, F, horizon_s) -> K      (numpy in, numpy out)
// register_python_solver() adds a factory of such objects to BOTH solver
// registries: the dynamic-size one (riccati_solve-style calls, the
// riccati_accuracy study) and the fixed 6 x 3 one that the SDDRE controller
// creates its subsystem solvers from. One registration serves both sizes
// through PythonRiccatiSolver<N, M>, an adapter from the fixed- or
// dynamic-size interface to the Python object: it copies the problem into
// dynamic matrices, takes the GIL (the C++ loop runs with it released),
// calls the Python method, and copies K back (checked by the library like
// any solver's K: finite, symmetric, PSD).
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

/// Adds name to the dynamic-size and the 6 x 3 solver registries; factory()
/// must return a PythonSolverInterface instance. Throws std::invalid_argument
/// when the name is taken in either registry (neither is changed then).
void register_python_solver(const std::string& name, const std::string& description, pybind11::object factory);

/// Binds Solver, register_solver and SolverFailure's handling into m.
void bind_python_solver(pybind11::module_& m);

}  // namespace qsddre::python
