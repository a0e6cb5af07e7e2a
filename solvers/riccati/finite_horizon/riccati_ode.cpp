// The DRE in tau on the packed upper triangle; see riccati_ode.hpp.
#include "solvers/riccati/finite_horizon/riccati_ode.hpp"

namespace qsddre::riccati {

template <int N>
RiccatiOde<N>::RiccatiOde(Eigen::Index n) : n_(n) {
  A_.setZero(n, n);
  S_.setZero(n, n);
  Q_.setZero(n, n);
  P_.setZero(n, n);
  PA_.setZero(n, n);
  PS_.setZero(n, n);
  dP_.setZero(n, n);
}

template <int N>
void RiccatiOde<N>::set_coefficients(const MatN& A, const MatN& S, const MatN& Q) {
  if (A.rows() != n_) *this = RiccatiOde(A.rows());
  A_ = A;
  S_ = S;
  Q_ = Q;
}

template <int N>
void RiccatiOde<N>::pack(const MatN& P, Eigen::Ref<Eigen::VectorXd> packed) {
  Eigen::Index k = 0;
  for (Eigen::Index j = 0; j < P.cols(); ++j)
    for (Eigen::Index i = 0; i <= j; ++i) packed(k++) = P(i, j);
}

template <int N>
void RiccatiOde<N>::unpack(const Eigen::Ref<const Eigen::VectorXd>& packed, MatN& P) {
  Eigen::Index k = 0;
  for (Eigen::Index j = 0; j < P.cols(); ++j)
    for (Eigen::Index i = 0; i <= j; ++i) P(i, j) = P(j, i) = packed(k++);
}

template <int N>
void RiccatiOde<N>::rhs(double /*tau*/, const Eigen::Ref<const Eigen::VectorXd>& packed,
                        Eigen::Ref<Eigen::VectorXd> dpacked) const {
  unpack(packed, P_);
  // Eq. (15) in tau: dP/dtau = Q + P A + (P A)^T - (P S) P.
  PA_.noalias() = P_ * A_;
  PS_.noalias() = P_ * S_;
  dP_ = Q_ + PA_ + PA_.transpose();
  dP_.noalias() -= PS_ * P_;
  pack(dP_, dpacked);
}

template class RiccatiOde<Eigen::Dynamic>;
template class RiccatiOde<6>;

}  // namespace qsddre::riccati
