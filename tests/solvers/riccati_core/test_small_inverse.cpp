// invert_in_place and solve_in_place (Gauss–Jordan, small fixed sizes) against
// Eigen's PartialPivLU, an independent implementation, and the identity A A^-1 = I.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include "solvers/riccati/dense/small_inverse.hpp"
#include "tests/support/random_matrices.hpp"

namespace {

using qsddre::riccati::invert_in_place;
using qsddre::riccati::invert_with_pivots;
using qsddre::riccati::solve_in_place;

template <int N>
void check_random(unsigned seed, double conditioning_decades) {
  std::mt19937 rng(seed);
  using Mat = Eigen::Matrix<double, N, N>;
  Eigen::Matrix<double, N, 1> sigma;  // A = Q1 diag(sigma) Q2: singular values spread over conditioning_decades
  const Mat A = qsddre::testing::random_matrix_with_spread<N>(rng, conditioning_decades, &sigma);
  Mat inverse = A;
  const auto report = invert_in_place(inverse);
  ASSERT_FALSE(report.singular);
  const Eigen::PartialPivLU<Mat> lu(A);
  const double cond = std::pow(10.0, conditioning_decades);
  // Both inverses are backward stable: they agree to ~ n u cond(A) relative.
  EXPECT_LE((inverse - lu.inverse()).norm() / lu.inverse().norm(), 1e2 * N * 2.2e-16 * cond) << "seed " << seed;
  // A A^-1 = I to ~ n u cond(A) as well.
  EXPECT_LE((A * inverse - Mat::Identity()).norm(), 1e2 * N * 2.2e-16 * cond) << "seed " << seed;
  // The pivot sequence of LU with partial pivoting of A^T (column-major storage
  // read as row-major, small_inverse.hpp): the same log|det| and pivots.
  const Eigen::PartialPivLU<Mat> lu_of_transpose(A.transpose());
  const auto lu_pivots = lu_of_transpose.matrixLU().diagonal().cwiseAbs();
  // log|det| = sum of log|pivot|: the relative pivot errors (~ n u cond(A) each, see below) add up.
  const double log_det_tolerance = 1e2 * N * N * 2.2e-16 * cond;
  EXPECT_NEAR(report.log_abs_determinant, lu_pivots.array().log().sum(), log_det_tolerance);
  // The smallest pivot is a Schur complement after cancellation: relative rounding ~ n u cond(A).
  EXPECT_NEAR(report.pivot_ratio(), lu_pivots.minCoeff() / lu_pivots.maxCoeff(),
              1e2 * N * 2.2e-16 * cond * report.pivot_ratio());
  // and |det A| = prod sigma_i exactly (Q1, Q2 orthogonal)
  EXPECT_NEAR(report.log_abs_determinant, sigma.array().log().sum(), log_det_tolerance);
}

TEST(SmallInverse, MatchesLuOnRandomMatrices6And12) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    check_random<6>(seed, 0.0);
    check_random<6>(seed, 6.0);
    check_random<12>(seed, 0.0);
    check_random<12>(seed, 8.0);
  }
}

TEST(SmallInverse, LogDeterminantOfHugeAndTinyPivotsDoesNotOverflow) {
  // |det| = (1e200)^12 and (1e-200)^12 are far outside double range; the
  // log is exact: 12 * (+-200) ln 10 (rounding of a sum of 12 logs of size 460).
  for (const double scale : {1e200, 1e-200}) {
    Eigen::Matrix<double, 12, 12> A = scale * Eigen::Matrix<double, 12, 12>::Identity();
    A(0, 11) = 0.5 * scale;  // not diagonal, still det = scale^12
    const auto report = invert_in_place(A);
    ASSERT_FALSE(report.singular);
    EXPECT_NEAR(report.log_abs_determinant, 12.0 * std::log(scale), 1e-12 * 12.0 * std::abs(std::log(scale)));
  }
}

// The pivot product's renormalisation reads the exponent off the bits; it
// must give std::frexp's mantissa and exponent bit for bit, normal or not.
TEST(SmallInverse, BinaryExponentSplitEqualsFrexp) {
  std::vector<double> values{1.0,
                             0.5,
                             0.75,
                             3.0,
                             1e300,
                             1e-300,
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::min(),
                             std::nextafter(std::numeric_limits<double>::min(), 1.0),
                             std::numeric_limits<double>::denorm_min(),
                             0.5 * std::numeric_limits<double>::min(),
                             0.0};
  std::mt19937_64 rng(29);
  for (int i = 0; i < 10000; ++i) {  // random bit patterns: every exponent, sign and mantissa
    const double x = std::bit_cast<double>(rng());
    if (std::isfinite(x)) values.push_back(x);  // either sign: the sign bit is kept
  }
  for (const double x : values) {
    int expected_exponent = 0, exponent = 0;
    const double expected = std::frexp(x, &expected_exponent);
    const double mantissa = qsddre::riccati::detail::split_binary_exponent(x, exponent);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(mantissa), std::bit_cast<std::uint64_t>(expected)) << x;
    EXPECT_EQ(exponent, expected_exponent) << x;
  }
}

