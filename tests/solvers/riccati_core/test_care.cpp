// CARE (Schur, Newton–Kleinman, sign function) against the CAREX benchmark collection as
// SciPy's test suite runs it, both spellings of the negative root, and every
// failure status the CARE produces.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "solvers/riccati/care.hpp"
#include "solvers/riccati/care_sign.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/common/quadrotor_problems.hpp"

namespace {

using Eigen::MatrixXd;
using qsddre::riccati::Balancing;
using qsddre::riccati::CareOptions;
using qsddre::riccati::CareSolver;
using qsddre::riccati::RiccatiStatus;
using qsddre::riccati::RootSign;

struct CarexCase {
  const char* name;
  MatrixXd A, B, Q, R;
  int scipy_min_decimal;  ///< SciPy's demanded decimals of |residual| entries; -1 = SciPy marks it failing
};

MatrixXd diag(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v(i++) = x;
  return v.asDiagonal();
}
MatrixXd mat(Eigen::Index rows, Eigen::Index cols, std::initializer_list<double> row_major) {
  MatrixXd m(rows, cols);
  auto it = row_major.begin();
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = *it++;
  return m;
}

// scipy/linalg/tests/test_solvers.py, TestSolveContinuousAre: the inline
// cases (carex 6, 15, 18, 19, 20 need SciPy's .npz data files and are not
// reproduced here), with SciPy's min_decimal per case.
std::vector<CarexCase> carex_cases() {
  std::vector<CarexCase> c;
  c.push_back({"carex1", mat(2, 2, {0, 1, 0, 0}), mat(2, 1, {0, 1}), diag({1, 2}), mat(1, 1, {1}), 14});
  c.push_back({"carex2", mat(2, 2, {4, 3, -4.5, -3.5}), mat(2, 1, {1, -1}), mat(2, 2, {9, 6, 6, 4}), mat(1, 1, {1}), 12});
  c.push_back({"carex3",
               mat(4, 4, {0, 1, 0, 0, 0, -1.89, 0.39, -5.53, 0, -0.034, -2.98, 2.43, 0.034, -0.0011, -0.99, -0.21}),
               mat(4, 2, {0, 0, 0.36, -1.6, -0.95, -0.032, 0.03, 0}),
               mat(4, 4, {2.313, 2.727, 0.688, 0.023, 2.727, 4.271, 1.148, 0.323, 0.688, 1.148, 0.313, 0.102, 0.023,
                          0.323, 0.102, 0.083}),
               MatrixXd::Identity(2, 2), 13});
  {
    MatrixXd A = mat(8, 8, {-0.991, 0.529, 0, 0, 0, 0, 0, 0, 0.522, -1.051, 0.596, 0, 0, 0, 0, 0,
                            0, 0.522, -1.118, 0.596, 0, 0, 0, 0, 0, 0, 0.522, -1.548, 0.718, 0, 0, 0,
                            0, 0, 0, 0.922, -1.64, 0.799, 0, 0, 0, 0, 0, 0, 0.922, -1.721, 0.901, 0,
                            0, 0, 0, 0, 0, 0.922, -1.823, 1.021, 0, 0, 0, 0, 0, 0, 0.922, -1.943});
    MatrixXd B = mat(2, 8, {3.84, 4.00, 37.60, 3.08, 2.36, 2.88, 3.08, 3.00, -2.88, -3.04, -2.80, -2.32, -3.32,
                            -3.82, -4.12, -3.96}).transpose() * 0.001;
    MatrixXd Q = mat(8, 8, {1.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.1, 0.0, 1.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0,
                            0.0, 0.0, 1.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0,
                            0.5, 0.1, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.1, 0.0, 0.0,
                            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1});
    c.push_back({"carex4", A, B, Q, MatrixXd::Identity(2, 2), 14});
  }
  c.push_back({"carex5",
               mat(9, 9, {-4.019, 5.120, 0., 0., -2.082, 0., 0., 0., 0.870,   -0.346, 0.986, 0., 0., -2.340, 0., 0., 0., 0.970,
                          -7.909, 15.407, -4.069, 0., -6.450, 0., 0., 0., 2.680,
                          -21.816, 35.606, -0.339, -3.870, -17.800, 0., 0., 0., 7.390,
                          -60.196, 98.188, -7.907, 0.340, -53.008, 0., 0., 0., 20.400,
                          0, 0, 0, 0, 94.000, -147.200, 0., 53.200, 0.,   0, 0, 0, 0, 0, 94.000, -147.200, 0, 0,
                          0, 0, 0, 0, 0, 12.800, 0.000, -31.600, 0,   0, 0, 0, 0, 12.800, 0.000, 0.000, 18.800, -31.600}),
               mat(9, 3, {0.010, -0.011, -0.151, 0.003, -0.021, 0.000, 0.009, -0.059, 0.000, 0.024, -0.162, 0.000,
                          0.068, -0.445, 0.000, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}),
               MatrixXd::Identity(9, 9), MatrixXd::Identity(3, 3), 11});
  c.push_back({"carex7", diag({1, -2}), mat(2, 1, {1e-6, 0}), MatrixXd::Ones(2, 2), mat(1, 1, {1}), -1});
  c.push_back({"carex8", diag({-0.1, -0.02}), mat(2, 2, {0.100, 0.000, 0.001, 0.010}),
               mat(2, 2, {100, 1000, 1000, 10000}), MatrixXd::Ones(2, 2) + diag({1e-6, 0}), 5});
  c.push_back({"carex9", mat(2, 2, {0, 1e6, 0, 0}), mat(2, 1, {0, 1}), MatrixXd::Identity(2, 2), mat(1, 1, {1}), 7});
  c.push_back({"carex10", mat(2, 2, {1.0000001, 1, 1., 1.0000001}), MatrixXd::Identity(2, 2),
               MatrixXd::Identity(2, 2), MatrixXd::Identity(2, 2), 14});
  c.push_back({"carex11", mat(2, 2, {3, 1, 4, 2}), mat(2, 1, {1, 1}), mat(2, 2, {-11, -5, -5, -2}), mat(1, 1, {1}), 14});
  {
    const MatrixXd W = mat(3, 3, {1, -2, -2, -2, 1, -2, -2, -2, 1});
    c.push_back({"carex12", mat(3, 3, {7e6, 2e6, 0, 2e6, 6e6, -2e6, 0, -2e6, 5e6}) / 3, MatrixXd::Identity(3, 3),
                 W * diag({1e-6, 1, 1e6}) * W / 9, MatrixXd::Identity(3, 3) * 1e6, -1});
  }
  c.push_back({"carex13", mat(4, 4, {0, 0.4, 0, 0, 0, 0, 0.345, 0, 0, -0.524e6, -0.465e6, 0.262e6, 0, 0, 0, -1e6}),
               mat(4, 1, {0, 0, 0, 1e6}), diag({1, 0, 1, 0}), mat(1, 1, {1}), 9});
  c.push_back({"carex14", mat(4, 4, {-1e-6, 1, 0, 0, -1, -1e-6, 0, 0, 0, 0, 1e-6, 1, 0, 0, -1, 1e-6}),
               MatrixXd::Ones(4, 1), MatrixXd::Ones(4, 4), mat(1, 1, {1}), 14});
  {
    MatrixXd A = MatrixXd::Zero(64, 64);
    for (int i = 0; i < 64; ++i) {
      A(i, i) = -2;
      if (i > 0) A(i, i - 1) = 1;
      if (i < 63) A(i, i + 1) = 1;
    }
    A(0, 63) = 1;
    A(63, 0) = 1;
    c.push_back({"carex16", A, MatrixXd::Identity(64, 64), MatrixXd::Identity(64, 64), MatrixXd::Identity(64, 64), 14});
  }
  {
    MatrixXd A = MatrixXd::Zero(21, 21);
    for (int i = 0; i < 20; ++i) A(i, i + 1) = 1;
    MatrixXd B = MatrixXd::Zero(21, 1);
    B(20, 0) = 1;
    MatrixXd Q = MatrixXd::Zero(21, 21);
    Q(0, 0) = 1;
    c.push_back({"carex17", A, B, Q, mat(1, 1, {1}), -1});
  }
  return c;
}

// Residual as SciPy computes it: X A + A^T X + Q - (X B) R^-1 (X B)^T.
MatrixXd scipy_residual(const CarexCase& c, const MatrixXd& X) {
  const MatrixXd XB = X * c.B;
  return X * c.A + c.A.transpose() * X + c.Q - XB * c.R.lu().solve(XB.transpose());
}

class Carex : public ::testing::TestWithParam<CarexCase> {};

TEST_P(Carex, ReachesScipyAccuracyOrReportsFailure) {
  const CarexCase& c = GetParam();
  const MatrixXd S = c.B * c.R.lu().solve(c.B.transpose());
  for (Balancing balancing : {Balancing::Off, Balancing::On}) {
    CareSolver care;
    CareOptions options;
    options.balancing = balancing;
    MatrixXd X = MatrixXd::Zero(c.A.rows(), c.A.rows());
    const auto report = care.solve_schur(c.A, S, c.Q, options, X);
    SCOPED_TRACE(std::string(c.name) + (balancing == Balancing::On ? " balanced" : " unbalanced") + ": " +
                 std::string(to_string(report.status)) + " " + report.message);
    // SciPy balances by default; its accuracy is demanded of our balanced solve.
    if (c.scipy_min_decimal >= 0 && balancing == Balancing::On) {
      ASSERT_TRUE(report.ok());
      // SciPy: assert_array_almost_equal(res, 0, decimal=d) <=> max |res_ij| < 1.5 * 10^-d
      EXPECT_LT(scipy_residual(c, X).cwiseAbs().maxCoeff(), 1.5 * std::pow(10.0, -c.scipy_min_decimal));
    }
    if (report.ok()) {
      // Whatever SciPy demands, a success must be a true stabilising solution:
      // an independent residual (SciPy's formula, not ours) small relative to
      // ||X|| (1e-8 = our own acceptance threshold) and a stable closed loop
      // (eigenvalues by Eigen, not the Schur form we used).
      EXPECT_LE(scipy_residual(c, X).norm() / std::max(X.norm(), c.Q.norm()), 1e-8);
      const Eigen::VectorXcd poles = (c.A - S * X).eigenvalues();
      EXPECT_LT(poles.real().maxCoeff(), 0.0);
      EXPECT_LE((X - X.transpose()).norm(), 0.0);  // symmetrised exactly
    } else {
      EXPECT_FALSE(report.message.empty());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ScipyCases, Carex, ::testing::ValuesIn(carex_cases()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Care, NegativeRootSpellingsAgree) {
  // AntiStabilizing root of (A) vs the paper's -K_n^+ (stabilising root of -A):
  // two different Schur selections on two different Hamiltonians.
  for (const auto& p : {qsddre::testing::to_dynamic(qsddre::testing::translation_problem()),
                        qsddre::testing::to_dynamic(qsddre::testing::orientation_hover()),
                        qsddre::testing::random_stabilizable_problem(12, 4, 7)}) {
    const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
    CareSolver care;
    CareOptions options;
    options.root = RootSign::AntiStabilizing;
    MatrixXd X_anti(p.A.rows(), p.A.rows()), X_paper(p.A.rows(), p.A.rows());
    ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, options, X_anti).ok());
    const auto paper = care.solve_negative_root_paper(p.A, S, p.Q, options, X_paper);
    ASSERT_TRUE(paper.ok()) << paper.message;
    // Both are backward stable (residuals ~1e-15) on balanced Hamiltonians;
    // the forward difference is bounded by cond(balanced CARE) * eps <~ 1e-13.
    EXPECT_MATRIX_NEAR(X_paper, X_anti, 1e-12);
    // K_ss^- is negative definite when (A, Q^1/2) is observable, and -A - S K_n stable
    const Eigen::VectorXcd poles = (p.A - S * X_anti).eigenvalues();
    EXPECT_GT(poles.real().minCoeff(), 0.0);
    EXPECT_LT(Eigen::SelfAdjointEigenSolver<MatrixXd>(X_anti).eigenvalues().maxCoeff(), 0.0);
  }
}

TEST(Care, NewtonFromNearbyStartMatchesSchurAndFallsBackFromBadStart) {
  const auto p = qsddre::testing::random_stabilizable_problem(6, 3, 11);
  const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
  for (RootSign root : {RootSign::Stabilizing, RootSign::AntiStabilizing}) {
    CareSolver care;
    CareOptions options;
    options.root = root;
    MatrixXd X_schur(6, 6), X_newton(6, 6);
    ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, options, X_schur).ok());
    const MatrixXd start = X_schur * 1.05;
    const auto newton = care.solve_newton(p.A, S, p.Q, start, options, X_newton);
    ASSERT_TRUE(newton.ok()) << newton.message;
    EXPECT_FALSE(newton.fell_back);
    EXPECT_GE(newton.iterations, 2);
    // Newton converges to the same root to rounding (step tolerance 1e-12, quadratic)
    EXPECT_MATRIX_NEAR(X_newton, X_schur, 1e-12);
    // A start with the wrong closed-loop sign (the other root) must fall back, not converge elsewhere.
    MatrixXd other(6, 6);
    CareOptions other_options = options;
    other_options.root = root == RootSign::Stabilizing ? RootSign::AntiStabilizing : RootSign::Stabilizing;
    ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, other_options, other).ok());
    const auto fallback = care.solve_newton(p.A, S, p.Q, other, options, X_newton);
    ASSERT_TRUE(fallback.ok());
    EXPECT_TRUE(fallback.fell_back);
    EXPECT_MATRIX_NEAR(X_newton, X_schur, 0.0);
  }
}

