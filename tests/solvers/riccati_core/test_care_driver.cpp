// The CARE driver (care_driver.hpp) against SLICOT: the extended-pencil
// method against SB02OD, the condition number and FERR against SB02QD on the
// same root, and the whole CAREX collection against SB02MD / SB02OD and the
// references (analytic X, or the binary128-refined root).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "solvers/riccati/care/care_driver.hpp"
#include "solvers/riccati/care/extended_pencil_care.hpp"
#include "tests/common/carex_evaluation.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

using Eigen::MatrixXd;
namespace rc = qsddre::riccati;
namespace qt = qsddre::testing;

const std::vector<qt::CarexExample>& small_carex() {
  static const std::vector<qt::CarexExample> examples = qt::carex_collection(false);
  return examples;
}

const std::vector<qt::CarexRow>& carex_rows() {
  static const std::vector<qt::CarexRow> rows = [] {
    std::vector<qt::CarexRow> r;
    for (const auto& c : small_carex()) r.push_back(qt::evaluate_carex(c));
    return r;
  }();
  return rows;
}

TEST(ExtendedPencilCare, MatchesSb02odOnRandomSystems) {
  for (int n : {2, 5, 12, 30}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const auto p = qt::random_stabilizable_problem(n, std::max(1, n / 3), 500u * n + seed);
      for (rc::RootSign root : {rc::RootSign::Stabilizing, rc::RootSign::AntiStabilizing}) {
        rc::CareOptions options;
        options.root = root;
        rc::ExtendedPencilCare pencil;
        MatrixXd X(n, n);
        const rc::CareReport report = pencil.solve(p.A, p.B, p.Q, p.R, options, X);
        ASSERT_TRUE(report.ok()) << report.message;
        const auto slicot = qt::slicot_sb02od(p.A, p.B, p.Q, p.R, root == rc::RootSign::Stabilizing);
        ASSERT_EQ(slicot.info, 0);
        // Same method, different code (SB02OD scales, we do not): forward
        // difference bounded by cond * eps; 1e2 n eps / rcond(U11) covers it
        // on these well-conditioned systems, as for SB02MD in test_slicot.cpp.
        const double tolerance = 1e2 * n * 2.2e-16 / std::min(report.rcond_u11, slicot.rcond) * X.norm();
        EXPECT_MATRIX_NEAR(X, slicot.X, tolerance) << "n = " << n << " seed " << seed;
      }
    }
  }
}

// Sun's condition number from the explicit n^2 x n^2 matrices of Omega^-1,
// Theta and Pi (Kronecker form, LU inverse): the exact 1-norms the
// estimator approximates, for n <= 30.
double exact_care_condition(const MatrixXd& A, const MatrixXd& S, const MatrixXd& Q, const MatrixXd& X) {
  const Eigen::Index n = A.rows(), N = n * n;
  const MatrixXd Ac = A - S * X;
  MatrixXd omega(N, N), theta_rhs(N, N), pi_rhs(N, N);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      MatrixXd E = MatrixXd::Zero(n, n);
      E(i, j) = 1.0;
      const MatrixXd image = Ac.transpose() * E + E * Ac, theta = E.transpose() * X + X * E,
                     pi = X * (0.5 * (E + E.transpose())) * X;
      omega.col(i + j * n) = Eigen::Map<const Eigen::VectorXd>(image.data(), N);
      theta_rhs.col(i + j * n) = Eigen::Map<const Eigen::VectorXd>(theta.data(), N);
      pi_rhs.col(i + j * n) = Eigen::Map<const Eigen::VectorXd>(pi.data(), N);
    }
  const MatrixXd omega_inverse = omega.partialPivLu().inverse();
  auto norm1 = [](const MatrixXd& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); };
  // The explicit inverse is itself only accurate to ~kappa(Omega) eps: no reference beyond 1e10.
  if (norm1(omega) * norm1(omega_inverse) > 1e10) return std::numeric_limits<double>::quiet_NaN();
  return (norm1(omega_inverse) * norm1(Q) + norm1(omega_inverse * theta_rhs) * norm1(A) +
          norm1(omega_inverse * pi_rhs) * norm1(S)) /
         norm1(X);
}

