#pragma once
// An extended-precision reference K(tau) for accuracy studies: a solution of
// the DRE (paper Eq. 15) that the solvers under test did not produce.
//
// Method: stepped Davison–Maki in long double (x87, 64-bit mantissa, unit
// roundoff ~5.4e-20). With the Hamiltonian H = [[-A, S], [Q, A^T]] of the
// DRE written forward in tau = tf - t, one sub-interval h maps
//     [X; Y] = exp(H h) [I; K(tau)],   K(tau + h) = Y X^-1,
// exactly for frozen matrices. h is chosen so that the fastest Hamiltonian
// mode grows by at most e^2 over a sub-interval, which keeps exp(H h) well
// conditioned; the long double exponential is Eigen's Padé scaling and
// squaring for long double. Once K stops changing to long double resolution
// (the stabilising CARE root attracts K as tau grows), later sub-intervals
// are skipped: K is then that fixed point to working precision.
//
// It is slow by design (no caching, long double arithmetic): use it to build
// references, not in a control loop.

#include <Eigen/Core>
#include <string>

#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

namespace qsddre::riccati {

struct ReferenceSolution {
  Eigen::MatrixXd K;             ///< K(tau) rounded to double
  long sub_intervals = 0;        ///< sub-intervals actually stepped
  double sub_interval_s = 0.0;   ///< h
  double converged_at_s = -1.0;  ///< tau from which K was a fixed point (-1: never)
  bool ok = false;
  std::string message;  ///< why not ok
};

/// K(horizon_s) of the DRE for the frozen problem, in long double.
/// The problem must already be valid (see FiniteHorizonRiccatiSolver::solve);
/// throws std::invalid_argument for a negative or non-finite horizon.
[[nodiscard]] ReferenceSolution reference_riccati_solution(const DynamicProblem& problem, double horizon_s);

}  // namespace qsddre::riccati
