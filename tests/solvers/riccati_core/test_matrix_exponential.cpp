// The fixed-size scaling-and-squaring exponential (matrix_exponential.cpp)
// against independent references: Eigen's MatrixFunctions exp in double and
// in long double (64-bit mantissa, Pade 18: accurate to ~1e-19), closed forms
// (diagonal, nilpotent Jordan block, rotation), exp(A) exp(-A) = I, the
// quadrotor's closed-loop matrices, and the overflow status.
//
// Error model for the random cases: scaling and squaring has backward error
// <= u = 2^-53 in the Pade step (Higham 2005), so the forward relative error
// is ~ kappa_exp(A) u plus the rounding of the O(n^3) products, where
// kappa_exp(A) = ||L(A)|| ||A||_F / ||exp(A)||_F is the relative condition
// number of exp (Higham, Functions of Matrices, Eq. (3.16)), computed here
// exactly from the Frechet derivative L.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>
#include <unsupported/Eigen/MatrixFunctions>

#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/exponential/matrix_exponential.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

using Eigen::MatrixXd;
using qsddre::riccati::ExponentialStatus;
using qsddre::riccati::matrix_exponential;
using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
constexpr double kUnitRoundoff = 0x1p-53;
constexpr double kNoLimit = std::numeric_limits<double>::infinity();

template <int N>
using Square = Eigen::Matrix<double, N, N>;

MatrixXd long_double_exp(const MatrixXd& A) {
  return LongMatrix(A.cast<long double>()).exp().cast<double>();
}

/// kappa_exp(A) in the Frobenius norm: ||L(A)|| is the 2-norm of the n^2 x n^2
/// Kronecker matrix of E -> L(A, E), whose columns are L(A, E_ij), read off
/// as the top-right block of exp([A E; 0 A]) (Higham, Functions of Matrices, Eq. (3.16)-(3.18)).
double exp_condition(const MatrixXd& A) {
  const Eigen::Index n = A.rows();
  MatrixXd kronecker(n * n, n * n);
  MatrixXd block = MatrixXd::Zero(2 * n, 2 * n);
  block.topLeftCorner(n, n) = A;
  block.bottomRightCorner(n, n) = A;
  for (Eigen::Index j = 0; j < n * n; ++j) {
    block.topRightCorner(n, n).setZero();
    block(j % n, n + j / n) = 1.0;
    const MatrixXd frechet = MatrixXd(block.exp()).topRightCorner(n, n);
    kronecker.col(j) = Eigen::Map<const Eigen::VectorXd>(frechet.data(), n * n);
  }
  const Eigen::SelfAdjointEigenSolver<MatrixXd> gram(kronecker.transpose() * kronecker, Eigen::EigenvaluesOnly);
  return std::sqrt(gram.eigenvalues().maxCoeff()) * A.norm() / MatrixXd(A.exp()).norm();
}

/// Forward-error bound for a backward-stable exp: 4 n kappa u, the factor n
/// for the rounding of the n-term inner products in the products and
/// squarings (measured on the random cases below: error / (kappa u) <= 3.4
/// for ours and 2.7 for Eigen's, at n = 6 and 12).
double exp_error_bound(const MatrixXd& A) {
  return 4.0 * static_cast<double>(A.rows()) * std::max(1.0, exp_condition(A)) * kUnitRoundoff;
}

double relative_error(const MatrixXd& actual, const MatrixXd& expected) {
  return (actual - expected).norm() / expected.norm();
}

/// Gaussian matrix, optionally shifted so that its spectral abscissa is 0
/// (exp(A) stays representable at ||A||_1 = 1e3), scaled to ||A||_1 = norm_1.
template <int N>
Square<N> random_matrix(unsigned seed, double norm_1, bool shift_to_zero_abscissa) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss;
  Square<N> A;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) A(i, j) = gauss(rng);
  if (shift_to_zero_abscissa) {
    const Eigen::EigenSolver<Square<N>> eig(A, false);
    A.diagonal().array() -= eig.eigenvalues().real().maxCoeff();
  }
  return A * (norm_1 / A.cwiseAbs().colwise().sum().maxCoeff());
}

