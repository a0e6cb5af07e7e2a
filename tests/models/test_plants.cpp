// Both plants under both registered integrators against analytic solutions
// (hover equilibrium, free fall and climb with drag) and conservation laws
// (torque-free rigid body), and against each other (same open-loop inputs).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "models/quadrotor/euler_plant.hpp"
#include "models/quadrotor/quaternion_plant.hpp"
#include "solvers/ode/integrator.hpp"
#include "tests/common/eigen_matchers.hpp"

namespace qsddre::quadrotor {
namespace {

namespace qs = quaternion_state;
namespace es = euler_state;

ode::IntegratorOptions options_for(const std::string& integrator) {
  ode::IntegratorOptions options;
  options.max_step_s = 1e-3;
  if (integrator == "cvode") {
    options.relative_tolerance = 1e-10;
    options.absolute_tolerance = 1e-12;
  }
  return options;
}

/// Integrates in 1 ms zero-order-hold intervals, as the runner does.
void fly(QuadrotorPlant& plant, ode::Integrator& integrator, double duration_s, Eigen::VectorXd& x) {
  const long steps = std::lround(duration_s / 1e-3);
  for (long k = 0; k < steps; ++k) {
    const ode::IntegrationResult r = integrator.integrate(plant, k * 1e-3, (k + 1) * 1e-3, x);
    ASSERT_TRUE(r.ok()) << r.message;
  }
}

class PlantIntegratorTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<ode::Integrator> make() const {
    return ode::integrator_registry().create(GetParam(), options_for(GetParam()));
  }
  /// Relative global error allowed after duration_s of 1 ms intervals.
  /// rk4 at h = 1 ms: local error ~(h/tau)^5 with tau = m/d = 1.9 s (or
  /// 1/|w| = 0.27 s for the spinning body) is below round-off, so 1e-10
  /// (free flight) / 1e-9 (tumbling body) leave room for 1e4 steps of
  /// round-off. cvode is re-initialised at every control interval (zero-order
  /// hold) and meets its rtol per interval; the per-interval errors add up,
  /// so N_intervals x rtol.
  double tolerance(double duration_s, double rk4_tolerance) const {
    return GetParam() == "rk4" ? rk4_tolerance : duration_s / 1e-3 * options_for("cvode").relative_tolerance;
  }
  QuadrotorParameters parameters;
};

TEST_P(PlantIntegratorTest, HoverEquilibriumStaysPut) {
  auto integrator = make();
  const ControlCommand hover{parameters.hover_thrust_n(), Eigen::Vector3d::Zero()};
  QuaternionPlant quaternion_plant(parameters);
  EulerPlant euler_plant(parameters);
  for (QuadrotorPlant* plant :
       {static_cast<QuadrotorPlant*>(&quaternion_plant), static_cast<QuadrotorPlant*>(&euler_plant)}) {
    plant->hold_input(hover);
    const Eigen::VectorXd x0 = plant->rest_state(Eigen::Vector3d(1.0, -2.0, 3.0), Eigen::Vector3d(0.0, 0.0, 0.7));
    Eigen::VectorXd x = x0;
    fly(*plant, *integrator, 10.0, x);
    // At yaw 0.7 the thrust axis is e3 to one ulp; a 1e-16 relative thrust
    // residual over 10 s moves z by at most ~1e-14 m.
    EXPECT_TRUE(testing::matrices_near(x, x0, 1e-14, 1.0)) << plant->name();
  }
}

TEST_P(PlantIntegratorTest, FreeFallAndClimbMatchAnalyticDragSolution) {
  auto integrator = make();
  const double m = parameters.mass_kg, g = parameters.gravity_m_per_s2, d = parameters.drag_kg_per_s(0);
  const double duration_s = 3.0;
  for (const double thrust_n : {0.0, 1.5 * m * g}) {
    const Eigen::Vector3d x0(0.5, -1.0, 2.0), v0(1.0, -2.0, 3.0);
    // A tilted, non-rotating attitude: the force F = R3 T_B - m g e3 is
    // constant, and a position rate R(q) v instead of v would show.
    const Eigen::Vector3d rpy(0.3, -0.2, 0.5);
    const Eigen::Vector3d force_n =
        rotation_matrix_from_euler(rpy).col(2) * thrust_n - m * g * Eigen::Vector3d::UnitZ();
    // v(t) = v_inf + (v0 - v_inf) e^{-d t / m}; x(t) = x0 + v_inf t + (v0 - v_inf) m/d (1 - e^{-d t/m})
    const Eigen::Vector3d v_inf = force_n / d;
    const double decay = std::exp(-d * duration_s / m);
    const Eigen::Vector3d v_expected = v_inf + (v0 - v_inf) * decay;
    const Eigen::Vector3d x_expected = x0 + v_inf * duration_s + (v0 - v_inf) * (m / d) * (1.0 - decay);

    QuaternionPlant quaternion_plant(parameters);
    EulerPlant euler_plant(parameters);
    for (QuadrotorPlant* plant :
         {static_cast<QuadrotorPlant*>(&quaternion_plant), static_cast<QuadrotorPlant*>(&euler_plant)}) {
      plant->hold_input({thrust_n, Eigen::Vector3d::Zero()});
      Eigen::VectorXd x = plant->rest_state(x0, rpy);
      x.segment<3>(plant->kind() == PlantKind::Quaternion ? qs::kVelocity : es::kVelocity) = v0;
      fly(*plant, *integrator, duration_s, x);
      EXPECT_TRUE(testing::matrices_near(plant->position_m(x), x_expected, tolerance(duration_s, 1e-10)))
          << plant->name();
      EXPECT_TRUE(testing::matrices_near(plant->velocity_m_per_s(x), v_expected, tolerance(duration_s, 1e-10)))
          << plant->name();
    }
  }
}

TEST_P(PlantIntegratorTest, TorqueFreeRigidBodyConservesEnergyAndMomentum) {
  auto integrator = make();
  parameters.inertia_kg_m2 << 4.856e-3, 6.0e-3, 8.801e-3;  // asymmetric: the rates tumble
  QuaternionPlant plant(parameters);
  plant.hold_input({parameters.hover_thrust_n(), Eigen::Vector3d::Zero()});
  Eigen::VectorXd x = plant.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.2, -0.3, 0.4));
  x.segment<3>(qs::kBodyRate) << 3.0, -1.0, 2.0;
  const auto energy = [&](const Eigen::VectorXd& s) {
    const Eigen::Vector3d w = s.segment<3>(qs::kBodyRate);
    return 0.5 * w.dot(parameters.inertia_kg_m2.cwiseProduct(w));
  };
  const auto world_momentum = [&](const Eigen::VectorXd& s) -> Eigen::Vector3d {
    const Quaternion q = s.segment<4>(qs::kQuaternion);
    return rotation_matrix(q / q.norm()) * parameters.inertia_kg_m2.cwiseProduct(s.segment<3>(qs::kBodyRate));
  };
  const double e0 = energy(x);
  const Eigen::Vector3d h0 = world_momentum(x);
  fly(plant, *integrator, 10.0, x);
  const double allowed = tolerance(10.0, 1e-9);  // see tolerance()
  EXPECT_NEAR(energy(x) / e0, 1.0, allowed);
  EXPECT_NEAR(parameters.inertia_kg_m2.cwiseProduct(x.segment<3>(qs::kBodyRate)).norm() / h0.norm(), 1.0, allowed);
  // The world-frame momentum vector is conserved too: this checks the frame
  // convention of q' = 1/2 q (x) [0; w] together with R(q).
  EXPECT_TRUE(testing::matrices_near(world_momentum(x), h0, allowed, h0.norm()));
}

