// The closed-form solvers (lyapunov-negative / lyapunov-positive) and the
// steady-state baseline: warm start along a trajectory, reuse when only tau
// changes, the long-horizon breakdown of the positive root, and the failure
// statuses the solvers produce themselves.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <string>

#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/solver_registry.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

using Eigen::MatrixXd;
using qsddre::riccati::RiccatiStatus;
namespace rc = qsddre::riccati;

std::unique_ptr<rc::SubsystemRiccatiSolver> make6(const std::string& name, rc::WarmStart warm = rc::WarmStart::On,
                                                  rc::CareMethod method = rc::CareMethod::SignFunction) {
  rc::RiccatiSolverOptions options;
  options.warm_start = warm;
  options.care_method = method;
  return rc::riccati_solver_registry().create<rc::SubsystemRiccatiSolver>(name, options);
}
std::unique_ptr<rc::DynamicRiccatiSolver> make_dynamic(const std::string& name) {
  return rc::riccati_solver_registry().create<rc::DynamicRiccatiSolver>(name);
}

TEST(ClosedForm, NewtonWarmStartAlongTrajectoryEqualsCold) {
  for (const char* name : {"lyapunov-negative", "lyapunov-positive", "steady-state"}) {
    auto warm = make6(name, rc::WarmStart::On, rc::CareMethod::Newton);
    auto cold = make6(name, rc::WarmStart::Off, rc::CareMethod::Newton);
    for (int step = 0; step < 500; ++step) {  // 0.5 s at 1 kHz
      const double t = 1e-3 * step;
      const auto p =
          step % 2 == 0 ? qsddre::testing::orientation_along_trajectory(t) : qsddre::testing::translation_problem();
      const double tau = 10.0 - t;
      const auto rw = warm->solve(p, std::min(tau, 1.0));
      const auto rcold = cold->solve(p, std::min(tau, 1.0));
      ASSERT_TRUE(rw.ok()) << name << " step " << step << ": " << rw.message;
      ASSERT_TRUE(rcold.ok()) << rcold.message;
      // 1e-10 relative: warm and cold are both backward stable and the
      // subsystems well conditioned (CARE residuals ~1e-15).
      EXPECT_TRUE(qsddre::testing::matrices_near(rw.K, rcold.K, 1e-10)) << name << " step " << step;
    }
    const auto& c = warm->counters();
    EXPECT_EQ(c.calls, 500);
    // steady-state: nearly every call after the first is warm. The closed
    // forms solve the translation problem (uncoupled axes) group by group,
    // where it is the same problem at every other call and is reused, not
    // warm-started (decoupled_closed_form.hpp): every orientation call after
    // the first is warm, 249 of 250.
    const bool group_by_group = std::string(name) != "steady-state";
    EXPECT_GT(c.warm_starts, group_by_group ? 240 : 400) << name;
    EXPECT_LE(c.fallbacks, c.warm_starts);
    EXPECT_EQ(cold->counters().warm_starts, 0);
    EXPECT_EQ(c.failures, 0);
  }
}