template <int N>
void check_random_against_references(unsigned seed) {
  for (double norm_1 : {1e-6, 1e-3, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 100.0, 1e3}) {
    for (bool shifted : {false, true}) {
      if (!shifted && norm_1 > 100.0) continue;  // exp would overflow: e^(abscissa) with abscissa ~ ||A|| / sqrt(n)
      const Square<N> A = random_matrix<N>(seed, norm_1, shifted);
      Square<N> E;
      const auto report = matrix_exponential<N>(A, 1.0, E, kNoLimit);
      ASSERT_TRUE(report.ok()) << report.message;
      const double bound = exp_error_bound(A);
      const MatrixXd reference = long_double_exp(A);
      const MatrixXd eigen_double = MatrixXd(A).exp();
      EXPECT_LE(relative_error(E, reference), bound)
          << N << "x" << N << " seed " << seed << " ||A||_1 " << norm_1 << " shifted " << shifted;
      // Eigen's double exp is within the same bound of the reference: the two differ by at most twice it.
      EXPECT_LE(relative_error(E, eigen_double), 2.0 * bound)
          << N << "x" << N << " seed " << seed << " ||A||_1 " << norm_1 << " shifted " << shifted;
    }
  }
}

TEST(MatrixExponentialFixedSize, RandomMatricesMatchEigenAndLongDouble) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    check_random_against_references<6>(seed);
    check_random_against_references<12>(seed + 100);
  }
}

TEST(MatrixExponentialFixedSize, DegreeAndScalingFollowHighamsThresholds) {
  // Just below and above each theta_m of Higham 2005 Table 2.3 the degree
  // switches and the error stays at the backward-stable level (a theta_m
  // typed too large would show here as a larger error at the boundary).
  const double theta[] = {1.495585217958292e-2, 2.539398330063230e-1, 9.504178996162932e-1, 2.097847961257068e0,
                          5.371920351148152e0};
  const int degree[] = {3, 5, 7, 9, 13};
  for (int k = 0; k < 5; ++k) {
    for (double factor : {1.0 - 1e-9, 1.0 + 1e-9}) {
      const Square<6> A = random_matrix<6>(7 + k, theta[k] * factor, false);
      Square<6> E;
      const auto report = matrix_exponential<6>(A, 1.0, E);
      ASSERT_TRUE(report.ok()) << report.message;
      const bool below = factor < 1.0;
      EXPECT_EQ(report.pade_degree, below ? degree[k] : (k < 4 ? degree[k + 1] : 13)) << "theta_" << degree[k];
      EXPECT_EQ(report.squarings, k == 4 && !below ? 1 : 0) << "theta_" << degree[k];
      EXPECT_LE(relative_error(E, long_double_exp(A)), exp_error_bound(A)) << "theta_" << degree[k];
    }
  }
  // ||A||_1 = 1e3: s = ceil(log2(1e3 / theta_13)) = 8
  Square<6> E;
  const auto report = matrix_exponential<6>(random_matrix<6>(3, 1e3, true), 1.0, E);
  EXPECT_EQ(report.pade_degree, 13);
  EXPECT_EQ(report.squarings, 8);
}

