// Davison–Maki, one-shot and stepped; see state_transition_solver.hpp.
#include "solvers/riccati/finite_horizon/state_transition_solver.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

namespace qsddre::riccati {
namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;
// ||exp|| beyond sqrt(DBL_MAX): products with it may overflow; report instead.
constexpr double kMaxExponentialNorm = 1.3407807929942596e154;
// K is a fixed point of the sub-interval map to rounding once it changes by
// no more than a few units in the last place.
constexpr double kFixedPointTolerance = 8 * std::numeric_limits<double>::epsilon();

// Symplectic diagonal scaling of the Hamiltonian: states x = D x~ (D =
// diag(d), powers of 2, so scaling and unscaling are exact) turn A, S, Q into
// D^-1 A D, D^-1 S D^-1, D Q D, i.e. H into T^-1 H T with T = diag(D, D^-1),
// which keeps it Hamiltonian. d is chosen Osborne-fashion: d_i balances the
// entries it multiplies (column i of A, row and column i of Q) against those
// it divides (row i of A, row and column i of S). A problem in units
// spanning many decades otherwise gives exp(H dt) a normwise rounding error
// far above its small blocks' size, which no signal of the solver sees (the
// Pade approximant of a Hamiltonian is symplectic, so K stays symmetric).
template <class MatN, class VecN>
void balance_states(const MatN& A, const MatN& S, const MatN& Q, VecN& d) {
  const Eigen::Index n = A.rows();
  d.setOnes(n);
  for (int sweep = 0; sweep < 20; ++sweep) {
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      double multiplied = 0.0, divided = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j != i) {
          multiplied += std::abs(A(j, i)) * d(i) / d(j);
          divided += std::abs(A(i, j)) * d(j) / d(i);
        }
        multiplied += std::abs(Q(i, j)) * d(i) * d(j);
        divided += std::abs(S(i, j)) / (d(i) * d(j));
      }
      if (!(multiplied > 0.0) || !(divided > 0.0) || !std::isfinite(multiplied + divided)) continue;
      // d_i -> f d_i multiplies `multiplied` by f and divides `divided` by f
      const double f = std::exp2(std::round(0.5 * std::log2(divided / multiplied)));
      if (f != 1.0 && multiplied * f + divided / f < 0.95 * (multiplied + divided)) {
        d(i) *= f;
        changed = true;
      }
    }
    if (!changed) break;
  }
}

}  // namespace

template <int N, int M>
StateTransitionSolver<N, M>::StateTransitionSolver(DavisonMaki variant, const RiccatiSolverOptions& options)
    : variant_(variant), options_(options) {
  if (N != Eigen::Dynamic) resize(N);
}

template <int N, int M>
std::string_view StateTransitionSolver<N, M>::name() const {
  return variant_ == DavisonMaki::OneShot ? "state-transition" : "state-transition-stepped";
}

template <int N, int M>
void StateTransitionSolver<N, M>::resize(Eigen::Index n) {
  if (X_.rows() == n && Hf_.rows() == 2 * n) return;
  Hf_.setZero(2 * n, 2 * n);
  Hf_dt_.setZero(2 * n, 2 * n);
  Phi_.setZero(2 * n, 2 * n);
  X_.setZero(n, n);
  Y_.setZero(n, n);
  X_inverse_.setZero(n, n);
  K_next_.setZero(n, n);
}

template <int N, int M>
long StateTransitionSolver<N, M>::subinterval_count(double horizon_s, Result& result) {
  if (variant_ == DavisonMaki::OneShot) return 1;
  double max_subinterval_s = options_.stepped.subinterval_s;
  if (!(max_subinterval_s > 0.0)) {
    // Every mode of exp(Hf dt) grows by at most e: dt <= 1 / max |Re lambda(Hf)|.
    eigen_.compute(Hf_, /*computeEigenvectors=*/false);
    if (eigen_.info() != Eigen::Success) {
      result.status = RiccatiStatus::NotConverged;
      result.message = std::string(name()) + ": eigenvalues of the Hamiltonian did not converge";
      return 0;
    }
    const double abscissa = eigen_.eigenvalues().real().cwiseAbs().maxCoeff();
    max_subinterval_s = abscissa > 0.0 ? 1.0 / abscissa : horizon_s;
  }
  const double count = std::ceil(horizon_s / max_subinterval_s);
  if (!(count <= static_cast<double>(options_.stepped.max_subintervals))) {
    std::ostringstream os;
    os << name() << ": horizon_s = " << horizon_s << " needs " << count << " sub-intervals of at most "
       << max_subinterval_s << " s, more than max_subintervals = " << options_.stepped.max_subintervals;
    result.status = RiccatiStatus::NotConverged;
    result.message = os.str();
    return 0;
  }
  return std::max(1L, static_cast<long>(count));
}

