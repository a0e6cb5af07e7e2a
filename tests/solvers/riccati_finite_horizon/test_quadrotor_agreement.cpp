// backward-rk4, backward-cvode, state-transition and state-transition-stepped
// against the extended-precision reference (long double stepped Davison–Maki,
// solvers/riccati/finite_horizon/reference_solution.hpp) and against each other on the
// quadrotor subsystems (paper Section 6, weights of Section 7.1).
#include <gtest/gtest.h>

#include "solvers/riccati/finite_horizon/backward_integration_solver.hpp"
#include "solvers/riccati/finite_horizon/reference_solution.hpp"
#include "solvers/riccati/finite_horizon/state_transition_solver.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace qsddre::riccati {
namespace {

constexpr int Dyn = Eigen::Dynamic;
using testing::to_dynamic;

struct Case {
  const char* name;
  SubsystemProblem problem;
};

std::vector<Case> subsystems() {
  return {
      {"translation", testing::translation_problem()},
      {"orientation_hover", testing::orientation_hover()},
      {"orientation_tilted_spinning", testing::orientation_problem(Eigen::Vector4d(0.9, 0.3, -0.2, 0.25).normalized(),
                                                                   Eigen::Vector3d(0.4, -0.3, 0.8))}};
}

constexpr double kHorizons[] = {0.01, 0.1, 1.0, 10.0};

RiccatiSolverOptions fine_rk4_options() {
  RiccatiSolverOptions o;
  o.backward.max_step_s = 1e-4;
  return o;
}

RiccatiSolverOptions tight_cvode_options() {
  RiccatiSolverOptions o;
  o.backward.relative_tolerance = 1e-12;
  o.backward.absolute_tolerance = 1e-14;
  return o;
}

double relative_error(const Eigen::MatrixXd& K, const Eigen::MatrixXd& reference) {
  return (K - reference).norm() / reference.norm();
}

TEST(QuadrotorAgreement, EverySolverMatchesTheExtendedPrecisionReference) {
  for (const auto& c : subsystems()) {
    const auto p = to_dynamic(c.problem);
    BackwardIntegrationSolver<Dyn, Dyn> rk4(BackwardIntegrator::Rk4, fine_rk4_options());
    BackwardIntegrationSolver<Dyn, Dyn> cvode(BackwardIntegrator::Cvode, tight_cvode_options());
    StateTransitionSolver<Dyn, Dyn> one_shot(DavisonMaki::OneShot, {});
    StateTransitionSolver<Dyn, Dyn> stepped(DavisonMaki::Stepped, {});
    for (double tau : kHorizons) {
      SCOPED_TRACE(std::string(c.name) + " tau " + std::to_string(tau));
      const auto reference = reference_riccati_solution(p, tau);
      ASSERT_TRUE(reference.ok) << reference.message;

      // Stepped Davison–Maki is exact per sub-interval; rounding only,
      // observed <= 2e-13: 1e-12.
      const auto rs = stepped.solve(p, tau);
      ASSERT_TRUE(rs.ok()) << rs.message;
      EXPECT_LE(relative_error(rs.K, reference.K), 1e-12);

      // RK4 at h = 1e-4 s: (lambda h)^4 / 120 with lambda <~ 30 /s gives
      // <~ 1e-12 per unit time, observed <= 2e-10 on the fast orientation
      // transient; its own estimate must bound it (3x margin + rounding).
      const auto rr = rk4.solve(p, tau);
      ASSERT_TRUE(rr.ok()) << rr.message;
      EXPECT_LE(relative_error(rr.K, reference.K), 1e-9);
      EXPECT_LE(relative_error(rr.K, reference.K), 3 * rr.diagnostics.error_estimate + 1e-13);

      // CVODE at rtol = 1e-12 bounds local, not global errors: observed
      // <= 3.4e-10 on the orientation transient, so agreement to 1e-9. Its
      // estimate bounds the error within 2x above a floor of 1e-10, where
      // tolerance proportionality fails near CVODE's rounding floor.
      const auto rc = cvode.solve(p, tau);
      ASSERT_TRUE(rc.ok()) << rc.message;
      EXPECT_LE(relative_error(rc.K, reference.K), 1e-9);
      EXPECT_LE(relative_error(rc.K, reference.K), 2 * rc.diagnostics.error_estimate + 1e-10);

      // One-shot: up to 1 s it succeeds; beyond it may break down, but only
      // as a status. Whatever it returns with success is as good as it says.
      const auto r1 = one_shot.solve(p, tau);
      if (tau <= 1.0) {
        EXPECT_TRUE(r1.ok()) << r1.message;
      }
      if (r1.ok()) {
        EXPECT_LE(relative_error(r1.K, reference.K), RiccatiSolverOptions{}.max_error_estimate);
      } else {
        EXPECT_TRUE(r1.status == RiccatiStatus::InaccurateResult || r1.status == RiccatiStatus::ExponentialOverflow)
            << to_string(r1.status);
        EXPECT_NE(r1.message.find("state-transition"), std::string::npos) << r1.message;
      }
    }
  }
}

TEST(QuadrotorAgreement, DavisonMakiSignAgreesWithBackwardIntegration) {
  // The sign of the Hamiltonian is derived in state_transition_solver.hpp;
  // an independent check is backward integration of Eq. (15) itself.
  // Random non-symmetric A so that A vs A^T mistakes show.
  const auto p = testing::random_stabilizable_problem(5, 2, 7);
  BackwardIntegrationSolver<Dyn, Dyn> rk4(BackwardIntegrator::Rk4, fine_rk4_options());
  StateTransitionSolver<Dyn, Dyn> one_shot(DavisonMaki::OneShot, {});
  for (double tau : {0.3, 2.0}) {
    const auto rr = rk4.solve(p, tau);
    const auto rd = one_shot.solve(p, tau);
    ASSERT_TRUE(rr.ok() && rd.ok()) << rr.message << rd.message;
    // RK4's own estimate is ~1e-13 here; 1e-10 is far below any sign error.
    EXPECT_MATRIX_NEAR(rd.K, rr.K, 1e-10);
  }
}

TEST(QuadrotorAgreement, OneShotReportsBreakdownAtLongHorizonsSteppedStaysAccurate) {
  for (const auto& c : subsystems()) {
    SCOPED_TRACE(c.name);
    const auto p = to_dynamic(c.problem);
    StateTransitionSolver<Dyn, Dyn> one_shot(DavisonMaki::OneShot, {});
    StateTransitionSolver<Dyn, Dyn> stepped(DavisonMaki::Stepped, {});
    const auto r1 = one_shot.solve(p, 1e3);
    EXPECT_FALSE(r1.ok());
    EXPECT_TRUE(r1.status == RiccatiStatus::ExponentialOverflow || r1.status == RiccatiStatus::InaccurateResult)
        << to_string(r1.status);
    EXPECT_NE(r1.message.find("exp(-H dt)"), std::string::npos) << r1.message;
    const auto rs = stepped.solve(p, 1e3);
    ASSERT_TRUE(rs.ok()) << rs.message;
    const auto reference = reference_riccati_solution(p, 1e3);
    ASSERT_TRUE(reference.ok) << reference.message;
    EXPECT_LE(relative_error(rs.K, reference.K), 1e-12);  // as at short horizons
  }
}

TEST(QuadrotorAgreement, SteppedHonoursAGivenSubinterval) {
  RiccatiSolverOptions options;
  options.stepped.subinterval_s = 0.05;
  StateTransitionSolver<Dyn, Dyn> stepped(DavisonMaki::Stepped, options);
  const auto p = to_dynamic(testing::translation_problem());
  const auto r = stepped.solve(p, 1.0);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.diagnostics.iterations, 20);  // 1 s / 0.05 s, K not yet converged
  EXPECT_LE(relative_error(r.K, reference_riccati_solution(p, 1.0).K), 1e-12);
}