// The default CARE method (sign function, both roots, E = (K_other - K_ss)^-1)
// against the ordered Schur method with Bartels–Stewart for Eq. (22): two
// independent routes to the same K along a trajectory.
TEST(ClosedForm, SignFunctionRouteEqualsSchurRoute) {
  for (const char* name : {"lyapunov-negative", "lyapunov-positive", "steady-state"}) {
    auto sign = make6(name, rc::WarmStart::On, rc::CareMethod::SignFunction);
    auto schur = make6(name, rc::WarmStart::Off, rc::CareMethod::Schur);
    for (int step = 0; step < 300; ++step) {
      const double t = 1e-2 * step;
      const auto p =
          step % 3 == 0 ? qsddre::testing::translation_problem() : qsddre::testing::orientation_along_trajectory(t);
      const double tau = std::min(10.0 - t, 1.0);
      const auto r_sign = sign->solve(p, tau);
      const auto r_schur = schur->solve(p, tau);
      ASSERT_TRUE(r_sign.ok()) << name << " step " << step << ": " << r_sign.message;
      ASSERT_TRUE(r_schur.ok()) << r_schur.message;
      // 1e-10 relative, as warm vs cold: both are backward stable, the
      // subsystems are well conditioned (CARE residuals ~1e-15).
      EXPECT_TRUE(qsddre::testing::matrices_near(r_sign.K, r_schur.K, 1e-10)) << name << " step " << step;
      EXPECT_FALSE(r_sign.diagnostics.fell_back) << name << " step " << step << ": the sign iteration converged";
    }
    // Some of the orientation problems are the chord warm start's
    // (chord_care_roots.hpp), checked by the bound above like the rest:
    // measured 16 of 200 for the closed forms. At this 10-20 ms spacing its
    // operator must be formed again on most calls, which costs more than the
    // sign function, so it backs off (at 1 kHz it answers ~all of them:
    // test_chord_care_roots.cpp). steady-state has one tracker for both
    // subsystems, and the chord from one's roots to the other's problem is refused.
    if (std::string(name) != "steady-state") {
      EXPECT_GE(sign->counters().warm_starts, 10) << name;
    }
  }
}

TEST(ClosedForm, OnlyHorizonChangedReusesTheFactorisation) {
  for (const char* name : {"lyapunov-negative", "lyapunov-positive", "steady-state"}) {
    auto reused = make6(name);
    const auto p = qsddre::testing::orientation_along_trajectory(0.2);
    ASSERT_TRUE(reused->solve(p, 3.0).ok());
    for (double tau : {0.0, 0.5, 1.0, 2.5}) {
      auto fresh = make6(name);
      const auto r1 = reused->solve(p, tau);
      const auto r2 = fresh->solve(p, tau);
      ASSERT_TRUE(r1.ok() && r2.ok()) << r1.message << r2.message;
      EXPECT_EQ(r1.diagnostics.iterations, 0) << "reuse does no CARE iterations";
      EXPECT_FALSE(r1.diagnostics.warm_started);
      // Same arithmetic on the same cached factors: identical bits.
      EXPECT_MATRIX_NEAR(r1.K, r2.K, 0.0);
    }
  }
}

TEST(ClosedForm, NegativeAndPositiveRootsAgreeWhilePositiveIsTrusted) {
  auto negative = make6("lyapunov-negative");
  auto positive = make6("lyapunov-positive");
  int positive_failures = 0;
  for (const auto& p : {qsddre::testing::translation_problem(), qsddre::testing::orientation_hover()}) {
    for (double tau : {0.01, 0.1, 1.0, 3.0, 10.0, 30.0, 100.0, 1e3, 1e5}) {
      const auto rn = negative->solve(p, tau);
      ASSERT_TRUE(rn.ok()) << "negative root is robust at every horizon: " << rn.message;
      const auto rp = positive->solve(p, tau);
      if (rp.ok()) {
        // The positive root's own error estimate is <= 1e-8 when it succeeds;
        // the negative root's is ~1e-14: agreement to 1e-8.
        EXPECT_TRUE(qsddre::testing::matrices_near(rp.K, rn.K, 1e-8)) << "tau " << tau;
        EXPECT_LE(rp.diagnostics.error_estimate, 1e-8);
      } else {
        ++positive_failures;
        EXPECT_TRUE(rp.status == RiccatiStatus::ExponentialOverflow || rp.status == RiccatiStatus::InaccurateResult)
            << to_string(rp.status);
        EXPECT_FALSE(rp.message.empty());
      }
    }
  }
  // At tau = 1e5 s, exp(-Acl tau) of the stabilising root overflows.
  EXPECT_GT(positive_failures, 0);
}

TEST(ClosedForm, PositiveRootOverflowIsReported) {
  auto positive = make6("lyapunov-positive");
  const auto r = positive->solve(qsddre::testing::translation_problem(), 1e5);
  EXPECT_EQ(r.status, RiccatiStatus::ExponentialOverflow) << r.message;
  EXPECT_NE(r.message.find("exp(-Acl tau)"), std::string::npos) << r.message;
}

