// Monte Carlo campaigns, library level: the sampled distributions against
// their analytic laws (uniform rotations, uniform mismatch), determinism of a
// case given (seed, index), the gust force and the plant decorator, the
// noise decorator's statistics, and the runs.csv round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "experiments/monte_carlo/campaign.hpp"
#include "experiments/monte_carlo/campaign_run.hpp"
#include "experiments/monte_carlo/disturbances.hpp"
#include "models/quadrotor/quaternion_plant.hpp"

namespace qsddre::experiments {
namespace {

constexpr long kSamples = 20000;

Campaign standard(long runs, double tf_s = 0.0) {
  return load_campaign(builtin_campaign_directory() / "standard.json", {runs, true, tf_s, {}, {}});
}

// n samples: a mean of a quantity with standard deviation sd has standard
// error sd / sqrt(n); 5 standard errors fail a correct sampler with
// probability < 1e-6 (and the seed is fixed, so the test is deterministic).
double five_standard_errors(double sd) {
  return 5.0 * sd / std::sqrt(static_cast<double>(kSamples));
}

TEST(CampaignSampling, AttitudeIsUniformOnSO3) {
  const Campaign c = standard(kSamples);
  Eigen::Vector4d mean = Eigen::Vector4d::Zero();
  long upside_down = 0, beyond_quarter_turn = 0;
  for (long i = 0; i < kSamples; ++i) {
    const CaseConditions k = sample_case(c, i);
    const quadrotor::Quaternion q = k.initial_attitude;
    ASSERT_NEAR(q.norm(), 1.0, 1e-15 * 4);  // a few ulps of rounding in the sqrt/sin/cos
    mean += q;
    const double r33 = 1.0 - 2.0 * (q(1) * q(1) + q(2) * q(2));
    upside_down += r33 < 0.0;
    beyond_quarter_turn += 2.0 * std::acos(std::min(1.0, std::abs(q(0)))) > std::numbers::pi / 2;
    // The Euler angles handed to the plant are the same rotation (+-q), to rounding.
    const quadrotor::Quaternion back = quadrotor::quaternion_from_euler(k.initial.euler_rad);
    ASSERT_NEAR(std::abs(back.dot(q)), 1.0, 1e-9) << "case " << i;  // asin/atan2 near gimbal lock lose digits
  }
  mean /= static_cast<double>(kSamples);
  // Uniform on S^3: each component has mean 0 and variance 1/4.
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(mean(j), 0.0, five_standard_errors(0.5)) << "component " << j;
  // Body z uniform on S^2: P(upside down, R33 < 0) = 1/2.
  const double p_down = static_cast<double>(upside_down) / kSamples;
  EXPECT_NEAR(p_down, 0.5, five_standard_errors(0.5));
  // Rotation angle density (1 - cos theta) / pi: P(theta > pi/2) = 1/2 + 1/pi.
  const double p_turn = 0.5 + 1.0 / std::numbers::pi;
  EXPECT_NEAR(static_cast<double>(beyond_quarter_turn) / kSamples, p_turn,
              five_standard_errors(std::sqrt(p_turn * (1 - p_turn))));
}

TEST(CampaignSampling, MismatchAndGustFollowTheirUniformRanges) {
  const Campaign c = standard(kSamples);
  const double m = c.scenario.controller.plant.mass_kg;
  double mean_mass = 0.0, mean_gust = 0.0, mean_offset_x = 0.0;
  for (long i = 0; i < kSamples; ++i) {
    const CaseConditions k = sample_case(c, i);
    const double e = k.controller_model.mass_kg / m - 1.0;
    ASSERT_LE(std::abs(e), 0.2);
    ASSERT_GE(k.gust.peak_force_n, 0.0);
    ASSERT_LE(k.gust.peak_force_n, 0.5);
    ASSERT_NEAR(k.gust.direction.norm(), 1.0, 1e-15 * 4);
    ASSERT_EQ(k.gust.direction.z(), 0.0);
    mean_mass += e;
    mean_gust += k.gust.peak_force_n;
    mean_offset_x += k.initial.position_m.x() - c.scenario.initial.position_m.x();
  }
  // U[-a, a] has sd a / sqrt(3); U[0, b] mean b / 2, sd b / sqrt(12).
  EXPECT_NEAR(mean_mass / kSamples, 0.0, five_standard_errors(0.2 / std::sqrt(3.0)));
  EXPECT_NEAR(mean_gust / kSamples, 0.25, five_standard_errors(0.5 / std::sqrt(12.0)));
  EXPECT_NEAR(mean_offset_x / kSamples, 0.0, five_standard_errors(1.0 / std::sqrt(3.0)));
}

TEST(CampaignSampling, ACaseDependsOnlyOnSeedAndIndex) {
  const Campaign a = standard(50);
  Campaign b = standard(50);
  EXPECT_EQ(sample_case(a, 17).initial.position_m, sample_case(b, 17).initial.position_m);
  EXPECT_EQ(sample_case(a, 17).initial_attitude, sample_case(a, 17).initial_attitude);
  EXPECT_NE(sample_case(a, 17).initial_attitude, sample_case(a, 18).initial_attitude);
  b.seed += 1;
  EXPECT_NE(sample_case(a, 17).initial_attitude, sample_case(b, 17).initial_attitude);
  EXPECT_THROW((void)sample_case(a, 50), std::out_of_range);
}

// --solver-option lands in the campaign's solver_options (so in
// resolved_json, which resume and merge compare) and in the options every
// flight's SDDRE solvers are created with; a key a flown solver does not
// declare is refused naming it.
TEST(CampaignSolverOptions, ReachTheFlownSolversAndTheResolvedCampaign) {
  const Campaign defaults = standard(1);
  EXPECT_EQ(defaults.scenario.controller.sddre.solver_options.care_method, riccati::CareMethod::SignFunction);
  CampaignOverrides overrides;
  overrides.runs = 1;
  overrides.quick = true;
  overrides.solver_options = {"care_method=schur"};
  const Campaign c = load_campaign(builtin_campaign_directory() / "standard.json", overrides);
  EXPECT_EQ(c.scenario.controller.sddre.solver_options.care_method, riccati::CareMethod::Schur);
  EXPECT_NE(c.resolved_json.find("\"care_method\": \"schur\""), std::string::npos);
  EXPECT_NE(c.resolved_json, defaults.resolved_json);
  overrides.solver_options = {"max_step_s=1e-3"};  // declared by backward-rk4, not by the lyapunov-* solvers flown
  EXPECT_THROW((void)load_campaign(builtin_campaign_directory() / "standard.json", overrides), InputError);
  overrides.controllers = {"sddre/backward-rk4"};
  const Campaign rk4 = load_campaign(builtin_campaign_directory() / "standard.json", overrides);
  EXPECT_EQ(rk4.scenario.controller.sddre.solver_options.backward.max_step_s, 1e-3);
}

TEST(CampaignRun, SameCaseSameRecordAndTheLineRoundTrips) {
  const Campaign c = standard(4, 0.2);
  for (std::size_t k = 0; k < c.controllers.size(); ++k) {
    const RunRecord first = fly_case(c, 2, k);
    const RunRecord again = fly_case(c, 2, k);
    EXPECT_EQ(format_run(first), format_run(again)) << c.controllers[k].label;
    const auto parsed = parse_run(format_run(first));
    ASSERT_TRUE(parsed);
    EXPECT_EQ(format_run(*parsed), format_run(first));  // %.17g: the line is the run, bit for bit
  }
  EXPECT_FALSE(parse_run("1,pd,completed,1,0.1"));
  EXPECT_FALSE(parse_run(format_run(fly_case(c, 0, 0)) + "x"));
}

TEST(Disturbances, GustShapeAndTheForceTheWrappedPlantAdds) {
  WindGust gust{Eigen::Vector3d(0.6, 0.8, 0.0), 0.4, 1.0, 2.0};
  EXPECT_EQ(gust.force_n(0.999), Eigen::Vector3d::Zero());
  EXPECT_EQ(gust.force_n(3.001), Eigen::Vector3d::Zero());
  EXPECT_NEAR((gust.force_n(2.0) - Eigen::Vector3d(0.24, 0.32, 0.0)).norm(), 0.0, 1e-15);  // peak at mid-gust
  EXPECT_NEAR(gust.force_n(1.5).norm(), 0.2, 1e-15);  // (1 - cos(pi/2)) / 2 = 1/2 of the peak
  quadrotor::QuadrotorParameters p;
  auto bare = std::make_unique<quadrotor::QuaternionPlant>(p);
  auto reference = std::make_unique<quadrotor::QuaternionPlant>(p);
  auto gusty = with_gust(std::move(bare), gust);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(13);
  x(3) = 1.0;
  const control::ControlCommand u{5.0, Eigen::Vector3d(0.01, 0.0, 0.0)};
  gusty->hold_input(u);
  reference->hold_input(u);
  Eigen::VectorXd with(13), without(13);
  gusty->rhs(2.0, x, with);
  reference->rhs(2.0, x, without);
  Eigen::VectorXd expected = without;
  expected.segment<3>(7) += gust.force_n(2.0) / p.mass_kg;  // Eq. (7) + F / m
  EXPECT_NEAR((with - expected).norm(), 0.0, 1e-15);
}

/// Records the state it is given.
class Recorder final : public control::Controller {
 public:
  std::string_view name() const override { return "recorder"; }
  control::PlantKind plant_kind() const override { return control::PlantKind::Quaternion; }
  std::vector<Eigen::VectorXd> seen;

