#pragma once
// Test-and-benchmark-only bindings to SLICOT's SB02MD (CARE, Laub's Schur
// method) and SB03MD (Lyapunov, Bartels–Stewart), the independent library the
// Riccati building blocks are compared with. Link SLICOT, LAPACK, BLAS, gfortran.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

extern "C" {
void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal, const char* sort, const int* n,
             double* a, const int* lda, double* g, const int* ldg, double* q, const int* ldq, double* rcond, double* wr,
             double* wi, double* s, const int* lds, double* u, const int* ldu, int* iwork, double* dwork,
             const int* ldwork, int* bwork, int* info, std::size_t, std::size_t, std::size_t, std::size_t, std::size_t);
void sb03md_(const char* dico, const char* job, const char* fact, const char* trana, const int* n, double* a,
             const int* lda, double* u, const int* ldu, double* c, const int* ldc, double* scale, double* sep,
             double* ferr, double* wr, double* wi, int* iwork, double* dwork, const int* ldwork, int* info, std::size_t,
             std::size_t, std::size_t, std::size_t);
}

namespace qsddre::testing {

struct SlicotResult {
  Eigen::MatrixXd X;
  double rcond = 0.0;  ///< SB02MD
  double ferr = 0.0;   ///< SB03MD forward error bound
  int info = 0;
};

/// Reusable SB02MD workspace, so a benchmark loop times the solve, not allocation.
struct SlicotCareWorkspace {
  explicit SlicotCareWorkspace(int n)
      : n(n),
        a(n, n),
        g(n, n),
        q(n, n),
        s(2 * n, 2 * n),
        u(2 * n, 2 * n),
        wr(2 * n),
        wi(2 * n),
        iwork(2 * n),
        dwork(static_cast<std::size_t>(std::max(2, 6 * n) * 4)),
        bwork(2 * n) {}
  int n;
  Eigen::MatrixXd a, g, q, s, u;
  std::vector<double> wr, wi;
  std::vector<int> iwork;
  std::vector<double> dwork;
  std::vector<int> bwork;

  /// A^T X + X A - X G X + Q = 0; X returned in q. stable: 'S' (stabilising) or 'U'.
  int solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G, const Eigen::MatrixXd& Q, bool stable, double& rcond) {
    a = A;
    g = G;
    q = Q;
    const int n2 = 2 * n;
    const int ldwork = static_cast<int>(dwork.size());
    int info = 0;
    sb02md_("C", "D", "U", "N", stable ? "S" : "U", &n, a.data(), &n, g.data(), &n, q.data(), &n, &rcond, wr.data(),
            wi.data(), s.data(), &n2, u.data(), &n2, iwork.data(), dwork.data(), &ldwork, bwork.data(), &info, 1, 1, 1,
            1, 1);
    return info;
  }
};

inline SlicotResult slicot_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G, const Eigen::MatrixXd& Q,
                                bool stable) {
  SlicotCareWorkspace ws(static_cast<int>(A.rows()));
  SlicotResult r;
  r.info = ws.solve(A, G, Q, stable, r.rcond);
  r.X = ws.q;
  return r;
}

/// Reusable SB03MD workspace: A X + X A^T + C = 0 (TRANA = 'T': op(A) = A^T).
struct SlicotLyapunovWorkspace {
  explicit SlicotLyapunovWorkspace(int n)
      : n(n),
        a(n, n),
        u(n, n),
        c(n, n),
        wr(n),
        wi(n),
        iwork(n * n + 1),
        dwork(static_cast<std::size_t>(std::max(4 * n * n + 8 * n, 16))) {}
  int n;
  Eigen::MatrixXd a, u, c;
  std::vector<double> wr, wi;
  std::vector<int> iwork;
  std::vector<double> dwork;

  int solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, double& scale, double& sep, double& ferr,
            bool estimate_error) {
    a = A;
    c = -C;
    const int ldwork = static_cast<int>(dwork.size());
    int info = 0;
    sb03md_("C", estimate_error ? "B" : "X", "N", "T", &n, a.data(), &n, u.data(), &n, c.data(), &n, &scale, &sep,
            &ferr, wr.data(), wi.data(), iwork.data(), dwork.data(), &ldwork, &info, 1, 1, 1, 1);
    if (scale != 1.0) c /= scale;
    return info;
  }
};

inline SlicotResult slicot_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  SlicotLyapunovWorkspace ws(static_cast<int>(A.rows()));
  SlicotResult r;
  double scale = 1.0, sep = 0.0;
  r.info = ws.solve(A, C, scale, sep, r.ferr, true);
  r.X = ws.c;
  return r;
}

}  // namespace qsddre::testing
