#pragma once
// The common face of the two quadrotor plants (quaternion, Eq. 9; Euler
// angles) for the closed-loop runner: an OdeSystem whose input is held fixed
// (zero-order hold) between control updates, with immutable parameters and
// actuator limits, uniform state accessors, and a query for states the
// attitude representation cannot handle (the Euler singularity).
// rhs() does not allocate.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

#include "models/quadrotor/actuator_limits.hpp"
#include "models/quadrotor/parameters.hpp"
#include "models/quadrotor/plant_input.hpp"
#include "models/quadrotor/quaternion.hpp"
#include "solvers/ode/integrator.hpp"

namespace qsddre::quadrotor {

class QuadrotorPlant : public ode::OdeSystem {
 public:
  /// Throws std::invalid_argument when parameters or limits are unusable.
  QuadrotorPlant(const QuadrotorParameters& parameters, const ActuatorLimits& limits);

  [[nodiscard]] virtual PlantKind kind() const = 0;
  [[nodiscard]] virtual std::string_view name() const = 0;

  /// Zero-order hold: rhs() uses this input until the next call.
  void hold_input(const ControlCommand& command) { input_ = command; }
  [[nodiscard]] const ControlCommand& held_input() const { return input_; }

  [[nodiscard]] const QuadrotorParameters& parameters() const { return parameters_; }
  [[nodiscard]] const ActuatorLimits& actuator_limits() const { return limits_; }
  /// Clips command to the actuator limits (no-op when they are disabled).
  SaturationFlags saturate(ControlCommand& command) const { return quadrotor::saturate(limits_, command); }

  /// Empty when the attitude representation is valid at x; otherwise a
  /// message naming the quantity and its value (Euler plant: |cos(pitch)|
  /// below its threshold). Allocates only when it reports.
  [[nodiscard]] virtual std::optional<std::string> representation_error(
      const Eigen::Ref<const Eigen::VectorXd>& x) const {
    (void)x;
    return std::nullopt;
  }
  /// True when rhs() was evaluated at a state representation_error() rejects
  /// since the last clear (an integrator may probe such a state inside an
  /// interval whose end points are fine).
  [[nodiscard]] bool singular_rhs_evaluated() const { return singular_rhs_evaluated_; }
  void clear_singular_rhs_evaluated() const { singular_rhs_evaluated_ = false; }

  /// Projects the attitude back onto its manifold (quaternion: q / |q|);
  /// no-op for representations without a constraint.
  virtual void renormalise(Eigen::Ref<Eigen::VectorXd> x) const { (void)x; }

  [[nodiscard]] virtual Eigen::Vector3d position_m(const Eigen::Ref<const Eigen::VectorXd>& x) const = 0;
  [[nodiscard]] virtual Eigen::Vector3d velocity_m_per_s(const Eigen::Ref<const Eigen::VectorXd>& x) const = 0;
  [[nodiscard]] virtual Eigen::Vector3d body_rate_rad_per_s(const Eigen::Ref<const Eigen::VectorXd>& x) const = 0;
  [[nodiscard]] virtual Quaternion attitude_quaternion(const Eigen::Ref<const Eigen::VectorXd>& x) const = 0;
  [[nodiscard]] virtual Eigen::Vector3d euler_rad(const Eigen::Ref<const Eigen::VectorXd>& x) const = 0;

  /// State at rest at position_m with the given ZYX attitude [roll, pitch, yaw].
  [[nodiscard]] virtual Eigen::VectorXd rest_state(const Eigen::Vector3d& position_m,
                                                   const Eigen::Vector3d& roll_pitch_yaw_rad) const = 0;
  /// Column names of the state for logs, snake_case with units (x_m, q0, ...).
  [[nodiscard]] virtual std::vector<std::string> state_names() const = 0;

 protected:
  void mark_singular_rhs_evaluated() const { singular_rhs_evaluated_ = true; }

 private:
  QuadrotorParameters parameters_;
  ActuatorLimits limits_;
  ControlCommand input_;
  mutable bool singular_rhs_evaluated_ = false;
};

}  // namespace qsddre::quadrotor
