// The peers' full finite-horizon step in C + SLICOT (SB02MD, SB03MD, MB05OD
// and BLAS/LAPACK: tests/common/slicot_step.hpp), which bench_riccati_core's
// slicot-step-* rows time beside lyapunov-negative / lyapunov-positive: the
// same K(tau) as those solvers on the same inputs (so the benchmark compares
// like with like), and both against the long double reference K(tau)
// (stepped Davison–Maki, reference_solution.hpp), which neither produced.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "solvers/riccati/finite_horizon/reference_solution.hpp"
#include "solvers/riccati/solver_registry.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/common/slicot_step.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

namespace rc = qsddre::riccati;
namespace qt = qsddre::testing;

struct NamedProblem {
  std::string name;
  rc::SubsystemProblem problem;
};

// The bench rows' inputs (translation and orientation at hover) and one
// tilted, spinning attitude of the warm trajectory.
std::vector<NamedProblem> step_problems() {
  return {{"translation", qt::translation_problem()},
          {"orientation hover", qt::orientation_hover()},
          {"orientation along the trajectory, t = 0.7 s", qt::orientation_along_trajectory(0.7)}};
}

void expect_step_matches(const char* solver_name, bool anti_stabilizing) {
  auto ours = rc::riccati_solver_registry().create<rc::SubsystemRiccatiSolver>(solver_name);
  qt::SlicotFiniteHorizonStep peer(6, 3, anti_stabilizing);
  for (const auto& [name, problem] : step_problems()) {
    const rc::DynamicProblem p = qt::to_dynamic(problem);
    for (const double tau : {0.1, 1.0, 10.0}) {
      SCOPED_TRACE(std::string(solver_name) + ", " + name + ", tau = " + std::to_string(tau));
      const auto reference = rc::reference_riccati_solution(p, tau);
      ASSERT_TRUE(reference.ok) << reference.message;
      const auto result = ours->solve(problem, tau);
      ASSERT_TRUE(result.ok()) << result.message;
      ASSERT_EQ(peer.solve(p.A, p.B, p.Q, p.R, p.F, tau), 0) << peer.failed_routine();
      // Ours against the reference: 1e-12, 30x the largest difference
      // measured on these inputs (3e-14) and below every error estimate the
      // solvers report for them (1e-15 .. 4.5e-11).
      EXPECT_TRUE(qt::matrices_near(result.K, reference.K, 1e-12)) << solver_name << " vs reference";
      // The peer against the reference and against ours: 1e-9. SB02MD's root
      // of the orientation CARE at hover is accurate to 1.2e-10 only
      // (relative CARE residual 2.6e-12, with SCAL = 'N' or 'G'; ours
      // <= 7e-16), which the step carries into K(tau) unamplified (1.8e-10
      // at tau = 0.1 s, 1.3e-10 at 1 and 10 s; translation 2e-14); a wrong
      // sign or transpose in Eqs. (21)-(22) is far above it.
      EXPECT_TRUE(qt::matrices_near(peer.K(), reference.K, 1e-9)) << "SLICOT step vs reference";
      EXPECT_TRUE(qt::matrices_near(peer.K(), result.K, 1e-9)) << "SLICOT step vs " << solver_name;
    }
  }
}

TEST(SlicotStep, NegativeRootEqualsLyapunovNegativeAndReference) {
  expect_step_matches("lyapunov-negative", true);
}

TEST(SlicotStep, PositiveRootEqualsLyapunovPositiveAndReference) {
  expect_step_matches("lyapunov-positive", false);
}

// A failing routine is reported by name, not passed on as a K: an R that is
// not positive definite stops the step at its first call (S = B R^-1 B^T).
TEST(SlicotStep, FailingRoutineIsReportedByName) {
  rc::DynamicProblem p = qt::to_dynamic(qt::translation_problem());
  p.R = -p.R;
  qt::SlicotFiniteHorizonStep peer(6, 3, true);
  EXPECT_GT(peer.solve(p.A, p.B, p.Q, p.R, p.F, 1.0), 0);
  ASSERT_NE(peer.failed_routine(), nullptr);
  EXPECT_EQ(std::string(peer.failed_routine()), "dposv (R)");
}

}  // namespace