TEST(ClosedForm, PositiveRootLossOfAccuracyIsReported) {
  // Coupled modes with widely spread closed-loop rates (about -10, -1, -1.4
  // /s): the exponential's growth spread makes the positive root's
  // rounding-error estimate exceed 1e-8 long before exp(-Acl tau) overflows.
  rc::DynamicProblem p;
  const Eigen::Matrix3d U = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  p.A = U * Eigen::Vector3d(-10, -0.1, 1).asDiagonal() * U.transpose();
  p.B = MatrixXd::Identity(3, 3);
  p.Q = MatrixXd::Identity(3, 3);
  p.R = MatrixXd::Identity(3, 3);
  p.F = 3.0 * MatrixXd::Identity(3, 3);
  auto positive = make_dynamic("lyapunov-positive");
  auto negative = make_dynamic("lyapunov-negative");
  bool reported = false;
  for (double tau : {0.5, 1.0, 2.0, 3.0, 5.0, 10.0}) {
    const auto rp = positive->solve(p, tau);
    const auto rn = negative->solve(p, tau);
    ASSERT_TRUE(rn.ok()) << rn.message;
    if (rp.ok()) {
      // trusted => right: agreement within its own 1e-8 acceptance threshold
      EXPECT_TRUE(qsddre::testing::matrices_near(rp.K, rn.K, 1e-8)) << "tau " << tau;
    } else {
      EXPECT_EQ(rp.status, RiccatiStatus::InaccurateResult) << rp.message;
      EXPECT_NE(rp.message.find("rounding-error estimate"), std::string::npos) << rp.message;
      reported = true;
    }
  }
  EXPECT_TRUE(reported) << "the estimate grows like e^{(2 rho_max - 4 rho_min) tau}: it must trip by tau = 10 s";
}

TEST(ClosedForm, TerminalWeightEqualToRootGivesRootForEveryHorizon) {
  auto p = qsddre::testing::to_dynamic(qsddre::testing::translation_problem());
  rc::CareSolver care;
  MatrixXd K_plus(6, 6);
  ASSERT_TRUE(care.solve_schur(p.A, qsddre::testing::input_weight_s(p.B, p.R), p.Q, {}, K_plus).ok());
  p.F = K_plus;
  auto positive = make_dynamic("lyapunov-positive");
  for (double tau : {0.0, 1.0, 50.0}) {
    const auto r = positive->solve(p, tau);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_MATRIX_NEAR(r.K, K_plus, 1e-14);  // the fixed point itself (K = F)
  }
  // A nonzero singular F - K_ss cannot be inverted in Pf = (F - K_ss)^-1.
  Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
  v(0) = 1.0;
  p.F = K_plus + v * v.transpose();
  const auto singular = positive->solve(p, 1.0);
  EXPECT_EQ(singular.status, RiccatiStatus::SingularTerminalDifference) << singular.message;
  EXPECT_NE(singular.message.find("rcond(F - K_ss)"), std::string::npos) << singular.message;
}

TEST(ClosedForm, SemidefiniteOrientationWeightIsWellPosed) {
  // Q_o = diag(2,2,2,0,0,0): (A_o, Q_o^1/2) is detectable (the rates drive the
  // attitude through Qv(q), invertible for q0 != 0), so the roots exist without
  // an epsilon: K_ss^+ > 0 and K_ss^- < 0 strictly.
  const auto p = qsddre::testing::to_dynamic(qsddre::testing::orientation_along_trajectory(0.8));
  const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
  rc::CareSolver care;
  MatrixXd plus(6, 6), minus(6, 6);
  ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, {}, plus).ok());
  rc::CareOptions anti;
  anti.root = rc::RootSign::AntiStabilizing;
  ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, anti, minus).ok());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(plus).eigenvalues().minCoeff(), 0.0);
  EXPECT_LT(Eigen::SelfAdjointEigenSolver<MatrixXd>(minus).eigenvalues().maxCoeff(), 0.0);
}

