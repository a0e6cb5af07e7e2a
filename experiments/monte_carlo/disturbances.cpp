#include "experiments/monte_carlo/disturbances.hpp"

#include <cmath>
#include <numbers>

#include "models/quadrotor/state_layout.hpp"

namespace qsddre::experiments {

Eigen::Vector3d WindGust::force_n(double t_s) const {
  const double s = t_s - start_s;
  if (peak_force_n == 0.0 || s < 0.0 || s > duration_s) return Eigen::Vector3d::Zero();
  return peak_force_n * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * s / duration_s)) * direction;
}

namespace {

using quadrotor::QuadrotorPlant;

class GustPlant final : public QuadrotorPlant {
 public:
  GustPlant(std::unique_ptr<QuadrotorPlant> inner, const WindGust& gust)
      : QuadrotorPlant(inner->parameters(), inner->actuator_limits()),
        inner_(std::move(inner)),
        gust_(gust),
        velocity_index_(inner_->kind() == control::PlantKind::Quaternion ? quadrotor::quaternion_state::kVelocity
                                                                         : quadrotor::euler_state::kVelocity) {}

  [[nodiscard]] control::PlantKind kind() const override { return inner_->kind(); }
  [[nodiscard]] std::string_view name() const override { return inner_->name(); }
  [[nodiscard]] int dimension() const override { return inner_->dimension(); }

  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> dxdt) const override {
    inner_->hold_input(held_input());  // the runner holds the input on this object
    inner_->clear_singular_rhs_evaluated();
    inner_->rhs(t, x, dxdt);
    if (inner_->singular_rhs_evaluated()) mark_singular_rhs_evaluated();
    dxdt.segment<3>(velocity_index_) += gust_.force_n(t) / parameters().mass_kg;  // Eq. (7) plus F / m
  }

  [[nodiscard]] std::optional<std::string> representation_error(
      const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return inner_->representation_error(x);
  }
  void renormalise(Eigen::Ref<Eigen::VectorXd> x) const override { inner_->renormalise(x); }
  [[nodiscard]] Eigen::Vector3d position_m(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return inner_->position_m(x);
  }
  [[nodiscard]] Eigen::Vector3d velocity_m_per_s(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return inner_->velocity_m_per_s(x);
  }
  [[nodiscard]] Eigen::Vector3d body_rate_rad_per_s(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return inner_->body_rate_rad_per_s(x);
  }
  [[nodiscard]] quadrotor::Quaternion attitude_quaternion(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return inner_->attitude_quaternion(x);
  }
  [[nodiscard]] Eigen::Vector3d euler_rad(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return inner_->euler_rad(x);
  }
  [[nodiscard]] Eigen::VectorXd rest_state(const Eigen::Vector3d& position_m,
                                           const Eigen::Vector3d& roll_pitch_yaw_rad) const override {
    return inner_->rest_state(position_m, roll_pitch_yaw_rad);
  }
  [[nodiscard]] std::vector<std::string> state_names() const override { return inner_->state_names(); }

 private:
  std::unique_ptr<QuadrotorPlant> inner_;
  WindGust gust_;
  int velocity_index_;
};

class NoisyStateController final : public control::Controller {
 public:
  NoisyStateController(std::unique_ptr<control::Controller> inner, const MeasurementNoise& noise, std::uint64_t seed)
      : inner_(std::move(inner)),
        noise_(noise),
        seed_(seed),
        rng_(seed),
        quaternion_(inner_->plant_kind() == control::PlantKind::Quaternion),
        seen_(quaternion_ ? quadrotor::quaternion_state::kSize : quadrotor::euler_state::kSize) {}

  [[nodiscard]] std::string_view name() const override { return inner_->name(); }
  [[nodiscard]] control::PlantKind plant_kind() const override { return inner_->plant_kind(); }
  [[nodiscard]] std::vector<std::string> diagnostic_names() const override { return inner_->diagnostic_names(); }
  [[nodiscard]] std::string_view solver_failure_limit_message() const override {
    return inner_->solver_failure_limit_message();
  }
  [[nodiscard]] control::ControllerStats stats() const override { return inner_->stats(); }
  void reset() override {
    rng_ = Rng(seed_);
    inner_->reset();
  }

 protected:
  control::ControlCommand do_compute(double t_s, const Eigen::Ref<const Eigen::VectorXd>& state,
                                     const control::Reference& reference,
                                     Eigen::Ref<Eigen::VectorXd> diagnostics) override {
    namespace qs = quadrotor::quaternion_state;
    namespace es = quadrotor::euler_state;
    seen_ = state;
    add_noise(seen_.segment<3>(qs::kPosition), noise_.position_m);
    add_noise(seen_.segment<3>(quaternion_ ? qs::kVelocity : es::kVelocity), noise_.velocity_m_per_s);
    add_noise(seen_.segment<3>(quaternion_ ? qs::kBodyRate : es::kBodyRate), noise_.body_rate_rad_per_s);
    if (noise_.attitude_rad == 0.0) return inner_->compute(t_s, seen_, reference, diagnostics);
    Eigen::Vector3d rotation = Eigen::Vector3d::Zero();
    add_noise(rotation, noise_.attitude_rad);
    if (quaternion_) {
      const quadrotor::Quaternion small(1.0, 0.5 * rotation.x(), 0.5 * rotation.y(), 0.5 * rotation.z());
      seen_.segment<4>(qs::kQuaternion) =
          quadrotor::normalized_quaternion(quadrotor::quaternion_product(seen_.segment<4>(qs::kQuaternion), small));
    } else {
      seen_.segment<3>(es::kEuler) += rotation;
    }
    return inner_->compute(t_s, seen_, reference, diagnostics);
  }

 private:
  template <class Segment>
  void add_noise(Segment&& v, double sigma) {
    if (sigma == 0.0) return;
    for (Eigen::Index i = 0; i < v.size(); ++i) v(i) += sigma * rng_.normal();
  }

  std::unique_ptr<control::Controller> inner_;
  MeasurementNoise noise_;
  std::uint64_t seed_;
  Rng rng_;
  bool quaternion_;
  Eigen::VectorXd seen_;  ///< allocated once; compute() does not allocate
};

}  // namespace

std::unique_ptr<QuadrotorPlant> with_gust(std::unique_ptr<QuadrotorPlant> plant, const WindGust& gust) {
  return std::make_unique<GustPlant>(std::move(plant), gust);
}

std::unique_ptr<control::Controller> with_measurement_noise(std::unique_ptr<control::Controller> controller,
                                                            const MeasurementNoise& noise, std::uint64_t seed) {
  return std::make_unique<NoisyStateController>(std::move(controller), noise, seed);
}

}  // namespace qsddre::experiments
