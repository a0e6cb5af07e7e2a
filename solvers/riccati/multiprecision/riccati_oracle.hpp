#pragma once
// The multiprecision Riccati oracle: K(tau) of the DRE (paper Eq. 15),
//     dK/dtau = Q + K A + A^T K - K S K,  K(0) = F,  S = B R^-1 B^T,
// for a frozen problem whose entries are taken as exact, in MPFR arithmetic
// (default 256 bits, ~77 significant digits), by two independent methods
// that are compared:
//
// 1. Doubling of the Hamiltonian flow. Over a step h the DRE's flow is the
//    linear fractional map K -> Hh + Ah^T K (I + Gh K)^-1 Ah, read off
//    exp(Ham h) = [[P11, P12], [P21, P22]] of Ham = [[-A, S], [Q, A^T]]:
//    Ah = P11^-1, Gh = P11^-1 P12, Hh = P21 P11^-1. Two steps compose into
//    one (the structure-preserving doubling recursion)
//        M = (I + G H)^-1,  A2 = A M A,  G2 = G + A M G A^T,  H2 = H + A^T H M A,
//    so tau = 2^k h costs one exponential with ||Ham h||_1 <= 1/2 and k
//    doublings, however stiff the problem or long the horizon.
// 2. The closed form about the stabilising CARE root K+ (Eq. 16): with
//    Acl = A - S K+ (stable) and Pi0 = F - K+,
//        K = K+ + exp(Acl^T tau) Pi0 (I + W Pi0)^-1 exp(Acl tau),
//        Acl W + W Acl^T = exp(Acl tau) S exp(Acl^T tau) - S
//    (W is the controllability Gramian of (Acl, B) over tau). K+ comes from
//    Newton–Kleinman in multiprecision started at the double-precision Schur
//    root; no inverse of Pi0 is needed (F = 0 and F = K+ are fine). Not
//    available when the problem has no stabilising root.
//
// The answer is method 1's K. `cross_checked` says whether method 2 ran and
// the two agreed to `agreement_digits`; when they disagree the oracle retries
// once at twice the precision before it reports the disagreement (ok = false).
// Slow by design (tens of ms per horizon at n = 6): build references with it,
// never call it in a control loop.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/multiprecision/mp_matrix.hpp"

namespace qsddre::riccati::multiprecision {

struct OracleOptions {
  int precision_bits = 256;        ///< MPFR mantissa bits (256: ~77 digits)
  double agreement_digits = 50.0;  ///< the two methods must agree to 10^-agreement_digits (relative, Frobenius)
  bool cross_check = true;         ///< run method 2 as well
};

struct OracleSolution {
  Eigen::MatrixXd K;           ///< K(tau) rounded to double
  MpMatrix K_mp;               ///< K(tau) at the working precision
  bool ok = false;             ///< method 1 succeeded and (when it ran) method 2 agreed
  bool cross_checked = false;  ///< method 2 ran and agreed
  /// ||K1 - K2||_F / ||K2||_F between the methods (NaN: method 2 did not run)
  double method_difference = std::numeric_limits<double>::quiet_NaN();
  int precision_bits = 0;  ///< precision of the answer (after a retry, twice the option)
  int doublings = 0;       ///< k of tau = 2^k h
  std::string message;     ///< why not ok, or why not cross-checked
};

/// K at each horizon (seconds, >= 0, finite) for one frozen problem (valid:
/// see FiniteHorizonRiccatiSolver::solve); throws std::invalid_argument for a
/// bad horizon. The CARE root of method 2 is computed once for all horizons.
[[nodiscard]] std::vector<OracleSolution> oracle_riccati_solutions(const DynamicProblem& problem,
                                                                   const std::vector<double>& horizons_s,
                                                                   const OracleOptions& options = {});

struct OracleCareRoot {
  Eigen::MatrixXd X;  ///< the stabilising root rounded to double
  MpMatrix X_mp;      ///< at the working precision
  bool ok = false;
  double relative_residual = std::numeric_limits<double>::quiet_NaN();  ///< ||A^T X + X A - X S X + Q||_F / ||X||_F
  std::string message;                                                  ///< why not ok
};

/// The stabilising root of the CARE A^T X + X A - X S X + Q = 0 (Eq. 16) by
/// Newton–Kleinman at precision_bits, started at the double-precision Schur
/// root (CareSolver::solve_schur); not ok when that start does not stabilise.
[[nodiscard]] OracleCareRoot oracle_stabilising_care_root(const Eigen::MatrixXd& A, const Eigen::MatrixXd& S,
                                                          const Eigen::MatrixXd& Q, int precision_bits = 256);

/// One horizon.
[[nodiscard]] OracleSolution oracle_riccati_solution(const DynamicProblem& problem, double horizon_s,
                                                     const OracleOptions& options = {});

}  // namespace qsddre::riccati::multiprecision