TEST(CareDriver, FerrWithinTenfoldOfSb02qdAndConditionOfTheExactOne) {
  int compared = 0, exact_compared = 0;
  for (std::size_t k = 0; k < carex_rows().size(); ++k) {
    const auto& row = carex_rows()[k];
    if (!(row.slicot_ferr == row.slicot_ferr) || !(row.ferr == row.ferr)) continue;
    SCOPED_TRACE(row.id + ": ferr " + std::to_string(row.ferr) + " vs SB02QD " + std::to_string(row.slicot_ferr) +
                 ", cond " + std::to_string(row.condition) + " vs " + std::to_string(row.slicot_condition));
    ++compared;
    // Required agreement: the same bound (dlacn2 on |Omega^-1| applied to the
    // same residual weight) on the same root, 10x either way. Floored at
    // 1e-16 (an estimate of exactly 0 for an exact root).
    // SB02QD caps its bound at 1 (no correct digit); ours is not capped.
    const double ferr = std::clamp(row.ferr, 1e-16, 1.0), slicot_ferr = std::clamp(row.slicot_ferr, 1e-16, 1.0);
    EXPECT_LE(ferr, 10.0 * slicot_ferr);
    EXPECT_GE(ferr, 0.1 * slicot_ferr);
    // SB02QD's condition estimate can be far below the exact value (1.6:
    // 1.7e9 against an exact 1.4e12, 4.1: 1.4e5 against 1.9e9, the ||Pi||
    // term): ours is never below a tenth of it, and is checked against the
    // exact condition number instead (the estimator is a lower bound with
    // dlacn2's usual factor; 10x).
    EXPECT_GE(row.condition, 0.1 * row.slicot_condition);
    const auto& c = small_carex()[k];
    if (c.A.rows() > 30) continue;
    rc::CareDriver driver;
    const rc::CareSolution solution = driver.solve(c.A, c.B, c.Q, c.R, {});
    if (!solution.has_root()) continue;
    const double exact = exact_care_condition(c.A, c.B * c.R.lu().solve(c.B.transpose()), c.Q, solution.X);
    if (!(exact == exact)) continue;
    ++exact_compared;
    EXPECT_LE(solution.condition_number(), 1.0001 * exact);  // a lower bound, up to rounding
    EXPECT_GE(solution.condition_number(), 0.1 * exact);
  }
  EXPECT_GE(compared, 20);        // every small example with a root
  EXPECT_GE(exact_compared, 12);  // those with n <= 30 and kappa(Omega) <= 1e10
}

TEST(CareDriver, CarexTableMeetsTheBounds) {
  int with_reference = 0, within_tenfold = 0;
  for (const auto& row : carex_rows()) {
    std::printf("%-15s n=%3ld m=%3ld ref=%-8s %-6s %-19s err=%.2e ferr=%.2e cond=%.2e md=%.2e od=%.2e qd_ferr=%.2e\n",
                row.id.c_str(), static_cast<long>(row.n), static_cast<long>(row.m), row.reference.c_str(),
                row.method.c_str(), row.status.c_str(), row.our_error, row.ferr, row.condition, row.sb02md_error,
                row.sb02od_error, row.slicot_ferr);
    if (row.reference == "none") continue;
    ++with_reference;
    SCOPED_TRACE(row.id + " " + row.status + ": " + row.message);
    // The returned root (success or not) within 10x of the best peer's error.
    const bool within = row.our_error <= 10.0 * std::max(row.best_peer_error(), 1e-15);
    if (within) ++within_tenfold;
    // Every example not within 10x of the best peer fails with a named reason.
    if (!within) {
      EXPECT_FALSE(row.ok);
      EXPECT_FALSE(row.message.empty());
    }
    // No success whose true error exceeds 100 x its own forward error bound.
    if (row.ok) {
      EXPECT_LE(row.our_error, 100.0 * std::max(row.ferr, 1e-16));
    }
  }
  EXPECT_GE(with_reference, 20);
  EXPECT_GE(within_tenfold, 0.9 * with_reference) << within_tenfold << " of " << with_reference;
}

TEST(CareDriver, IndefiniteQExamplesAreSolvedAndTheImaginaryAxisCaseFails) {
  int found = 0;
  for (const auto& row : carex_rows()) {
    if (row.id == "2.5") {  // eps = 0: Hamiltonian eigenvalues +-i on the imaginary axis
      ++found;
      EXPECT_EQ(row.status, "hamiltonian-imaginary-axis") << row.message;
      continue;
    }
    if (row.id != "1.3" && row.id != "1.4" && row.id != "2.5:eps=1" && row.id != "2.5:eps=1e-06") continue;
    ++found;
    SCOPED_TRACE(row.id + ": " + row.message);
    EXPECT_TRUE(row.ok);
    EXPECT_NE(row.reference, "none");
    // Accurate as the problem allows: within 100 x FERR and <= 1e-8 (these are well conditioned).
    EXPECT_LE(row.our_error, std::max(100.0 * row.ferr, 1e-15));
    EXPECT_LE(row.our_error, 1e-8);
  }
  EXPECT_EQ(found, 5) << "1.3, 1.4, 2.5 with eps = 1, 1e-6 and 0 must all be in the collection";
}

