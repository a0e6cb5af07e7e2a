// An outside project's plugin: one Riccati solver, one integrator and one
// controller, registered into whichever qsddre experiment binary loads it
// (--plugin). Built against the installed package by qsddre_add_plugin.
#include <Eigen/Dense>
#include <cmath>
#include <models/control/controller_registry.hpp>
#include <models/quadrotor/state_layout.hpp>
#include <solvers/common/plugin.hpp>
#include <solvers/ode/integrator.hpp>
#include <solvers/riccati/solver_registry.hpp>
#include <unsupported/Eigen/MatrixFunctions>

namespace {

namespace qr = qsddre::riccati;
namespace qo = qsddre::ode;
namespace qc = qsddre::control;

// Stepped Davison-Maki: K = Y X^-1 with d/dtau [X; Y] = M [X; Y],
// M = [-A, S; Q, A^T], S = B R^-1 B^T (then dK/dtau = Q + K A + A^T K - K S K,
// the DRE of paper Eq. 15 in tau = tf - t), re-initialised to [I; K] after
// every one of n equal steps h <= 0.1 s, all sharing one Phi = exp(M h).
class DavisonMakiSolver final : public qr::DynamicRiccatiSolver {
 public:
  std::string_view name() const override { return "plugin-davison-maki"; }

 protected:
  void do_solve(const Problem& p, double horizon_s, Result& r) override {
    const Eigen::Index n = p.A.rows();
    const Eigen::MatrixXd S = p.B * p.R.llt().solve(p.B.transpose());
    Eigen::MatrixXd M(2 * n, 2 * n);
    M << -p.A, S, p.Q, p.A.transpose();
    const long steps = std::max(1L, static_cast<long>(std::ceil(horizon_s / 0.1)));
    const Eigen::MatrixXd phi = (M * (horizon_s / static_cast<double>(steps))).exp();
    Eigen::MatrixXd K = p.F;
    for (long k = 0; k < steps; ++k) {
      const Eigen::MatrixXd X = phi.topLeftCorner(n, n) + phi.topRightCorner(n, n) * K;
      const Eigen::MatrixXd Y = phi.bottomLeftCorner(n, n) + phi.bottomRightCorner(n, n) * K;
      const Eigen::MatrixXd next = X.transpose().partialPivLu().solve(Y.transpose()).transpose();  // Y X^-1
      K = 0.5 * (next + next.transpose());  // exactly symmetric (not K = 0.5 (K + K^T): aliasing)
    }
    r.K = K;
    r.diagnostics.iterations = static_cast<int>(steps);
    if (!K.allFinite()) {
      r.status = qr::RiccatiStatus::ExponentialOverflow;
      r.message = "plugin-davison-maki: K overflowed";
    }
  }
};

// Heun's method (explicit trapezoid, second order), equal steps <= max_step_s.
class HeunIntegrator final : public qo::Integrator {
 public:
  explicit HeunIntegrator(const qo::IntegratorOptions& options) : max_step_s_(options.max_step_s) {}
  std::string_view name() const override { return "plugin-heun"; }
  int order() const override { return 2; }

 protected:
  qo::IntegrationResult do_integrate(const qo::OdeSystem& system, double t0, double t1,
                                     Eigen::Ref<Eigen::VectorXd> x) override {
    qo::IntegrationResult result;
    const long steps = std::max(1L, static_cast<long>(std::ceil(std::abs(t1 - t0) / max_step_s_)));
    const double h = (t1 - t0) / static_cast<double>(steps);
    k1_.resize(x.size());
    k2_.resize(x.size());
    predictor_.resize(x.size());
    for (long i = 0; i < steps; ++i) {
      const double t = t0 + h * static_cast<double>(i);
      system.rhs(t, x, k1_);
      predictor_ = x + h * k1_;
      system.rhs(t + h, predictor_, k2_);
      x += 0.5 * h * (k1_ + k2_);
      result.stats.rhs_evaluations += 2;
    }
    result.stats.steps = steps;
    if (!x.allFinite()) {
      result.status = qo::IntegratorStatus::NonFiniteState;
      result.message = "plugin-heun: the state became non-finite";
    }
    return result;
  }

 private:
  double max_step_s_;
  Eigen::VectorXd k1_, k2_, predictor_;
};

// Altitude and level-attitude PD on the Euler plant: thrust brings z to the
// reference, torques hold roll = pitch = 0 and yaw = the reference yaw.
class AltitudePdController final : public qc::Controller {
 public:
  explicit AltitudePdController(const qsddre::quadrotor::QuadrotorParameters& plant) : plant_(plant) {}
  std::string_view name() const override { return "plugin-altitude-pd"; }
  qc::PlantKind plant_kind() const override { return qc::PlantKind::Euler; }

 protected:
  qc::ControlCommand do_compute(double, const Eigen::Ref<const Eigen::VectorXd>& x, const qc::Reference& reference,
                                Eigen::Ref<Eigen::VectorXd>) override {
    namespace es = qsddre::quadrotor::euler_state;
    const auto& plant = plant_;
    const Eigen::Vector3d angles = x.segment<3>(es::kEuler);
    const double tilt = std::cos(angles(0)) * std::cos(angles(1));
    const double z_error = reference.position_m(2) - x(es::kPosition + 2);
    const double vz = x(es::kVelocity + 2);
    qc::ControlCommand command;
    command.thrust_n = plant.mass_kg * (plant.gravity_m_per_s2 + 2.0 * z_error - 2.0 * vz) / std::max(tilt, 0.5);
    const Eigen::Vector3d angle_error(angles(0), angles(1), angles(2) - reference.yaw_rad);
    command.torque_nm =
        plant.inertia_kg_m2.cwiseProduct(-16.0 * angle_error - 8.0 * Eigen::Vector3d(x.segment<3>(es::kBodyRate)));
    return command;
  }

 private:
  qsddre::quadrotor::QuadrotorParameters plant_;
};

}  // namespace

QSDDRE_PLUGIN("qsddre-test-plugin") {
  qr::riccati_solver_registry().add(
      "plugin-davison-maki", "plugin: stepped Davison-Maki, one exp(M h), h <= 0.1 s",
      [](const qr::RiccatiSolverOptions&) { return std::make_unique<DavisonMakiSolver>(); });
  qo::integrator_registry().add("plugin-heun", "plugin: Heun's method, equal steps <= max_step_s",
                                [](const qo::IntegratorOptions& o) { return std::make_unique<HeunIntegrator>(o); });
  qc::controller_registry().add(
      "plugin-altitude-pd", "plugin: altitude + level attitude PD on the Euler model",
      [](const qc::ControllerOptions& o) { return std::make_unique<AltitudePdController>(o.plant); });
}
