#pragma once
// The controller plug point. A controller maps (time, plant state, reference)
// to the four physical inputs: collective thrust T_B and body torques tau_B
// (paper Eqs. 7-8). It declares which plant's state layout it reads
// (models/quadrotor/state_layout.hpp) and the names of the per-step
// diagnostics it wants logged; compute() fills those in the same order.
// Controller parameters are immutable during a run; caches live inside the
// object, allocated at construction, so compute() does not allocate.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "models/quadrotor/plant_input.hpp"

namespace qsddre::control {

// The plant's input and kind belong to the plant (models/quadrotor/plant_input.hpp).
using quadrotor::ControlCommand;
using quadrotor::PlantKind;

/// Regulation target (paper Section 7: fly to a point and hold it).
struct Reference {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;  ///< psi_des of Eqs. (26)-(27)
};

class Controller {
 public:
  virtual ~Controller() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  [[nodiscard]] virtual PlantKind plant_kind() const = 0;
  /// Names of the values compute() writes into `diagnostics`, in order.
  [[nodiscard]] virtual std::vector<std::string> diagnostic_names() const { return {}; }
  /// state has 13 (Quaternion) or 12 (Euler) entries; diagnostics has
  /// diagnostic_names().size() entries.
  virtual ControlCommand compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state, const Reference& reference,
                                 Eigen::Ref<Eigen::VectorXd> diagnostics) = 0;
  /// Forgets per-run state (warm starts, held gains, counters).
  virtual void reset() {}
  /// Non-empty once the controller's solver has failed beyond its limit
  /// (SDDRE: max_consecutive_solver_failures); the closed-loop runner then
  /// ends the run with status solver-failure-limit and this message.
  [[nodiscard]] virtual std::string_view solver_failure_limit_message() const { return {}; }
};

}  // namespace qsddre::control
