// riccati_solve: one finite-horizon Riccati solve, or one CARE, from matrix files.
//
//   riccati_solve --solver NAME --A a.txt --B b.txt --Q q.txt --R r.txt
//                 [--F f.txt] [--horizon SECONDS] [--out k.txt]
//                 [--root stabilizing|anti-stabilizing] [--method auto|schur|pencil|sign]
//
// Reads the plain-text format of numpy.savetxt / Octave `save -ascii`
// (experiments/core/matrix_file.hpp), prints K (%.17g, same format) to stdout
// or writes it atomically to --out, and the status and diagnostics to stderr.
// Exit codes: 0 success; 1 a numerical failure status of the solver; 2
// unusable input (missing or malformed file, wrong shapes, non-finite or
// (for the finite-horizon solvers) indefinite weights, unknown solver, missing
// --horizon, bad options).
// Choices: F defaults to zeros (the cost has no terminal term); --horizon is
// required except for steady-state (whose K does not depend on it).
// With --solver steady-state and no --F the tool is a plain CARE solver
// A^T X + X A - X B R^-1 B^T X + Q = 0 (paper Eq. 16), by the CARE driver of
// solvers/riccati/care/care_driver.hpp: --root picks the stabilising (default)
// or anti-stabilising root, --method the method (auto: Hamiltonian Schur when
// R is well conditioned, the extended-pencil QZ method otherwise), and the
// report adds the method used, the condition number and the forward error
// bound (FERR), which decides success. Q and R need only be symmetric there
// (R nonsingular): an indefinite Q is a CARE like any other.
// Every flag and file is checked before any solve: a bad one names
// the flag or the file (and its line or shape) and exits 2, writing nothing.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "experiments/core/command_line.hpp"
#include "experiments/core/matrix_file.hpp"
#include "experiments/core/output_files.hpp"
#include "experiments/core/plugin_arguments.hpp"
#include "solvers/riccati/care/care_driver.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/kernel_status.hpp"
#include "solvers/riccati/solver_options.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace {

namespace rc = qsddre::riccati;
namespace ex = qsddre::experiments;

constexpr int kSuccess = 0;
constexpr int kNumericalFailure = 1;
constexpr int kUnusableInput = ex::kExitBadInput;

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

struct MatrixPaths {
  std::string A, B, Q, R, F;
};

/// Throws MatrixFileError naming the file when `m` is not rows x cols.
void require_shape(const Eigen::MatrixXd& m, const std::string& path, const char* name, Eigen::Index rows,
                   Eigen::Index cols, const std::string& why) {
  if (m.rows() == rows && m.cols() == cols) return;
  throw ex::MatrixFileError(path + ": " + name + " is " + std::to_string(m.rows()) + "x" + std::to_string(m.cols()) +
                            ", must be " + std::to_string(rows) + "x" + std::to_string(cols) + " (" + why + ")");
}

/// Reads every file and checks the shapes against A (n x n) and B (n x m).
rc::DynamicProblem read_problem(const MatrixPaths& paths) {
  rc::DynamicProblem p;
  p.A = ex::read_matrix_file(paths.A);
  const Eigen::Index n = p.A.rows();
  require_shape(p.A, paths.A, "A", n, n, "A is the n x n state matrix");
  p.B = ex::read_matrix_file(paths.B);
  const std::string n_text = "n = " + std::to_string(n) + " from " + paths.A;
  if (p.B.rows() != n) require_shape(p.B, paths.B, "B", n, p.B.cols(), "B is n x m, " + n_text);
  const Eigen::Index m = p.B.cols();
  p.Q = ex::read_matrix_file(paths.Q);
  require_shape(p.Q, paths.Q, "Q", n, n, "Q is n x n, " + n_text);
  p.R = ex::read_matrix_file(paths.R);
  require_shape(p.R, paths.R, "R", m, m, "R is m x m, m = " + std::to_string(m) + " from " + paths.B);
  if (paths.F.empty()) {
    p.F = Eigen::MatrixXd::Zero(n, n);
  } else {
    p.F = ex::read_matrix_file(paths.F);
    require_shape(p.F, paths.F, "F", n, n, "F is n x n, " + n_text);
  }
  return p;
}

