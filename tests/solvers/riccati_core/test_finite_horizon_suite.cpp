// The suite every registered finite-horizon Riccati solver inherits: it
// iterates riccati_solver_registry().names(), so a solver gets all of it by
// registering. References never come from the solver under test: the scalar
// DRE's analytic solution, the right-hand side of the DRE (finite differences),
// the CARE root (Schur method), and a fine-step RK4 integration written here.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <set>

#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/solver_registry.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

using Eigen::MatrixXd;
using qsddre::riccati::DynamicProblem;
using qsddre::riccati::RiccatiStatus;
namespace rc = qsddre::riccati;

// Infinite-horizon baselines return K_ss^+ for every horizon by design, so
// K(0) = F, the DRE residual and the finite-horizon analytic checks do not
// apply to them; they get the steady-state checks instead.
const std::set<std::string> kInfiniteHorizonBaselines = {"steady-state"};
// Solvers whose exponentials grow with the horizon (docs/architecture.md,
// section 4): past some horizon they may fail, but only with a breakdown
// status, never with a wrong number; up to 1 s they must succeed.
const std::set<std::string> kLongHorizonBreakdown = {"lyapunov-positive", "state-transition"};

bool is_baseline(const std::string& name) {
  return kInfiniteHorizonBaselines.count(name) != 0;
}
bool may_break_down(const std::string& name) {
  return kLongHorizonBreakdown.count(name) != 0;
}

// A breakdown must be one of these statuses, with a message.
::testing::AssertionResult is_breakdown(const rc::RiccatiResult<Eigen::Dynamic>& r) {
  if (r.status == RiccatiStatus::ExponentialOverflow || r.status == RiccatiStatus::InaccurateResult ||
      r.status == RiccatiStatus::LossOfDefiniteness || r.status == RiccatiStatus::LossOfSymmetry ||
      r.status == RiccatiStatus::NotConverged)
    return r.message.empty() ? ::testing::AssertionFailure() << "breakdown without message"
                             : ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "status " << to_string(r.status) << ": " << r.message;
}

MatrixXd dre_rhs(const DynamicProblem& p, const MatrixXd& K) {  // dK/dtau of Eq. (15)
  const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
  return p.Q + K * p.A + p.A.transpose() * K - K * S * K;
}

// Reference: classical RK4 on dK/dtau with a fixed small step (test-only).
MatrixXd rk4_reference(const DynamicProblem& p, double tau, double step) {
  MatrixXd K = p.F;
  const int steps = std::max(1, static_cast<int>(std::ceil(tau / step)));
  const double h = tau / steps;
  for (int i = 0; i < steps && tau > 0; ++i) {
    const MatrixXd k1 = dre_rhs(p, K);
    const MatrixXd k2 = dre_rhs(p, K + 0.5 * h * k1);
    const MatrixXd k3 = dre_rhs(p, K + 0.5 * h * k2);
    const MatrixXd k4 = dre_rhs(p, K + h * k3);
    K += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return K;
}

MatrixXd stabilizing_root(const DynamicProblem& p) {
  rc::CareSolver care;
  MatrixXd X(p.A.rows(), p.A.rows());
  const auto report = care.solve_schur(p.A, qsddre::testing::input_weight_s(p.B, p.R), p.Q, {}, X);
  EXPECT_TRUE(report.ok()) << report.message;
  return X;
}

// Scalar DRE dk/dtau = q + 2 a k - s k^2, k(0) = f, s = b^2 / r. With
// beta = sqrt(a^2 + s q), k+ = (a + beta)/s and y = k - k+ it is Bernoulli's
// y' = -2 beta y - s y^2, so k = k+ + y0 e^{-2 beta tau} / (1 + y0 s (1 - e^{-2 beta tau}) / (2 beta)).
double scalar_analytic(double a, double b, double q, double r, double f, double tau) {
  const double s = b * b / r;
  const double beta = std::sqrt(a * a + s * q);
  const double k_plus = (a + beta) / s;
  const double y0 = f - k_plus;
  const double decay = std::exp(-2.0 * beta * tau);
  return k_plus + y0 * decay / (1.0 + y0 * s * (1.0 - decay) / (2.0 * beta));
}

DynamicProblem scalar_problem(double a, double b, double q, double r, double f) {
  DynamicProblem p;
  p.A = MatrixXd::Constant(1, 1, a);
  p.B = MatrixXd::Constant(1, 1, b);
  p.Q = MatrixXd::Constant(1, 1, q);
  p.R = MatrixXd::Constant(1, 1, r);
  p.F = MatrixXd::Constant(1, 1, f);
  return p;
}

class EverySolver : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<rc::DynamicRiccatiSolver> make() const {
    return rc::riccati_solver_registry().create<rc::DynamicRiccatiSolver>(GetParam());
  }
  const std::string& name() const { return GetParam(); }
};

