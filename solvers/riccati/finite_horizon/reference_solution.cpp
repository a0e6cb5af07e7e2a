#include "solvers/riccati/finite_horizon/reference_solution.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace qsddre::riccati {

namespace {
using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

// Largest |Re(lambda)| of H, in double (only used to choose h).
double fastest_mode_rate(const Eigen::MatrixXd& hamiltonian) {
  Eigen::EigenSolver<Eigen::MatrixXd> eig(hamiltonian, false);
  if (eig.info() != Eigen::Success) return hamiltonian.cwiseAbs().rowwise().sum().maxCoeff();
  return eig.eigenvalues().real().cwiseAbs().maxCoeff();
}
}  // namespace

ReferenceSolution reference_riccati_solution(const DynamicProblem& p, double horizon_s) {
  if (!std::isfinite(horizon_s) || horizon_s < 0.0)
    throw std::invalid_argument("reference_riccati_solution: horizon_s = " + std::to_string(horizon_s) +
                                " must be finite and >= 0");
  const Eigen::Index n = p.A.rows();
  ReferenceSolution out;
  const LongMatrix A = p.A.cast<long double>();
  const LongMatrix B = p.B.cast<long double>();
  const LongMatrix R = p.R.cast<long double>();
  const LongMatrix S = B * R.llt().solve(B.transpose());
  // dK/dtau = Q + K A + A^T K - K S K (Eq. 15 with tau = tf - t) is the
  // Riccati equation of the linear system d/dtau [X; Y] = H [X; Y], K = Y X^-1.
  LongMatrix H(2 * n, 2 * n);
  H << -A, S, p.Q.cast<long double>(), A.transpose();
  const double rate = fastest_mode_rate(H.cast<double>());
  const double h_max = rate > 0.0 ? 2.0 / rate : horizon_s;
  const long steps = horizon_s > 0.0 ? std::max(1L, static_cast<long>(std::ceil(horizon_s / h_max))) : 0L;
  const long double h = steps > 0 ? static_cast<long double>(horizon_s) / steps : 0.0L;
  out.sub_interval_s = static_cast<double>(h);

  LongMatrix K = p.F.cast<long double>();
  if (steps > 0) {
    const LongMatrix Phi = (H * h).exp();
    const LongMatrix Phi11 = Phi.topLeftCorner(n, n), Phi12 = Phi.topRightCorner(n, n);
    const LongMatrix Phi21 = Phi.bottomLeftCorner(n, n), Phi22 = Phi.bottomRightCorner(n, n);
    constexpr long double kFixedPointTolerance = 64.0L * std::numeric_limits<long double>::epsilon();
    int unchanged_steps = 0;
    for (long k = 0; k < steps; ++k) {
      const LongMatrix X = Phi11 + Phi12 * K;
      const LongMatrix Y = Phi21 + Phi22 * K;
      Eigen::PartialPivLU<LongMatrix> lu(X.transpose());
      LongMatrix K_next = lu.solve(Y.transpose()).transpose();  // Y X^-1
      K_next = 0.5L * (K_next + K_next.transpose());
      if (!K_next.allFinite()) {
        out.message = "reference: K became non-finite at tau = " + std::to_string(static_cast<double>(h * k));
        return out;
      }
      const long double change = (K_next - K).norm() / std::max(1.0L, K_next.norm());
      K = std::move(K_next);
      ++out.sub_intervals;
      // Ten consecutive sub-intervals without change at the level of long
      // double rounding: K sits on the fixed point (a CARE root).
      unchanged_steps = change <= kFixedPointTolerance ? unchanged_steps + 1 : 0;
      if (unchanged_steps >= 10) {
        out.converged_at_s = static_cast<double>(h * (k + 1));
        break;
      }
    }
  }
  out.K = K.cast<double>();
  out.ok = true;
  return out;
}

}  // namespace qsddre::riccati