TEST(ClosedForm, CareFailuresPropagateAsStatuses) {
  for (const char* name : {"lyapunov-negative", "lyapunov-positive", "steady-state"}) {
    auto solver = make_dynamic(name);
    rc::DynamicProblem oscillator{MatrixXd(2, 2), MatrixXd::Zero(2, 1), MatrixXd::Zero(2, 2), MatrixXd::Identity(1, 1),
                                  MatrixXd::Identity(2, 2)};
    oscillator.A << 0, 1, -1, 0;  // no input, no weight: Hamiltonian eigenvalues +-i
    const auto r = solver->solve(oscillator, 1.0);
    EXPECT_EQ(r.status, RiccatiStatus::HamiltonianImaginaryAxis) << name << ": " << r.message;
    EXPECT_NE(r.message.find("imaginary axis"), std::string::npos);
    // An uncontrollable, unweighted mode on the wrong side: no root of the requested kind.
    const bool anti = std::string(name) == "lyapunov-negative";
    rc::DynamicProblem uncontrollable{MatrixXd::Constant(1, 1, anti ? -1.0 : 1.0), MatrixXd::Zero(1, 1),
                                      MatrixXd::Zero(1, 1), MatrixXd::Identity(1, 1), MatrixXd::Identity(1, 1)};
    const auto u = solver->solve(uncontrollable, 1.0);
    EXPECT_EQ(u.status, RiccatiStatus::NoStabilizingSolution) << name << ": " << u.message;
    EXPECT_NE(u.message.find("rcond(U11)"), std::string::npos);
    EXPECT_EQ(solver->counters().failures, 2);
  }
}

TEST(SteadyState, ReturnsStabilizingRootIgnoringHorizonAndF) {
  auto solver = make_dynamic("steady-state");
  const auto p = qsddre::testing::to_dynamic(qsddre::testing::translation_problem());
  rc::CareSolver care;
  MatrixXd K_plus(6, 6);
  ASSERT_TRUE(care.solve_schur(p.A, qsddre::testing::input_weight_s(p.B, p.R), p.Q, {}, K_plus).ok());
  for (double tau : {0.0, 1.0, 1e6}) {
    const auto r = solver->solve(p, tau);
    ASSERT_TRUE(r.ok());
    // Default CARE method is the sign function, an independent route to the
    // same root: agreement to rounding (the CARE is well conditioned).
    EXPECT_MATRIX_NEAR(r.K, K_plus, 1e-14);
    EXPECT_LT(r.diagnostics.relative_residual, 1e-14);
  }
}

}  // namespace

// Found by fuzz_riccati (tests/fuzz/regressions/riccati): x' = x with no
// input and q = 1 has only the anti-stabilising root K_ss^- = -1/2 (the
// stable invariant subspace of H is [0; 1]). The sign method therefore fails,
// the Schur fall-back returns K_ss^- alone, and Eq. (22) goes to
// Bartels–Stewart: E = 0 (S = 0). With S = 0 the DRE is linear,
// dK/dtau = 2K + 1, so K(tau) = -1/2 + (F + 1/2) e^{2 tau}.
TEST(ClosedForm, LyapunovRouteForEq22WhenOnlyOneRootExists) {
  auto solver = make_dynamic("lyapunov-negative");
  const MatrixXd one = MatrixXd::Identity(1, 1);
  for (double F : {0.0, 2.0}) {
    const rc::DynamicProblem p{one, MatrixXd::Zero(1, 1), one, one, F * one};
    for (double tau : {0.0, 0.3, 1.0}) {
      const auto r = solver->solve(p, tau);
      ASSERT_TRUE(r.ok()) << "F = " << F << ", tau = " << tau << ": " << r.message;
      const double expected = -0.5 + (F + 0.5) * std::exp(2.0 * tau);
      // 1e-13: a handful of roundings in a 1 x 1 evaluation of Eq. (21).
      EXPECT_NEAR(r.K(0, 0), expected, 1e-13 * std::abs(expected)) << "F = " << F << ", tau = " << tau;
    }
  }
  EXPECT_GT(solver->counters().fallbacks, 0) << "the sign method cannot give both roots here";
}

