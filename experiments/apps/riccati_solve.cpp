// riccati_solve: one finite-horizon Riccati solve from matrix files.
//
//   riccati_solve --solver NAME --A a.txt --B b.txt --Q q.txt --R r.txt
//                 [--F f.txt] [--horizon SECONDS] [--out k.txt]
//                 [--root stabilizing|anti-stabilizing]
//
// Reads the plain-text format of numpy.savetxt / Octave `save -ascii`
// (experiments/core/matrix_file.hpp), prints K (%.17g, same format) to stdout
// or writes it atomically to --out, and the status and diagnostics to stderr.
// Exit codes: 0 success; 1 a numerical failure status of the solver; 2
// unusable input (missing or malformed file, wrong shapes, non-finite or
// indefinite weights, unknown solver, missing --horizon, bad options).
// Choices: F defaults to zeros (the cost has no terminal term); --horizon is
// required except for steady-state (whose K does not depend on it);
// --root selects the CARE root, which needs the CARE solver
// (solvers/riccati/care.hpp) wired in here: until then it is an error (2).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>

#include "experiments/core/matrix_file.hpp"
#include "experiments/core/output_files.hpp"
#include "solvers/riccati/finite_horizon_solver.hpp"

namespace {

namespace rc = qsddre::riccati;
namespace ex = qsddre::experiments;

constexpr int kSuccess = 0;
constexpr int kNumericalFailure = 1;
constexpr int kUnusableInput = 2;

// Statuses that describe the input rather than the numerics.
bool is_input_status(rc::RiccatiStatus s) {
  using S = rc::RiccatiStatus;
  return s == S::NonFiniteInput || s == S::DimensionMismatch || s == S::RNotPositiveDefinite ||
         s == S::QNotSymmetricPsd || s == S::FNotSymmetricPsd || s == S::NegativeHorizon;
}

void print_diagnostics(const rc::RiccatiDiagnostics& d) {
  auto line = [](const char* name, double value) {
    if (value == value) std::fprintf(stderr, "%s: %.6g\n", name, value);  // skip NaN = not applicable
  };
  line("relative_residual", d.relative_residual);
  line("care_relative_residual", d.care_relative_residual);
  line("rcond_u11", d.rcond_u11);
  line("closed_loop_spectral_abscissa", d.closed_loop_spectral_abscissa);
  line("exponential_norm", d.exponential_norm);
  line("error_estimate", d.error_estimate);
  std::fprintf(stderr, "iterations: %d\nrhs_evaluations: %ld\n", d.iterations, d.rhs_evaluations);
}

}  // namespace

int main(int argc, char** argv) {
  auto& registry = rc::riccati_solver_registry<Eigen::Dynamic, Eigen::Dynamic>();
  CLI::App app{"Solves the differential Riccati equation -dK/dt = Q + K A + A^T K - K B R^-1 B^T K, K(tf) = F "
               "(paper Eq. 15) for K(tf - horizon). Matrices are plain text (numpy.savetxt / Octave save -ascii). "
               "Exit 0 success, 1 numerical failure, 2 unusable input."};
  std::string solver_name, a_path, b_path, q_path, r_path, f_path, out_path, root;
  std::optional<double> horizon_s;
  app.add_option("--solver", solver_name, "registered solver: " + registry.joined_names())->required();
  app.add_option("--A", a_path, "state matrix A (n x n)")->required();
  app.add_option("--B", b_path, "input matrix B (n x m)")->required();
  app.add_option("--Q", q_path, "state weight Q (n x n, symmetric PSD)")->required();
  app.add_option("--R", r_path, "input weight R (m x m, symmetric PD)")->required();
  app.add_option("--F", f_path, "terminal weight F = K(tf) (n x n, symmetric PSD; default zeros)");
  app.add_option("--horizon", horizon_s, "tf - t in seconds (required except for steady-state)");
  app.add_option("--out", out_path, "write K here (atomically) instead of stdout");
  app.add_option("--root", root, "CARE root: stabilizing|anti-stabilizing")
      ->check(CLI::IsMember({"stabilizing", "anti-stabilizing"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kUnusableInput;
  }

  std::unique_ptr<rc::DynamicRiccatiSolver> solver;
  try {
    solver = registry.create(solver_name);
  } catch (const qsddre::UnknownNameError& e) {
    std::fprintf(stderr, "riccati_solve: %s\n", e.what());
    return kUnusableInput;
  }
  if (!root.empty()) {
    std::fprintf(stderr,
                 "riccati_solve: --root %s needs the CARE solver (solvers/riccati/care.hpp), which this build does "
                 "not provide yet\n",
                 root.c_str());
    return kUnusableInput;
  }
  if (!horizon_s && solver_name != "steady-state") {
    std::fprintf(stderr, "riccati_solve: --horizon is required for the finite-horizon solver '%s'\n",
                 solver_name.c_str());
    return kUnusableInput;
  }

  rc::DynamicProblem problem;
  try {
    problem.A = ex::read_matrix_file(a_path);
    problem.B = ex::read_matrix_file(b_path);
    problem.Q = ex::read_matrix_file(q_path);
    problem.R = ex::read_matrix_file(r_path);
    problem.F = f_path.empty() ? Eigen::MatrixXd::Zero(problem.A.rows(), problem.A.rows())
                               : ex::read_matrix_file(f_path);
  } catch (const ex::MatrixFileError& e) {
    std::fprintf(stderr, "riccati_solve: %s\n", e.what());
    return kUnusableInput;
  }

  const auto result = solver->solve(problem, horizon_s.value_or(0.0));
  std::fprintf(stderr, "solver: %s\nstatus: %s\n", std::string(solver->name()).c_str(),
               std::string(rc::to_string(result.status)).c_str());
  if (!result.message.empty()) std::fprintf(stderr, "message: %s\n", result.message.c_str());
  print_diagnostics(result.diagnostics);
  if (!result.ok()) return is_input_status(result.status) ? kUnusableInput : kNumericalFailure;

  const std::string text = ex::format_matrix(result.K);
  if (out_path.empty()) {
    std::fputs(text.c_str(), stdout);
  } else {
    try {
      ex::write_file_atomically(out_path, text);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "riccati_solve: %s\n", e.what());
      return kUnusableInput;
    }
  }
  return kSuccess;
}
