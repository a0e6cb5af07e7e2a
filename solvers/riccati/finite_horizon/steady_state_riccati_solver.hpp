#pragma once
// `steady-state`: the infinite-horizon SDRE baseline, K = K_ss^+ (stabilising
// root of the CARE, Eq. 16) for every horizon. It ignores F and the horizon by
// design (so K(tau = 0) != F in general). diagnostics.relative_residual is the
// CARE residual of the returned K. The CARE method (sign function by
// default), warm start and the identical-problem reuse come from
// CareRootTracker.

#include <Eigen/Cholesky>

#include "solvers/riccati/finite_horizon/care_root_tracker.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/input_coupling.hpp"

namespace qsddre::riccati {

template <int N, int M>
class SteadyStateRiccatiSolver final : public FiniteHorizonRiccatiSolver<N, M> {
 public:
  using Base = FiniteHorizonRiccatiSolver<N, M>;
  using typename Base::Problem;
  using typename Base::Result;
  using MatN = Eigen::Matrix<double, N, N>;

  explicit SteadyStateRiccatiSolver(const RiccatiSolverOptions& options);
  [[nodiscard]] std::string_view name() const override { return "steady-state"; }
  void reset() override {
    tracker_.reset();
    coupling_.forget();
  }

 protected:
  void do_solve(const Problem& problem, double horizon_s, Result& result) override;

 private:
  CareRootTracker<N, M> tracker_;
  InputCoupling<N, M> coupling_;
  RiccatiDiagnostics last_diagnostics_;
};

extern template class SteadyStateRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic>;
extern template class SteadyStateRiccatiSolver<6, 3>;

}  // namespace qsddre::riccati
