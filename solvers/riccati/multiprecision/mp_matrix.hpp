#pragma once
// Dense multiprecision linear algebra for the Riccati oracle: MPFR numbers
// (mpfr::mpreal, libmpfrc++) in Eigen matrices (unsupported/Eigen/MPRealSupport).
// Only what the oracle needs: the exponential by scaling and squaring of a
// Taylor series summed to the working precision, and the Lyapunov equation by
// its Kronecker form (n <= ~16: an n^2 x n^2 LU).

#include <mpreal.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <unsupported/Eigen/MPRealSupport>

namespace qsddre::riccati::multiprecision {

using mpfr::mpreal;
using MpMatrix = Eigen::Matrix<mpreal, Eigen::Dynamic, Eigen::Dynamic>;

/// Sets MPFR's default precision for the scope (new mpreal values take it) and
/// restores the previous one on exit.
class ScopedPrecision {
 public:
  explicit ScopedPrecision(int bits) : previous_(mpreal::get_default_prec()) { mpreal::set_default_prec(bits); }
  ~ScopedPrecision() { mpreal::set_default_prec(previous_); }
  ScopedPrecision(const ScopedPrecision&) = delete;
  ScopedPrecision& operator=(const ScopedPrecision&) = delete;

 private:
  mp_prec_t previous_;
};

[[nodiscard]] MpMatrix to_mp(const Eigen::MatrixXd& X);
[[nodiscard]] Eigen::MatrixXd to_double(const MpMatrix& X);
/// max column sum
[[nodiscard]] mpreal one_norm(const MpMatrix& X);
/// ||X - Y||_F / ||Y||_F (||Y||_F floored at the smallest positive double)
[[nodiscard]] double relative_difference(const MpMatrix& X, const MpMatrix& Y);

/// exp(X) to the working precision: X / 2^s with ||X / 2^s||_1 <= 1/2, the
/// Taylor series until a term is below 2^-(precision + 8) of the sum, s squarings.
[[nodiscard]] MpMatrix exponential(const MpMatrix& X);

/// The Lyapunov operator X -> A X + X A^T as an LU of its Kronecker matrix
/// I (x) A + A (x) I; solve() returns X with A X + X A^T = C.
class KroneckerLyapunov {
 public:
  explicit KroneckerLyapunov(const MpMatrix& A);
  /// Smallest |pivot| / largest |pivot| of the LU (0: singular operator).
  [[nodiscard]] double pivot_ratio() const { return pivot_ratio_; }
  [[nodiscard]] MpMatrix solve(const MpMatrix& C) const;

 private:
  Eigen::Index n_;
  Eigen::PartialPivLU<MpMatrix> lu_;
  double pivot_ratio_ = 0.0;
};

}  // namespace qsddre::riccati::multiprecision
