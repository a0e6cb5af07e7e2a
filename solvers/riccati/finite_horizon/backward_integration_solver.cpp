// Backward integration of the DRE with its own error estimate; see
// backward_integration_solver.hpp.
#include "solvers/riccati/finite_horizon/backward_integration_solver.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace qsddre::riccati {
namespace {

ode::IntegratorOptions preset(BackwardIntegrator kind, const RiccatiSolverOptions& o) {
  ode::IntegratorOptions io;
  if (kind == BackwardIntegrator::Rk4) {
    io.max_step_s = o.backward.max_step_s;
  } else {
    io.max_step_s = 0.0;  // CVODE chooses its steps
    io.cvode_method = ode::CvodeMethod::Bdf;
    io.relative_tolerance = o.backward.relative_tolerance;
    io.absolute_tolerance = o.backward.absolute_tolerance;
  }
  return io;
}

/// The comparison run's options: twice the step, ten times the tolerances.
ode::IntegratorOptions loosened(ode::IntegratorOptions io) {
  io.max_step_s *= 2.0;
  io.relative_tolerance *= 10.0;
  io.absolute_tolerance *= 10.0;
  return io;
}

}  // namespace

template <int N, int M>
BackwardIntegrationSolver<N, M>::BackwardIntegrationSolver(std::string name, const std::string& integrator,
                                                           ode::IntegratorOptions integrator_options,
                                                           const RiccatiSolverOptions& options)
    : name_(std::move(name)), options_(options), integrator_options_(integrator_options) {
  integrator_options_.max_steps = options.backward.max_integration_steps;  // beyond it TooMuchWork (IntegratorFailure)
  answer_integrator_ = ode::integrator_registry().create(integrator, integrator_options_);
  comparison_integrator_ = ode::integrator_registry().create(integrator, loosened(integrator_options_));
  order_ = answer_integrator_->order();
  // Fixed step: two halves of the horizon with steps <= h, so the comparison
  // run (one piece, steps <= 2h) has exactly half as many steps.
  answer_pieces_ = order_ > 0 ? 2 : 1;
  if (N != Eigen::Dynamic) resize(N);
}

template <int N, int M>
BackwardIntegrationSolver<N, M>::BackwardIntegrationSolver(BackwardIntegrator kind, const RiccatiSolverOptions& options)
    : BackwardIntegrationSolver(kind == BackwardIntegrator::Rk4 ? "backward-rk4" : "backward-cvode",
                                kind == BackwardIntegrator::Rk4 ? "rk4" : "cvode", preset(kind, options), options) {}

template <int N, int M>
std::string_view BackwardIntegrationSolver<N, M>::name() const {
  return name_;
}

template <int N, int M>
void BackwardIntegrationSolver<N, M>::resize(Eigen::Index n) {
  if (ode_.n() == n && answer_state_.size() == packed_size(n)) return;
  ode_ = RiccatiOde<N>(n);
  K_comparison_.setZero(n, n);
  answer_state_.setZero(packed_size(n));
  comparison_state_.setZero(packed_size(n));
}

template <int N, int M>
ode::IntegrationResult BackwardIntegrationSolver<N, M>::run(ode::Integrator& integrator, double horizon_s, int pieces,
                                                            Eigen::VectorXd& state) {
  ode::IntegrationResult total;
  for (int i = 0; i < pieces; ++i) {
    const double tau0 = horizon_s * i / pieces;
    const double tau1 = (i + 1 == pieces) ? horizon_s : horizon_s * (i + 1) / pieces;
    const auto piece = integrator.integrate(ode_, tau0, tau1, state);
    total.stats.steps += piece.stats.steps;
    total.stats.rhs_evaluations += piece.stats.rhs_evaluations;
    if (!piece.ok()) {
      total.status = piece.status;
      total.message = piece.message;
      return total;
    }
  }
  return total;
}

