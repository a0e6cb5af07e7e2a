#pragma once
// The differential Riccati equation as an ODE in tau = tf - t
// (docs/architecture.md, section 4): with K(t) = P(tf - t), paper Eq. (15) becomes
//
//     dP/dtau = Q + P A + A^T P - P S P,   P(0) = F,   S = B R^-1 B^T,
//
// integrated from tau = 0 to the horizon by any registered Integrator. The
// state is the packed upper triangle of P, column by column (n (n+1) / 2
// entries): symmetry is exact by construction. For fixed N the workspaces are
// fixed-size, so an evaluation never allocates.

#include <Eigen/Core>

#include "solvers/ode/integrator.hpp"

namespace qsddre::riccati {

/// Number of entries of the packed upper triangle of an n x n matrix.
[[nodiscard]] constexpr Eigen::Index packed_size(Eigen::Index n) {
  return n * (n + 1) / 2;
}

template <int N>
class RiccatiOde final : public ode::OdeSystem {
 public:
  using MatN = Eigen::Matrix<double, N, N>;

  explicit RiccatiOde(Eigen::Index n = (N == Eigen::Dynamic ? 0 : N));

  /// Freezes the coefficients A, S = B R^-1 B^T and Q. Resizes (dynamic N).
  void set_coefficients(const MatN& A, const MatN& S, const MatN& Q);

  [[nodiscard]] int dimension() const override { return static_cast<int>(packed_size(n_)); }
  void rhs(double tau, const Eigen::Ref<const Eigen::VectorXd>& packed,
           Eigen::Ref<Eigen::VectorXd> dpacked) const override;

  [[nodiscard]] Eigen::Index n() const { return n_; }

  /// packed <- upper triangle of P (column by column).
  static void pack(const MatN& P, Eigen::Ref<Eigen::VectorXd> packed);
  /// P <- symmetric matrix whose upper triangle is packed.
  static void unpack(const Eigen::Ref<const Eigen::VectorXd>& packed, MatN& P);

 private:
  Eigen::Index n_;
  MatN A_, S_, Q_;
  mutable MatN P_, PA_, PS_, dP_;  // evaluation workspace
};

extern template class RiccatiOde<Eigen::Dynamic>;
extern template class RiccatiOde<6>;

}  // namespace qsddre::riccati
