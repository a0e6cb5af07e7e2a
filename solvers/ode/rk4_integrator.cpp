// Classical RK4 with equal sub-steps; see rk4_integrator.hpp.
#include "solvers/ode/rk4_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace qsddre::ode {

Rk4Integrator::Rk4Integrator(const IntegratorOptions& options)
    : max_step_s_(options.max_step_s), max_steps_(options.max_steps) {
  if (!(max_step_s_ > 0.0) || !std::isfinite(max_step_s_))
    throw std::invalid_argument("rk4: max_step_s must be positive and finite, got " + std::to_string(max_step_s_));
  if (max_steps_ <= 0)
    throw std::invalid_argument("rk4: max_steps must be positive, got " + std::to_string(max_steps_));
}

long Rk4Integrator::step_count(double t0, double t1) const {
  // An interval a few ulps longer than max_step_s (e.g. (k+1)/f - k/f with
  // max_step_s = 1/f) is still one step: the ratio is shaved by 1e-12 relative.
  const double steps = std::ceil(std::abs(t1 - t0) / max_step_s_ * (1.0 - 1e-12));
  // Saturate instead of overflowing long; do_integrate reports TooMuchWork.
  if (steps >= 9.0e18) return std::numeric_limits<long>::max();
  return std::max(1L, static_cast<long>(steps));
}

void Rk4Integrator::resize(Eigen::Index dimension) {
  if (k1_.size() == dimension) return;
  k1_.resize(dimension);
  k2_.resize(dimension);
  k3_.resize(dimension);
  k4_.resize(dimension);
  stage_state_.resize(dimension);
  last_good_.resize(dimension);
}

IntegrationResult Rk4Integrator::do_integrate(const OdeSystem& system, double t0, double t1,
                                              Eigen::Ref<Eigen::VectorXd> x) {
  IntegrationResult result;
  const long steps = step_count(t0, t1);
  if (steps > max_steps_) {
    std::ostringstream os;
    os << "rk4: interval [" << t0 << ", " << t1 << "] with max_step_s = " << max_step_s_ << " needs " << steps
       << " steps, more than max_steps = " << max_steps_;
    result.status = IntegratorStatus::TooMuchWork;
    result.message = os.str();
    return result;
  }
  resize(x.size());
  const double h = (t1 - t0) / static_cast<double>(steps);
  for (long i = 0; i < steps; ++i) {
    // t from the step index, not accumulated, so the last step ends on t1.
    const double t = (i + 1 == steps) ? t1 - h : t0 + static_cast<double>(i) * h;
    last_good_ = x;
    system.rhs(t, x, k1_);
    stage_state_ = x + (0.5 * h) * k1_;
    system.rhs(t + 0.5 * h, stage_state_, k2_);
    stage_state_ = x + (0.5 * h) * k2_;
    system.rhs(t + 0.5 * h, stage_state_, k3_);
    stage_state_ = x + h * k3_;
    system.rhs(t + h, stage_state_, k4_);
    x += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    result.stats.steps += 1;
    result.stats.rhs_evaluations += 4;
    if (!x.allFinite()) {
      std::ostringstream os;
      os << "rk4: state became non-finite in the step from t = " << t << " to t = " << t + h << " (step " << i + 1
         << " of " << steps << ", h = " << h << ")";
      x = last_good_;
      result.status = IntegratorStatus::NonFiniteState;
      result.message = os.str();
      return result;
    }
  }
  return result;
}

}  // namespace qsddre::ode
