// The closed forms group by group (decoupled_closed_form.hpp) on problems
// whose states fall into uncoupled groups: the quadrotor's subsystems at
// hover, and a generated family (random permutations of block-diagonal
// 6 x 3 problems, with lightly damped, stiff, semidefinite and repeated
// groups) against the multiprecision oracle, and against the same solver
// told to solve coupled.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "solvers/riccati/finite_horizon/closed_form_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/decoupled_closed_form.hpp"
#include "solvers/riccati/multiprecision/riccati_oracle.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace rc = qsddre::riccati;
namespace qt = qsddre::testing;

namespace {

rc::ClosedFormRiccatiSolver<6, 3> closed_form(rc::RootSign root, rc::Decoupling decoupling) {
  rc::RiccatiSolverOptions options;
  options.decoupling = decoupling;
  return rc::ClosedFormRiccatiSolver<6, 3>(root, options);
}

TEST(DecoupledClosedForm, QuadrotorSubsystemsSplitIntoTheirAxesOnlyWhereTheyAreUncoupled) {
  for (const rc::RootSign root : {rc::RootSign::AntiStabilizing, rc::RootSign::Stabilizing}) {
    auto solver = closed_form(root, rc::Decoupling::On);
    ASSERT_TRUE(solver.solve(qt::translation_problem(), 1.0).ok());
    EXPECT_EQ(solver.decoupled_groups(), 3);  // (x, vx), (y, vy), (z, vz)
    EXPECT_EQ(solver.repeated_groups(), 2);   // the same problem on every axis: one is solved
    ASSERT_TRUE(solver.solve(qt::orientation_hover(), 1.0).ok());
    EXPECT_EQ(solver.decoupled_groups(), 3);  // (q_i, omega_i) per body axis at rest
    EXPECT_EQ(solver.repeated_groups(), 1);   // Ixx = Iyy: the y axis copies the x axis
    ASSERT_TRUE(solver.solve(qt::orientation_along_trajectory(0.37), 1.0).ok());
    EXPECT_EQ(solver.decoupled_groups(), 1);  // body rates couple the axes
    EXPECT_EQ(solver.repeated_groups(), 0);
    auto coupled = closed_form(root, rc::Decoupling::Off);
    ASSERT_TRUE(coupled.solve(qt::translation_problem(), 1.0).ok());
    EXPECT_EQ(coupled.decoupled_groups(), 1);
  }
}

// A 6 x 3 problem made of groups of states (sizes given), each with its own
// inputs, permuted at random. Classes per group: generic (Gaussian A),
// lightly damped (an oscillator with damping ratio 1e-3 and a small Q), stiff
// (rates 1e3 and 1), semidefinite (Q zero on one state); a twin repeats the
// previous group's data.
enum class GroupClass { Generic, LightlyDamped, Stiff, Semidefinite, Twin };

struct GroupSpec {
  int size;
  GroupClass kind;
  std::vector<int> inputs;
};

struct FamilyProblem {
  std::string name;
  rc::SubsystemProblem problem;
  int groups;  ///< expected groups (1 when one has more than DecoupledClosedForm::kMaxGroupSize states)
};

FamilyProblem make_problem(const std::string& name, const std::vector<GroupSpec>& specs, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.5, 2.0);
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero(), Q = A, F = A;
  Eigen::Matrix<double, 6, 3> B = Eigen::Matrix<double, 6, 3>::Zero();
  Eigen::Matrix<double, 3, 3> R = Eigen::Matrix<double, 3, 3>::Zero();
  for (int c = 0; c < 3; ++c) R(c, c) = uniform(gen);
  int start = 0;
  int groups = 0;
  bool too_large = false;
  for (std::size_t g = 0; g < specs.size(); ++g) {
    const GroupSpec& s = specs[g];
    const int k = s.size;
    auto a = A.block(start, start, k, k);
    auto q = Q.block(start, start, k, k);
    auto f = F.block(start, start, k, k);
    if (s.kind == GroupClass::Twin) {  // the previous group's A, Q, F and S (its B through its own inputs)
      const GroupSpec& previous = specs[g - 1];
      const int p0 = start - k;
      a = A.block(p0, p0, k, k);
      q = Q.block(p0, p0, k, k);
      f = F.block(p0, p0, k, k);
      for (std::size_t c = 0; c < s.inputs.size(); ++c) {
        R(s.inputs[c], s.inputs[c]) = R(previous.inputs[c], previous.inputs[c]);
        for (int i = 0; i < k; ++i) B(start + i, s.inputs[c]) = B(p0 + i, previous.inputs[c]);
      }
    } else {
      for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) a(i, j) = normal(gen);
      Eigen::MatrixXd G(k, k);
      for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) G(i, j) = normal(gen);
      q = G * G.transpose() / k + 0.1 * Eigen::MatrixXd::Identity(k, k);
      f = q;
      if (s.kind == GroupClass::LightlyDamped && k >= 2) {
        const double omega = 5.0, zeta = 1e-3;
        a.setZero();
        a(0, 1) = omega;
        a(1, 0) = -omega;
        a(1, 1) = -2.0 * zeta * omega;
        q *= 1e-4;
      } else if (s.kind == GroupClass::Stiff) {
        a *= 0.1;
        a(0, 0) = -1e3;
        if (k > 1) a(1, 1) = -1.0;
      } else if (s.kind == GroupClass::Semidefinite) {
        q.row(k - 1).setZero();
        q.col(k - 1).setZero();
      }
      for (int i = 0; i < k; ++i)
        for (const int input : s.inputs) B(start + i, input) = normal(gen);
    }
    too_large = too_large || k > rc::DecoupledClosedForm::kMaxGroupSize;
    ++groups;
    start += k;
  }
  // A random permutation of the states: the groups are no longer contiguous.
  std::vector<int> order(6);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), gen);
  Eigen::PermutationMatrix<6> P;
  for (int i = 0; i < 6; ++i) P.indices()(i) = order[static_cast<std::size_t>(i)];
  rc::SubsystemProblem p;
  p.A = P * A * P.transpose();
  p.B = P * B;
  p.Q = P * Q * P.transpose();
  p.R = R;
  p.F = P * F * P.transpose();
  return {name, p, too_large ? 1 : groups};
}

