// Overflow-checked matrix exponential (see matrix_exponential.hpp).
#include "solvers/riccati/matrix_exponential.hpp"

#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

namespace qsddre::riccati {

template <int N>
ExponentialReport matrix_exponential(const Eigen::Matrix<double, N, N>& M, double t_s,
                                     Eigen::Matrix<double, N, N>& result, double max_norm) {
  ExponentialReport report;
  result = (M * t_s).exp();
  report.norm = result.norm();
  if (!result.allFinite() || !(report.norm <= max_norm)) {
    std::ostringstream os;
    os.precision(6);
    os << "matrix exponential exp(M t) overflowed: t = " << t_s << " s, ||M t||_F = " << (M * t_s).norm()
       << ", ||exp(M t)||_F = " << report.norm << " (limit " << max_norm << ")";
    report.status = RiccatiStatus::ExponentialOverflow;
    report.message = os.str();
  }
  return report;
}

template ExponentialReport matrix_exponential<Eigen::Dynamic>(const Eigen::MatrixXd&, double, Eigen::MatrixXd&,
                                                              double);
template ExponentialReport matrix_exponential<6>(const Eigen::Matrix<double, 6, 6>&, double,
                                                 Eigen::Matrix<double, 6, 6>&, double);

}  // namespace qsddre::riccati
