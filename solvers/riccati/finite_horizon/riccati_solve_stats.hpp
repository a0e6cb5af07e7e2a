#pragma once
// What a caller that solves once per control step records about its solves:
// a count per RiccatiStatus (typed, not a number in a log column), warm
// starts, fall-backs, the current and longest streak of failed solves, and
// the horizon range over which solves failed.

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <numeric>

#include "solvers/riccati/finite_horizon/riccati_status.hpp"

namespace qsddre::riccati {

struct RiccatiStatusCounts {
  std::array<long, kRiccatiStatusCount> by_status{};

  void add(RiccatiStatus status) { ++by_status[static_cast<std::size_t>(status)]; }
  [[nodiscard]] long operator[](RiccatiStatus status) const { return by_status[static_cast<std::size_t>(status)]; }
  [[nodiscard]] long total() const { return std::accumulate(by_status.begin(), by_status.end(), 0L); }
  [[nodiscard]] long failures() const { return total() - (*this)[RiccatiStatus::Success]; }
};

struct RiccatiSolveStats {
  RiccatiStatusCounts statuses;  ///< every solve, by status
  long warm_starts = 0;
  long fallbacks = 0;
  long failure_streak = 0;                                                ///< consecutive failed solves, now
  long longest_failure_streak = 0;                                        ///< over the record
  double min_failed_horizon_s = std::numeric_limits<double>::infinity();  ///< +inf: no failure
  double max_failed_horizon_s = -std::numeric_limits<double>::infinity();

  /// Records one solve (a RiccatiResult) at horizon_s; returns whether its K
  /// may be used.
  template <class Result>
  bool record(const Result& result, double horizon_s) {
    statuses.add(result.status);
    if (result.diagnostics.warm_started) ++warm_starts;
    if (result.diagnostics.fell_back) ++fallbacks;
    if (result.ok()) {
      failure_streak = 0;
      return true;
    }
    longest_failure_streak = std::max(longest_failure_streak, ++failure_streak);
    min_failed_horizon_s = std::min(min_failed_horizon_s, horizon_s);
    max_failed_horizon_s = std::max(max_failed_horizon_s, horizon_s);
    return false;
  }
  [[nodiscard]] long failures() const { return statuses.failures(); }
};

}  // namespace qsddre::riccati
