#pragma once
// `FaultInjectionSolver`: a finite-horizon Riccati solver that wraps another
// and turns chosen calls into failures, to test what a controller does when
// its solver fails mid-flight (tests/experiments/test_fault_injection.cpp).
// Test support: compiled into the tests that use it, not into the library.
//
// Calls are counted from 0 since construction or the last reset() (the
// SDDRE controller resets its solvers at the start of every run and calls
// each once per control step, so call k is control step k). A scheduled call
// still runs the wrapped solver (its warm-start state evolves as in a real
// flight), then reports schedule.status with the message "injected fault at
// call k" and a K full of NaN, so a caller that used a failed K would fly NaN
// and be caught. Unscheduled calls return the wrapped solver's result.
//
// Not a built-in registry entry: it needs a wrapped solver and a schedule,
// which the registry's RiccatiSolverOptions cannot carry without adding
// test-only fields to every solver's options. A test (or a user) registers it
// under a name of its own with riccati_solver_registry().add_template<
// FaultInjectionSolver>(...) (both sizes), and
// the controller picks it by that name like any other solver.

#include <memory>
#include <vector>

#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

namespace qsddre::riccati {

struct FaultSchedule {
  std::vector<long> failing_calls;  ///< call indices that fail (any order)
  RiccatiStatus status = RiccatiStatus::NotConverged;

  /// Calls first, first + 1, ..., first + count - 1 fail.
  [[nodiscard]] static FaultSchedule range(long first, long count, RiccatiStatus status = RiccatiStatus::NotConverged);
};

template <int N, int M>
class FaultInjectionSolver final : public FiniteHorizonRiccatiSolver<N, M> {
 public:
  using Base = FiniteHorizonRiccatiSolver<N, M>;
  using typename Base::Problem;
  using typename Base::Result;

  /// Throws std::invalid_argument for a null solver, a Success status or a
  /// negative call index.
  FaultInjectionSolver(std::unique_ptr<Base> wrapped, FaultSchedule schedule);

  [[nodiscard]] std::string_view name() const override { return "fault-injection"; }
  void reset() override;

  [[nodiscard]] long injected_faults() const { return injected_; }  ///< since construction
  [[nodiscard]] const Base& wrapped() const { return *wrapped_; }

 protected:
  void do_solve(const Problem& problem, double horizon_s, Result& result) override;

 private:
  std::unique_ptr<Base> wrapped_;
  FaultSchedule schedule_;  ///< failing_calls sorted
  long calls_since_reset_ = 0;
  long injected_ = 0;
};

extern template class FaultInjectionSolver<Eigen::Dynamic, Eigen::Dynamic>;
extern template class FaultInjectionSolver<6, 3>;

}  // namespace qsddre::riccati
