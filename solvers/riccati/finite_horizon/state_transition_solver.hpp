#pragma once
// `state-transition` and `state-transition-stepped`: Davison–Maki.
//
// Sign convention (derived, and checked numerically against backward
// integration in the tests): with P(tau) = K(tf - tau) the DRE (paper Eq. 15)
// is dP/dtau = Q + P A + A^T P - P S P, S = B R^-1 B^T. Writing P = Y X^-1
// with
//     d/dtau [X; Y] = Hf [X; Y],   Hf = [[-A, S], [Q, A^T]] = -H,
//     H = [[A, -S], [-Q, -A^T]]    (the CARE Hamiltonian, Eq. 16),
// gives dP/dtau = Y' X^-1 - Y X^-1 X' X^-1 = Q + A^T P + P A - P S P, so
//     [X; Y] = exp(-H tau) [I; F],   K = Y X^-1.
//
// One-shot: one exponential over the whole horizon. exp(Hf tau) has
// eigenvalues e^{+-lambda tau}, so its norm grows like e^{alpha tau} (alpha =
// the Hamiltonian's spectral abscissa) while K only needs the ratio Y X^-1:
// accuracy is lost as tau grows. It vouches for its answer with two signals
// (diagnostics.error_estimate, relative, is the smaller; either may vouch):
// a first-order rounding-error bound
//     err(K) / ||K|| ~ 2n u ||exp(Hf tau)|| (1 + ||F||) (1 + ||K||) ||X^-1|| / ||K||
// which is tight for n = 1 but pessimistic when ||S|| >> ||Q|| (the
// orientation subsystem: ~1e5 too high), and, for n > 1, the asymmetry
// ||Y X^-1 - (Y X^-1)^T|| / ||K|| of the unsymmetrised result (exact K is
// symmetric, so this is rounding error actually committed). Above
// options.max_error_estimate, or with X numerically singular (rcond <= u), or
// ||exp|| beyond sqrt(DBL_MAX), it returns InaccurateResult /
// ExponentialOverflow instead of a K.
//
// Stepped (modified Davison–Maki): the horizon is split into n equal
// sub-intervals dt, and each restarts from [X; Y] = [I; K]: K <- (Phi21 +
// Phi22 K)(Phi11 + Phi12 K)^-1 with Phi = exp(Hf dt) computed once per call.
// dt = horizon / ceil(horizon / dt_max), dt_max = options.stepped.subinterval_s if
// > 0, else 1 / alpha (every mode grows by at most e per sub-interval; alpha
// from the eigenvalues of Hf). The per-step estimates add up. Once K stops
// changing (relative change <= max(8 u, 2 x the step's asymmetry), i.e.
// within that step's rounding) the remaining sub-intervals would reproduce
// it, so they are skipped. A horizon needing more than
// options.stepped.max_subintervals sub-intervals is NotConverged (a work limit, like
// backward-*'s max_integration_steps), before any stepping.
//
// For the fixed 6 x 3 size every workspace (12 x 12 Hamiltonian and its
// exponential, eigen-solver, LU) is fixed-size: a call does not allocate.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/input_coupling.hpp"

namespace qsddre::riccati {

enum class DavisonMaki { OneShot, Stepped };

template <int N, int M>
class StateTransitionSolver final : public FiniteHorizonRiccatiSolver<N, M> {
 public:
  using Base = FiniteHorizonRiccatiSolver<N, M>;
  using typename Base::Problem;
  using typename Base::Result;
  static constexpr int kTwoN = N == Eigen::Dynamic ? Eigen::Dynamic : 2 * N;
  using MatN = Eigen::Matrix<double, N, N>;
  using MatH = Eigen::Matrix<double, kTwoN, kTwoN>;

  StateTransitionSolver(DavisonMaki variant, const RiccatiSolverOptions& options);
  [[nodiscard]] std::string_view name() const override;
  void reset() override { coupling_.forget(); }  // S is formed afresh: a cold solve reuses nothing

 protected:
  void do_solve(const Problem& problem, double horizon_s, Result& result) override;
  /// Every success is checked by perturbation (Verification::Auto or
  /// Always): the first-order bound and the asymmetry signal both miss
  /// errors on stiff problems (100-1000 x low on a 1e4 : 1e-2 chain).
  typename Base::VerificationRequest verification_wanted(const Problem& problem, const Result& result) const override;
  [[nodiscard]] bool remembers_last_problem() const override { return false; }  // each solve starts from F

 private:
  void resize(Eigen::Index n);
  /// Number of equal sub-intervals for the horizon; 0 with result failed.
  long subinterval_count(double horizon_s, Result& result);

  DavisonMaki variant_;
  RiccatiSolverOptions options_;
  InputCoupling<N, M> coupling_;
  MatH Hf_, Hf_dt_, Phi_;
  Eigen::EigenSolver<MatH> eigen_;
  Eigen::PartialPivLU<MatN> lu_;
  MatN X_, Y_, X_inverse_, K_next_;
  Eigen::Matrix<double, N, 1> scale_;  ///< d of the balanced states x = D x~
  MatN unscale_;                       ///< 1 / (d_i d_j): K = unscale_ .* K~
};

extern template class StateTransitionSolver<Eigen::Dynamic, Eigen::Dynamic>;
extern template class StateTransitionSolver<6, 3>;

}  // namespace qsddre::riccati
