#pragma once
// The simplest controller: holds the hover thrust m g (optionally scaled) and
// zero torque, whatever the state. For tests of the plant and the runner: at
// level attitude and zero velocity it is the exact equilibrium input.

#include "models/control/controller.hpp"
#include "models/quadrotor/parameters.hpp"

namespace qsddre::control {

class HoverController final : public Controller {
 public:
  /// thrust_scale multiplies m g (1 = exact hover; 0 = free fall).
  HoverController(const quadrotor::QuadrotorParameters& parameters, PlantKind plant_kind, double thrust_scale = 1.0);

  [[nodiscard]] std::string_view name() const override { return "hover"; }
  [[nodiscard]] PlantKind plant_kind() const override { return plant_kind_; }

 protected:
  ControlCommand do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state, const Reference& reference,
                            Eigen::Ref<Eigen::VectorXd> diagnostics) override;

 private:
  PlantKind plant_kind_;
  double thrust_n_;
};

}  // namespace qsddre::control
