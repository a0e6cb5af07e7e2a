#include "experiments/study/breakdown_theory.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace qsddre::experiments {

namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2.0;
/// ln(sqrt(DBL_MAX)): the solvers refuse exponentials with a larger norm.
const double kLogExponentialCap = 0.5 * std::log(std::numeric_limits<double>::max());
/// RK4's stability interval on the negative real axis: |1 + z + z^2/2 + z^3/6 + z^4/24| <= 1 for z in [-2.785, 0].
constexpr double kRk4RealStabilityLimit = 2.785;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

BreakdownPrediction earliest(double rounding_s, double overflow_s) {
  if (rounding_s < overflow_s) return {rounding_s, "rounding"};
  if (std::isfinite(overflow_s)) return {overflow_s, "overflow"};
  return {kInfinity, "none"};
}

// ln(eps / c) / rate, or +inf if the error does not grow (rate <= 0).
double growth_horizon(double threshold, double coefficient, double rate_per_s) {
  return rate_per_s > 0.0 ? std::log(threshold / coefficient) / rate_per_s : kInfinity;
}

}  // namespace

HamiltonianRates hamiltonian_rates(const riccati::DynamicProblem& p) {
  const Eigen::Index n = p.A.rows();
  const Eigen::MatrixXd S = p.B * p.R.llt().solve(p.B.transpose());
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << p.A, -S, -p.Q, -p.A.transpose();
  const Eigen::VectorXd re = Eigen::EigenSolver<Eigen::MatrixXd>(H, false).eigenvalues().real();
  // The n eigenvalues of largest real part are the stable closed loop's
  // rates (the spectrum is symmetric about the imaginary axis).
  std::vector<double> sorted(re.data(), re.data() + re.size());
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  HamiltonianRates r;
  r.fastest_per_s = std::max(sorted.front(), 0.0);
  r.slowest_per_s = std::max(sorted[static_cast<std::size_t>(n - 1)], 0.0);
  return r;
}

BreakdownPrediction predicted_breakdown(const std::string& solver, const riccati::DynamicProblem& problem,
                                        const HamiltonianRates& rates, const riccati::RiccatiSolverOptions& options) {
  const double n = static_cast<double>(problem.A.rows());
  const double threshold = options.max_error_estimate;
  const double overflow_s = rates.fastest_per_s > 0.0 ? kLogExponentialCap / rates.fastest_per_s : kInfinity;
  if (solver == "lyapunov-positive")
    return earliest(growth_horizon(threshold, n * kUnitRoundoff, rates.fastest_per_s - 3.0 * rates.slowest_per_s),
                    overflow_s);
  if (solver == "state-transition")
    return earliest(growth_horizon(threshold, 2.0 * n * kUnitRoundoff, rates.fastest_per_s - rates.slowest_per_s),
                    overflow_s);
  if (solver == "lyapunov-negative") return {kInfinity, "none"};
  if (solver == "state-transition-stepped") {
    // dt = 1 / a_max unless set; more than max_subintervals is NotConverged.
    const double dt_s = options.stepped.subinterval_s > 0.0 ? options.stepped.subinterval_s : 1.0 / rates.fastest_per_s;
    return {static_cast<double>(options.stepped.max_subintervals) * dt_s, "subinterval-limit"};
  }
  if (solver == "backward-rk4") {
    const double z = 2.0 * rates.fastest_per_s * options.backward.max_step_s;  // |h lambda| of the fastest DRE mode
    if (z > kRk4RealStabilityLimit) return {0.0, "rk4-stability"};
    // Truncation: |R(-z) - e^{-z}| ~ z^5 / 120 per step, accumulated over the
    // ~1/z steps in which the fastest mode decays: ~ z^4 / 120 relative.
    if (std::pow(z, 4) / 120.0 > threshold) return {0.0, "rk4-truncation"};
    // The answer is integrated in two halves, each limited to
    // max_integration_steps (backward_integration_solver.cpp; the step-doubling
    // comparison run takes the same number of steps of 2h).
    return {2.0 * static_cast<double>(options.backward.max_integration_steps) * options.backward.max_step_s,
            "work-limit"};
  }
  return {std::numeric_limits<double>::quiet_NaN(), "n/a"};
}

}  // namespace qsddre::experiments
