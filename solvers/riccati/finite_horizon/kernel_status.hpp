#pragma once
// The kernels (CARE, Lyapunov, matrix exponential) report in their own
// vocabulary; a finite-horizon solver maps their status (and the CARE's
// diagnostics) to its own at its boundary, here and nowhere else.

#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/exponential/matrix_exponential.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/lyapunov/lyapunov_solver.hpp"

namespace qsddre::riccati {

[[nodiscard]] RiccatiStatus to_riccati_status(CareStatus status);
[[nodiscard]] RiccatiStatus to_riccati_status(LyapunovStatus status);
[[nodiscard]] RiccatiStatus to_riccati_status(ExponentialStatus status);

/// What a CARE report says about the root, as a finite-horizon solver's
/// diagnostics (residual, rcond, closed-loop abscissa, iterations, warm start, fall-back).
[[nodiscard]] RiccatiDiagnostics to_riccati_diagnostics(const CareReport& care);

}  // namespace qsddre::riccati