TEST(Care, ImaginaryAxisHamiltonianIsReportedWithTheEigenvalue) {
  // Undamped oscillator, no input, no weight: H = diag(A, -A^T), eigenvalues +-i (semisimple).
  const MatrixXd A = mat(2, 2, {0, 1, -1, 0});
  CareSolver care;
  MatrixXd X(2, 2);
  const auto report = care.solve_schur(A, MatrixXd::Zero(2, 2), MatrixXd::Zero(2, 2), {}, X);
  EXPECT_EQ(report.status, RiccatiStatus::HamiltonianImaginaryAxis);
  EXPECT_NE(report.message.find("Hamiltonian eigenvalue"), std::string::npos) << report.message;
  EXPECT_NE(report.message.find("imaginary axis"), std::string::npos) << report.message;
  // With Q = I the axis eigenvalues are defective and computed ~sqrt(eps) off the
  // axis; the selection then succeeds formally and the residual check must refuse it.
  const auto defective = care.solve_schur(A, MatrixXd::Zero(2, 2), MatrixXd::Identity(2, 2), {}, X);
  EXPECT_FALSE(defective.ok());
  EXPECT_FALSE(defective.message.empty());
}

TEST(Care, UnstabilisableModeGivesNoStabilizingSolution) {
  // x' = x with no input and no weight: the stable eigenvector of H is [0; 1], U11 = 0.
  CareSolver care;
  MatrixXd X(1, 1);
  const auto report = care.solve_schur(mat(1, 1, {1}), mat(1, 1, {0}), mat(1, 1, {0}), {}, X);
  EXPECT_EQ(report.status, RiccatiStatus::NoStabilizingSolution);
  EXPECT_NE(report.message.find("rcond(U11) = 0"), std::string::npos) << report.message;
  // Mirror image for the anti-stabilising root: x' = -x.
  CareOptions anti;
  anti.root = RootSign::AntiStabilizing;
  const auto mirrored = care.solve_schur(mat(1, 1, {-1}), mat(1, 1, {0}), mat(1, 1, {0}), anti, X);
  EXPECT_EQ(mirrored.status, RiccatiStatus::NoStabilizingSolution);
  EXPECT_NE(mirrored.message.find("anti-stable invariant subspace"), std::string::npos) << mirrored.message;
}

