// The extended-precision reference K(tau) is cross-checked two independent
// ways: the scalar DRE's analytic solution, and a long double RK4 integration
// of the DRE with a step-halving error estimate; at long horizons it must
// satisfy the algebraic Riccati equation (a different equation).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>

#include "solvers/riccati/finite_horizon/reference_solution.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace qr = qsddre::riccati;
using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

namespace {

// Scalar DRE dk/dtau = q + 2 a k - s k^2, k(0) = f, s = b^2 / r, in long double.
long double scalar_exact(long double a, long double b, long double q, long double r, long double f, long double tau) {
  const long double s = b * b / r, beta = std::sqrt(a * a + q * s);
  const long double kp = (a + beta) / s, km = (a - beta) / s, c = (f - kp) / (f - km);
  const long double e = c * std::exp(-2.0L * beta * tau);
  return (kp - km * e) / (1.0L - e);
}

// Classical RK4 on dK/dtau = Q + K A + A^T K - K S K in long double.
LongMatrix rk4_long_double(const qr::DynamicProblem& p, double horizon_s, long steps) {
  const LongMatrix A = p.A.cast<long double>(), Q = p.Q.cast<long double>();
  const LongMatrix B = p.B.cast<long double>();
  const LongMatrix S = B * p.R.cast<long double>().llt().solve(B.transpose());
  auto f = [&](const LongMatrix& K) -> LongMatrix { return Q + K * A + A.transpose() * K - K * S * K; };
  LongMatrix K = p.F.cast<long double>();
  const long double h = static_cast<long double>(horizon_s) / steps;
  for (long i = 0; i < steps; ++i) {
    const LongMatrix k1 = f(K), k2 = f(K + 0.5L * h * k1), k3 = f(K + 0.5L * h * k2), k4 = f(K + h * k3);
    K += h / 6.0L * (k1 + 2.0L * k2 + 2.0L * k3 + k4);
  }
  return K;
}

// The quadrotor subsystems as the controller builds them (tests/support).
qr::DynamicProblem translation_problem() {
  return qsddre::testing::to_dynamic(qsddre::testing::translation_problem());
}

qr::DynamicProblem orientation_problem() {  // at a tilted, spinning attitude
  return qsddre::testing::to_dynamic(qsddre::testing::orientation_problem(
      Eigen::Vector4d(0.9, 0.3, -0.2, 0.25).normalized(), Eigen::Vector3d(0.4, -0.3, 0.8)));
}

}  // namespace

TEST(ReferenceSolution, MatchesScalarAnalyticSolution) {
  const double a = 0.7, b = 1.3, q = 2.0, r = 0.5, f = 0.2;
  qr::DynamicProblem p{Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                       Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r),
                       Eigen::MatrixXd::Constant(1, 1, f)};
  for (double tau : {0.0, 0.001, 0.01, 0.1, 1.0, 10.0, 1000.0, 1e4}) {
    const auto ref = qr::reference_riccati_solution(p, tau);
    ASSERT_TRUE(ref.ok) << ref.message;
    const long double exact = scalar_exact(a, b, q, r, f, tau);
    // The long double result is rounded once to double: 2 ulps of double.
    EXPECT_NEAR(ref.K(0, 0), static_cast<double>(exact), 4.5e-16 * std::abs(static_cast<double>(exact)))
        << "tau = " << tau;
  }
}

TEST(ReferenceSolution, MatchesLongDoubleRk4OnQuadrotorSubsystems) {
  struct Case {
    const char* name;
    qr::DynamicProblem problem;
    double horizon_s;
    long steps;
  };
  for (const Case& c : {Case{"translation", translation_problem(), 3.0, 4000},
                        Case{"orientation", orientation_problem(), 0.05, 8000}}) {
    const auto ref = qr::reference_riccati_solution(c.problem, c.horizon_s);
    ASSERT_TRUE(ref.ok) << ref.message;
    const LongMatrix coarse = rk4_long_double(c.problem, c.horizon_s, c.steps);
    const LongMatrix fine = rk4_long_double(c.problem, c.horizon_s, 2 * c.steps);
    // Richardson: the fine RK4 error is about |fine - coarse| / 15.
    const LongMatrix extrapolated = fine + (fine - coarse) / 15.0L;
    const double rk4_error = static_cast<double>((fine - coarse).norm() / 15.0L / fine.norm());
    ASSERT_LT(rk4_error, 1e-12) << c.name << ": the RK4 oracle is too coarse to judge the reference";
    // Tolerance: the oracle's own error estimate (x4 margin), floored at
    // a few double roundings of the result.
    const double tolerance = std::max(4.0 * rk4_error, 1e-15);
    EXPECT_TRUE(qsddre::testing::matrices_near(ref.K, extrapolated.cast<double>(), tolerance)) << c.name;
    std::printf("%s: reference vs long double RK4 %.3g (RK4 error estimate %.3g), %ld sub-intervals of %.3g s\n",
                c.name, (ref.K - extrapolated.cast<double>()).norm() / ref.K.norm(), rk4_error, ref.sub_intervals,
                ref.sub_interval_s);
  }
}

TEST(ReferenceSolution, LongHorizonSatisfiesTheAlgebraicRiccatiEquation) {
  for (const auto& p : {translation_problem(), orientation_problem()}) {
    const auto ref = qr::reference_riccati_solution(p, 1e4);
    ASSERT_TRUE(ref.ok) << ref.message;
    EXPECT_GE(ref.converged_at_s, 0.0) << "K should reach its fixed point well before 1e4 s";
    const Eigen::MatrixXd S = p.B * p.R.llt().solve(p.B.transpose());
    const Eigen::MatrixXd& K = ref.K;
    const Eigen::MatrixXd residual = p.Q + K * p.A + p.A.transpose() * K - K * S * K;
    // CARE residual relative to the size of its terms: a few hundred double
    // roundings of the products (||K S K|| dominates).
    const double scale = (K * S * K).norm() + p.Q.norm();
    EXPECT_LT(residual.norm() / scale, 1e-13);
  }
}

TEST(ReferenceSolution, RejectsNegativeHorizon) {
  EXPECT_THROW((void)qr::reference_riccati_solution(translation_problem(), -1.0), std::invalid_argument);
}
