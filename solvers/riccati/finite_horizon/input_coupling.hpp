#pragma once
// S = B R^-1 B^T, the quadratic coefficient of the Riccati equations
// (Eqs. 15-16), formed once per problem by every finite-horizon solver from
// the Cholesky factor of R (R > 0 is checked by solve() before do_solve()).
// Owns its workspace: no allocation at fixed size. S is kept while B and R
// do not change (bit for bit): in an SDDRE flight R is constant and B
// changes only with the state, so most control steps reuse it.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <limits>

#include "solvers/riccati/dense/small_product.hpp"

namespace qsddre::riccati {

template <int N, int M>
class InputCoupling {
 public:
  using MatN = Eigen::Matrix<double, N, N>;

  /// S for (B, R); valid until the next call.
  const MatN& compute(const Eigen::Matrix<double, N, M>& B, const Eigen::Matrix<double, M, M>& R) {
    // Same size, same entries (a NaN never compares equal, so it is never reused).
    if (valid_ && B.rows() == last_B_.rows() && B.cols() == last_B_.cols() && R.rows() == last_R_.rows() &&
        B == last_B_ && R == last_R_)
      return S_;
    last_B_ = B;
    last_R_ = R;
    valid_ = true;
    have_factor_ = true;
    r_factor_.compute(R);
    b_rinv_ = r_factor_.solve(B.transpose()).transpose();  // B R^-1 (R symmetric)
    multiply(S_, b_rinv_, B.transpose());
    return S_;
  }
  /// Takes S for (B, R) as given (a principal block of a larger problem's S,
  /// whose rows of B these are: decoupled_closed_form.hpp), as if computed;
  /// the Cholesky factor of R is then not formed (r_condition_lower_bound is NaN).
  template <class SBlock>
  void adopt(const SBlock& S, const Eigen::Matrix<double, N, M>& B, const Eigen::Matrix<double, M, M>& R) {
    S_ = S;
    last_B_ = B;
    last_R_ = R;
    valid_ = true;
    have_factor_ = false;
  }
  [[nodiscard]] const MatN& S() const { return S_; }
  /// The next compute() forms S afresh (a solver's reset(): no reuse across it).
  void forget() { valid_ = false; }
  /// (max_i l_ii / min_i l_ii)^2 of the Cholesky factor L of the last R: a
  /// lower bound on cond_2(R), whose rounding S carries (relative ~u cond(R)).
  [[nodiscard]] double r_condition_lower_bound() const {
    if (!have_factor_) return std::numeric_limits<double>::quiet_NaN();
    const auto diagonal = r_factor_.matrixLLT().diagonal().cwiseAbs();
    const double ratio = diagonal.maxCoeff() / diagonal.minCoeff();
    return ratio * ratio;
  }

 private:
  Eigen::LLT<Eigen::Matrix<double, M, M>> r_factor_;
  Eigen::Matrix<double, N, M> b_rinv_;
  MatN S_;
  Eigen::Matrix<double, N, M> last_B_;
  Eigen::Matrix<double, M, M> last_R_;
  bool valid_ = false;
  bool have_factor_ = false;
};

}  // namespace qsddre::riccati