TEST(Care, InaccurateResultWhenResidualExceedsThreshold) {
  const auto p = qsddre::testing::random_stabilizable_problem(6, 2, 3);
  const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
  CareSolver care;
  CareOptions strict;
  strict.max_relative_residual = 0.0;  // no computed root has a residual of exactly 0 here
  MatrixXd X(6, 6);
  const auto report = care.solve_schur(p.A, S, p.Q, strict, X);
  EXPECT_EQ(report.status, RiccatiStatus::InaccurateResult);
  EXPECT_NE(report.message.find("CARE relative residual"), std::string::npos) << report.message;
}

TEST(Care, ReportsDiagnostics) {
  const auto p = qsddre::testing::to_dynamic(qsddre::testing::translation_problem());
  const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
  CareSolver care;
  MatrixXd X(6, 6);
  const auto r = care.solve_schur(p.A, S, p.Q, {}, X);
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r.relative_residual, 1e-14);  // well-conditioned 6x6: residual at rounding level
  EXPECT_GT(r.rcond_u11, 1e-3);
  const Eigen::VectorXcd poles = (p.A - S * X).eigenvalues();
  EXPECT_NEAR(r.closed_loop_spectral_abscissa, poles.real().maxCoeff(), 1e-12);
  EXPECT_EQ(r.iterations, 0);
}

}  // namespace

