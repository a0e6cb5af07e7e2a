// Infinite-horizon baseline (see steady_state_riccati_solver.hpp).
#include "solvers/riccati/finite_horizon/steady_state_riccati_solver.hpp"

#include "solvers/riccati/finite_horizon/kernel_status.hpp"

namespace qsddre::riccati {

template <int N, int M>
SteadyStateRiccatiSolver<N, M>::SteadyStateRiccatiSolver(const RiccatiSolverOptions& options)
    : tracker_(RootSign::Stabilizing, options) {}

template <int N, int M>
void SteadyStateRiccatiSolver<N, M>::do_solve(const Problem& p, double /*horizon_s*/, Result& result) {
  if (tracker_.same_as_last(p)) {  // only the horizon changed: the root does not depend on it
    result.K = tracker_.root();
    result.diagnostics.relative_residual = last_diagnostics_.relative_residual;
    result.diagnostics.care_relative_residual = last_diagnostics_.care_relative_residual;
    result.diagnostics.rcond_u11 = last_diagnostics_.rcond_u11;
    result.diagnostics.closed_loop_spectral_abscissa = last_diagnostics_.closed_loop_spectral_abscissa;
    return;
  }
  const CareReport care = tracker_.solve(p, coupling_.compute(p.B, p.R));  // S = B R^-1 B^T
  result.diagnostics = to_riccati_diagnostics(care);
  if (!care.ok()) {
    result.status = to_riccati_status(care.status);
    result.message = care.message;
    return;
  }
  result.K = tracker_.root();
  last_diagnostics_ = result.diagnostics;
}

template class SteadyStateRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic>;
template class SteadyStateRiccatiSolver<6, 3>;

}  // namespace qsddre::riccati
