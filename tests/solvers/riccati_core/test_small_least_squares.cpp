// least_squares_solve (Householder QR as plain loops at fixed size) against
// Eigen's HouseholderQR, an independent implementation, and against systems
// with a known exact solution.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "solvers/riccati/dense/small_least_squares.hpp"

namespace {

using qsddre::riccati::least_squares_solve;
constexpr double kUnitRoundoff = 2.2e-16;

using Tall = Eigen::Matrix<double, 12, 6>;
using Square = Eigen::Matrix<double, 6, 6>;

// A = Q1 [diag(sigma); 0] Q2 with singular values spread over `decades`.
Tall random_tall(std::mt19937& rng, double decades) {
  std::normal_distribution<double> gauss;
  Eigen::Matrix<double, 12, 12> U;
  Square V;
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) U(i, j) = gauss(rng);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) V(i, j) = gauss(rng);
  const Eigen::Matrix<double, 12, 12> Q1 = Eigen::HouseholderQR<Eigen::Matrix<double, 12, 12>>(U).householderQ();
  const Square Q2 = Eigen::HouseholderQR<Square>(V).householderQ();
  Tall core = Tall::Zero();
  for (int i = 0; i < 6; ++i) core(i, i) = std::pow(10.0, -decades * i / 5.0);
  return Q1 * core * Q2;
}

TEST(SmallLeastSquares, MatchesEigenHouseholderQrOnRandomSystems) {
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss;
  for (double decades : {0.0, 2.0, 4.0}) {  // beyond 1e4, u cond^2 is O(1e-8): still a test, but a weak one
    for (int trial = 0; trial < 20; ++trial) {
      const Tall A = random_tall(rng, decades);
      Tall B;
      for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 12; ++i) B(i, j) = gauss(rng);
      const Eigen::HouseholderQR<Tall> reference(A);
      const Square expected = reference.solve(B);
      Tall A_work = A, B_work = B;
      Square X;
      Eigen::HouseholderQR<Tall> unused;
      const double conditioning = least_squares_solve(A_work, B_work, X, unused);
      const double cond = std::pow(10.0, decades);
      // Both are backward stable least-squares solvers; for an inconsistent
      // system the solution's sensitivity is ~ u cond^2 ||r|| (Golub & Van Loan 5.3.7).
      EXPECT_LE((X - expected).norm() / expected.norm(), 1e2 * kUnitRoundoff * cond * cond) << decades << " " << trial;
      // The same reflectors up to sign: |r_ii| agree to rounding of the column norms.
      const auto r = reference.matrixQR().diagonal().cwiseAbs();
      EXPECT_NEAR(conditioning, r.minCoeff() / r.maxCoeff(), 1e2 * kUnitRoundoff * cond * conditioning);
    }
  }
}

TEST(SmallLeastSquares, RecoversTheExactSolutionOfAConsistentSystem) {
  std::mt19937 rng(11);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 20; ++trial) {
    const Tall A = random_tall(rng, 6.0);
    Square X_true;
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) X_true(i, j) = gauss(rng);
    Tall A_work = A;
    Tall B = A * X_true;
    Square X;
    Eigen::HouseholderQR<Tall> unused;
    EXPECT_GT(least_squares_solve(A_work, B, X, unused), 0.0);
    // Consistent system: forward error ~ u cond(A) (no cond^2 term, the residual is zero).
    EXPECT_LE((X - X_true).norm() / X_true.norm(), 1e2 * kUnitRoundoff * 1e6) << trial;
  }
}

TEST(SmallLeastSquares, ReportsARankDeficientMatrixAsZeroConditioning) {
  Tall A = Tall::Zero();
  A.leftCols<5>().setIdentity();  // column 6 is zero
  Tall B = Tall::Ones();
  Square X;
  Eigen::HouseholderQR<Tall> unused;
  EXPECT_EQ(least_squares_solve(A, B, X, unused), 0.0);
}

TEST(SmallLeastSquares, DynamicSizeGivesTheSameSolution) {
  std::mt19937 rng(3);
  const Tall A = random_tall(rng, 3.0);
  Tall B = Tall::Identity();
  Tall A_work = A, B_work = B;
  Square X_fixed;
  Eigen::HouseholderQR<Tall> unused;
  const double fixed_conditioning = least_squares_solve(A_work, B_work, X_fixed, unused);
  Eigen::MatrixXd A_dynamic = A, B_dynamic = B, X_dynamic(6, 6);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr;
  const double dynamic_conditioning = least_squares_solve(A_dynamic, B_dynamic, X_dynamic, qr);
  // Two backward-stable solves of a system with cond 1e3: agreement to ~ u cond^2.
  EXPECT_LE((X_fixed - X_dynamic).norm() / X_fixed.norm(), 1e2 * kUnitRoundoff * 1e6);
  EXPECT_NEAR(fixed_conditioning, dynamic_conditioning, 1e2 * kUnitRoundoff * 1e3 * fixed_conditioning);
}

}  // namespace