// ---- Sign-function method (care_sign.hpp): both roots at once -------------

namespace sign_tests {

using qsddre::riccati::SignFunctionCare;

// Independent checks of a claimed root pair: SciPy's residual formula and the
// closed-loop spectra by Eigen's eigenvalue solver (not the sign iteration).
void expect_true_root_pair(const CarexCase& c, const MatrixXd& S, const MatrixXd& X_plus, const MatrixXd& X_minus) {
  // 1e-8: the acceptance threshold of every CARE method here (CareOptions).
  EXPECT_LE(scipy_residual(c, X_plus).norm() / std::max(X_plus.norm(), c.Q.norm()), 1e-8);
  EXPECT_LE(scipy_residual(c, X_minus).norm() / std::max(X_minus.norm(), c.Q.norm()), 1e-8);
  EXPECT_LT(Eigen::VectorXcd((c.A - S * X_plus).eigenvalues()).real().maxCoeff(), 0.0);
  EXPECT_GT(Eigen::VectorXcd((c.A - S * X_minus).eigenvalues()).real().minCoeff(), 0.0);
}

TEST_P(Carex, SignFunctionSucceedsWithTrueRootsOrReportsFailure) {
  const CarexCase& c = GetParam();
  const MatrixXd S = c.B * c.R.lu().solve(c.B.transpose());
  SignFunctionCare<Eigen::Dynamic> sign;
  const auto report = sign.solve(c.A, S, c.Q, CareOptions{});
  SCOPED_TRACE(std::string(c.name) + ": " + std::string(to_string(report.status)) + " " + report.message);
  if (report.ok())
    expect_true_root_pair(c, S, sign.stabilizing(), sign.anti_stabilizing());
  else
    EXPECT_FALSE(report.message.empty());
}

TEST(CareSign, BothRootsMatchTheOrderedSchurMethod) {
  for (int n : {2, 6, 12, 24}) {
    for (unsigned seed : {1u, 2u, 3u}) {
      const auto p = qsddre::testing::random_stabilizable_problem(n, std::max(1, n / 3), seed);
      const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
      SignFunctionCare<Eigen::Dynamic> sign;
      const auto report = sign.solve(p.A, S, p.Q, CareOptions{});
      ASSERT_TRUE(report.ok()) << "n = " << n << ": " << report.message;
      CareSolver care;
      CareOptions anti;
      anti.root = RootSign::AntiStabilizing;
      MatrixXd X_plus(n, n), X_minus(n, n);
      ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, CareOptions{}, X_plus).ok());
      ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, anti, X_minus).ok());
      // 1e-9: both methods are accurate to ~cond * eps; these random CAREs
      // have residuals ~1e-14 in both, so 5 digits of margin for conditioning.
      EXPECT_TRUE(qsddre::testing::matrices_near(sign.stabilizing(), X_plus, 1e-9)) << "n = " << n;
      EXPECT_TRUE(qsddre::testing::matrices_near(sign.anti_stabilizing(), X_minus, 1e-9)) << "n = " << n;
    }
  }
}