template <int N, int M>
void BackwardIntegrationSolver<N, M>::do_solve(const Problem& p, double horizon_s, Result& result) {
  resize(p.A.rows());
  ode_.set_coefficients(p.A, coupling_.compute(p.B, p.R), p.Q);  // S = B R^-1 B^T
  RiccatiOde<N>::pack(p.F, answer_state_);
  comparison_state_ = answer_state_;
  result.K = p.F;
  if (horizon_s == 0.0) {
    result.diagnostics.error_estimate = 0.0;
    return;
  }

  const auto answer = run(*answer_integrator_, horizon_s, answer_pieces_, answer_state_);
  result.diagnostics.iterations = static_cast<int>(std::min<long>(answer.stats.steps, std::numeric_limits<int>::max()));
  result.diagnostics.rhs_evaluations = answer.stats.rhs_evaluations;
  if (!answer.ok()) {
    result.status = RiccatiStatus::IntegratorFailure;
    result.message = std::string(name()) + ": integrating the DRE over horizon_s = " + std::to_string(horizon_s) +
                     " failed (" + std::string(ode::to_string(answer.status)) + "): " + answer.message +
                     (order_ > 0 ? "; max_step_s = " + std::to_string(integrator_options_.max_step_s) +
                                       " may be too long for this problem"
                                 : std::string());
    return;
  }
  RiccatiOde<N>::unpack(answer_state_, result.K);

  const auto comparison = run(*comparison_integrator_, horizon_s, 1, comparison_state_);
  result.diagnostics.rhs_evaluations += comparison.stats.rhs_evaluations;
  std::ostringstream os;
  os.precision(3);
  if (!comparison.ok()) {
    result.status = RiccatiStatus::InaccurateResult;
    os << name() << ": cannot vouch for K: the comparison run (" << (order_ > 0 ? "2 x max_step_s" : "10 x tolerances")
       << ") failed: " << comparison.message;
    result.message = os.str();
    return;
  }
  RiccatiOde<N>::unpack(comparison_state_, K_comparison_);
  const double difference = (result.K - K_comparison_).norm();
  // cvode: err(tight) <= diff / (rho - 1) when the 10x looser run is rho >= 2
  // times less accurate: the difference itself.
  double scale = 1.0;
  if (order_ > 0 && comparison.stats.steps > 0) {
    // Richardson: err(h) = C h^p, err(2h) ~ C (r h)^p with r = step ratio (2).
    const double r = static_cast<double>(answer.stats.steps) / static_cast<double>(comparison.stats.steps);
    if (r > 1.0) scale = 1.0 / (std::pow(r, order_) - 1.0);
  }
  const double k_norm = result.K.norm();
  // Rounding accumulated over the steps (a random walk of n u per step) is
  // not reduced by Richardson's factor: it floors the estimate.
  const double rounding = static_cast<double>(result.K.rows()) * std::numeric_limits<double>::epsilon() *
                          std::sqrt(static_cast<double>(std::max<long>(answer.stats.steps, 1)));
  const double estimate = std::max(
      rounding, difference == 0.0 ? 0.0 : scale * difference / std::max(k_norm, std::numeric_limits<double>::min()));
  result.diagnostics.error_estimate = estimate;
  if (!(estimate <= options_.max_error_estimate)) {
    result.status = RiccatiStatus::InaccurateResult;
    os << name() << ": estimated relative error of K " << estimate << " exceeds max_error_estimate "
       << options_.max_error_estimate << " (horizon_s = " << horizon_s << ", " << answer.stats.steps << " steps";
    if (order_ > 0)
      os << " of at most max_step_s = " << integrator_options_.max_step_s << " s; decrease max_step_s)";
    else
      os << " at rtol = " << integrator_options_.relative_tolerance << "; tighten the tolerances)";
    result.message = os.str();
  }
}

template <int N, int M>
typename BackwardIntegrationSolver<N, M>::Base::VerificationRequest
BackwardIntegrationSolver<N, M>::verification_wanted(const Problem& /*problem*/, const Result& /*result*/) const {
  return Base::verification_request(options_, coupling_.r_condition_lower_bound() > kIllConditionedR);
}

template class BackwardIntegrationSolver<Eigen::Dynamic, Eigen::Dynamic>;
template class BackwardIntegrationSolver<6, 3>;

}  // namespace qsddre::riccati