TEST_P(EverySolver, TerminalConditionSymmetryDefiniteness) {
  // This test is about symmetry and definiteness, not accuracy. On the
  // orientation subsystem as flown (the paper's rate factor) backward-cvode at
  // its default rtol 1e-11 estimates its own error at ~1.6e-8 at tau = 0.1 s,
  // above its 1e-8 acceptance, and rightly refuses; rtol 1e-12 (as the
  // accuracy tests ask) lets every tolerance-driven solver succeed. The closed
  // forms ignore the option.
  rc::RiccatiSolverOptions tight;
  tight.backward.relative_tolerance = 1e-12;
  auto solver = rc::riccati_solver_registry().create<rc::DynamicRiccatiSolver>(name(), tight);
  for (const auto& p : {qsddre::testing::to_dynamic(qsddre::testing::translation_problem()),
                        qsddre::testing::to_dynamic(qsddre::testing::orientation_hover())}) {
    const auto r0 = solver->solve(p, 0.0);
    ASSERT_TRUE(r0.ok()) << r0.message;
    if (!is_baseline(name())) {
      // K(tau = 0) = F up to the rounding of round trips such as
      // K_ss + ((F - K_ss)^-1)^-1: eps * cond(F - K_ss), and cond(F - K_ss^-)
      // ~ 5e4 for the orientation subsystem (rate block of K_ss^- ~ 4e-4
      // against F = 20 on the attitude block): 1e-10 relative.
      EXPECT_MATRIX_NEAR(r0.K, p.F, 1e-10);
    }
    for (double tau : {0.01, 0.1, 1.0, 10.0}) {
      const auto r = solver->solve(p, tau);
      if (may_break_down(name()) && tau > 1.0 && !r.ok()) {
        EXPECT_TRUE(is_breakdown(r));
        continue;
      }
      ASSERT_TRUE(r.ok()) << "tau " << tau << ": " << r.message;
      EXPECT_EQ((r.K - r.K.transpose()).norm(), 0.0) << "solvers symmetrise their result";
      const double lmin = Eigen::SelfAdjointEigenSolver<MatrixXd>(r.K).eigenvalues().minCoeff();
      // K(tau) >= 0 (Q, F >= 0); rounding floor 1e-12 ||K||
      EXPECT_GE(lmin, -1e-12 * r.K.norm()) << "tau " << tau;
    }
  }
}

TEST_P(EverySolver, DreResidualByFiniteDifference) {
  if (is_baseline(name())) GTEST_SKIP() << "K is constant by design";
  auto solver = make();
  for (const auto& p :
       {scalar_problem(1.0, 1.0, 1.0, 1.0, 2.0), qsddre::testing::to_dynamic(qsddre::testing::translation_problem())}) {
    for (double tau : {0.05, 0.5, 2.0}) {
      // Fourth-order central difference, h = 1e-4. Fastest rate of K here
      // ~ 2 ||S K(0)|| = 40 /s (F = 100 Q_t): truncation h^4 40^5 / 30 ~ 3e-10
      // relative; a solver accurate to ~1e-14 contributes ~1.5e-14 / h ~ 1e-10.
      const double h = 1e-4;
      auto K = [&](double t) {
        const auto r = solver->solve(p, t);
        EXPECT_TRUE(r.ok()) << r.message;
        return MatrixXd(r.K);
      };
      const MatrixXd dK = (8.0 * (K(tau + h) - K(tau - h)) - (K(tau + 2 * h) - K(tau - 2 * h))) / (12.0 * h);
      const MatrixXd rhs = dre_rhs(p, K(tau));
      EXPECT_LE((dK - rhs).norm() / std::max(rhs.norm(), K(tau).norm()), 1e-8) << "tau " << tau;
    }
  }
}

TEST_P(EverySolver, ConvergesToCareRootAsHorizonGrows) {
  if (may_break_down(name())) GTEST_SKIP() << "exponentials grow with tau; breakdown asserted elsewhere";
  auto solver = make();
  for (const auto& p : {qsddre::testing::to_dynamic(qsddre::testing::translation_problem()),
                        qsddre::testing::to_dynamic(qsddre::testing::orientation_hover())}) {
    const auto r = solver->solve(p, 100.0);
    ASSERT_TRUE(r.ok()) << r.message;
    // At tau = 100 s the slowest closed-loop mode (>~ 0.3 /s) has decayed by
    // e^-60: K equals K_ss^+ to the accuracy of the two computations.
    EXPECT_MATRIX_NEAR(r.K, stabilizing_root(p), 1e-10);
  }
}

