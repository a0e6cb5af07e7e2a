// Two independent high-precision CARE references agree on the CAREX
// collection: the binary128-residual Newton refinement the CAREX table uses
// (tests/common/care_reference.hpp: residual in binary128, corrections in
// double) and the MPFR oracle (oracle_stabilising_care_root: Newton–Kleinman
// entirely at 256 bits, Kronecker Lyapunov solves). Run on the examples small
// enough for the oracle's O(n^6) Lyapunov solves.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <limits>

#include "solvers/riccati/care/care_driver.hpp"
#include "solvers/riccati/multiprecision/riccati_oracle.hpp"
#include "tests/common/care_reference.hpp"
#include "tests/common/carex_collection.hpp"
#include "tests/common/carex_evaluation.hpp"

namespace {

using Eigen::MatrixXd;
namespace rc = qsddre::riccati;
namespace qt = qsddre::testing;

/// The oracle's Kronecker solve is an n^2 x n^2 system at 256 bits: n <= 8 keeps the test to seconds.
constexpr Eigen::Index kLargestOracleN = 8;

TEST(CareReference, AgreesWithTheMultiprecisionOracle) {
  int compared = 0;
  for (const auto& c : qt::carex_collection(false)) {
    if (c.A.rows() > kLargestOracleN) continue;
    rc::CareDriver driver;
    const rc::CareSolution start = driver.solve(c.A, c.B, c.Q, c.R, {});
    if (!start.has_root() || !start.X.allFinite()) continue;  // no root to refine (named failures)
    const qt::CareReference reference = qt::refine_care_reference(c.A, c.B, c.Q, c.R, start.X);
    if (!reference.converged) continue;
    const MatrixXd S = c.B * c.R.lu().solve(c.B.transpose());
    const rc::multiprecision::OracleCareRoot oracle = rc::multiprecision::oracle_stabilising_care_root(c.A, S, c.Q);
    if (!oracle.ok) continue;
    ++compared;
    // The oracle solves with S = B R^-1 B^T rounded to double, the reference
    // with B and R themselves: the two CAREs differ by eps relative in S, so
    // their roots by up to cond * eps; each is itself within a few ulps of
    // max|X| of its own root. 64 eps max(1, cond) allows both (as the
    // analytic-root test in test_care_driver.cpp).
    const double allowed = 64 * std::numeric_limits<double>::epsilon() * std::max(1.0, start.condition_number());
    const double difference = qt::max_relative_error(reference.X, oracle.X);
    std::printf("CAREX %-16s n=%2d  cond %.2e  |X_binary128 - X_mpfr| / max|X| = %.2e (allowed %.2e)\n", c.id.c_str(),
                static_cast<int>(c.A.rows()), start.condition_number(), difference, allowed);
    EXPECT_LE(difference, allowed) << c.id;
  }
  // The small CAREX examples with a convergent reference and a stabilising
  // double start number well over ten; fewer means the loop skipped silently.
  EXPECT_GE(compared, 10);
}

}  // namespace
