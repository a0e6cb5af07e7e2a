#pragma once
// The closed-loop matrix (papers/solver-study/): the SDDRE cascade flown with every
// registered Riccati solver (both subsystems) x every integrator, on a
// scenario. Per flight: final position error, energy, solver failures and
// fall-backs, wall time per simulated second, and the largest relative gain
// difference against the long double reference K along the trajectory.

#include <string>
#include <vector>

#include "experiments/core/scenario.hpp"
#include "experiments/core/table.hpp"

namespace qsddre::experiments {

struct MatrixRow {
  std::string scenario;
  std::string solver;
  std::string integrator;
  std::string status;  ///< runner status
  double position_error_mm = 0.0;
  double energy = 0.0;
  /// max over sampled states of ||G - G_ref||_F, over the largest ||G_ref||_F, G = R^-1 B^T K,
  /// for the orientation and translation subsystems (see gain_difference_along).
  double max_translation_gain_difference = 0.0;
  double max_orientation_gain_difference = 0.0;
  long solver_failures = 0;
  /// The failed solves by subsystem and status, with the horizons they had,
  /// e.g. "orientation inaccurate-result x39 at tau 0.01..0.39 s" (from the
  /// logged statuses: every control step when log rate = control rate).
  std::string solver_failure_detail;
  std::string last_solver_failure;  ///< the controller's last failure message (why)
  long solver_fallbacks = 0;
  double wall_time_per_simulated_s = 0.0;
};

struct MatrixOptions {
  std::vector<std::string> solvers;      ///< registered names
  std::vector<std::string> integrators;  ///< registered names
  int gain_samples = 20;                 ///< states sampled along each trajectory for the gain check
};

/// Flies `scenario` with controller "sddre" for every solver x integrator.
[[nodiscard]] std::vector<MatrixRow> run_closed_loop_matrix(const Scenario& scenario, const MatrixOptions& options);

[[nodiscard]] Table closed_loop_matrix_table(const std::vector<MatrixRow>& rows);

}  // namespace qsddre::experiments
