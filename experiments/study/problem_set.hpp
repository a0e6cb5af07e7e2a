#pragma once
// The frozen-matrix problem set of the Riccati accuracy study (papers/solver-study/):
// quadrotor subsystems at sampled states, a scalar problem with an analytic
// solution, a stiff problem, a problem on which one-shot Davison–Maki is known
// to fail, and random stabilisable systems. Deterministic: the random systems
// come from a seeded generator.

#include <cstdint>
#include <string>
#include <vector>

#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

namespace qsddre::experiments {

struct StudyProblem {
  std::string name;         ///< snake_case, unique, e.g. "orientation_tilted"
  std::string description;  ///< one line for the write-up
  riccati::DynamicProblem problem;
};

/// Options of the problem set; the defaults are the full study.
struct ProblemSetOptions {
  std::vector<int> random_sizes{6, 12, 24, 48};
  std::uint64_t seed = 20221101;
};

/// The scalar DRE problem a = 0.5, b = 1, q = 2, r = 1, f = 0.3.
[[nodiscard]] StudyProblem scalar_problem();
/// A = diag(-1e-3 ... -1e3) (6 decades), B = I, Q = I, R = I, F = I.
[[nodiscard]] StudyProblem stiff_problem();
/// Hamiltonian eigenvalues of very different magnitude (about 1e2 and 1e-2):
/// exp(-H tau) overflows the conditioning of one-shot Davison–Maki early.
[[nodiscard]] StudyProblem davison_maki_hard_problem();
/// A random stabilisable system of size n (m = max(1, n / 3) inputs).
[[nodiscard]] StudyProblem random_problem(int n, std::uint64_t seed);

}  // namespace qsddre::experiments