/// The CARE path (steady-state, no --F): the driver's root, method, condition and FERR.
int solve_care(const rc::DynamicProblem& p, rc::RootSign root, rc::CareAlgorithm method, Eigen::MatrixXd& X) {
  rc::CareDriverOptions options;
  options.root = root;
  options.algorithm = method;
  rc::CareDriver driver;
  const rc::CareSolution solution = driver.solve(p.A, p.B, p.Q, p.R, options);  // throws on bad data
  const rc::CareReport& report = solution.report;
  std::fprintf(stderr, "solver: care-%s (%s root)\nstatus: %s\n", std::string(rc::to_string(solution.method)).c_str(),
               root == rc::RootSign::Stabilizing ? "stabilizing" : "anti-stabilizing",
               std::string(rc::to_string(report.status)).c_str());
  if (!report.message.empty()) std::fprintf(stderr, "message: %s\n", report.message.c_str());
  std::fprintf(stderr, "method: %s (requested %s%s)\n", std::string(rc::to_string(solution.method)).c_str(),
               std::string(rc::to_string(method)).c_str(), solution.tried_both ? ", both methods tried" : "");
  auto line = [](const char* name, double value) {
    if (value == value) std::fprintf(stderr, "%s: %.6g\n", name, value);  // skip NaN = not computed
  };
  line("rcond_r", solution.rcond_r);
  line("condition_number", solution.condition_number());
  line("forward_error_bound", solution.forward_error_bound());
  line("sep", solution.condition.sep);
  if (solution.method == rc::CareAlgorithm::Schur)
    std::fprintf(stderr, "decoupled_groups: %d (%d copied from an identical group)\nnewton_refinement_steps: %d\n",
                 report.decoupled_groups, report.repeated_groups, report.refinement_steps);
  print_diagnostics(rc::to_riccati_diagnostics(report));
  if (!report.ok()) return kNumericalFailure;
  X = solution.X;
  return kSuccess;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "riccati_solve: %s\n", message.c_str());
  return kUnusableInput;
}

}  // namespace

