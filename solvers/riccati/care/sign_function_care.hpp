#pragma once
// Both roots of the CARE (paper Eq. 16) from one matrix sign function of the
// Hamiltonian H = [[A, -S], [-Q, -A^T]] (Roberts 1971; Byers 1987):
//
//     W = sign(H),  W [I; X+] = -[I; X+],  W [I; X-] = [I; X-]
//
// i.e. the stabilising root X+ spans the null space of W + I and the
// anti-stabilising root X- that of W - I; each is the solution of a
// consistent 2n x n least-squares problem (Householder QR):
//
//     [W12; W22 + I] X+ = -[W11 + I; W21],   [W12; W22 - I] X- = -[W11 - I; W21].
//
// Usually the top block alone suffices: with T = [[I, I], [X+, X-]],
// W = T diag(-I, I) T^-1 gives W12 = -2 (X+ - X-)^-1 and
// W11 = -I + 2 (X+ - X-)^-1 X+, so
//
//     X+ = -W12^-1 (W11 + I),   X- = X+ + 2 W12^-1,   (X+ - X-)^-1 = -W12 / 2,
//
// one 6 x 6 inverse for both roots. Used when W12 is well conditioned and both
// residuals reach the level of the least-squares extraction
// (kFastExtractionResidual in sign_function_care.cpp); otherwise the least-squares
// extraction decides. (X+ - X-)^-1 = -W12 / 2 needs no inverse at all.
//
// W by Newton's iteration Z <- (c Z + Z^-1 / c) / 2 with determinant scaling
// c = |det Z|^(-1/2n) while far from convergence, then the inverse-free
// Newton–Schulz iteration Z <- Z (3 I - Z^2) / 2 once ||Z^2 - I||_1 < 1/4
// (quadratic convergence in that ball). Every iterate is Hamiltonian (a
// rational function of H; Byers 1987), so the Newton–Schulz products are
// formed from the n x n blocks of Z = [[E, F], [G, -E^T]] with F, G
// symmetric: Z^2 - I = [[M, N], [K, M^T]] with N = EF - (EF)^T and
// K = GE - (GE)^T needs 4 block products instead of 8, and the Hamiltonian
// update Z (Z^2 - I) 6 instead of 8; reading E, F, G as the Hamiltonian part
// of Z also removes the rounding-level departure from structure left by the
// Newton steps' inverses. The iteration stops after the Newton–Schulz step
// whose predicted defect (3/4 d^2 + d^3/4 from the defect d before it) is at
// rounding level, instead of taking one more step to see the update vanish,
// and without a step once the measured defect is within 10x of that level
// (Z^2 = I to rounding: Z is sign(H), and a step could not lower the defect).
//
// Why it is here: the closed form of Section 5 needs K_ss and the
// solution E of Eq. (22); with both roots, E = (K_other - K_ss)^-1 exactly
// (subtracting the two CAREs gives Acl^T D + D Acl - D S D = 0 for
// D = K_other - K_ss, Acl = A - S K_ss; multiply by D^-1 on both sides), so one
// sign function replaces the ordered 12 x 12 Schur form, the Schur form of
// Acl and the Lyapunov solve. On the quadrotor subsystems it takes 2
// (translation) and 5-6 (orientation) steps, of which 2 and 3 are Newton
// steps with a 12 x 12 inverse, and reaches the residual of the balanced
// Schur method (tests/solvers/riccati_core).
//
// Failure is reported, never guessed: an eigenvalue on (or close to) the
// imaginary axis makes Z singular or stops convergence; the caller then runs
// the Schur method, which names the eigenvalue. Fixed-size (N = 6) solves do
// not allocate.

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>

#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/dense/small_inverse.hpp"

namespace qsddre::riccati {

struct SignCareReport {
  CareStatus status = CareStatus::Success;
  std::string message;
  int iterations = 0;  ///< Newton plus Newton–Schulz steps
  double stabilizing_relative_residual = std::numeric_limits<double>::quiet_NaN();
  double anti_stabilizing_relative_residual = std::numeric_limits<double>::quiet_NaN();
  /// Conditioning of the basis the roots were extracted from: the Frobenius
  /// rcond of W12 (top-block extraction), or min over both least-squares bases
  /// of min|r_ii| / max|r_ii| of their R factor (a cheap signal, not an rcond estimate).
  double basis_conditioning = std::numeric_limits<double>::quiet_NaN();
  /// true if the top-block extraction was not accurate enough (or W12 was
  /// ill-conditioned) and the roots come from the least-squares extraction
  bool least_squares_extraction = false;
  [[nodiscard]] bool ok() const { return status == CareStatus::Success; }
};

template <int N>
class SignFunctionCare {
 public:
  static constexpr int kTwoN = N == Eigen::Dynamic ? Eigen::Dynamic : 2 * N;
  using MatN = Eigen::Matrix<double, N, N>;
  using MatH = Eigen::Matrix<double, kTwoN, kTwoN>;
  using Basis = Eigen::Matrix<double, kTwoN, N>;

  /// Both roots of A^T X + X A - X S X + Q = 0. On failure the roots are unspecified.
  SignCareReport solve(const MatN& A, const MatN& S, const MatN& Q, const CareOptions& options);
  [[nodiscard]] const MatN& stabilizing() const { return stabilizing_; }
  [[nodiscard]] const MatN& anti_stabilizing() const { return anti_stabilizing_; }
  /// (X+ - X-)^-1 = -W12 / 2 (symmetrised): read off the sign function, no inverse.
  [[nodiscard]] const MatN& inverse_root_gap() const { return inverse_root_gap_; }

 private:
  bool iterate_sign(SignCareReport& report, const CareOptions& options);
  void read_hamiltonian_blocks();
  void write_hamiltonian_blocks();
  [[nodiscard]] double hamiltonian_norm() const;
  SmallInverseReport newton_step(double& change);
  double square_minus_identity();
  double newton_schulz_step();
  double extract_root(double sign_of_root, MatN& X);
  double extract_roots_from_top_blocks(const CareOptions& options);
  void compute_residuals(const MatN& A, const MatN& S, const MatN& Q, SignCareReport& report);

  MatH Z_, Z_next_;
  Eigen::PartialPivLU<MatH> lu_;  // dynamic size only (invert_with_pivots)
  // Hamiltonian blocks of Z = [[E, F], [G, -E^T]] (F, G symmetric) and of the
  // skew-Hamiltonian Z^2 - I = [[M, N], [K, M^T]] (N, K skew-symmetric)
  MatN E_, F_, G_, M_, N_, K_, product_, delta_, delta_f_;
  Basis basis_, rhs_;
  Eigen::HouseholderQR<Basis> qr_;    // dynamic size only (least_squares_solve)
  Eigen::PartialPivLU<MatN> lu_top_;  // dynamic size only (invert_with_pivots)
  MatN stabilizing_, anti_stabilizing_, inverse_root_gap_, w12_inverse_, work_, residual_;
};

extern template class SignFunctionCare<Eigen::Dynamic>;
extern template class SignFunctionCare<6>;
extern template class SignFunctionCare<1>;
extern template class SignFunctionCare<2>;
extern template class SignFunctionCare<3>;

}  // namespace qsddre::riccati
