// Two problems on which the closed-form solvers once returned success with an
// error estimate far below their actual error, checked against the
// multiprecision oracle:
//   non-normal: lyapunov-positive, A = [[-1, 5], [0, -20]], B = Q = R = F = I,
//     horizons 1 and 5 s (it reported 9.3e-9 with an actual error of 3.1e-3);
//   stiff chain: lyapunov-negative, A = [[-1e4, 0, 0], [1, -1, 0], [0, 1, -0.01]],
//     B = e1, Q = I, R = 1, F = I, horizons 0.01 .. 200 s (estimate 6.7e-12,
//     actual error up to 2.7e-7).
// A failure status is an acceptable answer to the first. The second must be
// accurate: ||K_ss^-|| / ||K_ss^+|| = 2e6 there, and lyapunov-negative
// evaluates the form about the stabilising root instead
// (closed_form_riccati_solver.hpp, "Cancellation").
#include <gtest/gtest.h>

#include <cstdio>

#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/multiprecision/riccati_oracle.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qsddre::riccati {
namespace {

DynamicProblem non_normal_case() {
  Eigen::MatrixXd A(2, 2);
  A << -1, 5, 0, -20;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2, 2);
  return {A, I, I, I, I};
}

DynamicProblem stiff_chain_case() {
  Eigen::MatrixXd A(3, 3), B(3, 1);
  A << -1e4, 0, 0, 1, -1, 0, 0, 1, -0.01;
  B << 1, 0, 0;
  return {A, B, Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Identity(3, 3)};
}

struct Outcome {
  RiccatiResult<Eigen::Dynamic> result;
  double relative_error;
};

Outcome solve_against_oracle(const std::string& solver_name, const DynamicProblem& p, double tau) {
  auto solver = riccati_solver_registry().create<DynamicRiccatiSolver>(solver_name, RiccatiSolverOptions{});
  const auto oracle = multiprecision::oracle_riccati_solution(p, tau);
  EXPECT_TRUE(oracle.ok && oracle.cross_checked) << oracle.message;
  Outcome out{solver->solve(p, tau), std::nan("")};
  if (out.result.K.allFinite()) out.relative_error = (out.result.K - oracle.K).norm() / oracle.K.norm();
  std::printf("%s tau = %g: %s, error %.3g, estimate %.3g\n", solver_name.c_str(), tau,
              std::string(to_string(out.result.status)).c_str(), out.relative_error,
              out.result.diagnostics.error_estimate);
  return out;
}

TEST(NamedStressCases, NonNormalPositiveRootFailsOrIsAccurate) {
  for (const double tau : {1.0, 5.0}) {
    const Outcome o = solve_against_oracle("lyapunov-positive", non_normal_case(), tau);
    if (o.result.ok()) {
      EXPECT_LE(o.relative_error, 1e-8) << "tau = " << tau;  // "accurate" of the study
      EXPECT_LE(o.relative_error, 10.0 * o.result.diagnostics.error_estimate) << "tau = " << tau;
    }
  }
}

TEST(NamedStressCases, StiffChainNegativeRootIsAccurate) {
  for (const double tau : {0.01, 0.1, 1.0, 10.0, 100.0, 200.0}) {
    const Outcome o = solve_against_oracle("lyapunov-negative", stiff_chain_case(), tau);
    ASSERT_TRUE(o.result.ok()) << o.result.message;
    EXPECT_LE(o.relative_error, 1e-8) << "tau = " << tau;  // "accurate" of the study
    EXPECT_LE(o.relative_error, 10.0 * o.result.diagnostics.error_estimate) << "tau = " << tau;
  }
}

// The chain is well conditioned as a finite-horizon problem (the oracle's
// two methods agree), so the stepped solver, which needs no CARE, must answer
// it: accurate (errors 3e-14 .. 1.4e-10 measured) and with an estimate that
// bounds the error (it once reported 2e-18 .. 8e-16, 100-1000 x too low).
TEST(NamedStressCases, StiffChainSteppedStateTransitionIsAccurateAndVouches) {
  for (const double tau : {0.01, 1.0, 200.0}) {
    const Outcome o = solve_against_oracle("state-transition-stepped", stiff_chain_case(), tau);
    ASSERT_TRUE(o.result.ok()) << "tau = " << tau << ": " << o.result.message;
    EXPECT_LE(o.relative_error, 1e-8) << "tau = " << tau;  // "accurate" of the study
    EXPECT_LE(o.relative_error, 10.0 * o.result.diagnostics.error_estimate) << "tau = " << tau;
  }
}

}  // namespace
}  // namespace qsddre::riccati