TEST(MatrixExponentialFixedSize, DiagonalIsTheScalarExponential) {
  Eigen::Matrix<double, 12, 1> d;
  d << -20, -7.5, -1, -1e-3, 0, 1e-7, 0.3, 1, 2.5, 6, 11, 20;
  for (double t : {1e-4, 0.1, 1.0}) {
    Square<12> E;
    const auto report = matrix_exponential<12>(Square<12>(d.asDiagonal()), t, E);
    ASSERT_TRUE(report.ok()) << report.message;
    // A diagonal matrix stays diagonal exactly (every off-diagonal term is a sum of 0 * x).
    EXPECT_EQ((E - Square<12>(E.diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 0.0);
    for (int i = 0; i < 12; ++i) {
      // Each diagonal entry is a scalar r_m(y)^(2^s), y = x 2^-s. The
      // denominator q_m(y) = p_m(-y) is an alternating sum for y > 0 (the
      // numerator for y < 0): relative rounding ~ p_m(|y|) / p_m(-|y|) u ~ e^|y| u,
      // plus ~2m roundings of the sums; each squaring doubles a relative error.
      const double x = d(i) * t;
      const double y = std::ldexp(x, -report.squarings);
      const double relative = std::ldexp(std::exp(std::abs(y)) + 26.0, report.squarings) * kUnitRoundoff;
      EXPECT_NEAR(E(i, i), std::exp(x), relative * std::exp(x)) << "x = " << x;
    }
  }
}

TEST(MatrixExponentialFixedSize, NilpotentJordanBlockIsTheFiniteTaylorSum) {
  // J = lambda I + c N (N the shift): exp(J) = e^lambda sum_{k<6} (c N)^k / k!,
  // entry (i, i+k) = e^lambda c^k / k!.
  for (double lambda : {0.0, -2.0}) {
    for (double c : {1e-3, 0.7, 3.0, 10.0}) {
      Square<6> J = lambda * Square<6>::Identity();
      J.diagonal<1>().setConstant(c);
      Square<6> expected = Square<6>::Zero();
      double term = std::exp(lambda);
      for (int k = 0; k < 6; ++k) {
        expected.diagonal(k).setConstant(term);
        term *= c / (k + 1);
      }
      Square<6> E;
      ASSERT_TRUE(matrix_exponential<6>(J, 1.0, E).ok());
      // A Jordan block is far from normal (kappa_exp >> ||J||): the bound uses its exact kappa_exp.
      EXPECT_LE(relative_error(E, expected), exp_error_bound(J)) << "lambda " << lambda << " c " << c;
      // Upper triangular stays upper triangular exactly (products, and no row interchange in the solve).
      EXPECT_EQ(E.triangularView<Eigen::StrictlyLower>().toDenseMatrix().cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

TEST(MatrixExponentialFixedSize, RotationBlocksGiveCosineAndSine) {
  // Three 2 x 2 blocks [0 w; -w 0] -> [cos w, sin w; -sin w, cos w].
  const double w[] = {1e-3, 0.9, 40.0};
  Square<6> A = Square<6>::Zero();
  for (int b = 0; b < 3; ++b) {
    A(2 * b, 2 * b + 1) = w[b];
    A(2 * b + 1, 2 * b) = -w[b];
  }
  Square<6> E;
  ASSERT_TRUE(matrix_exponential<6>(A, 1.0, E).ok());
  for (int b = 0; b < 3; ++b) {
    Eigen::Matrix2d expected;
    expected << std::cos(w[b]), std::sin(w[b]), -std::sin(w[b]), std::cos(w[b]);
    // Normal matrix: kappa_exp <= ||A||_F ~ 57; the O(1) entries are within 4 n kappa u of exact.
    EXPECT_LE((E.block<2, 2>(2 * b, 2 * b) - expected).cwiseAbs().maxCoeff(), 24.0 * 57.0 * kUnitRoundoff)
        << "w = " << w[b];
  }
  EXPECT_LE((E.transpose() * E - Square<6>::Identity()).norm(), 24.0 * 57.0 * kUnitRoundoff);  // orthogonal, same bound
}

TEST(MatrixExponentialFixedSize, ExpOfMinusAIsTheInverse) {
  // A and -A commute: exp(A) exp(-A) = I. Each factor carries a relative
  // error <= 4 n kappa u, so the product is off by ~ that times ||e^A|| ||e^-A||.
  for (unsigned seed = 1; seed <= 5; ++seed) {
    for (double norm_1 : {0.01, 1.0, 8.0}) {
      const Square<12> A = random_matrix<12>(seed, norm_1, false);
      Square<12> plus, minus;
      ASSERT_TRUE(matrix_exponential<12>(A, 1.0, plus).ok());
      ASSERT_TRUE(matrix_exponential<12>(A, -1.0, minus).ok());
      const double tolerance = 2.0 * exp_error_bound(A) * plus.norm() * minus.norm();
      EXPECT_LE((plus * minus - Square<12>::Identity()).norm(), tolerance) << "seed " << seed << " norm " << norm_1;
    }
  }
}

TEST(MatrixExponentialFixedSize, QuadrotorOrientationClosedLoop) {
  // exp(-Acl tau) and exp(-T tau) (T the real Schur form of Acl) as the
  // closed-form solver uses them, Acl = A - S X for the stabilising root.
  for (double t_s : {0.0, 0.37, 1.3}) {
    const auto p = qsddre::testing::orientation_along_trajectory(t_s);
    const MatrixXd S = p.B * p.R.inverse() * p.B.transpose();
    qsddre::riccati::CareSolver care(6);
    MatrixXd X(6, 6);
    ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, {}, X).ok());
    const Square<6> closed_loop = p.A - S * X;
    const Square<6> schur_form = Eigen::RealSchur<Square<6>>(closed_loop).matrixT();
    for (const Square<6>& M : {closed_loop, schur_form}) {
      for (double tau : {0.01, 0.1, 1.0, 10.0}) {
        Square<6> E;
        const auto report = matrix_exponential<6>(M, -tau, E, kNoLimit);
        ASSERT_TRUE(report.ok()) << report.message;
        const MatrixXd A = -tau * M;
        EXPECT_LE(relative_error(E, long_double_exp(A)), exp_error_bound(A)) << "t " << t_s << " tau " << tau;
      }
    }
  }
}

TEST(MatrixExponentialFixedSize, OverflowAndNonFiniteInputAreReported) {
  Square<12> A = random_matrix<12>(5, 1.0, false);
  Square<12> E;
  // ||A t||_1 = 1e300: ~1000 squarings, the result overflows to Inf/NaN.
  auto report = matrix_exponential<12>(A, 1e300, E);
  EXPECT_EQ(report.status, ExponentialStatus::Overflow);
  EXPECT_NE(report.message.find("t = 1e+300 s"), std::string::npos) << report.message;
  // exp(400 I) = e^400 I ~ 5e173 I: finite, but past the default limit sqrt(DBL_MAX).
  report = matrix_exponential<12>(Square<12>::Identity(), 400.0, E);
  EXPECT_EQ(report.status, ExponentialStatus::Overflow);
  EXPECT_NE(report.message.find("limit 1.34078e+154"), std::string::npos) << report.message;
  A(3, 4) = std::numeric_limits<double>::quiet_NaN();
  report = matrix_exponential<12>(A, 1.0, E);
  EXPECT_EQ(report.status, ExponentialStatus::Overflow);
  EXPECT_NE(report.message.find("||M t||_F = nan"), std::string::npos) << report.message;
  EXPECT_EQ(report.pade_degree, 0);
  // Within the limit nothing is reported: e^300 ~ 2e130 < sqrt(DBL_MAX).
  report = matrix_exponential<12>(Square<12>::Identity(), 300.0, E);
  EXPECT_TRUE(report.ok()) << report.message;
  // relative 2^s (e^|y| + 26) u as for the diagonal (s = 6, y = 300 / 64), plus std::exp, sqrt and the norm (~14 u)
  ASSERT_EQ(report.squarings, 6);
  const double relative = (std::ldexp(std::exp(300.0 / 64.0) + 26.0, 6) + 14.0) * kUnitRoundoff;
  EXPECT_NEAR(report.norm, std::sqrt(12.0) * std::exp(300.0), relative * report.norm);
}

}  // namespace
