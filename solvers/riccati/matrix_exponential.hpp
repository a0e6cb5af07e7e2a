#pragma once
// Matrix exponential exp(M t) through Eigen's unsupported MatrixFunctions
// (Higham's scaling and squaring with Pade approximants), wrapped so that
// overflow is reported as a status instead of returned as Inf/NaN.
// Instantiated for Eigen::MatrixXd and the 6 x 6 subsystem size (fixed size:
// no allocation).

#include <Eigen/Core>
#include <limits>
#include <string>

#include "solvers/riccati/finite_horizon_solver.hpp"

namespace qsddre::riccati {

struct ExponentialReport {
  RiccatiStatus status = RiccatiStatus::Success;
  std::string message;
  double norm = std::numeric_limits<double>::quiet_NaN();  ///< ||exp(M t)||_F (growth signal)
  [[nodiscard]] bool ok() const { return status == RiccatiStatus::Success; }
};

/// result = exp(M * t_s). ExponentialOverflow when an entry of the result is
/// not finite or ||exp(M t)||_F exceeds max_norm (default: DBL_MAX^(1/2), so
/// that a product of two such exponentials still fits in a double).
template <int N>
ExponentialReport matrix_exponential(const Eigen::Matrix<double, N, N>& M, double t_s,
                                     Eigen::Matrix<double, N, N>& result,
                                     double max_norm = 1.3407807929942596e154);

extern template ExponentialReport matrix_exponential<Eigen::Dynamic>(const Eigen::MatrixXd&, double,
                                                                     Eigen::MatrixXd&, double);
extern template ExponentialReport matrix_exponential<6>(const Eigen::Matrix<double, 6, 6>&, double,
                                                        Eigen::Matrix<double, 6, 6>&, double);

}  // namespace qsddre::riccati