// Subnormal pivots (the library's frexp path) still give log|det| exactly.
TEST(SmallInverse, LogDeterminantOfSubnormalPivots) {
  const double tiny = 1e-310;  // subnormal
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Identity();
  A(2, 2) = tiny;
  A(4, 4) = tiny;
  const auto report = invert_in_place(A);
  ASSERT_FALSE(report.singular);
  // Both sides are sums of a few correctly rounded terms of size ~700 (logs,
  // exponent * ln 2): a few u of 1428 each, so 8 u relative covers both.
  EXPECT_NEAR(report.log_abs_determinant, 2.0 * std::log(tiny),
              8 * std::numeric_limits<double>::epsilon() * 2.0 * std::abs(std::log(tiny)));
}

// 40 pivots of 2^-100 * 0.75: the determinant (~1e-1210) is far below the
// double range, the mantissa product (0.75^40 ~ 1e-5) is not; log|det| =
// 40 (log 0.75 - 100 ln 2) in closed form.
TEST(SmallInverse, LogDeterminantBeyondTheDoubleRange) {
  constexpr int kN = 40;
  const double pivot = 0.75 * std::ldexp(1.0, -100);
  Eigen::Matrix<double, kN, kN> A = pivot * Eigen::Matrix<double, kN, kN>::Identity();
  // off-diagonal: a real elimination; below A's diagonal is above that of the
  // A^T the elimination sees (small_inverse.hpp), so no interchange: the same pivots
  A(kN - 1, 0) = 1.0;
  const auto report = invert_in_place(A);
  ASSERT_FALSE(report.singular);
  const double expected = kN * (std::log(0.75) - 100.0 * std::log(2.0));
  // A few correctly rounded terms of size ~2800 on each side: 8 u relative.
  EXPECT_NEAR(report.log_abs_determinant, expected, 8 * std::numeric_limits<double>::epsilon() * std::abs(expected));
  EXPECT_EQ(report.min_abs_pivot, pivot);
  EXPECT_EQ(report.max_abs_pivot, pivot);
}

TEST(SmallInverse, PivotingHandlesAZeroLeadingEntry) {
  Eigen::Matrix<double, 3, 3> A;
  A << 0, 1, 2, 1, 0, 3, 4, -3, 8;  // a(0,0) = 0: needs a row interchange
  Eigen::Matrix<double, 3, 3> inverse = A;
  ASSERT_FALSE(invert_in_place(inverse).singular);
  Eigen::Matrix<double, 3, 3> expected;  // exact, by the adjugate: det A = -2
  expected << -4.5, 7.0, -1.5, -2.0, 4.0, -1.0, 1.5, -2.0, 0.5;
  EXPECT_LE((inverse - expected).norm(), 1e-14);  // a few roundings on O(1) entries
}

TEST(SmallInverse, SingularMatrixIsReported) {
  Eigen::Matrix<double, 3, 3> A;
  A << 1, 2, 3, 2, 4, 6, 1, 0, 1;  // row 2 = 2 row 1
  EXPECT_TRUE(invert_in_place(A).singular);
  Eigen::Matrix<double, 2, 2> nan_matrix;
  nan_matrix << std::nan(""), 1, 1, 1;
  EXPECT_TRUE(invert_in_place(nan_matrix).singular);
}

TEST(SmallInverse, DynamicSizeGivesTheSameReportThroughEigensLu) {
  Eigen::Matrix<double, 3, 3> A;
  A << 0, 1, 2, 1, 0, 3, 4, -3, 8;
  Eigen::Matrix<double, 3, 3> fixed_inverse;
  Eigen::PartialPivLU<Eigen::Matrix<double, 3, 3>> fixed_lu;
  Eigen::MatrixXd dynamic_inverse;
  Eigen::PartialPivLU<Eigen::MatrixXd> dynamic_lu;
  const auto fixed = invert_with_pivots(A, fixed_inverse, fixed_lu);
  const auto dynamic = invert_with_pivots(Eigen::MatrixXd(A), dynamic_inverse, dynamic_lu);
  ASSERT_FALSE(fixed.singular);
  ASSERT_FALSE(dynamic.singular);
  // The same |det| = 2 and inverse, to a few roundings of O(1) numbers; the
  // pivots of A's LU at dynamic size (4, 1, 1/2), of A^T's at fixed size
  // (column-major storage read as row-major: 2, 1.5, 2/3).
  EXPECT_NEAR(dynamic.log_abs_determinant, std::log(2.0), 1e-14);
  EXPECT_NEAR(fixed.log_abs_determinant, dynamic.log_abs_determinant, 1e-14);
  EXPECT_NEAR(dynamic.pivot_ratio(), 0.5 / 4.0, 1e-14);
  EXPECT_NEAR(fixed.pivot_ratio(), (2.0 / 3.0) / 2.0, 1e-14);
  EXPECT_LE((fixed_inverse - dynamic_inverse).norm(), 1e-14);
  Eigen::MatrixXd singular(3, 3);
  singular << 1, 2, 3, 2, 4, 6, 1, 0, 1;
  const auto report = invert_with_pivots(Eigen::MatrixXd(singular), dynamic_inverse, dynamic_lu);
  EXPECT_TRUE(report.singular);
  EXPECT_EQ(report.pivot_ratio(), 0.0);
}

