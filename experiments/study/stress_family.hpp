#pragma once
// The stress family of the Riccati accuracy study: small frozen problems
// (n = 1..12) from the classes on which finite-horizon solvers lose accuracy
// or misjudge it, generated deterministically from a seed, and the horizons
// (1e-3 .. 1e3 s) they are solved at. See papers/solver-study/README.md
// ("Stress family") for the classes' definitions and the results.

#include <cstdint>
#include <string>
#include <vector>

#include "experiments/study/problem_set.hpp"

namespace qsddre::experiments {

/// The classes, in generation order:
///   non_normal         A = -diag(10^U[-1,1]) + c N, N strictly upper Gaussian, c = 10^U[1,3] (||A|| >> rho(A))
///   stiff              eigenvalues -1 .. -10^s, s = U[3,6]: orthogonal eigenvectors, or a bidiagonal chain
///   badly_scaled       a benign problem in state units 10^U[-5,5] (x' = T x, T diagonal)
///   weak_modes         modes reached only through B entries 10^-U[6,10] and Q = C^T C of rank n - 1
///   ill_conditioned_r  R = U diag(1 .. 10^-U[6,10]) U^T, m >= 2
///   terminal_extreme   F = 0 or F = 10^U[6,10] I
///   fast_unstable      unstable open loop with eigenvalues up to +10^U[1,3]
///   lightly_damped     oscillators with damping ratio 10^U[-4,-2] and Q = 10^U[-6,-3] I
///   quadrotor_sdc      translation and orientation SDC matrices (Section 6, regulation weights) at
///                      random attitudes, velocities and body rates
[[nodiscard]] const std::vector<std::string>& stress_classes();

struct StressProblem {
  std::string problem_class;  ///< one of stress_classes()
  StudyProblem study;         ///< name "<class>_<index>_n<n>"
};

struct StressFamilyOptions {
  int problems_per_class = 8;
  /// Also the two named problems (the family's regression cases):
  ///   non_normal_named_n2  A = [[-1, 5], [0, -20]], B = Q = R = F = I
  ///   stiff_named_chain_n3 A = [[-1e4, 0, 0], [1, -1, 0], [0, 1, -0.01]], B = e1, Q = I, R = 1, F = I
  bool named_problems = true;
  std::uint64_t seed = 20261217;
};

/// problems_per_class problems of every class (the quadrotor class gives
/// translation and orientation problems in turn), sizes cycling through 1..12.
[[nodiscard]] std::vector<StressProblem> stress_family(const StressFamilyOptions& options = {});

/// One per decade, 1e-3 .. 1e3 s.
[[nodiscard]] std::vector<double> stress_horizons_s();

}  // namespace qsddre::experiments
