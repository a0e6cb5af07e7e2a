// Overflow-checked matrix exponential (see matrix_exponential.hpp).
//
// Fixed sizes: Higham's scaling and squaring, written out here so that every
// product is the fixed-size lazy product of small_product.hpp and the Pade
// denominator is a Gauss–Jordan solve (small_inverse.hpp). Eigen's
// MatrixFunctions implements the same algorithm, but through the
// cache-blocked GEMM and LU kernels, whose packing costs more than the
// arithmetic at 6 x 6.
//   N. J. Higham, "The scaling and squaring method for the matrix exponential
//   revisited", SIAM J. Matrix Anal. Appl. 26(4):1179-1193, 2005
//   (Algorithm 2.3; theta_m of Table 2.3, Pade coefficients b_k of Eq. (2.5)
//   and the odd/even splittings (2.6)-(2.8) below); the same theta_m are
//   those of Al-Mohy and Higham, SIAM J. Matrix Anal. Appl. 31(3):970-989,
//   2009, Table 3.1 (m <= 13).
// Dynamic size keeps Eigen's implementation (the blocked kernels pay off).
#include "solvers/riccati/exponential/matrix_exponential.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "solvers/riccati/dense/small_inverse.hpp"
#include "solvers/riccati/dense/small_product.hpp"