template <int N>
void check_solve(unsigned seed) {
  using Mat = Eigen::Matrix<double, N, N>;
  std::srand(seed);  // Eigen's Random(): uniform in [-1, 1], from std::rand
  const Mat A = Mat::Random();
  const Mat B = Mat::Random();
  const Eigen::PartialPivLU<Mat> lu(A);
  const Mat expected = lu.solve(B);
  Mat work = A, X = B;
  const auto report = solve_in_place(work, X);
  ASSERT_FALSE(report.singular);
  // Random matrices: cond(A) ~ n-ish (printed on failure); both solves are
  // within ~ n u cond(A) of exact.
  const double cond = lu.inverse().norm() * A.norm();
  EXPECT_LE((X - expected).norm() / expected.norm(), 1e2 * N * 2.2e-16 * cond) << "seed " << seed << " cond " << cond;
  // Same pivot sequence as LU: the pivots agree to ~ n u cond(A) relative (as in check_random).
  const auto lu_pivots = lu.matrixLU().diagonal().cwiseAbs();
  const double pivot_tolerance = 1e2 * N * 2.2e-16 * cond;
  EXPECT_NEAR(report.log_abs_determinant, lu_pivots.array().log().sum(), N * pivot_tolerance);
  EXPECT_NEAR(report.min_abs_pivot, lu_pivots.minCoeff(), pivot_tolerance * lu_pivots.minCoeff());
  EXPECT_NEAR(report.max_abs_pivot, lu_pivots.maxCoeff(), pivot_tolerance * lu_pivots.maxCoeff());
}

TEST(SmallInverse, SolveMatchesLuOnRandomSystems6And12) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    check_solve<6>(seed);
    check_solve<12>(seed + 50);
  }
}

TEST(SmallInverse, SolveHandlesAZeroLeadingEntryAndReportsSingular) {
  Eigen::Matrix<double, 3, 3> A;
  A << 0, 1, 2, 1, 0, 3, 4, -3, 8;  // a(0,0) = 0: needs a row interchange
  Eigen::Matrix<double, 3, 2> B;
  B << 1, 0, 0, 1, 0, 2;
  Eigen::Matrix<double, 3, 2> X = B;
  Eigen::Matrix<double, 3, 3> work = A;
  ASSERT_FALSE(solve_in_place(work, X).singular);
  Eigen::Matrix<double, 3, 3> inverse;  // exact, by the adjugate: det A = -2
  inverse << -4.5, 7.0, -1.5, -2.0, 4.0, -1.0, 1.5, -2.0, 0.5;
  EXPECT_LE((X - inverse * B).norm(), 1e-14);  // a few roundings on O(1) entries
  work << 1, 2, 3, 2, 4, 6, 1, 0, 1;           // row 2 = 2 row 1
  X = B;
  EXPECT_TRUE(solve_in_place(work, X).singular);
}

}  // namespace

namespace {
TEST(SmallInverse, ReciprocalConditionIsTheExactFrobeniusValue) {
  // diag(2, 1/2): ||A||_F = ||A^-1||_F = sqrt(4.25), so 1 / cond_F = 1 / 4.25
  // (a few roundings of O(1) numbers); a singular matrix gives 0.
  Eigen::Matrix2d A = Eigen::Vector2d(2.0, 0.5).asDiagonal();
  Eigen::Matrix2d inverse;
  Eigen::PartialPivLU<Eigen::Matrix2d> lu;
  EXPECT_NEAR(qsddre::riccati::invert_with_reciprocal_condition(A, inverse, lu), 1.0 / 4.25, 1e-15);
  EXPECT_NEAR(inverse(1, 1), 2.0, 1e-15);
  A << 1, 2, 2, 4;
  EXPECT_EQ(qsddre::riccati::invert_with_reciprocal_condition(A, inverse, lu), 0.0);
}
}  // namespace
