#pragma once
// Matrix exponential exp(M t) by Higham's scaling and squaring with Pade
// approximants (Higham 2005), wrapped so that overflow is reported as a
// status instead of returned as Inf/NaN. Fixed sizes (instantiated for the
// 6 x 6 subsystems and 12 x 12, the size of their Hamiltonians) use our allocation-free
// implementation of that algorithm with the small fixed-size kernels;
// Eigen::MatrixXd uses Eigen's unsupported MatrixFunctions (same algorithm).

#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>

namespace qsddre::riccati {

enum class ExponentialStatus {
  Success,
  Overflow,  ///< exp(M t) not finite, or ||exp(M t)||_F above the caller's limit
};

[[nodiscard]] std::string_view to_string(ExponentialStatus status);

struct ExponentialReport {
  ExponentialStatus status = ExponentialStatus::Success;
  std::string message;
  double norm = std::numeric_limits<double>::quiet_NaN();  ///< ||exp(M t)||_F (growth signal)
  int pade_degree = 0;  ///< m of the [m/m] Pade approximant (fixed sizes; 0 when Eigen chose it or M t is not finite)
  int squarings = 0;    ///< s: exp(M t) = r_m(M t 2^-s)^(2^s) (fixed sizes)
  [[nodiscard]] bool ok() const { return status == ExponentialStatus::Success; }
};

/// result = exp(M * t_s). ExponentialOverflow when an entry of the result is
/// not finite or ||exp(M t)||_F exceeds max_norm (default: DBL_MAX^(1/2), so
/// that a product of two such exponentials still fits in a double).
template <int N>
ExponentialReport matrix_exponential(const Eigen::Matrix<double, N, N>& M, double t_s,
                                     Eigen::Matrix<double, N, N>& result, double max_norm = 1.3407807929942596e154);

extern template ExponentialReport matrix_exponential<Eigen::Dynamic>(const Eigen::MatrixXd&, double, Eigen::MatrixXd&,
                                                                     double);
extern template ExponentialReport matrix_exponential<6>(const Eigen::Matrix<double, 6, 6>&, double,
                                                        Eigen::Matrix<double, 6, 6>&, double);
extern template ExponentialReport matrix_exponential<12>(const Eigen::Matrix<double, 12, 12>&, double,
                                                         Eigen::Matrix<double, 12, 12>&, double);
extern template ExponentialReport matrix_exponential<1>(const Eigen::Matrix<double, 1, 1>&, double,
                                                        Eigen::Matrix<double, 1, 1>&, double);
extern template ExponentialReport matrix_exponential<2>(const Eigen::Matrix<double, 2, 2>&, double,
                                                        Eigen::Matrix<double, 2, 2>&, double);
extern template ExponentialReport matrix_exponential<3>(const Eigen::Matrix<double, 3, 3>&, double,
                                                        Eigen::Matrix<double, 3, 3>&, double);

}  // namespace qsddre::riccati
