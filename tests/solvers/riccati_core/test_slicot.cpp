// CARE and Lyapunov against SLICOT (SB02MD, SB03MD; test-only dependency) on
// random stabilisable systems.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <vector>

#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/lyapunov/lyapunov_solver.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/common/slicot.hpp"
#include "tests/support/quadrotor_problems.hpp"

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

// A CARE of uncoupled groups of states, the states shuffled: random
// stabilisable blocks of sizes 1, 2, 3, 5 and 7 (n = 18) on the diagonal,
// then the symmetric permutation P A P^T (likewise S, Q). Decoupling::On
// finds the 5 groups and solves 5 small CAREs; SB02MD solves the whole
// 36 x 36 Hamiltonian.
TEST(SlicotComparison, DecoupledCareMatchesSb02mdOnTheWholeProblem) {
  const std::vector<int> sizes = {3, 1, 7, 2, 5};
  const int n = 18;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    MatrixXd A = MatrixXd::Zero(n, n), S = MatrixXd::Zero(n, n), Q = MatrixXd::Zero(n, n);
    int offset = 0;
    for (int k : sizes) {
      const auto p = qsddre::testing::random_stabilizable_problem(k, 1, 3000u * seed + k);
      A.block(offset, offset, k, k) = p.A;
      S.block(offset, offset, k, k) = qsddre::testing::input_weight_s(p.B, p.R);
      Q.block(offset, offset, k, k) = p.Q;
      offset += k;
    }
    Eigen::PermutationMatrix<Eigen::Dynamic> shuffle(n);
    shuffle.setIdentity();
    std::mt19937 rng(seed);
    std::shuffle(shuffle.indices().data(), shuffle.indices().data() + n, rng);
    A = shuffle * A * shuffle.transpose();
    S = shuffle * S * shuffle.transpose();
    Q = shuffle * Q * shuffle.transpose();
    for (auto root : {qsddre::riccati::RootSign::Stabilizing, qsddre::riccati::RootSign::AntiStabilizing}) {
      const bool stable = root == qsddre::riccati::RootSign::Stabilizing;
      const auto slicot = qsddre::testing::slicot_care(A, S, Q, stable);
      ASSERT_EQ(slicot.info, 0);
      qsddre::riccati::CareSolver care;
      qsddre::riccati::CareOptions options;
      options.root = root;
      MatrixXd X(n, n), X_coupled(n, n);
      const auto report = care.solve_schur(A, S, Q, options, X);
      ASSERT_TRUE(report.ok()) << report.message;
      EXPECT_EQ(report.decoupled_groups, 5);
      // As in CareMatchesSb02md: forward difference <= 1e2 n eps / rcond(U11).
      const double tolerance = 1e2 * n * 2.2e-16 / std::min(report.rcond_u11, slicot.rcond);
      EXPECT_MATRIX_NEAR(X, slicot.X, tolerance) << "seed " << seed << " stable " << stable;
      EXPECT_LE(report.relative_residual, 10.0 * care.relative_residual(A, S, Q, slicot.X) + 1e-15);
      // X couples exactly the states the problem couples: where shuffled block
      // i and block j differ, X is 0 exactly (SB02MD's is ~eps there).
      const Eigen::MatrixXi block_of = [&] {
        Eigen::MatrixXi pattern = Eigen::MatrixXi::Zero(n, n);
        int start = 0;
        for (int k : sizes) {
          pattern.block(start, start, k, k).setOnes();
          start += k;
        }
        return Eigen::MatrixXi(shuffle * pattern * shuffle.transpose());
      }();
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          if (block_of(i, j) == 0) {
            EXPECT_EQ(X(i, j), 0.0) << i << ", " << j;
          }
      // The whole Hamiltonian, ordered by the same code, gives the same root.
      options.decoupling = qsddre::riccati::Decoupling::Off;
      const auto coupled = care.solve_schur(A, S, Q, options, X_coupled);
      ASSERT_TRUE(coupled.ok()) << coupled.message;
      EXPECT_EQ(coupled.decoupled_groups, 1);
      EXPECT_MATRIX_NEAR(X, X_coupled, tolerance);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RandomSystems, SlicotComparison, ::testing::Values(2, 6, 12, 24, 48));

}  // namespace
