// The fixed-size (6 x 3) path allocates nothing per call after construction
// (docs/architecture.md, section 5): global operator new is counted in this binary.
// backward-cvode included: CVodeReInit + CVode on the reused memory do not
// allocate either.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/solver_registry.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// The replacement operator new below allocates with malloc, so free is the
// matching release; GCC's -Wmismatched-new-delete (seen at -O1 with the
// sanitizers) cannot see through the replacement.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace {

long allocations_of_one_solve(qsddre::riccati::SubsystemRiccatiSolver& solver,
                              const qsddre::riccati::SubsystemProblem& problem, double horizon_s) {
  const auto warm_up = solver.solve(problem, horizon_s);  // first call may size workspaces
  EXPECT_TRUE(warm_up.ok()) << warm_up.message;
  const long before = g_allocations.load();
  const auto result = solver.solve(problem, horizon_s);
  const long count = g_allocations.load() - before;
  EXPECT_TRUE(result.ok()) << result.message;
  return count;
}

TEST(FixedSizeAllocations, RiccatiSolversDoNotAllocatePerCall) {
  const auto orientation = qsddre::testing::orientation_along_trajectory(0.37);
  for (const char* name : {"backward-cvode", "backward-rk4", "state-transition", "state-transition-stepped"}) {
    auto solver = qsddre::riccati::riccati_solver_registry().create<qsddre::riccati::SubsystemRiccatiSolver>(name);
    EXPECT_EQ(allocations_of_one_solve(*solver, orientation, 0.5), 0) << name;
  }
}

// The closed forms, coupled (orientation along the trajectory: a new problem
// at every call, the warm path) and group by group (translation, and the
// orientation at rest: decoupled_closed_form.hpp), cold and warm.
TEST(FixedSizeAllocations, ClosedFormsDoNotAllocatePerCall) {
  for (const char* name : {"lyapunov-negative", "lyapunov-positive"}) {
    auto solver = qsddre::riccati::riccati_solver_registry().create<qsddre::riccati::SubsystemRiccatiSolver>(name);
    for (const auto& problem : {qsddre::testing::translation_problem(), qsddre::testing::orientation_hover(),
                                qsddre::testing::orientation_along_trajectory(0.37)}) {
      EXPECT_EQ(allocations_of_one_solve(*solver, problem, 0.5), 0) << name;
      (void)solver->solve(qsddre::testing::orientation_along_trajectory(0.2), 0.5);  // another problem first
      const long before = g_allocations.load();
      solver->reset();
      const auto cold = solver->solve(problem, 0.7);
      EXPECT_TRUE(cold.ok()) << cold.message;
      EXPECT_EQ(g_allocations.load() - before, 0) << name << " (cold)";
    }
  }
}

// CareSolver (dynamic size) promises the same after its first call at a given
// n: on a coupled problem (orientation along the trajectory) and on one split
// into decoupled groups with copies of identical groups (translation).
TEST(FixedSizeAllocations, CareSolverDoesNotAllocatePerCallOnceSized) {
  for (const auto& problem :
       {qsddre::testing::translation_problem(), qsddre::testing::orientation_along_trajectory(0.37)}) {
    const auto p = qsddre::testing::to_dynamic(problem);
    const Eigen::MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
    qsddre::riccati::CareSolver care(6);
    Eigen::MatrixXd X(6, 6);
    (void)care.solve_schur(p.A, S, p.Q, {}, X);
    const long before = g_allocations.load();
    const auto report = care.solve_schur(p.A, S, p.Q, {}, X);
    const long count = g_allocations.load() - before;
    EXPECT_TRUE(report.ok()) << report.message;
    EXPECT_EQ(count, 0) << "groups " << report.decoupled_groups;
  }
}

}  // namespace
