#pragma once
// The few LAPACK routines the Riccati building blocks call directly, declared
// by hand (Fortran calling convention: every argument by pointer, hidden
// character-length arguments at the end). Internal header: include only from
// .cpp files in solvers/riccati/.

#include <cstddef>

extern "C" {
using LapackSelect2 = int (*)(const double* real_part, const double* imag_part);
using LapackSelect3 = int (*)(const double* alpha_real, const double* alpha_imag, const double* beta);

void dgees_(const char* jobvs, const char* sort, LapackSelect2 select, const int* n, double* a, const int* lda,
            int* sdim, double* wr, double* wi, double* vs, const int* ldvs, double* work, const int* lwork, int* bwork,
            int* info, std::size_t jobvs_len, std::size_t sort_len);
void dgges_(const char* jobvsl, const char* jobvsr, const char* sort, LapackSelect3 selctg, const int* n, double* a,
            const int* lda, double* b, const int* ldb, int* sdim, double* alphar, double* alphai, double* beta,
            double* vsl, const int* ldvsl, double* vsr, const int* ldvsr, double* work, const int* lwork, int* bwork,
            int* info, std::size_t jobvsl_len, std::size_t jobvsr_len, std::size_t sort_len);
/// Hager–Higham 1-norm estimator, reverse communication (kase 1: x <- A x, kase 2: x <- A^T x).
void dlacn2_(const int* n, double* v, double* x, int* isgn, double* est, int* kase, int* isave);
void dgebal_(const char* job, const int* n, double* a, const int* lda, int* ilo, int* ihi, double* scale, int* info,
             std::size_t job_len);
void dgebak_(const char* job, const char* side, const int* n, const int* ilo, const int* ihi, const double* scale,
             const int* m, double* v, const int* ldv, int* info, std::size_t job_len, std::size_t side_len);
void dgetrf_(const int* m, const int* n, double* a, const int* lda, int* ipiv, int* info);
void dgetrs_(const char* trans, const int* n, const int* nrhs, const double* a, const int* lda, const int* ipiv,
             double* b, const int* ldb, int* info, std::size_t trans_len);
void dgecon_(const char* norm, const int* n, const double* a, const int* lda, const double* anorm, double* rcond,
             double* work, int* iwork, int* info, std::size_t norm_len);
double dlange_(const char* norm, const int* m, const int* n, const double* a, const int* lda, double* work,
               std::size_t norm_len);
void dtrsyl_(const char* trana, const char* tranb, const int* isgn, const int* m, const int* n, const double* a,
             const int* lda, const double* b, const int* ldb, double* c, const int* ldc, double* scale, int* info,
             std::size_t trana_len, std::size_t tranb_len);
}
