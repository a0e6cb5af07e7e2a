#pragma once
// The controller plug point. A controller maps (time, plant state, reference)
// to the four physical inputs: collective thrust T_B and body torques tau_B
// (paper Eqs. 7-8). It declares which plant's state layout it reads
// (models/quadrotor/state_layout.hpp) and the names of the per-step
// diagnostics it wants logged; compute() fills those in the same order.
// Controller parameters are immutable during a run; caches live inside the
// object, allocated at construction, so compute() does not allocate.
//
// Shape (the same as the Riccati solvers' and the integrators'): one public
// non-virtual entry point compute() that checks the sizes once (the state has
// the entries of plant_kind()'s layout, diagnostics one per
// diagnostic_names() entry) and calls the protected virtual do_compute();
// what the controller's solvers did over a run is read through the generic
// stats() (per-subsystem Riccati solve records, controller_stats.hpp), not
// through the concrete class.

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

struct ControllerStats;  // controller_stats.hpp

class Controller {
 public:
  virtual ~Controller() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  [[nodiscard]] virtual PlantKind plant_kind() const = 0;
  /// Names of the values compute() writes into `diagnostics`, in order.
  [[nodiscard]] virtual std::vector<std::string> diagnostic_names() const { return {}; }
  /// The command at time t_s. state has the entries of plant_kind()'s layout
  /// (13 quaternion, 12 Euler) and diagnostics one per diagnostic_names()
  /// entry; std::invalid_argument naming the controller and both sizes
  /// otherwise. Then do_compute().
  ControlCommand compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state, const Reference& reference,
                         Eigen::Ref<Eigen::VectorXd> diagnostics);
  /// Forgets per-run state (warm starts, held gains, counters).
  virtual void reset() {}
  /// Non-empty once the controller's solver has failed beyond its limit
  /// (SDDRE: max_consecutive_solver_failures); the closed-loop runner then
  /// ends the run with status solver-failure-limit and this message.
  [[nodiscard]] virtual std::string_view solver_failure_limit_message() const { return {}; }
  /// What the controller's solvers did since reset() (default: nothing;
  /// include controller_stats.hpp to call it).
  [[nodiscard]] virtual ControllerStats stats() const;

 protected:
  /// compute() with sizes checked: state.size() is the layout's,
  /// diagnostics.size() == diagnostic_names().size().
  virtual ControlCommand do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state,
                                    const Reference& reference, Eigen::Ref<Eigen::VectorXd> diagnostics) = 0;

 private:
  Eigen::Index diagnostic_count_ = -1;  ///< diagnostic_names().size(), read at the first compute()
};

}  // namespace qsddre::control
