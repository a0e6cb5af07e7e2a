#pragma once
// Test-and-benchmark-only: the full finite-horizon step of paper Section 5 as
// a C programmer with SLICOT writes it, the peer the closed-form solvers
// (`lyapunov-negative`, `lyapunov-positive`) are timed and checked against:
//
//     S    = B R^-1 B^T                       dposv + dgemm
//     K_ss : CARE (Eq. 16), chosen root       SB02MD (Laub's Schur method)
//     Acl  = A - S K_ss                       dgemm
//     E    : Acl E + E Acl^T = S  (Eq. 22)    SB03MD (Bartels–Stewart)
//     Pf   = (F - K_ss)^-1                    dgesv
//     M    = exp(-Acl tau)                    MB05OD (Padé, scaling and squaring, balancing)
//     P    = E + M (Pf - E) M^T   (Eq. 21)    dgemm x 2
//     K    = K_ss + P^-1                      dgesv
//
// Eq. (22)'s sign: with Pi = K - K_ss, P = Pi^-1 satisfies dP/dtau = S -
// Acl P - P Acl^T (tau = tf - t), whose fixed point E is Eq. (22) as above.
// P^-1 by LU (dgesv), as the closed form does: P = (K - K_ss)^-1 is not
// definite for the positive root. Link SLICOT, LAPACK, BLAS, gfortran.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "tests/common/slicot.hpp"

extern "C" {
void mb05od_(const char* balanc, const int* n, const int* ndiag, const double* delta, double* a, const int* lda,
             int* mdig, int* idig, int* iwork, double* dwork, const int* ldwork, int* iwarn, int* info,
             std::size_t balanc_len);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
            const int* ldc, std::size_t transa_len, std::size_t transb_len);
void dgesv_(const int* n, const int* nrhs, double* a, const int* lda, int* ipiv, double* b, const int* ldb, int* info);
void dposv_(const char* uplo, const int* n, const int* nrhs, double* a, const int* lda, double* b, const int* ldb,
            int* info, std::size_t uplo_len);
}

namespace qsddre::testing {

/// Reusable workspace for the whole step (no allocation per call after the first).
class SlicotFiniteHorizonStep {
 public:
  /// MB05OD's recommended diagonal Padé degree ("in the absence of further information").
  static constexpr int kPadeDegree = 9;

  /// anti_stabilizing: K_ss the anti-stabilising root (SB02MD SORT = 'U',
  /// as `lyapunov-negative`), else the stabilising one ('S', `lyapunov-positive`).
  SlicotFiniteHorizonStep(int n, int m, bool anti_stabilizing)
      : n_(n),
        m_(m),
        anti_stabilizing_(anti_stabilizing),
        care_(n),
        lyapunov_(n),
        r_(m, m),
        r_inverse_bt_(m, n),
        s_(n, n),
        minus_s_(n, n),
        acl_(n, n),
        exp_(n, n),
        d_(n, n),
        work_(n, n),
        lu_(n, n),
        K_(n, n),
        pivots_(n),
        exp_iwork_(n),
        exp_dwork_(static_cast<std::size_t>(n * (2 * n + kPadeDegree + 1) + kPadeDegree)) {}

  /// K(tau) of Eq. (21) into K(); 0 on success, else the failing routine's
  /// INFO and failed_routine() names it (MB05OD's accuracy warnings IWARN
  /// are not failures; SB03MD's scale is applied).
  int solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
            const Eigen::MatrixXd& F, double tau) {
    const double one = 1.0, zero = 0.0, minus_one = -1.0;
    int info = 0;
    // S = B R^-1 B^T
    r_ = R;
    r_inverse_bt_ = B.transpose();
    dposv_("U", &m_, &n_, r_.data(), &m_, r_inverse_bt_.data(), &m_, &info, 1);
    if (info != 0) return fail("dposv (R)", info);
    dgemm_("N", "N", &n_, &n_, &m_, &one, B.data(), &n_, r_inverse_bt_.data(), &m_, &zero, s_.data(), &n_, 1, 1);
    // K_ss (Eq. 16), in care_.q
    double rcond = 0.0;
    info = care_.solve(A, s_, Q, !anti_stabilizing_, rcond);
    if (info != 0) return fail("SB02MD", info);
    const Eigen::MatrixXd& K_ss = care_.q;
    // Acl = A - S K_ss
    acl_ = A;
    dgemm_("N", "N", &n_, &n_, &n_, &minus_one, s_.data(), &n_, K_ss.data(), &n_, &one, acl_.data(), &n_, 1, 1);
    // E (Eq. 22): the workspace solves Acl X + X Acl^T + C = 0, so C = -S; E in lyapunov_.c
    minus_s_ = -s_;
    double scale = 1.0, sep = 0.0, ferr = 0.0;
    info = lyapunov_.solve(acl_, minus_s_, scale, sep, ferr, false);
    if (info != 0) return fail("SB03MD", info);
    const Eigen::MatrixXd& E = lyapunov_.c;
    // D = Pf - E, Pf = (F - K_ss)^-1
    lu_ = F - K_ss;
    d_.setIdentity();
    dgesv_(&n_, &n_, lu_.data(), &n_, pivots_.data(), d_.data(), &n_, &info);
    if (info != 0) return fail("dgesv (F - K_ss)", info);
    d_ -= E;
    // M = exp(-Acl tau)
    exp_ = -acl_;
    int mdig = 0, idig = 0, iwarn = 0;
    const int ldwork = static_cast<int>(exp_dwork_.size());
    mb05od_("S", &n_, &kPadeDegree, &tau, exp_.data(), &n_, &mdig, &idig, exp_iwork_.data(), exp_dwork_.data(), &ldwork,
            &iwarn, &info, 1);
    if (info != 0) return fail("MB05OD", info);
    // P = E + M D M^T (Eq. 21), in lu_
    dgemm_("N", "N", &n_, &n_, &n_, &one, exp_.data(), &n_, d_.data(), &n_, &zero, work_.data(), &n_, 1, 1);
    lu_ = E;
    dgemm_("N", "T", &n_, &n_, &n_, &one, work_.data(), &n_, exp_.data(), &n_, &one, lu_.data(), &n_, 1, 1);
    // K = K_ss + P^-1 (symmetrised, as the closed form's)
    work_.setIdentity();
    dgesv_(&n_, &n_, lu_.data(), &n_, pivots_.data(), work_.data(), &n_, &info);
    if (info != 0) return fail("dgesv (P)", info);
    K_ = K_ss + 0.5 * (work_ + work_.transpose());
    failed_routine_ = nullptr;
    return 0;
  }

  [[nodiscard]] const Eigen::MatrixXd& K() const { return K_; }
  /// The routine whose INFO the last solve() returned (nullptr after a success).
  [[nodiscard]] const char* failed_routine() const { return failed_routine_; }

 private:
  int fail(const char* routine, int info) {
    failed_routine_ = routine;
    return info;
  }

  int n_, m_;
  bool anti_stabilizing_;
  SlicotCareWorkspace care_;
  SlicotLyapunovWorkspace lyapunov_;
  Eigen::MatrixXd r_, r_inverse_bt_, s_, minus_s_, acl_, exp_, d_, work_, lu_, K_;
  std::vector<int> pivots_, exp_iwork_;
  std::vector<double> exp_dwork_;
  const char* failed_routine_ = nullptr;
};

}  // namespace qsddre::testing