TEST(QuadrotorAgreement, SteppedRefusesMoreSubintervalsThanItsWorkLimit) {
  // 1 s in sub-intervals of 0.05 s needs 20 (the test above); a limit of 19
  // must refuse before stepping, naming the count and the limit.
  RiccatiSolverOptions options;
  options.stepped.subinterval_s = 0.05;
  options.stepped.max_subintervals = 19;
  StateTransitionSolver<Dyn, Dyn> stepped(DavisonMaki::Stepped, options);
  const auto r = stepped.solve(to_dynamic(testing::translation_problem()), 1.0);
  EXPECT_EQ(r.status, RiccatiStatus::NotConverged) << r.message;
  EXPECT_NE(r.message.find("needs 20 sub-intervals"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("max_subintervals = 19"), std::string::npos) << r.message;
  options.stepped.max_subintervals = 20;  // exactly enough: solves
  StateTransitionSolver<Dyn, Dyn> enough(DavisonMaki::Stepped, options);
  EXPECT_TRUE(enough.solve(to_dynamic(testing::translation_problem()), 1.0).ok());
}

TEST(QuadrotorAgreement, BackwardRk4WithTooLongAStepSaysSo) {
  // h = 0.05 s on the orientation subsystem (Hamiltonian rates ~ 17 /s):
  // RK4 is stable but far from 1e-8 accurate; the step-doubling estimate
  // must catch it.
  RiccatiSolverOptions options;
  options.backward.max_step_s = 0.05;
  BackwardIntegrationSolver<Dyn, Dyn> rk4(BackwardIntegrator::Rk4, options);
  const auto r = rk4.solve(to_dynamic(testing::orientation_hover()), 1.0);
  EXPECT_TRUE(r.status == RiccatiStatus::InaccurateResult || r.status == RiccatiStatus::IntegratorFailure)
      << to_string(r.status) << ": " << r.message;
  EXPECT_NE(r.message.find("max_step_s"), std::string::npos) << r.message;
}

TEST(QuadrotorAgreement, FixedSizePathAgreesWithDynamic) {
  for (const auto& c : subsystems()) {
    const auto p = to_dynamic(c.problem);
    for (auto variant : {DavisonMaki::OneShot, DavisonMaki::Stepped}) {
      StateTransitionSolver<6, 3> fixed(variant, {});
      StateTransitionSolver<Dyn, Dyn> dynamic(variant, {});
      for (double tau : {0.0, 0.1, 1.0, 10.0}) {
        const auto rf = fixed.solve(c.problem, tau);
        const auto rd = dynamic.solve(p, tau);
        ASSERT_EQ(rf.status, rd.status) << c.name << " " << rf.message << " | " << rd.message;
        // Same algorithm; fixed and dynamic Eigen kernels differ only in
        // summation order: rounding amplified by cond(X) <~ 1e5.
        if (rf.ok()) {
          EXPECT_MATRIX_NEAR(rf.K, rd.K, 1e-11) << c.name << " tau " << tau;
        }
      }
    }
    for (auto kind : {BackwardIntegrator::Rk4, BackwardIntegrator::Cvode}) {
      BackwardIntegrationSolver<6, 3> fixed(kind, tight_cvode_options());
      BackwardIntegrationSolver<Dyn, Dyn> dynamic(kind, tight_cvode_options());
      for (double tau : {0.0, 0.1, 1.0}) {
        const auto rf = fixed.solve(c.problem, tau);
        const auto rd = dynamic.solve(p, tau);
        ASSERT_EQ(rf.status, rd.status) << c.name << " " << rf.message << " | " << rd.message;
        // Identical step sequences (rk4) / near-identical (CVODE's adaptivity
        // reacts to rounding): 1e-12 rk4, CVODE within its tolerance.
        const double tolerance = kind == BackwardIntegrator::Rk4 ? 1e-12 : 30 * 1e-12;
        if (rf.ok()) {
          EXPECT_MATRIX_NEAR(rf.K, rd.K, tolerance) << c.name << " tau " << tau;
        }
      }
    }
  }
}

}  // namespace
}  // namespace qsddre::riccati
