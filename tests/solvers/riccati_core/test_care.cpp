// CARE (Schur, Newton–Kleinman, sign function) against the CAREX benchmark collection as
// SciPy's test suite runs it, both spellings of the negative root, and every
// failure status the CARE produces.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <utility>
#include <vector>

#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/care/sign_function_care.hpp"
#include "tests/common/carex_cases.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

using Eigen::MatrixXd;
using qsddre::riccati::Balancing;
using qsddre::riccati::CareOptions;
using qsddre::riccati::CareSolver;
using qsddre::riccati::CareStatus;
using qsddre::riccati::RootSign;
using qsddre::testing::carex18_heat_flow;
using qsddre::testing::carex20_rotating_axle;
using qsddre::testing::carex_cases;
using qsddre::testing::CarexCase;
using qsddre::testing::diag;
using qsddre::testing::mat;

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
// carex20 (n = 421, SciPy xfails it) costs ~4 s per Schur solve and ~2 s for
// the sign method here, ~11 s for its two tests: disabled by default; run it with
// --gtest_also_run_disabled_tests --gtest_filter='*carex20*'.
INSTANTIATE_TEST_SUITE_P(DISABLED_ScipyLargeCases, Carex, ::testing::Values(carex20_rotating_axle()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Care, NewtonRefinementRescuesTheSchurRootOfCarex18) {
  // CAREX 18: ||X||_F ~ 7e-4 against ||A||_F ~ 6e3. The Schur root's residual
  // relative to ||X|| is ~1.2e-8, just above the 1e-8 check; one Newton step
  // in correction form brings it to rounding level.
  const CarexCase c = carex18_heat_flow();
  const MatrixXd S = c.B * c.R.lu().solve(c.B.transpose());
  CareSolver care;
  CareOptions unrefined;
  unrefined.max_refinement_steps = 0;
  MatrixXd X_schur(100, 100), X(100, 100);
  const auto refused = care.solve_schur(c.A, S, c.Q, unrefined, X_schur);
  ASSERT_EQ(refused.status, CareStatus::InaccurateResult) << refused.message;
  EXPECT_GT(refused.relative_residual, 1e-8);
  const auto report = care.solve_schur(c.A, S, c.Q, {}, X);
  ASSERT_TRUE(report.ok()) << report.message;
  EXPECT_EQ(report.refinement_steps, 1);
  // Independent residual (SciPy's formula): 100x below the check (measured:
  // 7e-14). The step is a correction of the Schur root, smaller relative to X
  // than that root's relative residual (measured: 3e-10 against 1.2e-8), not a
  // jump to another root, which would move X by O(||X||).
  EXPECT_LE(scipy_residual(c, X).norm() / X.norm(), 1e-10);
  EXPECT_LE((X - X_schur).norm(), refused.relative_residual * X.norm());
  // A threshold no root can meet: refinement stops when the residual stops
  // falling and the refusal names both residuals.
  CareOptions impossible;
  impossible.max_relative_residual = 0.0;
  const auto still_refused = care.solve_schur(c.A, S, c.Q, impossible, X);
  EXPECT_EQ(still_refused.status, CareStatus::InaccurateResult);
  EXPECT_NE(still_refused.message.find("Newton refinement steps"), std::string::npos) << still_refused.message;
}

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
  EXPECT_EQ(report.status, CareStatus::HamiltonianImaginaryAxis);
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
  EXPECT_EQ(report.status, CareStatus::NoStabilizingSolution);
  EXPECT_NE(report.message.find("rcond(U11) = 0"), std::string::npos) << report.message;
  // Mirror image for the anti-stabilising root: x' = -x.
  CareOptions anti;
  anti.root = RootSign::AntiStabilizing;
  const auto mirrored = care.solve_schur(mat(1, 1, {-1}), mat(1, 1, {0}), mat(1, 1, {0}), anti, X);
  EXPECT_EQ(mirrored.status, CareStatus::NoStabilizingSolution);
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
  EXPECT_EQ(report.status, CareStatus::InaccurateResult);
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
  // Decoupled: each axis is x = [p, v], A = [[0, 1], [0, -a]], b = [0, 1],
  // Q = diag(q_p, q_v), R = 1. Entry by entry the CARE gives x12^2 = q_p,
  // x22^2 + 2 a x22 = 2 x12 + q_v, x11 = x12 (a + x22); the stabilising root
  // takes the positive square roots.
  EXPECT_EQ(r.decoupled_groups, 3);
  const double a = -p.A(3, 3), q_p = p.Q(0, 0), q_v = p.Q(3, 3);
  const double x12 = std::sqrt(q_p), x22 = -a + std::sqrt(a * a + 2 * x12 + q_v), x11 = x12 * (a + x22);
  MatrixXd expected = MatrixXd::Zero(6, 6);
  for (int axis = 0; axis < 3; ++axis) {
    expected(axis, axis) = x11;
    expected(axis, axis + 3) = expected(axis + 3, axis) = x12;
    expected(axis + 3, axis + 3) = x22;
  }
  // A 4 x 4 Hamiltonian per axis with rcond(U11) ~ 0.5: the root to ~10 eps
  // of its largest entry (0.52; measured: 1.7e-16).
  EXPECT_MATRIX_NEAR(X, expected, 1.2e-15);
}

}  // namespace

// ---- Sign-function method (sign_function_care.hpp): both roots at once -------------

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

// The sign method returns both roots or neither. Where the anti-stabilising
// root does not exist it reports NoStabilizingSolution, a legitimate status
// even where SciPy (stabilising root only) passes: carex6 and carex18, like
// carex2, 7 and 19, have a singular anti-stable basis in the Schur method too
// (rcond(U11) ~ 1e-16 .. 1e-19).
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

