#pragma once
// The stress study: every registered finite-horizon solver on the stress
// family (stress_family.hpp) against references the caller supplies (the
// multiprecision oracle, solvers/riccati/multiprecision/riccati_oracle.hpp,
// which the product libraries do not link), each point judged by the error
// against the reference and by the solver's own error estimate:
//   accurate   success and relative error <= 1e-8
//   middling   success and 1e-8 < error <= 1e-6
//   failure    a failure status (the solver said it could not be trusted)
//   lie        success and error > 1e-6
// and the ratio actual error / error estimate of every success.

#include <functional>
#include <string>
#include <vector>

#include "experiments/core/table.hpp"
#include "experiments/study/riccati_accuracy.hpp"
#include "experiments/study/stress_family.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

namespace qsddre::experiments {

/// Error of "accurate" and of a "lie" (the bounds).
inline constexpr double kStressAccurateError = 1e-8;
inline constexpr double kStressLieError = 1e-6;

/// K(tau) at each horizon for one problem; an empty matrix where there is no reference.
using StressReference =
    std::function<std::vector<Eigen::MatrixXd>(const riccati::DynamicProblem&, const std::vector<double>& horizons_s)>;

struct StressPoint {
  std::string solver, problem, problem_class;
  int n = 0;
  double horizon_s = 0.0;
  std::string status;           ///< RiccatiStatus name, or "skipped"
  double relative_error = 0.0;  ///< ||K - K_ref||_F / ||K_ref||_F (NaN: no finite K or no reference)
  double error_estimate = 0.0;  ///< the solver's diagnostics.error_estimate
  std::string verdict;          ///< accurate | middling | failure | lie | skipped | no-reference
  /// relative_error / error_estimate for a success (NaN otherwise; +inf for a zero estimate and nonzero error)
  [[nodiscard]] double ratio() const;
};

[[nodiscard]] std::vector<StressPoint> run_stress_study(
    const std::vector<StressProblem>& problems, const std::vector<std::string>& solvers,
    const std::vector<double>& horizons_s, const StressReference& reference,
    const riccati::RiccatiSolverOptions& options = study_solver_options());

/// Per solver (and per class when by_class): points, accurate, middling,
/// failure, lie, and the successes' actual / estimate: median, 99th
/// percentile, maximum, share <= 10 and share <= 100.
[[nodiscard]] Table stress_summary_table(const std::vector<StressPoint>& points, bool by_class);
[[nodiscard]] Table stress_points_table(const std::vector<StressPoint>& points);

/// ||A^T A - A A^T||_F / ||A||_F^2 of the open loop (0: A normal).
[[nodiscard]] double departure_from_normality(const Eigen::MatrixXd& A);

/// The breakdown theory (breakdown_theory.hpp) on the stress family, for
/// lyapunov-positive and state-transition: per problem, the open loop's
/// departure from normality, the predicted breakdown horizon, the largest
/// horizon up to which every point was accurate (measured), and whether the
/// prediction held (yes: every point below the predicted horizon accurate;
/// no: an earlier point was not).
[[nodiscard]] Table stress_breakdown_table(const std::vector<StressProblem>& problems,
                                           const std::vector<StressPoint>& points,
                                           const riccati::RiccatiSolverOptions& options = study_solver_options());

}  // namespace qsddre::experiments