template <int N, int M>
void StateTransitionSolver<N, M>::do_solve(const Problem& p, double horizon_s, Result& result) {
  const Eigen::Index n = p.A.rows();
  resize(n);
  result.K = p.F;
  if (horizon_s == 0.0) {
    result.diagnostics.error_estimate = 0.0;
    return;
  }
  // Hf = [[-A, S], [Q, A^T]] = -H: d/dtau [X; Y] = Hf [X; Y], in the balanced
  // states x = D x~ (balance_states): K~ = D K D, K = unscale_ .* K~.
  const MatN& S = coupling_.compute(p.B, p.R);  // S = B R^-1 B^T
  balance_states(p.A, S, p.Q, scale_);
  // n = 1: a scalar has no scaling to correct, and the first-order bound
  // below is not invariant under it (its 1 + ||K|| terms grow with d^2)
  if (n == 1) scale_.setOnes(n);
  unscale_ = scale_.cwiseInverse() * scale_.cwiseInverse().transpose();
  const double max_unscale = unscale_.maxCoeff();
  Hf_.topLeftCorner(n, n) = -(scale_.cwiseInverse().asDiagonal() * p.A * scale_.asDiagonal());
  Hf_.topRightCorner(n, n) = S.cwiseProduct(unscale_);
  Hf_.bottomLeftCorner(n, n) = p.Q.cwiseQuotient(unscale_);
  Hf_.bottomRightCorner(n, n) = -Hf_.topLeftCorner(n, n).transpose();
  result.K = p.F.cwiseQuotient(unscale_);

  const long count = subinterval_count(horizon_s, result);
  if (count == 0) return;
  const double dt = horizon_s / static_cast<double>(count);
  Hf_dt_ = Hf_ * dt;
  Phi_ = Hf_dt_.exp();
  const double phi_norm = Phi_.norm();
  result.diagnostics.exponential_norm = phi_norm;
  std::ostringstream os;
  os.precision(3);
  if (!std::isfinite(phi_norm) || phi_norm > kMaxExponentialNorm) {
    os << name() << ": ||exp(-H dt)||_F = " << phi_norm << " at dt = " << dt << " s (horizon_s = " << horizon_s
       << ") exceeds " << kMaxExponentialNorm;
    if (variant_ == DavisonMaki::OneShot) os << "; use state-transition-stepped for long horizons";
    result.status = RiccatiStatus::ExponentialOverflow;
    result.message = os.str();
    return;
  }

  // Eq. (15) via [X; Y] = exp(-H dt) [I; K], K <- Y X^-1, per sub-interval.
  const double relative_rounding = 2.0 * static_cast<double>(n) * kUnitRoundoff * phi_norm;
  double estimate = 0.0, max_asymmetry = 0.0, min_rcond = std::numeric_limits<double>::infinity();
  long stepped = 0;
  for (long step = 0; step < count; ++step) {
    X_ = Phi_.topLeftCorner(n, n);
    X_.noalias() += Phi_.topRightCorner(n, n) * result.K;
    Y_ = Phi_.bottomLeftCorner(n, n);
    Y_.noalias() += Phi_.bottomRightCorner(n, n) * result.K;
    lu_.compute(X_);
    const double rcond = lu_.rcond();
    min_rcond = std::min(min_rcond, rcond);
    ++stepped;
    if (!(rcond > kUnitRoundoff)) {
      os << name() << ": X = Phi11 + Phi12 K is numerically singular (rcond " << rcond << ") in sub-interval "
         << step + 1 << " of " << count << " (dt = " << dt << " s, ||exp(-H dt)||_F = " << phi_norm << ")";
      result.status = RiccatiStatus::InaccurateResult;
      result.message = os.str();
      result.diagnostics.rcond_u11 = min_rcond;
      result.diagnostics.iterations = static_cast<int>(stepped);
      return;
    }
    X_inverse_ = lu_.inverse();
    K_next_.noalias() = Y_ * X_inverse_;
    // in the original states (the unscaling is exact)
    const double asymmetry = (K_next_ - K_next_.transpose()).cwiseProduct(unscale_).norm() /
                             std::max(K_next_.cwiseProduct(unscale_).norm(), std::numeric_limits<double>::min());
    max_asymmetry = std::max(max_asymmetry, asymmetry);
    // First-order perturbation of Y X^-1 by the exponential's rounding.
    estimate += relative_rounding * (1.0 + result.K.norm()) * (1.0 + K_next_.norm()) * X_inverse_.norm();
    const double change = (K_next_ - result.K).norm();
    result.K = 0.5 * (K_next_ + K_next_.transpose());
    // Fixed point: the change is within this step's own rounding (a few ulps,
    // or twice the rounding the asymmetry shows); later steps reproduce K.
    if (change <= std::max(kFixedPointTolerance, 2.0 * asymmetry) * result.K.norm()) break;
  }
  // back to the original states: ||D^-1 E D^-1||_F <= max_ij 1/(d_i d_j) ||E||_F
  const double scaled_k_norm = result.K.norm();
  result.K = result.K.cwiseProduct(unscale_);
  estimate = estimate * std::max(1.0, max_unscale * scaled_k_norm / std::max(result.K.norm(), 1e-300)) /
             std::max(scaled_k_norm, std::numeric_limits<double>::min());
  // Two signals; either may vouch. The first-order bound is rigorous to first
  // order but blind to block scaling (||S|| >> ||Q|| makes ||exp|| large
  // without hurting K); the asymmetry of Y X^-1 measures the rounding error
  // actually committed (exact K is symmetric; an unstructured error E gives
  // ||E - E^T|| ~ sqrt(2) ||E||). It says nothing for n = 1, where the bound is tight.
  if (n > 1) estimate = std::min(estimate, max_asymmetry);
  // Neither signal sees an error committed the same way in every
  // sub-interval (the exponential's own approximation error, ~u, is smooth in
  // the data, so the perturbation check does not see it either): it adds up
  // over the sub-intervals, n u each (a 1e4 : 1e-2 stiff chain: 1.4e-10 after
  // 2e6 sub-intervals).
  estimate = std::max(estimate, static_cast<double>(stepped) * static_cast<double>(n) * 2.0 * kUnitRoundoff);
  result.diagnostics.error_estimate = estimate;
  result.diagnostics.rcond_u11 = min_rcond;
  result.diagnostics.iterations = static_cast<int>(stepped);
  if (!(estimate <= options_.max_error_estimate)) {
    os << name() << ": estimated relative error of K " << estimate << " exceeds max_error_estimate "
       << options_.max_error_estimate << " (horizon_s = " << horizon_s << ", ||exp(-H dt)||_F = " << phi_norm
       << " at dt = " << dt << " s, min rcond(X) = " << min_rcond << ", asymmetry of Y X^-1 " << max_asymmetry << ")";
    if (variant_ == DavisonMaki::OneShot) os << "; use state-transition-stepped for long horizons";
    result.status = RiccatiStatus::InaccurateResult;
    result.message = os.str();
  }
}

template <int N, int M>
typename StateTransitionSolver<N, M>::Base::VerificationRequest StateTransitionSolver<N, M>::verification_wanted(
    const Problem& /*problem*/, const Result& /*result*/) const {
  // every answer (papers/solver-study, "The stress family")
  return Base::verification_request(options_, /*hard=*/true);
}

template class StateTransitionSolver<Eigen::Dynamic, Eigen::Dynamic>;
template class StateTransitionSolver<6, 3>;

}  // namespace qsddre::riccati