// Found by fuzz_riccati (tests/fuzz/regressions/riccati): a = 5.125,
// b = 1.65e40 (S ~ 3e80), q = 0, r = 1, F = 0. Then K = 0 solves the DRE for
// every tau (the exact reference), with K_ss^+ = 2a/S ~ 4e-80 and K_ss^- = 0.
// At tau = 5 s the positive root's exp(-Acl tau) = e^{a tau} ~ 1e11 calls for
// the cross-check against the stabilising form, whose I + X0 W (= e^{-2 a
// tau} in exact arithmetic) is singular to working precision: it forms no K.
// The cross-check then compared the answer with that unformed K (an Eigen
// size assertion in the fuzz build, an out-of-bounds read in release), and
// once that was fixed, returned K = K_ss^+ with an estimate of 2e-16.
TEST(ClosedForm, CrossCheckThatFormsNoKIsNoSecondOpinion) {
  const MatrixXd one = MatrixXd::Identity(1, 1), zero = MatrixXd::Zero(1, 1);
  const double b = 0x1.8404069746163p+133;  // the fuzz input's bytes
  for (const char* name : {"lyapunov-negative", "lyapunov-positive"}) {
    auto solver = make_dynamic(name);  // one object: the fuzz target's order of solves
    for (auto [a, tau] : {std::pair{5.125, 5.0}, std::pair{5.125, 2.5}, std::pair{-2.875, 5.0}}) {
      const rc::DynamicProblem p{a * one, b * one, zero, one, zero};
      const auto r = solver->solve(p, tau);
      if (!r.ok()) {
        EXPECT_FALSE(r.message.empty()) << name;
        continue;
      }
      // Exact K = 0: any other K is a relative error of 1, which a success's
      // estimate must cover (0.1: the estimates are trusted to within 10x).
      EXPECT_TRUE(r.K(0, 0) == 0.0 || r.diagnostics.error_estimate >= 0.1)
          << name << ", a = " << a << ", tau = " << tau << ": K = " << r.K(0, 0)
          << ", estimate = " << r.diagnostics.error_estimate;
    }
  }
  auto positive = make_dynamic("lyapunov-positive");
  const auto r = positive->solve({5.125 * one, b * one, zero, one, zero}, 5.0);
  EXPECT_EQ(r.status, RiccatiStatus::InaccurateResult) << r.message;
  EXPECT_NE(r.message.find("second opinion"), std::string::npos) << r.message;
}

TEST(ClosedForm, OverflowingInputWeightIsAStatusForEveryCareMethod) {
  // Finite input whose S = B R^-1 B^T overflows (b = 1e200, r = 1: S = 1e400):
  // found by fuzz_riccati, where LAPACK's dgebal stopped the process.
  const MatrixXd one = MatrixXd::Identity(1, 1);
  const rc::DynamicProblem p{one, 1e200 * one, one, one, one};
  for (auto method : {rc::CareMethod::SignFunction, rc::CareMethod::Schur, rc::CareMethod::Newton}) {
    rc::RiccatiSolverOptions options;
    options.care_method = method;
    for (const char* name : {"lyapunov-negative", "lyapunov-positive", "steady-state"}) {
      auto solver = rc::riccati_solver_registry().create<rc::DynamicRiccatiSolver>(name, options);
      const auto r = solver->solve(p, 1.0);
      EXPECT_EQ(r.status, RiccatiStatus::NonFiniteIntermediate) << name << ": " << r.message;
      EXPECT_NE(r.message.find("S = B R^-1 B^T overflowed"), std::string::npos) << name << ": " << r.message;
    }
  }
}
