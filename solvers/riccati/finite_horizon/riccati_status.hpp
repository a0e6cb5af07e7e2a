#pragma once
// The finite-horizon solvers' status: what solve() reports (the kernels'
// statuses are mapped to it at the solver boundary, kernel_status.hpp). In its
// own header so that what only counts or prints statuses (riccati_solve_stats.hpp,
// a controller's options and statistics) does not include the plug point.

#include <cstddef>
#include <string_view>

namespace qsddre::riccati {

enum class RiccatiStatus {
  Success,
  NonFiniteInput,     ///< NaN/Inf in A, B, Q, R, F or the horizon
  DimensionMismatch,  ///< shapes of A, B, Q, R, F disagree
  RNotPositiveDefinite,
  QNotSymmetricPsd,
  FNotSymmetricPsd,
  NegativeHorizon,
  HamiltonianImaginaryAxis,    ///< eigenvalue of the Hamiltonian within tolerance of the imaginary axis
  NoStabilizingSolution,       ///< CARE root does not exist / basis U11 singular
  SingularTerminalDifference,  ///< F - K_ss singular (closed form)
  ExponentialOverflow,         ///< exp(.) overflowed or grew past what double can resolve
  NotConverged,                ///< iteration (Newton) or integrator did not converge
  IntegratorFailure,           ///< backward integration failed (message carries the integrator's)
  LossOfSymmetry,              ///< result not symmetric to tolerance
  LossOfDefiniteness,          ///< result not positive semidefinite to tolerance
  InaccurateResult,            ///< own accuracy signal (residual, error estimate) too large
  SingularLyapunovOperator,    ///< A X + X A^T + C = 0 has no unique solution (lambda_i + lambda_j ~ 0)
  NonFiniteIntermediate,       ///< a matrix formed from finite input (S = B R^-1 B^T, the Hamiltonian, Acl) overflowed
};

[[nodiscard]] std::string_view to_string(RiccatiStatus status);

/// Statuses that describe the input (shapes, NaN/Inf, R, Q, F, the horizon)
/// rather than the numerics: callers report them as bad input.
[[nodiscard]] bool is_input_status(RiccatiStatus status);

/// Number of RiccatiStatus values (NonFiniteIntermediate is the last one;
/// test_kernel_status checks every index below has a name and this one none).
inline constexpr std::size_t kRiccatiStatusCount = static_cast<std::size_t>(RiccatiStatus::NonFiniteIntermediate) + 1;

}  // namespace qsddre::riccati
