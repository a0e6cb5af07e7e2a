// Bartels–Stewart Lyapunov solver against a Kronecker-product oracle, and the
// overflow-checked matrix exponential against closed forms.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "solvers/riccati/exponential/matrix_exponential.hpp"
#include "solvers/riccati/lyapunov/lyapunov_solver.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

using Eigen::MatrixXd;
using qsddre::riccati::ExponentialStatus;
using qsddre::riccati::LyapunovSolver;
using qsddre::riccati::LyapunovStatus;
using qsddre::riccati::ResidualCheck;

// Test oracle only: vec(A X + X A^T) = (I (x) A + A (x) I) vec(X), O(n^6).
MatrixXd kronecker_lyapunov(const MatrixXd& A, const MatrixXd& C) {
  const Eigen::Index n = A.rows();
  MatrixXd L = MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index k = 0; k < n; ++k) {
        L(j * n + i, j * n + k) += A(i, k);  // (A X)_ij = sum_k A_ik X_kj
        L(j * n + i, k * n + i) += A(j, k);  // (X A^T)_ij = sum_k X_ik A_jk
      }
  const Eigen::VectorXd x = L.fullPivLu().solve(-Eigen::Map<const Eigen::VectorXd>(C.data(), n * n));
  return Eigen::Map<const MatrixXd>(x.data(), n, n);
}

TEST(Lyapunov, MatchesKroneckerOracle) {
  for (int n : {1, 2, 5, 12}) {
    const auto p = qsddre::testing::random_stabilizable_problem(n, 1, 100 + n);
    const MatrixXd A = p.A - 2.0 * MatrixXd::Identity(n, n);  // keep lambda_i + lambda_j away from 0
    LyapunovSolver lyapunov;
    MatrixXd X(n, n);
    const auto report = lyapunov.solve(A, p.Q, X, ResidualCheck::Compute);
    ASSERT_TRUE(report.ok()) << report.message;
    // Both solvers are backward stable; the operator is well conditioned
    // (min |lambda_i + lambda_j| >~ 1), so agreement to ~100 eps.
    EXPECT_MATRIX_NEAR(X, kronecker_lyapunov(A, p.Q), 1e-12);
    EXPECT_LT(report.relative_residual, 1e-14);
    EXPECT_EQ((X - X.transpose()).norm(), 0.0);
  }
}

TEST(Lyapunov, NonSymmetricRightHandSideAndIndefiniteA) {
  // A with eigenvalues of both signs but no lambda_i + lambda_j = 0.
  MatrixXd A(3, 3);
  A << 1, 2, 0, 0, -3, 1, 0.5, 0, 0.7;
  const MatrixXd C = MatrixXd::Identity(3, 3);
  LyapunovSolver lyapunov;
  MatrixXd X(3, 3);
  ASSERT_TRUE(lyapunov.solve(A, C, X).ok());
  EXPECT_MATRIX_NEAR(X, kronecker_lyapunov(A, C), 1e-12);  // as above, moderately conditioned
}

TEST(Lyapunov, NonFiniteMatrixIsReportedNotPassedToLapack) {
  // dgees (and dgebal) stop the whole process on Inf/NaN; the solver must
  // refuse first, naming the matrix.
  LyapunovSolver lyapunov;
  MatrixXd X(2, 2);
  MatrixXd A = -MatrixXd::Identity(2, 2);
  A(0, 1) = std::numeric_limits<double>::infinity();
  auto report = lyapunov.solve(A, MatrixXd::Identity(2, 2), X);
  EXPECT_EQ(report.status, LyapunovStatus::NonFiniteIntermediate);
  EXPECT_NE(report.message.find("Lyapunov matrix is not finite"), std::string::npos) << report.message;
  MatrixXd C = MatrixXd::Identity(2, 2);
  C(1, 1) = std::numeric_limits<double>::quiet_NaN();
  report = lyapunov.solve(-MatrixXd::Identity(2, 2), C, X);
  EXPECT_EQ(report.status, LyapunovStatus::NonFiniteIntermediate);
  EXPECT_NE(report.message.find("right-hand side is not finite"), std::string::npos) << report.message;
}

TEST(Lyapunov, SingularOperatorIsReported) {
  MatrixXd A(2, 2);
  A << 0, 1, -1, 0;  // eigenvalues +-i: lambda_1 + lambda_2 = 0
  LyapunovSolver lyapunov;
  MatrixXd X(2, 2);
  const auto report = lyapunov.solve(A, MatrixXd::Identity(2, 2), X);
  EXPECT_EQ(report.status, LyapunovStatus::SingularOperator);
  EXPECT_NE(report.message.find("min |lambda_i + lambda_j| of A = 0"), std::string::npos) << report.message;
}

TEST(MatrixExponential, RotationAndDiagonalClosedForms) {
  MatrixXd A(2, 2);
  A << 0, -1, 1, 0;
  MatrixXd E;
  ASSERT_TRUE(qsddre::riccati::matrix_exponential<Eigen::Dynamic>(A, 0.7, E).ok());
  MatrixXd expected(2, 2);
  expected << std::cos(0.7), -std::sin(0.7), std::sin(0.7), std::cos(0.7);
  EXPECT_MATRIX_NEAR(E, expected, 1e-15);  // Pade 13 on a norm-0.7 matrix: rounding level
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 1>(-1, 0.5, 2, -3, 0, 1).asDiagonal();
  Eigen::Matrix<double, 6, 6> ED;
  ASSERT_TRUE(qsddre::riccati::matrix_exponential<6>(D, 2.0, ED).ok());
  const Eigen::Matrix<double, 6, 6> expected_d = (2.0 * D.diagonal()).array().exp().matrix().asDiagonal();
  EXPECT_MATRIX_NEAR(ED, expected_d, 1e-14);  // scaling and squaring over ||2D|| = 6: a few squarings
}

TEST(MatrixExponential, OverflowIsReported) {
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Identity();
  Eigen::Matrix<double, 6, 6> E;
  const auto report = qsddre::riccati::matrix_exponential<6>(D, 800.0, E);  // e^800 > DBL_MAX
  EXPECT_EQ(report.status, ExponentialStatus::Overflow);
  EXPECT_NE(report.message.find("t = 800 s"), std::string::npos) << report.message;
  // Finite but past the default limit sqrt(DBL_MAX) ~ 1.3e154 (e^400 ~ 5e173)
  const auto large = qsddre::riccati::matrix_exponential<6>(D, 400.0, E);
  EXPECT_EQ(large.status, ExponentialStatus::Overflow);
  EXPECT_NE(large.message.find("limit"), std::string::npos) << large.message;
}

}  // namespace
