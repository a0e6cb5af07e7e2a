#pragma once
// The Riccati accuracy study (papers/solver-study/): every registered finite-horizon
// solver on every problem at every horizon, against the extended-precision
// reference (solvers/riccati/finite_horizon/reference_solution.hpp).

#include <limits>
#include <string>
#include <vector>

#include "experiments/core/table.hpp"
#include "experiments/study/problem_set.hpp"

namespace qsddre::experiments {

/// Largest problem size on which the backward-* solvers are run (status
/// "skipped" beyond it).
inline constexpr int kMaxBackwardIntegrationSize = 12;

/// Error threshold of "accurate" in the summary (papers/solver-study/).
inline constexpr double kAccurateRelativeError = 1e-8;

struct AccuracyRow {
  std::string solver;
  std::string problem;
  double horizon_s = 0.0;
  double relative_error = 0.0;  ///< ||K - K_ref||_F / ||K_ref||_F (NaN when K is not returned finite)
  std::string status;           ///< RiccatiStatus name
  bool symmetric = false;       ///< ||K - K^T||_F <= 1e-12 ||K||_F
  bool positive_definite = false;
  double solve_time_s = 0.0;  ///< wall time of this solve (orientation only; bench/ is the authority)
};

struct AccuracySummary {
  std::string solver;
  std::string problem;
  double max_accurate_horizon_s = 0.0;  ///< largest horizon up to which every result was accurate SPD success
  std::string first_failure;            ///< what went wrong at the next horizon ("none" if never)
  double first_failure_horizon_s = std::numeric_limits<double>::infinity();  ///< that horizon (inf if never)
  /// Smallest horizon from which every longer horizon is accurate (NaN: the
  /// longest is not). For `steady-state` this is where the infinite-horizon
  /// answer becomes the finite-horizon one.
  double accurate_from_s = std::numeric_limits<double>::quiet_NaN();
  /// Success status but error > 1e-6 or not SPD: the number lied. Not
  /// counted for the infinite-horizon baseline, which does not claim to solve
  /// the finite-horizon problem.
  int silent_failures = 0;
  /// breakdown_theory.hpp: the predicted breakdown horizon (+inf none, NaN
  /// no prediction) and its mechanism; filled by add_breakdown_predictions.
  double predicted_breakdown_horizon_s = std::numeric_limits<double>::quiet_NaN();
  std::string predicted_mechanism = "n/a";
  /// "yes" if max_accurate_horizon_s <= predicted <= first_failure_horizon_s
  /// (the prediction falls in the grid step where the breakdown was
  /// measured), "no" otherwise, "n/a" without a prediction.
  std::string prediction_brackets = "n/a";
  /// The measured breakdown as one number: the geometric middle of the grid
  /// step sqrt(max_accurate * first_failure) (NaN if either is 0 or inf), and
  /// predicted / measured (within the grid step's factor sqrt(10^(1/3)) of 1
  /// when the prediction brackets).
  double measured_breakdown_horizon_s = std::numeric_limits<double>::quiet_NaN();
  double prediction_ratio = std::numeric_limits<double>::quiet_NaN();
};

/// The registered name of the infinite-horizon baseline.
inline constexpr const char* kInfiniteHorizonBaseline = "steady-state";

/// Log grid from 1e-3 s to 1e4 s with `per_decade` points per decade.
[[nodiscard]] std::vector<double> log_horizon_grid(int per_decade, double first_s = 1e-3, double last_s = 1e4);

/// Solver options of the study: the defaults, except that every backward-*
/// solve is capped at 2e5 integrator steps (20 s of horizon at the default
/// RK4 step), so that long horizons report too much work instead of running
/// 1e8 steps.
[[nodiscard]] riccati::RiccatiSolverOptions study_solver_options();

/// The study's problems: the scalar, stiff and Davison–Maki-hard problems, the
/// flown quadrotor subsystems and random systems of n = 6, 12, 24, 48 (quick:
/// fewer quadrotor states, n = 6, 12).
[[nodiscard]] std::vector<StudyProblem> accuracy_problem_set(bool quick);

/// Runs every solver in `solvers` (registered names) on every problem and horizon.
[[nodiscard]] std::vector<AccuracyRow> run_accuracy_study(
    const std::vector<StudyProblem>& problems, const std::vector<std::string>& solvers,
    const std::vector<double>& horizons_s, const riccati::RiccatiSolverOptions& options = study_solver_options());

[[nodiscard]] std::vector<AccuracySummary> summarise_accuracy(const std::vector<AccuracyRow>& rows);

/// Fills the predicted breakdown of every summary row from its problem's
/// Hamiltonian (throws std::invalid_argument for a problem not in `problems`).
void add_breakdown_predictions(std::vector<AccuracySummary>& summary, const std::vector<StudyProblem>& problems,
                               const riccati::RiccatiSolverOptions& options = study_solver_options());

/// Per problem: name, n, m, closed-loop rates (breakdown_theory.hpp), description.
[[nodiscard]] Table problem_table(const std::vector<StudyProblem>& problems);

[[nodiscard]] Table accuracy_table(const std::vector<AccuracyRow>& rows);
[[nodiscard]] Table accuracy_summary_table(const std::vector<AccuracySummary>& summary);

}  // namespace qsddre::experiments