TEST_P(EverySolver, ScalarAnalyticSolution) {
  // 1e-12 relative (the closed forms reach it: only rounding in exp and one
  // division on a scalar) is below the default tolerances of the
  // tolerance-driven solvers: ask them for it (rtol 1e-14 and a 1e-4 s
  // maximum step; the closed forms ignore these options).
  rc::RiccatiSolverOptions accurate;
  accurate.backward.relative_tolerance = 1e-14;
  accurate.backward.absolute_tolerance = 1e-16;
  accurate.backward.max_step_s = 1e-4;
  auto solver = rc::riccati_solver_registry().create<rc::DynamicRiccatiSolver>(name(), accurate);
  // Unstable, stable and neutral scalar plants; F above and below k+.
  for (auto [a, b, q, r, f] : {std::tuple{1.0, 1.0, 1.0, 1.0, 2.0}, std::tuple{-0.5, 2.0, 3.0, 0.5, 0.0},
                               std::tuple{0.0, 1.0, 0.2, 1.0, 20.0}}) {
    const auto p = scalar_problem(a, b, q, r, f);
    for (double tau : {0.0, 0.01, 0.1, 1.0, 10.0}) {
      const auto res = solver->solve(p, tau);
      if (is_baseline(name())) {
        ASSERT_TRUE(res.ok()) << res.message;
        const double k_plus = scalar_analytic(a, b, q, r, f, 1e3);   // tau -> infinity
        EXPECT_NEAR(res.K(0, 0), k_plus, 1e-12 * std::abs(k_plus));  // 1e-12 relative, as above
        continue;
      }
      ASSERT_TRUE(res.ok()) << "tau " << tau << ": " << res.message;
      const double expected = scalar_analytic(a, b, q, r, f, tau);
      EXPECT_NEAR(res.K(0, 0), expected, 1e-12 * std::abs(expected)) << "a=" << a << " f=" << f << " tau=" << tau;
    }
  }
}

TEST_P(EverySolver, QuadrotorSubsystemsAgreeWithFineRk4Reference) {
  auto solver = make();
  const auto translation = qsddre::testing::to_dynamic(qsddre::testing::translation_problem());
  const auto orientation = qsddre::testing::to_dynamic(qsddre::testing::orientation_along_trajectory(0.37));
  for (const auto* p : {&translation, &orientation}) {
    for (double tau : {0.01, 0.1, 1.0, 10.0}) {
      const auto r = solver->solve(*p, tau);
      if (may_break_down(name()) && tau > 1.0 && !r.ok()) {
        EXPECT_TRUE(is_breakdown(r));
        continue;
      }
      ASSERT_TRUE(r.ok()) << "tau " << tau << ": " << r.message;
      if (is_baseline(name())) continue;
      // RK4 with h = 2e-4 s: fastest Hamiltonian rate here <~ 30 /s, so
      // (lambda h)^4 / 120 <~ 1e-12 per unit time; over 10 s a global error
      // <~ 1e-10. The solvers themselves are accurate to their own 1e-8
      // acceptance threshold at most; 1e-8 covers both.
      EXPECT_MATRIX_NEAR(r.K, rk4_reference(*p, tau, 2e-4), 1e-8) << "tau " << tau;
    }
  }
}

TEST_P(EverySolver, FixedSizePathAgreesWithDynamic) {
  auto dynamic_solver = make();
  auto fixed_solver = rc::riccati_solver_registry().create<rc::SubsystemRiccatiSolver>(name());
  for (const auto& p : {qsddre::testing::translation_problem(), qsddre::testing::orientation_along_trajectory(1.1)}) {
    for (double tau : {0.0, 0.1, 1.0, 10.0}) {
      const auto rf = fixed_solver->solve(p, tau);
      const auto rd = dynamic_solver->solve(qsddre::testing::to_dynamic(p), tau);
      ASSERT_EQ(rf.status, rd.status) << rf.message << " | " << rd.message;
      if (!rf.ok()) continue;
      // Same algorithm; the kernels differ (fixed size: Gauss–Jordan inverses
      // and coefficient-based products; dynamic: LU and blocked GEMM), so the
      // two agree to rounding amplified by cond <~ 1e3, or to the error each
      // path estimates for itself where that is larger (lyapunov-positive's
      // growing exponential).
      const double own_estimates = std::isfinite(rf.diagnostics.error_estimate + rd.diagnostics.error_estimate)
                                       ? rf.diagnostics.error_estimate + rd.diagnostics.error_estimate
                                       : 0.0;
      EXPECT_MATRIX_NEAR(rf.K, rd.K, std::max(1e-12, own_estimates))
          << "tau " << tau << ", error estimates " << rf.diagnostics.error_estimate << " + "
          << rd.diagnostics.error_estimate;
    }
  }
}