 protected:
  control::ControlCommand do_compute(double, const Eigen::Ref<const Eigen::VectorXd>& x, const control::Reference&,
                                     Eigen::Ref<Eigen::VectorXd>) override {
    seen.push_back(x);
    return {};
  }
};

TEST(Disturbances, MeasurementNoiseHasItsStandardDeviationAndReplaysAfterReset) {
  auto recorder = std::make_unique<Recorder>();
  Recorder* log = recorder.get();
  auto noisy = with_measurement_noise(std::move(recorder), {0.01, 0.02, 0.0, 0.03}, 42);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(13);
  x(3) = 1.0;
  Eigen::VectorXd d(0);
  constexpr int n = 4000;
  for (int i = 0; i < n; ++i) (void)noisy->compute(0.0, x, {}, d);
  Eigen::VectorXd sum_sq = Eigen::VectorXd::Zero(13);
  for (const auto& s : log->seen) sum_sq += (s - x).cwiseAbs2();
  const Eigen::VectorXd sd = (sum_sq / n).cwiseSqrt();
  // The sample sd of n normals has relative standard error ~ 1 / sqrt(2n) = 1.1 %; 5 % is > 4 of them.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(sd(i), 0.01, 0.05 * 0.01);
    EXPECT_NEAR(sd(7 + i), 0.02, 0.05 * 0.02);
    EXPECT_NEAR(sd(10 + i), 0.03, 0.05 * 0.03);
  }
  for (int i = 3; i < 7; ++i) EXPECT_EQ(sd(i), 0.0);  // no attitude noise asked for
  const Eigen::VectorXd first = log->seen.front();
  noisy->reset();
  (void)noisy->compute(0.0, x, {}, d);
  EXPECT_EQ(log->seen.back(), first);  // the stream restarts: a run replays exactly
}

}  // namespace
}  // namespace qsddre::experiments
