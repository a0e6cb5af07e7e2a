#include "tests/support/fault_injection_solver.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace qsddre::riccati {

FaultSchedule FaultSchedule::range(long first, long count, RiccatiStatus status) {
  FaultSchedule schedule;
  schedule.status = status;
  for (long i = 0; i < count; ++i) schedule.failing_calls.push_back(first + i);
  return schedule;
}

template <int N, int M>
FaultInjectionSolver<N, M>::FaultInjectionSolver(std::unique_ptr<Base> wrapped, FaultSchedule schedule)
    : wrapped_(std::move(wrapped)), schedule_(std::move(schedule)) {
  if (!wrapped_) throw std::invalid_argument("FaultInjectionSolver: wrapped solver is null");
  if (schedule_.status == RiccatiStatus::Success)
    throw std::invalid_argument("FaultInjectionSolver: the injected status must be a failure, not success");
  std::sort(schedule_.failing_calls.begin(), schedule_.failing_calls.end());
  if (!schedule_.failing_calls.empty() && schedule_.failing_calls.front() < 0)
    throw std::invalid_argument("FaultInjectionSolver: call index " + std::to_string(schedule_.failing_calls.front()) +
                                " is negative");
}

template <int N, int M>
void FaultInjectionSolver<N, M>::reset() {
  wrapped_->reset();
  calls_since_reset_ = 0;
}

template <int N, int M>
void FaultInjectionSolver<N, M>::do_solve(const Problem& problem, double horizon_s, Result& result) {
  const long call = calls_since_reset_++;
  result = wrapped_->solve(problem, horizon_s);
  if (!std::binary_search(schedule_.failing_calls.begin(), schedule_.failing_calls.end(), call)) return;
  ++injected_;
  result.status = schedule_.status;
  result.message = "injected fault at call " + std::to_string(call);
  result.K.setConstant(std::numeric_limits<double>::quiet_NaN());  // must never be used
}

template class FaultInjectionSolver<Eigen::Dynamic, Eigen::Dynamic>;
template class FaultInjectionSolver<6, 3>;

}  // namespace qsddre::riccati