TEST(CareSign, FixedSizeQuadrotorRootsMatchAndConvergeQuickly) {
  for (const auto& p : {qsddre::testing::translation_problem(), qsddre::testing::orientation_hover(),
                        qsddre::testing::orientation_along_trajectory(0.7)}) {
    const Eigen::Matrix<double, 6, 6> S = qsddre::testing::input_weight_s(p.B, p.R);
    SignFunctionCare<6> sign;
    const auto report = sign.solve(p.A, S, p.Q, CareOptions{});
    ASSERT_TRUE(report.ok()) << report.message;
    EXPECT_LE(report.iterations, 12) << "scaled Newton + Newton–Schulz needs few steps here";
    // Rounding level: the balanced Schur method reaches ~1e-15 on these too.
    EXPECT_LT(report.stabilizing_relative_residual, 1e-13);
    EXPECT_LT(report.anti_stabilizing_relative_residual, 1e-13);
    CareSolver care;
    MatrixXd X_plus(6, 6);
    ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, CareOptions{}, X_plus).ok());
    EXPECT_TRUE(qsddre::testing::matrices_near(sign.stabilizing(), X_plus, 1e-10));
  }
}

TEST(CareSign, ImaginaryAxisEigenvaluesAreAFailureNotARoot) {
  // Undamped oscillator, no input: H has eigenvalues +-i, there is no dichotomy.
  const MatrixXd A = mat(2, 2, {0, 1, -1, 0});
  SignFunctionCare<Eigen::Dynamic> sign;
  const auto report = sign.solve(A, MatrixXd::Zero(2, 2), MatrixXd::Zero(2, 2), CareOptions{});
  EXPECT_FALSE(report.ok());
  EXPECT_FALSE(report.message.empty());
  // x' = 0 with no input: eigenvalue 0, Z singular at the first step.
  const auto zero = sign.solve(MatrixXd::Zero(1, 1), MatrixXd::Zero(1, 1), MatrixXd::Zero(1, 1), CareOptions{});
  EXPECT_EQ(zero.status, RiccatiStatus::HamiltonianImaginaryAxis);
  EXPECT_NE(zero.message.find("singular"), std::string::npos) << zero.message;
}

}  // namespace sign_tests
