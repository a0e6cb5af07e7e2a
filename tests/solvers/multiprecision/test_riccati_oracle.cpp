// The multiprecision Riccati oracle against the scalar DRE's closed form in
// MPFR, against the published digits of a non-normal 2 x 2 case, against the
// long double reference where that is accurate, and its two methods against
// each other on stiff and long-horizon problems.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solvers/riccati/finite_horizon/reference_solution.hpp"
#include "solvers/riccati/multiprecision/riccati_oracle.hpp"

namespace qsddre::riccati::multiprecision {
namespace {

DynamicProblem make_problem(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd Q, Eigen::MatrixXd R,
                            Eigen::MatrixXd F) {
  return DynamicProblem{std::move(A), std::move(B), std::move(Q), std::move(R), std::move(F)};
}

struct ScalarCase {
  double a, b, q, r, f;
};

// dk/dtau = q + 2 a k - s k^2, s = b^2 / r: k = (k+ - k- e) / (1 - e),
// e = c exp(-2 beta tau), c = (f - k+) / (f - k-), k+- = (a +- beta) / s,
// beta = sqrt(a^2 + q s); evaluated in MPFR at the current precision.
mpreal scalar_exact(const ScalarCase& c, double tau) {
  const mpreal a(c.a), q(c.q), f(c.f), s = mpreal(c.b) * mpreal(c.b) / mpreal(c.r);
  const mpreal beta = mpfr::sqrt(a * a + q * s);
  const mpreal k_plus = (a + beta) / s, k_minus = (a - beta) / s;
  const mpreal e = (f - k_plus) / (f - k_minus) * mpfr::exp(-2 * beta * mpreal(tau));
  return (k_plus - k_minus * e) / (1 - e);
}

TEST(RiccatiOracle, ScalarDreToFortyDigits) {
  const ScalarCase cases[] = {{1.0, 1.0, 1.0, 1.0, 2.0},
                              {-0.5, 2.0, 3.0, 0.5, 0.0},
                              {0.0, 1.0, 0.2, 1.0, 20.0},
                              {2.0, 0.5, 4.0, 2.0, 0.3},
                              {-1e4, 1.0, 1.0, 1.0, 1.0}};
  const std::vector<double> horizons{1e-3, 0.1, 1.0, 10.0, 1e3};
  double worst = 0.0;
  for (const ScalarCase& c : cases) {
    const DynamicProblem p = make_problem(Eigen::MatrixXd::Constant(1, 1, c.a), Eigen::MatrixXd::Constant(1, 1, c.b),
                                          Eigen::MatrixXd::Constant(1, 1, c.q), Eigen::MatrixXd::Constant(1, 1, c.r),
                                          Eigen::MatrixXd::Constant(1, 1, c.f));
    const std::vector<OracleSolution> got = oracle_riccati_solutions(p, horizons);
    for (std::size_t i = 0; i < horizons.size(); ++i) {
      ASSERT_TRUE(got[i].ok) << got[i].message;
      EXPECT_TRUE(got[i].cross_checked) << got[i].message;
      const ScopedPrecision precision(got[i].precision_bits);
      const mpreal exact = scalar_exact(c, horizons[i]);
      const double error = mpreal(mpfr::abs(got[i].K_mp(0, 0) - exact) / mpfr::abs(exact)).toDouble();
      worst = std::max(worst, error);
      // The certification level: >= 40 significant digits (256 bits carry ~77).
      EXPECT_LE(error, 1e-40) << "a = " << c.a << ", tau = " << horizons[i];
    }
  }
  std::printf("scalar DRE: worst relative error of the oracle %.3g\n", worst);
}

TEST(RiccatiOracle, NonNormalCaseMatchesPublishedDigits) {
  Eigen::MatrixXd A(2, 2);
  A << -1, 5, 0, -20;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2, 2);
  const OracleSolution got = oracle_riccati_solution(make_problem(A, I, I, I, I), 1.0);
  ASSERT_TRUE(got.ok) << got.message;
  EXPECT_TRUE(got.cross_checked);
  Eigen::MatrixXd published(2, 2);
  published << 0.43875937546754615, 0.10307662088953028, 0.10307662088953028, 0.050579568988169027;
  // The published values carry 17 significant digits.
  EXPECT_LE((got.K - published).norm() / published.norm(), 1e-16);
}

TEST(RiccatiOracle, AgreesWithLongDoubleReferenceOnABenignProblem) {
  Eigen::MatrixXd A(3, 3), B(3, 1);
  A << 0.1, 1, 0, 0, -0.3, 1, -0.2, 0.4, -0.5;
  B << 0, 0, 1;
  const DynamicProblem p = make_problem(A, B, Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Identity(1, 1),
                                        0.5 * Eigen::MatrixXd::Identity(3, 3));
  for (const double tau : {0.01, 1.0, 10.0, 100.0}) {
    const OracleSolution got = oracle_riccati_solution(p, tau);
    ASSERT_TRUE(got.ok) << got.message;
    EXPECT_TRUE(got.cross_checked);
    const ReferenceSolution ref = reference_riccati_solution(p, tau);
    ASSERT_TRUE(ref.ok);
    // Long double (u ~ 5e-20) on a well-conditioned problem, rounded to double: a few ulps.
    EXPECT_LE((got.K - ref.K).norm() / got.K.norm(), 1e-15) << "tau = " << tau;
  }
}

TEST(RiccatiOracle, MethodsAgreeOnStiffLongHorizons) {
  Eigen::MatrixXd A(3, 3), B(3, 1);
  A << -1e4, 0, 0, 1, -1, 0, 0, 1, -0.01;
  B << 1, 0, 0;
  const DynamicProblem p = make_problem(A, B, Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Identity(1, 1),
                                        Eigen::MatrixXd::Identity(3, 3));
  const std::vector<double> horizons{1e-3, 0.01, 1.0, 200.0, 1e3};
  for (const OracleSolution& got : oracle_riccati_solutions(p, horizons)) {
    ASSERT_TRUE(got.ok) << got.message;
    EXPECT_TRUE(got.cross_checked);
    EXPECT_LE(got.method_difference, 1e-50);  // the oracle's promise (OracleOptions::agreement_digits)
  }
}

TEST(RiccatiOracle, HigherPrecisionReproducesTheDigits) {
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, 2e3, -3;
  const Eigen::MatrixXd B = Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd R(2, 2);
  R << 1, 0, 0, 1e-8;
  const DynamicProblem p = make_problem(A, B, Eigen::MatrixXd::Identity(2, 2), R, Eigen::MatrixXd::Zero(2, 2));
  const OracleSolution at_256 = oracle_riccati_solution(p, 5.0);
  OracleOptions more;
  more.precision_bits = 512;
  const OracleSolution at_512 = oracle_riccati_solution(p, 5.0, more);
  ASSERT_TRUE(at_256.ok && at_512.ok);
  const ScopedPrecision precision(512);
  // 256 bits carry ~77 digits; the problem's conditioning (cond(R) = 1e8) leaves > 60.
  EXPECT_LE(relative_difference(at_256.K_mp, at_512.K_mp), 1e-60);
}

TEST(RiccatiOracle, ZeroHorizonIsTheTerminalWeightAndBadHorizonsThrow) {
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd F(2, 2);
  F << 2, 0.5, 0.5, 1;
  const DynamicProblem p = make_problem(-I, I, I, I, F);
  EXPECT_EQ(oracle_riccati_solution(p, 0.0).K, F);
  EXPECT_THROW((void)oracle_riccati_solution(p, -1.0), std::invalid_argument);
  EXPECT_THROW((void)oracle_riccati_solution(p, std::nan("")), std::invalid_argument);
}

TEST(RiccatiOracle, SaysWhenItCannotCrossCheck) {
  // A = I, B = 0-ish direction: the unstable mode x2 is not controllable, so
  // there is no stabilising root; the doubling method still answers.
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << -1, 0, 0, 1;
  B << 1, 0;
  const DynamicProblem p = make_problem(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1),
                                        Eigen::MatrixXd::Identity(2, 2));
  const OracleSolution got = oracle_riccati_solution(p, 2.0);
  ASSERT_TRUE(got.ok) << got.message;
  EXPECT_FALSE(got.cross_checked);
  EXPECT_FALSE(got.message.empty());
  // Decoupled: k22 solves dk/dtau = 1 + 2 k (s = 0), k(0) = 1: k = 1.5 e^{2 tau} - 0.5.
  EXPECT_NEAR(got.K(1, 1) / (1.5 * std::exp(4.0) - 0.5), 1.0, 1e-15);
}

}  // namespace
}  // namespace qsddre::riccati::multiprecision

namespace qsddre::riccati::multiprecision {
namespace {

TEST(RiccatiOracle, CareRootOfTheScalarCare) {
  // a = 1, s = 1, q = 1: x = a + sqrt(a^2 + q s) = 1 + sqrt(2).
  const Eigen::MatrixXd one = Eigen::MatrixXd::Constant(1, 1, 1.0);
  const OracleCareRoot root = oracle_stabilising_care_root(one, one, one);
  ASSERT_TRUE(root.ok) << root.message;
  const ScopedPrecision precision(256);
  const double error = mpreal(mpfr::abs(root.X_mp(0, 0) - (1 + mpfr::sqrt(mpreal(2))))).toDouble();
  EXPECT_LE(error, 1e-60);  // Newton-Kleinman converges to the working precision (~1e-77)
  EXPECT_LE(root.relative_residual, 1e-60);
}

}  // namespace
}  // namespace qsddre::riccati::multiprecision
