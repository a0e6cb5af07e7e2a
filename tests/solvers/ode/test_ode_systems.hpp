#pragma once
// Small ODEs with closed-form solutions, shared by the integrator tests.

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <utility>

#include "solvers/ode/integrator.hpp"

namespace qsddre::ode::testing {

/// An OdeSystem from a lambda (tests only).
class LambdaSystem final : public OdeSystem {
 public:
  using Rhs = std::function<void(double, const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd>)>;
  LambdaSystem(int dimension, Rhs rhs) : dimension_(dimension), rhs_(std::move(rhs)) {}
  [[nodiscard]] int dimension() const override { return dimension_; }
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> dxdt) const override {
    rhs_(t, x, dxdt);
  }

 private:
  int dimension_;
  Rhs rhs_;
};

/// x1' = x2, x2' = x3, x3' = x4, x4' = 0: x1 = t^3 for x(0) = (0, 0, 0, 6).
/// The matrix is nilpotent of order 4, so one RK4 step is exp(hA) exactly.
inline LambdaSystem cubic_chain() {
  return LambdaSystem(4, [](double, const auto& x, auto dxdt) { dxdt << x(1), x(2), x(3), 0.0; });
}
inline Eigen::Vector4d cubic_chain_solution(double t) {
  return {t * t * t, 3 * t * t, 6 * t, 6.0};
}

/// Harmonic oscillator x'' = -omega^2 x, omega = 2: x = (cos 2t, -2 sin 2t).
inline LambdaSystem oscillator() {
  return LambdaSystem(2, [](double, const auto& x, auto dxdt) { dxdt << x(1), -4.0 * x(0); });
}
inline Eigen::Vector2d oscillator_solution(double t) {
  return {std::cos(2 * t), -2 * std::sin(2 * t)};
}

/// Non-autonomous, nonlinear: y' = -2 t y^2, y(0) = 1, so y = 1 / (1 + t^2).
inline LambdaSystem rational_decay() {
  return LambdaSystem(1, [](double t, const auto& x, auto dxdt) { dxdt(0) = -2.0 * t * x(0) * x(0); });
}

/// SUNDIALS' cvAnalytic_mels problem, stiff for lambda = -100:
/// y' = lambda y + 1/(1+t^2) - lambda atan(t), y(0) = 0, so y = atan(t).
inline LambdaSystem stiff_arctan(double lambda = -100.0) {
  return LambdaSystem(1, [lambda](double t, const auto& x, auto dxdt) {
    dxdt(0) = lambda * x(0) + 1.0 / (1.0 + t * t) - lambda * std::atan(t);
  });
}

/// y' = y^2, y(0) = 1: y = 1 / (1 - t) blows up at t = 1.
inline LambdaSystem blow_up() {
  return LambdaSystem(1, [](double, const auto& x, auto dxdt) { dxdt(0) = x(0) * x(0); });
}

}  // namespace qsddre::ode::testing
