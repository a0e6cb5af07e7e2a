// invert_symmetric_indefinite (Bunch–Kaufman LDL^T) against Eigen's
// FullPivLU (an independent factorisation), the identity Y Y^-1 = I and exact
// determinants, on the classes that force its 2 x 2 pivots: zero diagonals,
// the J Z of quadrotor Hamiltonians, and spread-out spectra of both signs.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "solvers/riccati/dense/symmetric_indefinite_inverse.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

using qsddre::riccati::invert_symmetric_indefinite;
using qsddre::riccati::SymmetricInverseReport;
using qsddre::riccati::SymmetricInverseWorkspace;

constexpr double kU = 2.2e-16;

template <class Mat>
Mat random_orthogonal(std::mt19937& rng, int n) {
  std::normal_distribution<double> gauss;
  Mat G(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) G(i, j) = gauss(rng);
  return Eigen::HouseholderQR<Mat>(G).householderQ();
}

// Y = Q diag(+-10^-k) Q^T: eigenvalues of both signs over `decades`, det known exactly.
template <class Mat>
Mat spread_symmetric(std::mt19937& rng, int n, double decades, double& log_abs_det) {
  const Mat Q = random_orthogonal<Mat>(rng, n);
  Eigen::VectorXd lambda(n);
  log_abs_det = 0.0;
  for (int i = 0; i < n; ++i) {
    lambda(i) = (i % 2 == 0 ? 1.0 : -1.0) * std::pow(10.0, -decades * i / std::max(1, n - 1));
    log_abs_det += std::log(std::abs(lambda(i)));
  }
  return Q * lambda.asDiagonal() * Q.transpose();
}

template <class Mat>
void expect_inverse(const Mat& Y, double cond, const std::string& what, SymmetricInverseReport* out = nullptr) {
  const int n = static_cast<int>(Y.rows());
  Mat X = Y;
  SymmetricInverseWorkspace<Mat::RowsAtCompileTime> work;
  const SymmetricInverseReport report = invert_symmetric_indefinite(X, work);
  ASSERT_FALSE(report.singular) << what;
  // Bunch–Kaufman is normwise backward stable with bounded growth: Y X = I to ~ n u cond(Y).
  const double tolerance = 1e2 * n * kU * cond;
  EXPECT_LE((Y * X - Mat::Identity(n, n)).norm(), tolerance) << what;
  const Mat reference = Eigen::FullPivLU<Mat>(Y).inverse();
  EXPECT_LE((X - reference).norm() / reference.norm(), tolerance) << what;
  EXPECT_EQ(X, X.transpose()) << what << ": the inverse is written symmetric, bit for bit";
  // log|det| against the LU's (independent pivots): relative pivot errors ~ n u cond add up over n pivots.
  const double lu_log_det = Eigen::FullPivLU<Mat>(Y).matrixLU().diagonal().cwiseAbs().array().log().sum();
  EXPECT_NEAR(report.log_abs_determinant, lu_log_det, 1e2 * n * n * kU * cond) << what;
  if (out != nullptr) *out = report;
}

TEST(SymmetricIndefiniteInverse, SpreadSpectraOfBothSigns6And12AndDynamic) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    for (double decades : {0.0, 4.0, 8.0}) {
      double log_det = 0.0;
      const auto Y12 = spread_symmetric<Eigen::Matrix<double, 12, 12>>(rng, 12, decades, log_det);
      SymmetricInverseReport report;
      expect_inverse(Y12, std::pow(10.0, decades), "n = 12, decades " + std::to_string(decades), &report);
      // |det Y| = prod |lambda_i| exactly (Q orthogonal).
      EXPECT_NEAR(report.log_abs_determinant, log_det, 1e2 * 144 * kU * std::pow(10.0, decades));
      const auto Y6 = spread_symmetric<Eigen::Matrix<double, 6, 6>>(rng, 6, decades, log_det);
      expect_inverse(Y6, std::pow(10.0, decades), "n = 6");
      const auto Yd = spread_symmetric<Eigen::MatrixXd>(rng, 9 + trial % 7, decades, log_det);
      expect_inverse(Yd, std::pow(10.0, decades), "dynamic n = " + std::to_string(Yd.rows()));
    }
  }
}

TEST(SymmetricIndefiniteInverse, ZeroDiagonalNeedsTwoByTwoPivots) {
  // [[0, B], [B^T, 0]] has a zero diagonal: no 1 x 1 pivot exists at the start.
  std::mt19937 rng(11);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, 12, 12> Y = Eigen::Matrix<double, 12, 12>::Zero();
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) Y(i, 6 + j) = Y(6 + j, i) = gauss(rng);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Y);
    const double cond = svd.singularValues()(0) / svd.singularValues()(11);
    SymmetricInverseReport report;
    expect_inverse(Y, cond, "zero diagonal, trial " + std::to_string(trial), &report);
    EXPECT_GE(report.two_by_two_pivots, 1);
  }
}

TEST(SymmetricIndefiniteInverse, QuadrotorHamiltoniansTimesJ) {
  // J H = [[-Q, -A^T], [-A, S]] for H = [[A, -S], [-Q, -A^T]]: the first
  // Newton step of the sign iteration on the translation and orientation subsystems.
  for (const auto& p : {qsddre::testing::translation_problem(), qsddre::testing::orientation_hover(),
                        qsddre::testing::orientation_along_trajectory(0.7)}) {
    const Eigen::Matrix<double, 6, 6> S = qsddre::testing::input_weight_s(p.B, p.R);
    Eigen::Matrix<double, 12, 12> JH;
    JH << -p.Q, -p.A.transpose(), -p.A, S;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(JH);
    const double cond = svd.singularValues()(0) / svd.singularValues()(11);
    expect_inverse(JH, cond, "quadrotor J H");
  }
}

TEST(SymmetricIndefiniteInverse, SingularMatricesAreReportedNotInverted) {
  Eigen::Matrix<double, 12, 12> Y = Eigen::Matrix<double, 12, 12>::Zero();
  SymmetricInverseWorkspace<12> work;
  EXPECT_TRUE(invert_symmetric_indefinite(Y, work).singular) << "the zero matrix";
  // Rank 11: the eigenvalue spread must show it (the LU analogue: a pivot at rounding level).
  std::mt19937 rng(3);
  Eigen::Matrix<double, 12, 12> Q = random_orthogonal<Eigen::Matrix<double, 12, 12>>(rng, 12);
  Eigen::Matrix<double, 12, 1> lambda = Eigen::Matrix<double, 12, 1>::LinSpaced(12, -5.0, 6.0);
  lambda(5) = 0.0;
  Y = Q * lambda.asDiagonal() * Q.transpose();
  const SymmetricInverseReport report = invert_symmetric_indefinite(Y, work);
  // Rounding leaves an eigenvalue of ~ n u ||Y|| in place of the zero one.
  EXPECT_TRUE(report.singular || report.eigenvalue_ratio() < 1e2 * 12 * kU) << report.eigenvalue_ratio();
  Eigen::Matrix<double, 12, 12> nan_matrix = Eigen::Matrix<double, 12, 12>::Identity();
  nan_matrix(4, 4) = std::nan("");
  EXPECT_TRUE(invert_symmetric_indefinite(nan_matrix, work).singular) << "a NaN entry";
}

}  // namespace