int main(int argc, char** argv) {
  if (const auto exit_code = ex::load_plugins(argc, argv, "riccati_solve", std::cerr)) return *exit_code;
  auto& registry = rc::riccati_solver_registry();
  CLI::App app{
      "Solves the differential Riccati equation -dK/dt = Q + K A + A^T K - K B R^-1 B^T K, K(tf) = F "
      "(paper Eq. 15) for K(tf - horizon); with --solver steady-state, no --F and --root, the CARE "
      "(Eq. 16). Matrices are plain text (numpy.savetxt / Octave save -ascii). "
      "Exit 0 success, 1 numerical failure, 2 unusable input.",
      "riccati_solve"};
  MatrixPaths paths;
  std::string solver_name, out_path, root, method;
  std::optional<double> horizon_s;
  app.add_option("--solver", solver_name, "registered solver: " + registry.joined_names())->required();
  app.add_option("--A", paths.A, "state matrix A (n x n)")->required();
  app.add_option("--B", paths.B, "input matrix B (n x m)")->required();
  app.add_option("--Q", paths.Q, "state weight Q (n x n, symmetric; PSD for the finite-horizon solvers)")->required();
  app.add_option("--R", paths.R, "input weight R (m x m, symmetric; PD for the finite-horizon solvers)")->required();
  app.add_option("--F", paths.F, "terminal weight F = K(tf) (n x n, symmetric PSD; default zeros)");
  app.add_option("--horizon", horizon_s, "tf - t in seconds (required except for steady-state)");
  app.add_option("--out", out_path, "write K here (atomically) instead of stdout");
  std::vector<std::string> solver_option_texts;
  ex::add_solver_option_flag(app, solver_option_texts, "the solver");
  app.add_option("--root", root, "CARE root (with --solver steady-state, no --F): stabilizing|anti-stabilizing")
      ->check(CLI::IsMember({"stabilizing", "anti-stabilizing"}));
  app.add_option("--method", method, "CARE method (with --solver steady-state, no --F): auto|schur|pencil|sign")
      ->check(CLI::IsMember({"auto", "schur", "pencil", "sign"}));
  if (const auto exit_code = ex::parse_command_line(app, argc, argv, "riccati_solve", std::cout, std::cerr))
    return *exit_code;

  // Flags first, then the files: nothing is solved or written before all pass.
  std::unique_ptr<rc::DynamicRiccatiSolver> solver;
  try {
    if (!registry.contains(solver_name)) return fail("--solver: " + registry.unknown_name_message(solver_name));
    rc::RiccatiSolverOptions solver_options;
    rc::apply_solver_option_texts(solver_options, solver_option_texts, {solver_name});
    solver = registry.create<rc::DynamicRiccatiSolver>(solver_name, solver_options);
  } catch (const std::invalid_argument& e) {
    return fail(std::string("--solver-option: ") + e.what());
  }
  if (!root.empty() && (solver_name != "steady-state" || !paths.F.empty()))
    return fail("--root " + root + " selects a root of the CARE: it needs --solver steady-state and no --F");
  if (!method.empty() && (solver_name != "steady-state" || !paths.F.empty()))
    return fail("--method " + method + " selects the CARE method: it needs --solver steady-state and no --F");
  const bool care_path = solver_name == "steady-state" && paths.F.empty();
  if (!horizon_s && solver_name != "steady-state")
    return fail("--horizon is required for the finite-horizon solver '" + solver_name + "'");
  if (horizon_s) {
    if (const auto problem = ex::check_number("--horizon", *horizon_s, 0.0, std::numeric_limits<double>::infinity());
        !problem.empty())
      return fail(problem);
  }
  if (!out_path.empty()) {
    if (const auto problem = ex::check_output_file(out_path); !problem.empty()) return fail(problem);
  }
  rc::DynamicProblem problem;
  try {
    problem = read_problem(paths);
  } catch (const ex::MatrixFileError& e) {
    return fail(e.what());
  }
  Eigen::MatrixXd K;
  if (care_path) {  // the CARE driver checks its own data (symmetric Q, R; no definiteness needed)
    const auto sign = root == "anti-stabilizing" ? rc::RootSign::AntiStabilizing : rc::RootSign::Stabilizing;
    const auto algorithm = rc::care_algorithm_from_string(method.empty() ? "auto" : method);
    int code = kNumericalFailure;
    try {
      code = solve_care(problem, sign, *algorithm, K);
    } catch (const std::invalid_argument& e) {
      return fail(e.what());
    }
    if (code != kSuccess) return code;
  } else {
    rc::RiccatiResult<Eigen::Dynamic> checked;
    if (!rc::validate_problem(problem, horizon_s.value_or(0.0), checked))
      return fail(std::string(rc::to_string(checked.status)) + ": " + checked.message);
    const auto result = solver->solve(problem, horizon_s.value_or(0.0));
    std::fprintf(stderr, "solver: %s\nstatus: %s\n", std::string(solver->name()).c_str(),
                 std::string(rc::to_string(result.status)).c_str());
    if (!result.message.empty()) std::fprintf(stderr, "message: %s\n", result.message.c_str());
    print_diagnostics(result.diagnostics);
    if (!result.ok()) return rc::is_input_status(result.status) ? kUnusableInput : kNumericalFailure;
    K = result.K;
  }

  const std::string text = ex::format_matrix(K);
  if (out_path.empty()) {
    std::fputs(text.c_str(), stdout);
    return kSuccess;
  }
  try {
    ex::write_file_atomically(out_path, text);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  return kSuccess;
}
