#pragma once
// The scalar DRE dk/dtau = q + 2 a k - s k^2, k(0) = f, s = b^2 / r, and its
// closed form (roots k+- = (a +- beta) / s, beta = sqrt(a^2 + q s)):
//     c = (f - k+) / (f - k-),  e = c exp(-2 beta tau),  k = (k+ - k- e) / (1 - e).

#include <Eigen/Core>
#include <cmath>

#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

namespace qsddre::testing {

struct ScalarDre {
  double a, b, q, r, f;

  [[nodiscard]] double exact(double tau) const {
    const double s = b * b / r;
    const double beta = std::sqrt(a * a + q * s);
    const double k_plus = (a + beta) / s, k_minus = (a - beta) / s;
    const double c = (f - k_plus) / (f - k_minus);
    const double e = c * std::exp(-2.0 * beta * tau);
    return (k_plus - k_minus * e) / (1.0 - e);
  }

  [[nodiscard]] riccati::DynamicProblem problem() const {
    riccati::DynamicProblem p;
    p.A = Eigen::MatrixXd::Constant(1, 1, a);
    p.B = Eigen::MatrixXd::Constant(1, 1, b);
    p.Q = Eigen::MatrixXd::Constant(1, 1, q);
    p.R = Eigen::MatrixXd::Constant(1, 1, r);
    p.F = Eigen::MatrixXd::Constant(1, 1, f);
    return p;
  }
};

/// Unstable, stable and neutral plants; F above and below k+.
inline const ScalarDre kScalarCases[] = {
    {1.0, 1.0, 1.0, 1.0, 2.0},
    {-0.5, 2.0, 3.0, 0.5, 0.0},
    {0.0, 1.0, 0.2, 1.0, 20.0},
    {2.0, 0.5, 4.0, 2.0, 0.3},
};

inline constexpr double kScalarHorizons[] = {0.0, 0.01, 0.1, 1.0, 10.0};

}  // namespace qsddre::testing
