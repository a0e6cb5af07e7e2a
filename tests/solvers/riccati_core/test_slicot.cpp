// CARE and Lyapunov against SLICOT (SB02MD, SB03MD; test-only dependency) on
// random stabilisable systems.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "solvers/riccati/care.hpp"
#include "solvers/riccati/lyapunov.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/common/quadrotor_problems.hpp"
#include "tests/common/slicot.hpp"

namespace {

using Eigen::MatrixXd;

class SlicotComparison : public ::testing::TestWithParam<int> {};

TEST_P(SlicotComparison, CareMatchesSb02md) {
  const int n = GetParam();
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const auto p = qsddre::testing::random_stabilizable_problem(n, std::max(1, n / 3), 1000u * n + seed);
    const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
    for (auto root : {qsddre::riccati::RootSign::Stabilizing, qsddre::riccati::RootSign::AntiStabilizing}) {
      const bool stable = root == qsddre::riccati::RootSign::Stabilizing;
      const auto slicot = qsddre::testing::slicot_care(p.A, S, p.Q, stable);
      ASSERT_EQ(slicot.info, 0);
      qsddre::riccati::CareSolver care;
      qsddre::riccati::CareOptions options;
      options.root = root;
      MatrixXd X(n, n);
      const auto report = care.solve_schur(p.A, S, p.Q, options, X);
      ASSERT_TRUE(report.ok()) << report.message;
      // Same method (Laub), different code: forward difference bounded by
      // cond(CARE) * eps; 1e2 * n * eps / rcond(U11) covers it for these
      // well-conditioned random systems (rcond(U11) >~ 1e-2 here).
      const double tolerance = 1e2 * n * 2.2e-16 / std::min(report.rcond_u11, slicot.rcond);
      EXPECT_MATRIX_NEAR(X, slicot.X, tolerance) << "n = " << n << " seed " << seed << " stable " << stable;
      // Our residual no worse than 10x SLICOT's (same backward-stable method).
      EXPECT_LE(report.relative_residual, 10.0 * care.relative_residual(p.A, S, p.Q, slicot.X) + 1e-15);
    }
  }
}

TEST_P(SlicotComparison, LyapunovMatchesSb03md) {
  const int n = GetParam();
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const auto p = qsddre::testing::random_stabilizable_problem(n, 1, 2000u * n + seed);
    const MatrixXd A = p.A - 1.5 * MatrixXd::Identity(n, n);  // generic, min |lambda_i + lambda_j| away from 0
    const auto slicot = qsddre::testing::slicot_lyapunov(A, p.Q);
    ASSERT_EQ(slicot.info, 0);
    qsddre::riccati::LyapunovSolver lyapunov;
    MatrixXd X(n, n);
    ASSERT_TRUE(lyapunov.solve(A, p.Q, X).ok());
    // Both Bartels–Stewart; difference bounded by eps ||C|| / sep(A, -A^T);
    // SB03MD's own forward-error bound FERR is that estimate.
    EXPECT_MATRIX_NEAR(X, slicot.X, std::max(10.0 * slicot.ferr, 1e-13));
  }
}

INSTANTIATE_TEST_SUITE_P(RandomSystems, SlicotComparison, ::testing::Values(2, 6, 12, 24, 48));

}  // namespace
