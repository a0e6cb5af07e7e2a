#pragma once
// Test-and-experiment-only bindings to the SLICOT routines the CARE driver is
// measured against: SB02OD (CARE by the extended-pencil generalized Schur
// method), SB02QD (condition and forward error bound of a CARE root) and
// BB01AD (the CAREX benchmark generator). Link SLICOT, LAPACK, BLAS, gfortran.

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

extern "C" {
void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo, const char* jobl, const char* sort,
             const int* n, const int* m, const int* p, const double* a, const int* lda, const double* b, const int* ldb,
             const double* q, const int* ldq, const double* r, const int* ldr, const double* l, const int* ldl,
             double* rcond, double* x, const int* ldx, double* alfar, double* alfai, double* beta, double* s,
             const int* lds, double* t, const int* ldt, double* u, const int* ldu, const double* tol, int* iwork,
             double* dwork, const int* ldwork, int* bwork, int* info, std::size_t, std::size_t, std::size_t,
             std::size_t, std::size_t, std::size_t);
void sb02qd_(const char* job, const char* fact, const char* trana, const char* uplo, const char* lyapun, const int* n,
             const double* a, const int* lda, double* t, const int* ldt, double* u, const int* ldu, const double* g,
             const int* ldg, const double* q, const int* ldq, const double* x, const int* ldx, double* sep,
             double* rcond, double* ferr, int* iwork, double* dwork, const int* ldwork, int* info, std::size_t,
             std::size_t, std::size_t, std::size_t, std::size_t);
void bb01ad_(const char* def, const int* nr, double* dpar, int* ipar, const int* bpar, char* chpar, int* vec, int* n,
             int* m, int* p, double* a, const int* lda, double* b, const int* ldb, double* c, const int* ldc, double* g,
             const int* ldg, double* q, const int* ldq, double* x, const int* ldx, double* dwork, const int* ldwork,
             int* info, std::size_t, std::size_t);
}

namespace qsddre::testing {

struct Sb02odResult {
  Eigen::MatrixXd X;
  double rcond = 0.0;  ///< of the system U11 X = U21
  int info = 0;
};

/// SB02OD with B and R (JOBB = 'B'), L = 0, Q and R full: A^T X + X A - X B R^-1 B^T X + Q = 0.
/// stable: the stabilising root (SORT = 'S'), else the anti-stabilising one ('U').
inline Sb02odResult slicot_sb02od(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                  const Eigen::MatrixXd& R, bool stable) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols()), p = 0, n2 = 2 * n, ext = 2 * n + m;
  const int one = 1;
  Sb02odResult r;
  r.X.resize(n, n);
  std::vector<double> alfar(n2), alfai(n2), beta(n2), s(static_cast<std::size_t>(ext) * ext),
      t(static_cast<std::size_t>(ext) * n2), u(static_cast<std::size_t>(n2) * n2);
  const int ldwork = std::max({7 * (2 * n + 1) + 16, 16 * n, 2 * n + m, 3 * m}) * 8 + 64 * ext;
  std::vector<double> dwork(ldwork);
  std::vector<int> iwork(std::max({1, m, n2})), bwork(n2);
  const double tol = 0.0, l_dummy = 0.0;
  sb02od_("C", "B", "N", "U", "Z", stable ? "S" : "U", &n, &m, &p, A.data(), &n, B.data(), &n, Q.data(), &n, R.data(),
          &m, &l_dummy, &one, &r.rcond, r.X.data(), &n, alfar.data(), alfai.data(), beta.data(), s.data(), &ext,
          t.data(), &ext, u.data(), &n2, &tol, iwork.data(), dwork.data(), &ldwork, bwork.data(), &r.info, 1, 1, 1, 1,
          1, 1);
  return r;
}

struct Sb02qdResult {
  double sep = 0.0, rcond = 0.0, ferr = 0.0;
  int info = 0;
};

/// SB02QD (JOB = 'B', FACT = 'N', TRANA = 'N', LYAPUN = 'O') for the root X of A^T X + X A - X G X + Q = 0.
inline Sb02qdResult slicot_sb02qd(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G, const Eigen::MatrixXd& Q,
                                  const Eigen::MatrixXd& X) {
  const int n = static_cast<int>(A.rows());
  Sb02qdResult r;
  Eigen::MatrixXd T(n, n), U(n, n);
  const int ldwork = std::max(1, 6 * n * n + 8 * n);
  std::vector<double> dwork(ldwork);
  std::vector<int> iwork(std::max(1, n * n));
  sb02qd_("B", "N", "N", "U", "O", &n, A.data(), &n, T.data(), &n, U.data(), &n, G.data(), &n, Q.data(), &n, X.data(),
          &n, &r.sep, &r.rcond, &r.ferr, iwork.data(), dwork.data(), &ldwork, &r.info, 1, 1, 1, 1, 1);
  return r;
}

struct Bb01adExample {
  Eigen::MatrixXd A, B, Q, R, X;  ///< X empty when BB01AD has no exact solution for the example
  std::string note;               ///< BB01AD's description of the example
  int info = 0;                   ///< 1: BB01AD needs a data file it does not ship
};

/// BB01AD example group.number with its default parameters (use_defaults) or
/// with dpar / ipar as given (see BB01AD's DPAR, IPAR). B and R in factored
/// form, Q as the full matrix.
inline Bb01adExample slicot_bb01ad(int group, int number, bool use_defaults, std::vector<double> dpar = {},
                                   std::vector<int> ipar = {}) {
  constexpr int kMax = 128;
  dpar.resize(7, 0.0);
  ipar.resize(4, 0);
  const int nr[2] = {group, number};
  const int bpar[6] = {0, 1, 1, 1, 1, 1};  // B and R returned; R, Q full storage; Q (not C, W) returned
  char chpar[256] = {};
  int vec[9] = {};
  int n = 0, m = 0, p = 0, info = 0;
  const int ld = kMax, ldwork = kMax * kMax;
  Eigen::MatrixXd a(kMax, kMax), b(kMax, kMax), c(kMax, kMax), g(kMax, kMax), q(kMax, kMax), x(kMax, kMax);
  std::vector<double> dwork(ldwork);
  bb01ad_(use_defaults ? "D" : "N", nr, dpar.data(), ipar.data(), bpar, chpar, vec, &n, &m, &p, a.data(), &ld, b.data(),
          &ld, c.data(), &ld, g.data(), &ld, q.data(), &ld, x.data(), &ld, dwork.data(), &ldwork, &info, 1, 255);
  Bb01adExample e;
  e.info = info;
  if (info != 0) return e;
  e.A = a.topLeftCorner(n, n);
  e.B = b.topLeftCorner(n, m);
  e.R = g.topLeftCorner(m, m);
  e.Q = q.topLeftCorner(n, n);
  if (vec[8]) e.X = x.topLeftCorner(n, n);
  std::string note(chpar, 255);
  note.erase(note.find_last_not_of(' ') + 1);
  e.note = note;
  return e;
}

}  // namespace qsddre::testing