// Every registered integrator, so that a new one is tested without editing this file.
INSTANTIATE_TEST_SUITE_P(Integrators, PlantIntegratorTest, ::testing::ValuesIn(ode::integrator_registry().names()));

TEST(PlantAgreement, QuaternionAndEulerModelsAgreeOnOpenLoopManoeuvre) {
  const QuadrotorParameters parameters;
  QuaternionPlant quaternion_plant(parameters);
  EulerPlant euler_plant(parameters);
  auto qi = ode::integrator_registry().create("rk4", options_for("rk4"));
  auto ei = ode::integrator_registry().create("rk4", options_for("rk4"));
  const Eigen::Vector3d rpy0(0.1, -0.2, 0.3);
  Eigen::VectorXd xq = quaternion_plant.rest_state(Eigen::Vector3d::Zero(), rpy0);
  Eigen::VectorXd xe = euler_plant.rest_state(Eigen::Vector3d::Zero(), rpy0);
  double max_abs_pitch = 0.0;
  for (long k = 0; k < 3000; ++k) {
    const double t = k * 1e-3;
    const ControlCommand u{parameters.hover_thrust_n() * (1.0 + 0.2 * std::sin(t)),
                           2e-3 * Eigen::Vector3d(std::sin(2 * t), std::cos(3 * t), 0.5 * std::sin(t))};
    quaternion_plant.hold_input(u);
    euler_plant.hold_input(u);
    ASSERT_TRUE(qi->integrate(quaternion_plant, t, t + 1e-3, xq).ok());
    ASSERT_TRUE(ei->integrate(euler_plant, t, t + 1e-3, xe).ok());
    max_abs_pitch = std::max(max_abs_pitch, std::abs(xe(es::kEuler + 1)));
  }
  ASSERT_LT(max_abs_pitch, 1.2);                              // non-singular manoeuvre
  EXPECT_GT((euler_plant.euler_rad(xe) - rpy0).norm(), 0.3);  // and a real one
  // Both are the same ODE in two coordinates, integrated by RK4 at 1 ms:
  // each carries ~1e-12 of discretisation error, far below the 1e-9 asked.
  EXPECT_LT((quaternion_plant.position_m(xq) - euler_plant.position_m(xe)).norm(), 1e-9);
  EXPECT_LT((quaternion_plant.euler_rad(xq) - euler_plant.euler_rad(xe)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((quaternion_plant.body_rate_rad_per_s(xq) - euler_plant.body_rate_rad_per_s(xe)).norm(), 1e-9);
}

TEST(EulerPlant, KinematicMatrixInverseAndSingularityReport) {
  const Eigen::Vector3d rpy(0.4, -0.7, 1.1);
  EXPECT_TRUE(testing::matrices_near((euler_kinematic_matrix(rpy) * inverse_euler_kinematic_matrix(rpy)).eval(),
                                     Eigen::Matrix3d::Identity(), 1e-15));  // 1/cos(0.7) ~ 1.3: round-off
  const EulerPlant plant({}, {}, EulerPlantOptions{1e-2});
  Eigen::VectorXd x = plant.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 1.5, 0.0));
  EXPECT_FALSE(plant.representation_error(x).has_value());  // |cos(1.5)| = 0.07
  x(es::kEuler + 1) = 1.5705;                               // |cos| = 3e-4
  const auto error = plant.representation_error(x);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("cos(pitch)"), std::string::npos);
  Eigen::VectorXd dxdt(es::kSize);
  plant.clear_singular_rhs_evaluated();
  plant.rhs(0.0, x, dxdt);
  EXPECT_TRUE(plant.singular_rhs_evaluated());
  EXPECT_THROW(EulerPlant({}, {}, EulerPlantOptions{1.5}), std::invalid_argument);
}

TEST(ActuatorLimits, SaturationClipsAndFlags) {
  ActuatorLimits limits;
  ControlCommand command{10.0, Eigen::Vector3d(0.5, -0.5, 0.01)};
  EXPECT_FALSE(saturate(limits, command).any());  // disabled by default
  limits.enabled = true;
  limits.max_thrust_n = 8.0;
  limits.max_torque_nm << 0.1, 0.1, 0.1;
  const SaturationFlags flags = saturate(limits, command);
  EXPECT_TRUE(flags.thrust && flags.torque_x && flags.torque_y);
  EXPECT_FALSE(flags.torque_z);
  EXPECT_EQ(command.thrust_n, 8.0);
  EXPECT_EQ(command.torque_nm, Eigen::Vector3d(0.1, -0.1, 0.01));
  limits.min_thrust_n = 9.0;
  EXPECT_THROW(QuaternionPlant({}, limits), std::invalid_argument);
}

}  // namespace
}  // namespace qsddre::quadrotor
