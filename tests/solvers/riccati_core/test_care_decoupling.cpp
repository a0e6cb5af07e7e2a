// CARE by the ordered Schur method on decoupled problems (care_solver.hpp): the
// groups are the connected components of the coupling graph, the root is
// block diagonal in them, and a failing group is named. The comparison with
// SLICOT on shuffled block problems is in test_slicot.cpp.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "solvers/riccati/care/care_solver.hpp"
#include "tests/common/eigen_matchers.hpp"

namespace {

using Eigen::MatrixXd;
using qsddre::riccati::CareOptions;
using qsddre::riccati::CareSolver;
using qsddre::riccati::CareStatus;
using qsddre::riccati::Decoupling;

TEST(Care, DecoupledGroupsAreTheConnectedComponentsOfTheCouplingGraph) {
  // 300 random sparse coupling graphs on 12 states, each edge i - j placed in
  // A, S or Q at random (one direction only in A). Reference: the components
  // by a breadth-first search written here. The decoupled root must have
  // exact zeros between components and equal the whole-Hamiltonian root.
  const int n = 12;
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> state(0, n - 1), where(0, 3), edge_count(0, 14);
  std::uniform_real_distribution<double> weight(0.1, 0.5);
  for (int trial = 0; trial < 300; ++trial) {
    MatrixXd A = -2.0 * MatrixXd::Identity(n, n), S = MatrixXd::Identity(n, n), Q = MatrixXd::Identity(n, n);
    Eigen::MatrixXi adjacent = Eigen::MatrixXi::Identity(n, n);
    for (int e = edge_count(rng); e > 0; --e) {
      const int i = state(rng), j = state(rng);
      const double w = weight(rng);
      switch (where(rng)) {
        case 0:
          A(i, j) += w;
          break;
        case 1:
          A(j, i) += w;
          break;
        case 2:
          S(i, j) += 0.1 * w, S(j, i) += 0.1 * w;
          break;
        default:
          Q(i, j) += 0.1 * w, Q(j, i) += 0.1 * w;
          break;
      }
      adjacent(i, j) = adjacent(j, i) = 1;
    }
    std::vector<int> component(n, -1);
    int components = 0;
    for (int start = 0; start < n; ++start) {
      if (component[start] >= 0) continue;
      std::vector<int> frontier = {start};
      component[start] = components;
      while (!frontier.empty()) {
        const int i = frontier.back();
        frontier.pop_back();
        for (int j = 0; j < n; ++j)
          if (adjacent(i, j) != 0 && component[j] < 0) {
            component[j] = components;
            frontier.push_back(j);
          }
      }
      ++components;
    }
    CareSolver care;
    MatrixXd X(n, n), X_whole(n, n);
    const auto report = care.solve_schur(A, S, Q, {}, X);
    ASSERT_TRUE(report.ok()) << "trial " << trial << ": " << report.message;
    EXPECT_EQ(report.decoupled_groups, components) << "trial " << trial;
    CareOptions whole;
    whole.decoupling = Decoupling::Off;
    ASSERT_TRUE(care.solve_schur(A, S, Q, whole, X_whole).ok());
    // Diagonally dominant, S = Q ~ I, |X_ij| <= ~0.3: well conditioned, both
    // orderings backward stable, so they agree to ~100 eps (measured: 4e-15).
    EXPECT_MATRIX_NEAR(X, X_whole, 2e-14) << "trial " << trial;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (component[i] != component[j]) {
          EXPECT_EQ(X(i, j), 0.0) << "trial " << trial << " (" << i << ", " << j << ")";
        }
  }
}

TEST(Care, FailureInOneDecoupledGroupNamesTheGroupAndItsStates) {
  // States 0 and 2 form a solvable double integrator; state 1 is x' = x with
  // no input and no weight (unstabilisable): group 2 of 2 fails, nothing written.
  MatrixXd A = MatrixXd::Zero(3, 3), S = MatrixXd::Zero(3, 3), Q = MatrixXd::Identity(3, 3);
  A(0, 2) = 1;
  A(1, 1) = 1;
  S(2, 2) = 1;
  Q(1, 1) = 0;
  CareSolver care;
  MatrixXd X = MatrixXd::Constant(3, 3, 7.0);
  const auto report = care.solve_schur(A, S, Q, {}, X);
  EXPECT_EQ(report.status, CareStatus::NoStabilizingSolution);
  EXPECT_EQ(report.decoupled_groups, 2);
  EXPECT_NE(report.message.find("decoupled group 2 of 2 (states 1): basis U11"), std::string::npos) << report.message;
  EXPECT_MATRIX_NEAR(X, MatrixXd::Constant(3, 3, 7.0), 0.0);
  // Coupling state 1 to state 0 through Q makes it one group of 3: the same
  // failure, reported for the whole problem.
  Q(0, 1) = Q(1, 0) = 0.1;
  const auto coupled = care.solve_schur(A, S, Q, {}, X);
  EXPECT_EQ(coupled.decoupled_groups, 1);
  EXPECT_EQ(coupled.message.find("decoupled group"), std::string::npos) << coupled.message;
}

}  // namespace