namespace qsddre::riccati {
namespace {

// Higham 2005, Table 2.3: the largest ||A||_1 for which the [m/m] Pade
// approximant r_m(A) has relative backward error <= u = 2^-53.
constexpr double kTheta3 = 1.495585217958292e-2;
constexpr double kTheta5 = 2.539398330063230e-1;
constexpr double kTheta7 = 9.504178996162932e-1;
constexpr double kTheta9 = 2.097847961257068e0;
constexpr double kTheta13 = 5.371920351148152e0;

// Coefficients b_0..b_m of p_m(x) = sum_k b_k x^k, Higham 2005 Eq. (2.5)
// scaled to integers (r_m = p_m(A) / p_m(-A) is invariant under scaling).
// clang-format off
constexpr double kPade3[] = {120.0, 60.0, 12.0, 1.0};
constexpr double kPade5[] = {30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0};
constexpr double kPade7[] = {17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0, 1.0};
constexpr double kPade9[] = {17643225600.0, 8821612800.0, 2075673600.0, 302702400.0, 30270240.0,
                             2162160.0,     110880.0,     3960.0,       90.0,        1.0};
constexpr double kPade13[] = {64764752532480000.0, 32382376266240000.0, 7771770303897600.0, 1187353796428800.0,
                              129060195264000.0,   10559470521600.0,    670442572800.0,    33522128640.0,
                              1323241920.0,        40840800.0,          960960.0,          16380.0,
                              182.0,               1.0};
// clang-format on

template <int N>
using Square = Eigen::Matrix<double, N, N>;

/// p_m(A) = V + U with U odd and V even in A (Higham 2005, Eq. (2.6)):
/// U = A (b_1 I + b_3 A^2 + ... + b_m A^{m-1}), V = b_0 I + b_2 A^2 + ... + b_{m-1} A^{m-1},
/// for m in {3, 5, 7, 9}: floor(m/2) + 1 products (A^2, ..., A^{m-1}, then A times the odd sum).
template <int N>
void pade_low_degree(const Square<N>& A, const double* b, int m, Square<N>& U, Square<N>& V, Square<N>& odd_sum) {
  Square<N> even_power[4];  // A^2, A^4, A^6, A^8
  multiply(even_power[0], A, A);
  const int even_powers = (m - 1) / 2;
  for (int j = 1; j < even_powers; ++j) multiply(even_power[j], even_power[j - 1], even_power[0]);
  odd_sum = b[1] * Square<N>::Identity();
  V = b[0] * Square<N>::Identity();
  for (int j = 0; j < even_powers; ++j) {
    odd_sum += b[2 * j + 3] * even_power[j];
    V += b[2 * j + 2] * even_power[j];
  }
  multiply(U, A, odd_sum);
}

/// m = 13 with 6 products (Higham 2005, Eq. (2.8)):
/// U = A [A^6 (b13 A^6 + b11 A^4 + b9 A^2) + b7 A^6 + b5 A^4 + b3 A^2 + b1 I],
/// V = A^6 (b12 A^6 + b10 A^4 + b8 A^2) + b6 A^6 + b4 A^4 + b2 A^2 + b0 I.
template <int N>
void pade13(const Square<N>& A, Square<N>& U, Square<N>& V, Square<N>& work) {
  const double* b = kPade13;
  Square<N> A2, A4, A6;
  multiply(A2, A, A);
  multiply(A4, A2, A2);
  multiply(A6, A4, A2);
  work = b[13] * A6 + b[11] * A4 + b[9] * A2;
  multiply(V, A6, work);  // V holds the inner product of U for now
  V += b[7] * A6 + b[5] * A4 + b[3] * A2;
  V.diagonal().array() += b[1];
  multiply(U, A, V);
  work = b[12] * A6 + b[10] * A4 + b[8] * A2;
  multiply(V, A6, work);
  V += b[6] * A6 + b[4] * A4 + b[2] * A2;
  V.diagonal().array() += b[0];
}

/// result = exp(A) by Higham 2005, Algorithm 2.3. Returns false when the
/// Pade denominator is singular (only for non-finite A: Higham shows
/// q_m(A) is well conditioned for ||A||_1 <= theta_m).
template <int N>
bool scaling_and_squaring(Square<N> A, Square<N>& result, ExponentialReport& report) {
  const double norm_1 = A.cwiseAbs().colwise().sum().template maxCoeff<Eigen::PropagateNaN>();
  Square<N> U, V, work;
  report.squarings = 0;
  if (!std::isfinite(norm_1)) return false;
  if (norm_1 <= kTheta3) {
    report.pade_degree = 3;
    pade_low_degree<N>(A, kPade3, 3, U, V, work);
  } else if (norm_1 <= kTheta5) {
    report.pade_degree = 5;
    pade_low_degree<N>(A, kPade5, 5, U, V, work);
  } else if (norm_1 <= kTheta7) {
    report.pade_degree = 7;
    pade_low_degree<N>(A, kPade7, 7, U, V, work);
  } else if (norm_1 <= kTheta9) {
    report.pade_degree = 9;
    pade_low_degree<N>(A, kPade9, 9, U, V, work);
  } else {
    // s = ceil(log2(||A||_1 / theta_13)), from the binary exponent (exact):
    // ||A||_1 / theta_13 = f 2^e with f in [0.5, 1) gives ||A 2^-e||_1 < theta_13.
    report.pade_degree = 13;
    int exponent = 0;
    std::frexp(norm_1 / kTheta13, &exponent);
    report.squarings = std::max(exponent, 0);
    A *= std::ldexp(1.0, -report.squarings);  // a power of 2: exact
    pade13<N>(A, U, V, work);
  }
  // r_m(A) = q_m(A)^-1 p_m(A) with p_m(A) = V + U and q_m(A) = p_m(-A) = V - U.
  work = V - U;
  result = V + U;
  if (solve_in_place(work, result).singular) return false;
  // exp(A) = r_m(A 2^-s)^(2^s): s squarings, alternating between two buffers.
  for (int i = 0; i < report.squarings; ++i) {
    if (i % 2 == 0)
      multiply(work, result, result);
    else
      multiply(result, work, work);
  }
  if (report.squarings % 2 == 1) result = work;
  return true;
}

}  // namespace

std::string_view to_string(ExponentialStatus status) {
  switch (status) {
    case ExponentialStatus::Success:
      return "success";
    case ExponentialStatus::Overflow:
      return "exponential-overflow";
  }
  return "unknown";
}

template <int N>
ExponentialReport matrix_exponential(const Eigen::Matrix<double, N, N>& M, double t_s,
                                     Eigen::Matrix<double, N, N>& result, double max_norm) {
  ExponentialReport report;
  if constexpr (N == Eigen::Dynamic) {
    result = (M * t_s).exp();
  } else {
    if (!scaling_and_squaring<N>(M * t_s, result, report)) result.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  report.norm = result.norm();
  if (!result.allFinite() || !(report.norm <= max_norm)) {
    std::ostringstream os;
    os.precision(6);
    os << "matrix exponential exp(M t) overflowed: t = " << t_s << " s, ||M t||_F = " << (M * t_s).norm()
       << ", ||exp(M t)||_F = " << report.norm << " (limit " << max_norm << ")";
    report.status = ExponentialStatus::Overflow;
    report.message = os.str();
  }
  return report;
}

template ExponentialReport matrix_exponential<Eigen::Dynamic>(const Eigen::MatrixXd&, double, Eigen::MatrixXd&, double);
template ExponentialReport matrix_exponential<6>(const Eigen::Matrix<double, 6, 6>&, double,
                                                 Eigen::Matrix<double, 6, 6>&, double);
template ExponentialReport matrix_exponential<12>(const Eigen::Matrix<double, 12, 12>&, double,
                                                  Eigen::Matrix<double, 12, 12>&, double);
// DecoupledClosedForm's group sizes
template ExponentialReport matrix_exponential<1>(const Eigen::Matrix<double, 1, 1>&, double,
                                                 Eigen::Matrix<double, 1, 1>&, double);
template ExponentialReport matrix_exponential<2>(const Eigen::Matrix<double, 2, 2>&, double,
                                                 Eigen::Matrix<double, 2, 2>&, double);
template ExponentialReport matrix_exponential<3>(const Eigen::Matrix<double, 3, 3>&, double,
                                                 Eigen::Matrix<double, 3, 3>&, double);

}  // namespace qsddre::riccati
