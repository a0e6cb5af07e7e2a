#pragma once
// What a controller's Riccati solvers did over a run (Controller::stats()):
// one RiccatiSolveStats per subsystem that solves and the message of the last
// failed solve. Its own header so that the controller plug point
// (controller.hpp), and the controllers that solve nothing, include no
// Riccati header.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "solvers/riccati/finite_horizon/riccati_solve_stats.hpp"

namespace qsddre::control {

/// One record per subsystem that solves ({"translation", ...},
/// {"orientation", ...} for the SDDRE cascade), and the message of the last
/// failed solve. Empty for a controller that solves nothing.
struct ControllerStats {
  std::vector<std::pair<std::string, riccati::RiccatiSolveStats>> solves;
  std::string last_solver_failure;

  /// The record of `subsystem`, or nullptr when it has none.
  [[nodiscard]] const riccati::RiccatiSolveStats* find(std::string_view subsystem) const;
  /// Totals over the subsystems.
  [[nodiscard]] long solver_failures() const;
  [[nodiscard]] long solver_warm_starts() const;
  [[nodiscard]] long solver_fallbacks() const;
  /// The longest run of consecutive failed solves of any one subsystem.
  [[nodiscard]] long longest_solver_failure_streak() const;
};

}  // namespace qsddre::control
