// Section 6 SDC factorisations: A(x) x + B(x) u against the subsystem rows of
// the plant's own right-hand side (Eq. 9) and against a hand-written Eq. (4)/(8),
// at random states. Where a factorisation is exact the residual is round-off;
// where it approximates, the residual must equal exactly the neglected term.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "models/quadrotor/quaternion.hpp"
#include "models/quadrotor/quaternion_plant.hpp"
#include "models/quadrotor/sdc_factorisation.hpp"
#include "tests/common/eigen_matchers.hpp"

namespace qsddre::quadrotor {
namespace {

namespace qs = quaternion_state;
// A few products of O(1-100) numbers: relative round-off well below 1e-13.
constexpr double kRoundOff = 1e-13;

struct Sample {
  QuaternionState x;
  ControlCommand u;
};

Sample random_sample(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Sample s;
  for (int i = 0; i < qs::kSize; ++i) s.x(i) = 3.0 * unit(rng);
  s.x.segment<4>(qs::kQuaternion) = normalized_quaternion(s.x.segment<4>(qs::kQuaternion));
  s.u.thrust_n = 5.0 * (1.0 + unit(rng));
  s.u.torque_nm = 1e-2 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  return s;
}

SubsystemVector translation_rows(const QuaternionState& dxdt) {
  SubsystemVector f;
  f << dxdt.segment<3>(qs::kPosition), dxdt.segment<3>(qs::kVelocity);
  return f;
}
SubsystemVector orientation_rows(const QuaternionState& dxdt) {
  SubsystemVector f;
  f << dxdt.segment<3>(qs::kQuaternion + 1), dxdt.segment<3>(qs::kBodyRate);
  return f;
}

class SdcTest : public ::testing::Test {
 protected:
  QuadrotorParameters parameters;
  std::mt19937 rng{42};
};

TEST_F(SdcTest, TranslationHoverIdentityIsExactForWorldVelocity) {
  for (int i = 0; i < 50; ++i) {
    const Sample s = random_sample(rng);
    const SubsystemSdc sdc = translation_sdc(parameters, s.x);
    const SubsystemVector f = translation_rows(quaternion_plant_derivative(parameters, s.x, s.u));
    const Eigen::Vector3d ut = translation_subsystem_input(parameters, s.x, s.u.thrust_n);
    EXPECT_MATRIX_NEAR(sdc.state_matrix * translation_subsystem_state(s.x) + sdc.input_matrix * ut, f, kRoundOff);
  }
}

TEST_F(SdcTest, TranslationAsPrintedErrsByExactlyTheHoverTerm) {
  SdcOptions options;
  options.translation_kinematics = TranslationKinematics::RotationMatrix;
  for (int i = 0; i < 50; ++i) {
    const Sample s = random_sample(rng);
    const SubsystemSdc sdc = translation_sdc(parameters, s.x, options);
    const SubsystemVector f = translation_rows(quaternion_plant_derivative(parameters, s.x, s.u));
    const Eigen::Vector3d ut = translation_subsystem_input(parameters, s.x, s.u.thrust_n, options);
    const SubsystemVector residual = sdc.state_matrix * translation_subsystem_state(s.x) + sdc.input_matrix * ut - f;
    // The neglected term: (R(q) - I) xi1_dot in the position rows, nothing else.
    SubsystemVector neglected = SubsystemVector::Zero();
    neglected.head<3>() = (rotation_matrix(s.x.segment<4>(qs::kQuaternion)) - Eigen::Matrix3d::Identity()) *
                          s.x.segment<3>(qs::kVelocity);
    EXPECT_TRUE(testing::matrices_near(residual, neglected, kRoundOff, 10.0));  // floor: |f| ~ 10
    EXPECT_GT(neglected.norm(), 0.1);  // the samples are far from hover: the test can fail
  }
}

TEST_F(SdcTest, TranslationForceScalingIsExactToo) {
  SdcOptions options;
  options.translation_input = TranslationInput::Force;
  const Sample s = random_sample(rng);
  const SubsystemSdc sdc = translation_sdc(parameters, s.x, options);
  EXPECT_MATRIX_NEAR(sdc.input_matrix.bottomRows<3>(), (Eigen::Matrix3d::Identity() / parameters.mass_kg).eval(),
                     kRoundOff);
  const Eigen::Vector3d ut = translation_subsystem_input(parameters, s.x, s.u.thrust_n, options);
  EXPECT_MATRIX_NEAR(sdc.state_matrix * translation_subsystem_state(s.x) + sdc.input_matrix * ut,
                     translation_rows(quaternion_plant_derivative(parameters, s.x, s.u)), kRoundOff);
}

TEST_F(SdcTest, OrientationExactOptionsReproduceEqs4And8) {
  SdcOptions options;
  options.quaternion_rate_factor = QuaternionRateFactor::Exact;
  for (int i = 0; i < 50; ++i) {
    const Sample s = random_sample(rng);
    const SubsystemSdc sdc = orientation_sdc(parameters, s.x, options);
    const SubsystemVector model =
        sdc.state_matrix * orientation_subsystem_state(s.x) + sdc.input_matrix * s.u.torque_nm;
    EXPECT_MATRIX_NEAR(model, orientation_rows(quaternion_plant_derivative(parameters, s.x, s.u)), kRoundOff);
    // Hand-written Eq. (4) vector part: q_v' = 1/2 (q0 w + q_v x w).
    const Eigen::Vector3d w = s.x.segment<3>(qs::kBodyRate), qv = s.x.segment<3>(qs::kQuaternion + 1);
    EXPECT_MATRIX_NEAR(model.head<3>(), (0.5 * (s.x(qs::kQuaternion) * w + qv.cross(w))).eval(), kRoundOff);
  }
}

TEST_F(SdcTest, OrientationPaperFactorDoublesTheKinematicRows) {
  for (int i = 0; i < 50; ++i) {
    const Sample s = random_sample(rng);
    const SubsystemSdc sdc = orientation_sdc(parameters, s.x);  // defaults: factor as printed
    const SubsystemVector model =
        sdc.state_matrix * orientation_subsystem_state(s.x) + sdc.input_matrix * s.u.torque_nm;
    const SubsystemVector f = orientation_rows(quaternion_plant_derivative(parameters, s.x, s.u));
    // Dropped 1/2: the kinematic residual is exactly q_v' itself; rate rows exact.
    SubsystemVector neglected = SubsystemVector::Zero();
    neglected.head<3>() = f.head<3>();
    EXPECT_TRUE(testing::matrices_near((model - f).eval(), neglected, kRoundOff, 1.0));
  }
}

TEST_F(SdcTest, OrientationIdentityReadingDropsTheGyroscopicTerm) {
  parameters.inertia_kg_m2 << 4.856e-3, 6.0e-3, 8.801e-3;  // asymmetric: every gyroscopic component non-zero
  SdcOptions options;
  options.quaternion_rate_factor = QuaternionRateFactor::Exact;
  options.orientation_rate_block = OrientationRateBlock::CrossIdentity;
  for (int i = 0; i < 50; ++i) {
    const Sample s = random_sample(rng);
    const SubsystemSdc sdc = orientation_sdc(parameters, s.x, options);
    const SubsystemVector model =
        sdc.state_matrix * orientation_subsystem_state(s.x) + sdc.input_matrix * s.u.torque_nm;
    const SubsystemVector f = orientation_rows(quaternion_plant_derivative(parameters, s.x, s.u));
    const Eigen::Vector3d w = s.x.segment<3>(qs::kBodyRate);
    SubsystemVector neglected = SubsystemVector::Zero();
    neglected.tail<3>() = (w.cross(parameters.inertia_kg_m2.cwiseProduct(w))).cwiseQuotient(parameters.inertia_kg_m2);
    EXPECT_TRUE(testing::matrices_near((model - f).eval(), neglected, kRoundOff, 10.0));  // floor: |f| ~ 10
    EXPECT_GT(neglected.norm(), 1e-3);  // far above the 1e-12 round-off: the test can fail
  }
}

TEST_F(SdcTest, InputMatricesAreConstant) {
  const Sample a = random_sample(rng), b = random_sample(rng);
  EXPECT_MATRIX_NEAR(translation_sdc(parameters, a.x).input_matrix, translation_sdc(parameters, b.x).input_matrix, 0.0);
  EXPECT_MATRIX_NEAR(orientation_sdc(parameters, a.x).input_matrix, orientation_sdc(parameters, b.x).input_matrix, 0.0);
  // The plant's methods are the same factorisations.
  const QuaternionPlant plant(parameters);
  EXPECT_MATRIX_NEAR(plant.orientation_sdc(a.x).state_matrix, orientation_sdc(parameters, a.x).state_matrix, 0.0);
}

}  // namespace
}  // namespace qsddre::quadrotor