TEST_P(EverySolver, InvalidInputIsAStatusWithAMessage) {
  auto solver = make();
  const auto good = qsddre::testing::to_dynamic(qsddre::testing::translation_problem());
  auto expect = [&](DynamicProblem p, double tau, RiccatiStatus status, const char* fragment) {
    const auto r = solver->solve(p, tau);
    EXPECT_EQ(r.status, status) << r.message;
    EXPECT_NE(r.message.find(fragment), std::string::npos) << r.message;
  };
  auto p = good;
  p.A(0, 0) = std::nan("");
  expect(p, 1.0, RiccatiStatus::NonFiniteInput, "A has a non-finite entry");
  expect(good, std::numeric_limits<double>::infinity(), RiccatiStatus::NonFiniteInput, "horizon_s is inf");
  p = good;
  p.B = MatrixXd::Ones(5, 3);
  expect(p, 1.0, RiccatiStatus::DimensionMismatch, "B 5x3");
  p = good;
  p.R = -MatrixXd::Identity(3, 3);
  expect(p, 1.0, RiccatiStatus::RNotPositiveDefinite, "min eigenvalue -1");
  p = good;
  p.Q(0, 0) = -1.0;
  expect(p, 1.0, RiccatiStatus::QNotSymmetricPsd, "Q is not positive semidefinite");
  p = good;
  p.Q(0, 1) = 0.5;
  expect(p, 1.0, RiccatiStatus::QNotSymmetricPsd, "Q is not symmetric");
  p = good;
  p.F = -p.F;
  expect(p, 1.0, RiccatiStatus::FNotSymmetricPsd, "F is not positive semidefinite");
  expect(good, -1.0, RiccatiStatus::NegativeHorizon, "horizon_s = -1 is negative");
}

TEST_P(EverySolver, ValidationMemoryChecksEveryChangedProblem) {
  // solve() skips the weight checks for the weights it validated last; a
  // change in any one entry of a weight (here after a successful call) is
  // checked again; the horizon, A and B are checked on every call.
  auto solver = make();
  const auto good = qsddre::testing::to_dynamic(qsddre::testing::translation_problem());
  ASSERT_TRUE(solver->solve(good, 0.5).ok());
  EXPECT_EQ(solver->solve(good, -1.0).status, RiccatiStatus::NegativeHorizon);
  EXPECT_EQ(solver->solve(good, std::nan("")).status, RiccatiStatus::NonFiniteInput);
  auto p = good;
  p.F(2, 2) = -1e-3;
  EXPECT_EQ(solver->solve(p, 0.5).status, RiccatiStatus::FNotSymmetricPsd);
  ASSERT_TRUE(solver->solve(good, 0.5).ok());
  p = good;
  p.R(1, 1) = -p.R(1, 1);
  EXPECT_EQ(solver->solve(p, 0.5).status, RiccatiStatus::RNotPositiveDefinite);
  ASSERT_TRUE(solver->solve(good, 0.5).ok());
  p = good;  // same weights, new dynamics: only A and B are checked, and they are
  p.A(3, 1) = std::numeric_limits<double>::infinity();
  auto r = solver->solve(p, 0.5);
  EXPECT_EQ(r.status, RiccatiStatus::NonFiniteInput);
  EXPECT_NE(r.message.find("A has a non-finite entry"), std::string::npos) << r.message;
  p = good;
  p.B(0, 2) = std::nan("");
  r = solver->solve(p, 0.5);
  EXPECT_EQ(r.status, RiccatiStatus::NonFiniteInput);
  EXPECT_NE(r.message.find("B has a non-finite entry"), std::string::npos) << r.message;
  p = good;
  p.B.conservativeResize(6, 2);  // R stays 3 x 3
  EXPECT_EQ(solver->solve(p, 0.5).status, RiccatiStatus::DimensionMismatch);
}

INSTANTIATE_TEST_SUITE_P(Registered, EverySolver, ::testing::ValuesIn(rc::riccati_solver_registry().names()),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

}  // namespace