TEST(CareDriver, AutoChoosesThePencilForNearlySingularR) {
  for (const auto& row : carex_rows()) {
    if (row.id != "2.2") continue;  // R = [[1 + eps, 1], [1, 1]], eps = 1e-8: rcond(R) ~ 2.5e-9
    EXPECT_EQ(row.method, "pencil");
    // More accurate than both peers (SB02MD forms S; measured 6e-13 against
    // 8e-10 and 1.4e-9); Sun's condition number (7.8e9, perturbations of S)
    // makes FERR ~1e-5, above the default tolerance: a named refusal with the root.
    EXPECT_LE(row.our_error, row.best_peer_error());
    EXPECT_LE(row.our_error, row.ferr);
    if (!row.ok) {
      EXPECT_NE(row.message.find("forward error bound FERR"), std::string::npos) << row.message;
    }
    return;
  }
  FAIL() << "CAREX 2.2 missing from the collection";
}

TEST(CareDriver, EveryMethodSolvesAWellConditionedCareAndReportsItself) {
  const auto p = qt::random_stabilizable_problem(8, 3, 77);
  const auto slicot = qt::slicot_sb02od(p.A, p.B, p.Q, p.R, true);
  ASSERT_EQ(slicot.info, 0);
  for (rc::CareAlgorithm method :
       {rc::CareAlgorithm::Schur, rc::CareAlgorithm::Pencil, rc::CareAlgorithm::Sign, rc::CareAlgorithm::Auto}) {
    rc::CareDriver driver;
    rc::CareDriverOptions options;
    options.algorithm = method;
    const rc::CareSolution solution = driver.solve(p.A, p.B, p.Q, p.R, options);
    ASSERT_TRUE(solution.ok()) << to_string(method) << ": " << solution.report.message;
    EXPECT_EQ(solution.method, method == rc::CareAlgorithm::Auto ? rc::CareAlgorithm::Schur : method);
    // FERR is a bound on the max-entry relative error: checked against SB02OD's root.
    const double difference = qt::max_relative_error(solution.X, slicot.X);
    EXPECT_LE(difference, 100.0 * solution.forward_error_bound() + 1e-14) << to_string(method);
    EXPECT_GT(solution.condition_number(), 1.0);
  }
}

// The binary128-refined reference (care_reference.hpp) against the
// collection's analytic X: started from SB02MD's root, it must land on the
// analytic root to a few ulps of max|X| wherever the refinement converges.
TEST(CareReference, RefinementReproducesTheAnalyticRoots) {
  int checked = 0;
  for (const auto& c : small_carex()) {
    if (c.X_exact.size() == 0) continue;
    const MatrixXd S = c.B * c.R.lu().solve(c.B.transpose());
    const auto start = qt::slicot_care(c.A, S, c.Q, true);
    if (start.info != 0) continue;
    const qt::CareReference ref = qt::refine_care_reference(c.A, c.B, c.Q, c.R, start.X);
    if (!ref.converged) continue;
    ++checked;
    // Converged means the last correction was <= 8 eps max|X|. The analytic X
    // solves the CARE of the exact parameters; the stored data are rounded
    // (relative eps), which moves the root by up to cond * eps (2.5 with
    // eps = 1e-6: cond 9e6, measured 2.8e-11): 64 eps max(1, cond) allows both.
    rc::CareDriver driver;
    const double condition = driver.solve(c.A, c.B, c.Q, c.R, {}).condition_number();
    EXPECT_LE(qt::max_relative_error(ref.X, c.X_exact),
              64 * std::numeric_limits<double>::epsilon() * std::max(1.0, condition))
        << c.id;
  }
  EXPECT_GE(checked, 8);
}

TEST(CareDriver, BadInputNamesTheMatrix) {
  const MatrixXd A = MatrixXd::Identity(2, 2), B = MatrixXd::Ones(2, 1), R = MatrixXd::Ones(1, 1);
  MatrixXd Q = MatrixXd::Identity(2, 2);
  rc::CareDriver driver;
  Q(0, 1) = 1.0;  // not symmetric
  try {
    driver.solve(A, B, Q, R, {});
    FAIL() << "non-symmetric Q accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Q is not symmetric"), std::string::npos) << e.what();
  }
  EXPECT_THROW(driver.solve(A, MatrixXd::Ones(3, 1), MatrixXd::Identity(2, 2), R, {}), std::invalid_argument);
  MatrixXd A_nan = A;
  A_nan(1, 1) = std::nan("");
  EXPECT_THROW(driver.solve(A_nan, B, MatrixXd::Identity(2, 2), R, {}), std::invalid_argument);
}

TEST(CareDriver, AlgorithmNamesRoundTrip) {
  for (const char* name : {"auto", "schur", "pencil", "sign"}) {
    const auto algorithm = rc::care_algorithm_from_string(name);
    ASSERT_TRUE(algorithm.has_value()) << name;
    EXPECT_EQ(rc::to_string(*algorithm), name);
  }
  EXPECT_FALSE(rc::care_algorithm_from_string("newton").has_value());
}

}  // namespace