// The stopping rules (sign_function_care.cpp) save the steps that cannot
// change Z: translation reaches Z^2 = I to rounding after its 2 Newton steps,
// orientation after 3 Newton and 2 Newton–Schulz steps at hover, and along the
// trajectory needs at most one Newton–Schulz step more. A rule that takes a
// step past the defect floor (or one that stops before it) fails here; the
// roots' accuracy at these counts is the test above.
TEST(CareSign, StopsAtTheDefectFloorWithoutAWastedStep) {
  const struct {
    const char* name;
    qsddre::riccati::SubsystemProblem problem;
    int max_steps;
  } cases[] = {
      {"translation", qsddre::testing::translation_problem(), 2},
      {"orientation at hover", qsddre::testing::orientation_hover(), 5},
      {"orientation at t = 0.7 s", qsddre::testing::orientation_along_trajectory(0.7), 6},
      {"orientation at t = 2.3 s", qsddre::testing::orientation_along_trajectory(2.3), 6},
  };
  for (const auto& c : cases) {
    const Eigen::Matrix<double, 6, 6> S = qsddre::testing::input_weight_s(c.problem.B, c.problem.R);
    SignFunctionCare<6> sign;
    const auto report = sign.solve(c.problem.A, S, c.problem.Q, CareOptions{});
    ASSERT_TRUE(report.ok()) << c.name << ": " << report.message;
    EXPECT_LE(report.iterations, c.max_steps) << c.name;
    EXPECT_GE(report.iterations, 2) << c.name << ": no Hamiltonian here is its own sign";
    // Rounding level, as the balanced Schur method reaches on these problems.
    EXPECT_LT(std::max(report.stabilizing_relative_residual, report.anti_stabilizing_relative_residual), 1e-13)
        << c.name;
  }
}

// Both extraction routes against the analytic roots: the top-block formulas
// (X+ = -W12^-1 (W11 + I), X- = X+ + 2 W12^-1) on a well-conditioned problem,
// and the least-squares route when W12 = -2 (X+ - X-)^-1 is ill-conditioned:
// the second mode is nearly uncontrollable (s = weak_input), so X+ - X- ~
// 2 |a| / s there. Two scalar CAREs 2 a x - s x^2 + q = 0, rotated by an
// orthogonal U so that nothing is diagonal: X = U diag(x) U^T.
TEST(CareSign, TopBlockAndLeastSquaresExtractionBothGiveTheTrueRoots) {
  const double angle = 0.7;
  MatrixXd U(2, 2);
  U << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  for (const double weak_input : {1.0, 1e-4, 1e-6, 1e-8}) {
    const Eigen::Vector2d a(0.5, -1.0), s(1.0, weak_input), q(2.0, 1.0);
    const MatrixXd A = U * a.asDiagonal() * U.transpose();
    const MatrixXd S = U * s.asDiagonal() * U.transpose();
    const MatrixXd Q = U * q.asDiagonal() * U.transpose();
    SignFunctionCare<Eigen::Dynamic> sign;
    CareOptions options;
    // X- is conditioned like 1 / s (below), so its residual is ~ u / s: at s = 1e-8
    // that is at the default 1e-8 (measured 1.9e-9 with an LU Newton inverse, 2.5e-8 with an LDL^T one).
    options.max_relative_residual = std::max(options.max_relative_residual, 1e2 * 2.2e-16 / weak_input);
    const auto report = sign.solve(A, S, Q, options);
    ASSERT_TRUE(report.ok()) << weak_input << ": " << report.message;
    Eigen::Vector2d x_plus, x_minus;
    for (int i = 0; i < 2; ++i) {  // the roots without cancellation
      const double root = std::sqrt(a(i) * a(i) + s(i) * q(i));
      x_plus(i) = a(i) > 0.0 ? (a(i) + root) / s(i) : q(i) / (root - a(i));
      x_minus(i) = a(i) > 0.0 ? -q(i) / (root + a(i)) : (a(i) - root) / s(i);
    }
    const MatrixXd X_plus = U * x_plus.asDiagonal() * U.transpose();
    const MatrixXd X_minus = U * x_minus.asDiagonal() * U.transpose();
    // Top-block route when W12 is well conditioned; least squares once the
    // top-block residual exceeds 1e-13, here because rcond(W12) ~ 1.5 s (the
    // top-block X+ had error 7e-13 / 5e-11 / 3e-9 at s = 1e-4 / 1e-6 / 1e-8).
    EXPECT_EQ(report.least_squares_extraction, weak_input < 1e-2) << weak_input;
    // X+ is well conditioned in every case: rounding level (observed <= 7e-16).
    EXPECT_LE((sign.stabilizing() - X_plus).norm() / X_plus.norm(), 1e-14) << weak_input;
    // X- has a mode of size 2 / s: its conditioning grows like 1 / s (observed 2e-13 at 1e-4, 1.3e-9 at 1e-8).
    EXPECT_LE((sign.anti_stabilizing() - X_minus).norm() / X_minus.norm(), 1e2 * 2.2e-16 / weak_input) << weak_input;
    // (X+ - X-)^-1 = -W12 / 2: W's entries are O(1) and inherit the same 1 / s
    // conditioning (observed 2e-13 at 1e-4, 1.6e-10 at 1e-8).
    const MatrixXd gap_inverse = (X_plus - X_minus).inverse();
    EXPECT_LE((sign.inverse_root_gap() - gap_inverse).norm(), 1e2 * 2.2e-16 / weak_input) << weak_input;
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
  EXPECT_EQ(zero.status, CareStatus::HamiltonianImaginaryAxis);
  EXPECT_NE(zero.message.find("singular"), std::string::npos) << zero.message;
}

}  // namespace sign_tests