std::vector<FamilyProblem> family() {
  using GC = GroupClass;
  std::vector<FamilyProblem> out;
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const std::string s = "_" + std::to_string(seed);
    out.push_back(
        make_problem("axes" + s, {{2, GC::Generic, {0}}, {2, GC::Generic, {1}}, {2, GC::Generic, {2}}}, seed));
    out.push_back(make_problem("twins" + s, {{2, GC::Generic, {0}}, {2, GC::Twin, {1}}, {2, GC::Twin, {2}}}, seed));
    out.push_back(make_problem("halves" + s, {{3, GC::Generic, {0}}, {3, GC::Semidefinite, {1, 2}}}, seed));
    out.push_back(
        make_problem("one_two_three" + s, {{1, GC::Generic, {0}}, {2, GC::Stiff, {1}}, {3, GC::Generic, {2}}}, seed));
    out.push_back(make_problem(
        "lightly_damped" + s, {{2, GC::LightlyDamped, {0}}, {2, GC::Generic, {1}}, {2, GC::LightlyDamped, {2}}}, seed));
    out.push_back(make_problem("stiff" + s, {{3, GC::Stiff, {0, 1}}, {3, GC::Stiff, {2}}}, seed));
    // A group of 4 states: solved coupled.
    out.push_back(make_problem("four_two" + s, {{4, GC::Generic, {0, 1}}, {2, GC::Generic, {2}}}, seed));
  }
  return out;
}

double relative_difference(const Eigen::MatrixXd& x, const Eigen::MatrixXd& reference) {
  return (x - reference).norm() / reference.norm();
}

// The solver's promise on each success: error against the oracle within 10 x
// its own estimate (the stress family's bound, tests/study/test_stress_family.cpp)
// and never above 1e-6 (that study's "lie" threshold); the coupled solve of
// the same problem agrees within both estimates.
TEST(DecoupledClosedForm, GeneratedFamilyMeetsItsEstimatesAgainstTheOracleAndTheCoupledSolve) {
  const std::vector<double> horizons_s = {0.1, 2.0};
  int successes = 0, decoupled = 0;
  double worst_ratio = 0.0;
  for (const FamilyProblem& f : family()) {
    const auto oracle = rc::multiprecision::oracle_riccati_solutions(qt::to_dynamic(f.problem), horizons_s);
    for (const rc::RootSign root : {rc::RootSign::AntiStabilizing, rc::RootSign::Stabilizing}) {
      auto solver = closed_form(root, rc::Decoupling::On);
      auto coupled = closed_form(root, rc::Decoupling::Off);
      for (std::size_t h = 0; h < horizons_s.size(); ++h) {
        ASSERT_TRUE(oracle[h].ok) << f.name << ": " << oracle[h].message;
        const auto result = solver.solve(f.problem, horizons_s[h]);
        const std::string where = f.name + (root == rc::RootSign::Stabilizing ? " positive" : " negative") +
                                  " root at tau = " + std::to_string(horizons_s[h]) + " s";
        EXPECT_EQ(solver.decoupled_groups(), f.groups) << where;
        if (!result.ok()) continue;  // a refusal is allowed; a success is a promise
        ++successes;
        decoupled += solver.decoupled_groups() > 1;
        const double error = relative_difference(result.K, oracle[h].K);
        EXPECT_LE(error, 1e-6) << where;
        worst_ratio = std::max(worst_ratio, error / result.diagnostics.error_estimate);
        EXPECT_LE(error, 10.0 * result.diagnostics.error_estimate) << where << ": error " << error;
        const auto reference = coupled.solve(f.problem, horizons_s[h]);
        if (reference.ok()) {
          EXPECT_LE(relative_difference(result.K, reference.K),
                    10.0 * (result.diagnostics.error_estimate + reference.diagnostics.error_estimate))
              << where;
        }
      }
    }
  }
  std::printf("%d successes, %d of them solved in groups, worst error / estimate %.3g\n", successes, decoupled,
              worst_ratio);
  // Most answers are successes, and most of those were solved in groups.
  EXPECT_GE(successes, 40);
  EXPECT_GE(decoupled, 30);
}

// A group without a solution names itself and its states, and its status is the answer's.
TEST(DecoupledClosedForm, FailureInOneGroupNamesTheGroupAndItsStates) {
  // Two controlled double integrators, and on states 4, 5 an undamped
  // oscillator without input: its Hamiltonian block has eigenvalues +-i.
  rc::SubsystemProblem p;
  p.A.setZero();
  p.B.setZero();
  for (int axis = 0; axis < 2; ++axis) {
    p.A(2 * axis, 2 * axis + 1) = 1.0;
    p.B(2 * axis + 1, axis) = 1.0;
  }
  p.A(4, 5) = 1.0;
  p.A(5, 4) = -1.0;
  p.Q.setIdentity();
  p.R.setIdentity();
  p.F.setIdentity();
  auto solver = closed_form(rc::RootSign::AntiStabilizing, rc::Decoupling::On);
  const auto result = solver.solve(p, 1.0);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(solver.decoupled_groups(), 3);
  EXPECT_NE(result.message.find("decoupled group 3 of 3 (states 4, 5)"), std::string::npos) << result.message;
}

}  // namespace
