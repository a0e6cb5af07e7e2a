// The chord warm start of the sign-function CARE (chord_care_roots.hpp):
// along the quadrotor's attitude trajectory against the sign function and
// the multiprecision oracle; on drifting generated problems with the hard
// classes in them (lightly damped, stiff, semidefinite Q, jumps between
// unrelated problems), through the closed form, against the oracle; and its
// refusals (a wrong pair of roots, a closed loop on the imaginary axis).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "solvers/riccati/care/chord_care_roots.hpp"
#include "solvers/riccati/care/sign_function_care.hpp"
#include "solvers/riccati/finite_horizon/closed_form_riccati_solver.hpp"
#include "solvers/riccati/multiprecision/riccati_oracle.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace rc = qsddre::riccati;
namespace qt = qsddre::testing;

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

double relative_difference(const Eigen::MatrixXd& x, const Eigen::MatrixXd& reference) {
  return (x - reference).norm() / reference.norm();
}

Mat6 input_weight(const rc::SubsystemProblem& p) {
  return p.B * p.R.inverse() * p.B.transpose();
}

// Every accepted chord answer along 300 samples at 1 kHz: both roots and E
// against the sign function (another method) on the same problem, and X+
// against the multiprecision oracle every 50th sample. Bound 1e-12: both
// methods' roots have relative residuals <= 1e-14 and the closed loop's
// Lyapunov operator here is conditioned ~1e2, so they agree to ~1e-13.
TEST(ChordCareRoots, QuadrotorTrajectoryRootsEqualTheSignFunctionsAndTheOracles) {
  rc::SignFunctionCare<6> sign;
  rc::ChordCareRoots<6> chord;
  const rc::CareOptions options;
  int accepted = 0, corrections = 0;
  double worst = 0.0, worst_oracle = 0.0;
  for (int k = 0; k < 300; ++k) {
    const rc::SubsystemProblem p = qt::orientation_along_trajectory(1e-3 * k);
    const Mat6 S = input_weight(p);
    ASSERT_TRUE(sign.solve(p.A, S, p.Q, options).ok());
    if (!chord.ready()) {
      chord.remember(sign.stabilizing(), sign.anti_stabilizing());
      continue;
    }
    const rc::ChordCareReport report = chord.solve(p.A, S, p.Q, options);
    if (!report.ok) {
      chord.remember(sign.stabilizing(), sign.anti_stabilizing());
      continue;
    }
    ++accepted;
    corrections += report.corrections;
    EXPECT_LE(std::max(report.stabilizing_relative_residual, report.anti_stabilizing_relative_residual), 1e-14);
    worst = std::max({worst, relative_difference(chord.stabilizing(), sign.stabilizing()),
                      relative_difference(chord.anti_stabilizing(), sign.anti_stabilizing()),
                      relative_difference(chord.inverse_root_gap(), sign.inverse_root_gap())});
    if (k % 50 == 0) {
      const auto oracle = rc::multiprecision::oracle_stabilising_care_root(p.A, S, p.Q);
      ASSERT_TRUE(oracle.ok) << oracle.message;
      worst_oracle = std::max(worst_oracle, relative_difference(chord.stabilizing(), oracle.X));
    }
  }
  std::printf(
      "accepted %d of 299, %.2f chord steps per solve (both roots), worst difference %.3g (sign), %.3g (oracle)\n",
      accepted, static_cast<double>(corrections) / std::max(accepted, 1), worst, worst_oracle);
  EXPECT_GE(accepted, 290);  // the trajectory drifts smoothly: the warm start should almost never refuse
  EXPECT_LE(worst, 1e-12);
  EXPECT_LE(worst_oracle, 1e-12);
}

// One call as CareRootTracker makes it (care_root_tracker.cpp): the chord
// when it is ready (a skipped call counts towards its back-off), otherwise,
// or when it refuses, the sign function, whose roots it remembers. The
// chord's report when it answered.
std::optional<rc::ChordCareReport> solve_as_the_tracker_does(rc::ChordCareRoots<6>& chord,
                                                             rc::SignFunctionCare<6>& sign, const Mat6& A,
                                                             const Mat6& S, const Mat6& Q) {
  const rc::CareOptions options;
  if (chord.ready()) {
    const rc::ChordCareReport report = chord.solve(A, S, Q, options);
    if (report.ok) return report;
  } else {
    chord.skip();
  }
  EXPECT_TRUE(sign.solve(A, S, Q, options).ok());
  chord.remember(sign.stabilizing(), sign.anti_stabilizing());
  return std::nullopt;
}

// The chord's starting points along a trajectory sampled every step_s:
// per accepted call, the extrapolation's degree and how far the start was
// (the larger relative residual of the two starting roots).
struct StartingPoints {
  int accepted = 0;
  int quadratic = 0;          ///< accepted calls that started from the degree-2 prediction
  double log_residual = 0.0;  ///< sum of log(start residual) over those
  double mean_residual() const { return std::exp(log_residual / std::max(quadratic, 1)); }
};

StartingPoints starts_along_trajectory(double step_s, int calls) {
  rc::SignFunctionCare<6> sign;
  rc::ChordCareRoots<6> chord;
  StartingPoints starts;
  for (int k = 0; k < calls; ++k) {
    const rc::SubsystemProblem p = qt::orientation_along_trajectory(step_s * k);
    const auto report = solve_as_the_tracker_does(chord, sign, p.A, input_weight(p), p.Q);
    if (!report) continue;
    ++starts.accepted;
    if (report->prediction_degree == 2) {
      ++starts.quadratic;
      starts.log_residual += std::log(report->start_relative_residual);
    }
  }
  return starts;
}

// On a smooth trajectory the quadratic prediction is chosen, and it is
// third-order accurate: halving the sampling interval divides its error,
// hence the starting residual (linear in it), by 2^3 = 8. The bounds [5, 13]
// leave room for the fourth-order term and for residual against distance;
// a linear prediction would give 4, the last roots 2.
TEST(ChordCareRoots, ExtrapolatesSmoothDriftWithThirdOrderAccuracy) {
  const StartingPoints coarse = starts_along_trajectory(2e-3, 150);
  const StartingPoints fine = starts_along_trajectory(1e-3, 300);
  std::printf("quadratic starts %d of %d and %d of %d, mean start residual %.3g (2 ms) and %.3g (1 ms), ratio %.2f\n",
              coarse.quadratic, coarse.accepted, fine.quadratic, fine.accepted, coarse.mean_residual(),
              fine.mean_residual(), coarse.mean_residual() / fine.mean_residual());
  EXPECT_GE(coarse.quadratic, coarse.accepted - 3);  // all but the first calls of a history
  EXPECT_GE(fine.quadratic, fine.accepted - 3);
  const double ratio = coarse.mean_residual() / fine.mean_residual();
  EXPECT_GE(ratio, 5.0);
  EXPECT_LE(ratio, 13.0);
}

// Where each call's problem is the same one perturbed afresh (measurement
// noise), extrapolating amplifies the perturbation: for independent
// perturbations of the roots with variance v, the predictions of degree
// 0, 1 and 2 miss by 2v, 6v and 20v. The chord then starts from the last
// roots; the averages of a few calls separate 2v from 6v almost always
// (bound: 90 % of the calls).
TEST(ChordCareRoots, StartsFromTheLastRootsWhenTheProblemsAreNoisy) {
  const rc::SubsystemProblem base = qt::orientation_along_trajectory(0.2);
  const Mat6 S = input_weight(base);
  rc::SignFunctionCare<6> sign;
  rc::ChordCareRoots<6> chord;
  std::mt19937 gen(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  int accepted = 0, from_last_roots = 0;
  for (int k = 0; k < 200; ++k) {
    Mat6 A = base.A;
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i)
        if (A(i, j) != 0.0) A(i, j) *= 1.0 + 1e-4 * normal(gen);  // relative noise on the nonzero entries
    const auto report = solve_as_the_tracker_does(chord, sign, A, S, base.Q);
    if (!report) continue;
    ++accepted;
    from_last_roots += report->prediction_degree == 0;
  }
  std::printf("accepted %d of 199, %d from the last roots\n", accepted, from_last_roots);
  EXPECT_GE(accepted, 150);  // a 1e-4 perturbation is well within the chord's reach
  EXPECT_GE(from_last_roots, 0.9 * accepted);
}

// A pair whose difference is not positive definite is not the stabilising
// and anti-stabilising pair, however small its residuals: remembered the
// other way round, the exact roots of the same problem are refused.
TEST(ChordCareRoots, RefusesASwappedPairOfExactRoots) {
  const rc::SubsystemProblem p = qt::orientation_along_trajectory(0.2);
  const Mat6 S = input_weight(p);
  rc::SignFunctionCare<6> sign;
  const rc::CareOptions options;
  ASSERT_TRUE(sign.solve(p.A, S, p.Q, options).ok());
  rc::ChordCareRoots<6> chord;
  chord.remember(sign.anti_stabilizing(), sign.stabilizing());
  const rc::ChordCareReport report = chord.solve(p.A, S, p.Q, options);
  EXPECT_FALSE(report.ok);
  EXPECT_NE(std::string(report.refusal).find("not positive definite"), std::string::npos) << report.refusal;
  chord.remember(sign.stabilizing(), sign.anti_stabilizing());
  EXPECT_TRUE(chord.solve(p.A, S, p.Q, options).ok);
}

// ---- drifting generated problems through the closed form ----

enum class DriftClass { Generic, LightlyDamped, Stiff, Semidefinite, Jumps };

const char* to_string(DriftClass c) {
  switch (c) {
    case DriftClass::Generic:
      return "generic";
    case DriftClass::LightlyDamped:
      return "lightly damped";
    case DriftClass::Stiff:
      return "stiff";
    case DriftClass::Semidefinite:
      return "semidefinite Q";
    case DriftClass::Jumps:
      return "jumps";
  }
  return "?";
}

rc::SubsystemProblem base_problem(DriftClass kind, std::mt19937& gen) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto gaussian = [&](int rows, int cols) {
    Eigen::MatrixXd x(rows, cols);
    for (double& v : x.reshaped()) v = normal(gen);
    return x;
  };
  rc::SubsystemProblem p;
  p.A = gaussian(6, 6) / std::sqrt(6.0);
  p.B = gaussian(6, 3);
  const Eigen::MatrixXd G = gaussian(6, 6);
  p.Q = G * G.transpose() / 6.0 + 0.1 * Mat6::Identity();
  const Eigen::MatrixXd H = gaussian(3, 3);
  p.R = Eigen::Matrix3d::Identity() + H * H.transpose() / 3.0;
  if (kind == DriftClass::LightlyDamped) {  // three oscillators, damping ratio 1e-3, in random coordinates
    Mat6 blocks = Mat6::Zero();
    for (int b = 0; b < 3; ++b) {
      const double omega = 1.0 + b;
      blocks(2 * b, 2 * b + 1) = omega;
      blocks(2 * b + 1, 2 * b) = -omega;
      blocks(2 * b + 1, 2 * b + 1) = -2e-3 * omega;
    }
    const Mat6 V = Eigen::HouseholderQR<Mat6>(gaussian(6, 6)).householderQ();
    p.A = V * blocks * V.transpose();
    p.Q = 1e-3 * Mat6::Identity();
  } else if (kind == DriftClass::Stiff) {  // rates 1e3 and 1 on either half of the states
    Eigen::Matrix<double, 6, 1> rates;
    rates << -1e3, -1e3, -1e3, -1.0, 0.5, -0.5;
    p.A = rates.asDiagonal();
    p.A += 0.1 * gaussian(6, 6);
  } else if (kind == DriftClass::Semidefinite) {  // two weighted states; generic A keeps (A, Q) observable
    p.Q.setZero();
    p.Q(0, 0) = 1.0;
    p.Q(3, 3) = 2.0;
  }
  p.Q = (0.5 * (p.Q + p.Q.transpose())).eval();
  p.R = (0.5 * (p.R + p.R.transpose())).eval();
  p.F = p.Q;
  return p;
}

// 60 problems at 1 kHz spacing drifting smoothly (A_k = A + 0.05 sin(2 pi k /
// 256) dA: ~1e-3 relative per step, like the quadrotor's), or for Jumps
// switching between two unrelated problems every 10 steps.
std::vector<rc::SubsystemProblem> drifting_sequence(DriftClass kind, unsigned seed) {
  std::mt19937 gen(seed);
  const rc::SubsystemProblem first = base_problem(kind == DriftClass::Jumps ? DriftClass::Generic : kind, gen);
  const rc::SubsystemProblem other = base_problem(DriftClass::Generic, gen);
  std::normal_distribution<double> normal(0.0, 1.0);
  Mat6 dA;
  for (double& v : dA.reshaped()) v = normal(gen);
  dA *= first.A.norm() / dA.norm();
  std::vector<rc::SubsystemProblem> sequence;
  for (int k = 0; k < 60; ++k) {
    rc::SubsystemProblem p = kind == DriftClass::Jumps && (k / 10) % 2 == 1 ? other : first;
    p.A += 0.05 * std::sin(2.0 * M_PI * k / 256.0) * dA;
    sequence.push_back(p);
  }
  return sequence;
}

// The solver's promise on every success, warm-started along each sequence:
// error against the oracle (every 6th step) within 10 x its own estimate and
// never above 1e-6 (the stress family's bounds, tests/study/test_stress_family.cpp).
TEST(ChordCareRoots, DriftingGeneratedProblemsMeetTheClosedFormsPromiseAgainstTheOracle) {
  int checked = 0, chord_answers = 0;
  double worst_ratio = 0.0;
  for (const DriftClass kind : {DriftClass::Generic, DriftClass::LightlyDamped, DriftClass::Stiff,
                                DriftClass::Semidefinite, DriftClass::Jumps}) {
    for (const rc::RootSign root : {rc::RootSign::AntiStabilizing, rc::RootSign::Stabilizing}) {
      rc::ClosedFormRiccatiSolver<6, 3> solver(root, rc::RiccatiSolverOptions{});
      const std::vector<rc::SubsystemProblem> sequence = drifting_sequence(kind, 7u + static_cast<unsigned>(kind));
      for (std::size_t k = 0; k < sequence.size(); ++k) {
        const auto result = solver.solve(sequence[k], 1.0);
        chord_answers += result.ok() && result.diagnostics.warm_started;
        if (k % 6 != 5 || !result.ok()) continue;  // a refusal is allowed; a success is a promise
        const std::string where = std::string(to_string(kind)) +
                                  (root == rc::RootSign::Stabilizing ? ", positive root" : ", negative root") +
                                  ", step " + std::to_string(k);
        const auto oracle = rc::multiprecision::oracle_riccati_solutions(qt::to_dynamic(sequence[k]), {1.0});
        ASSERT_TRUE(oracle[0].ok) << where << ": " << oracle[0].message;
        const double error = relative_difference(result.K, oracle[0].K);
        ++checked;
        worst_ratio = std::max(worst_ratio, error / result.diagnostics.error_estimate);
        EXPECT_LE(error, 1e-6) << where;
        EXPECT_LE(error, 10.0 * result.diagnostics.error_estimate)
            << where << ": error " << error << ", estimate " << result.diagnostics.error_estimate;
      }
    }
  }
  std::printf("%d answers checked against the oracle, %d chord answers in all, worst error / estimate %.3g\n", checked,
              chord_answers, worst_ratio);
  EXPECT_GE(checked, 80);  // of 100 checkpoints: most answers are successes
  // Of 600 solves, the share the warm start answered (measured 264: the
  // jumps, and calls in the back-off after a refusal or a dear call, go to
  // the sign function): the family exercises the chord, not only its refusals.
  EXPECT_GE(chord_answers, 200);
}

// A closed loop driven onto the imaginary axis: a warm start from the
// solvable problems just before must not turn the unsolvable one into a
// success. The last oscillator's damping falls to zero with no weight on its
// states (at zero, a Hamiltonian eigenvalue pair on the axis). On the way,
// a warm answer that succeeds agrees with the cold one within both estimates.
TEST(ChordCareRoots, AClosedLoopReachingTheImaginaryAxisFailsWarmAsCold) {
  std::mt19937 gen(3);
  rc::SubsystemProblem p = base_problem(DriftClass::Generic, gen);
  p.A.setZero();
  for (int axis = 0; axis < 3; ++axis) p.A(2 * axis, 2 * axis + 1) = 1.0;
  p.A(5, 4) = -1.0;
  p.Q.setIdentity();
  p.Q(4, 4) = p.Q(5, 5) = 0.0;
  p.F = Mat6::Identity();
  for (const rc::RootSign root : {rc::RootSign::AntiStabilizing, rc::RootSign::Stabilizing}) {
    rc::ClosedFormRiccatiSolver<6, 3> warm(root, rc::RiccatiSolverOptions{});
    int warm_answers = 0;
    // 0.1 falling by 2 % a step to 0.009 (near problems: the chord's), then 0
    std::vector<double> dampings;
    for (double d = 0.1; d > 0.009; d *= 0.98) dampings.push_back(d);
    dampings.push_back(0.0);
    for (const double damping : dampings) {
      p.A(5, 5) = -damping;
      const auto answer = warm.solve(p, 1.0);
      warm_answers += answer.ok() && answer.diagnostics.warm_started;
      rc::ClosedFormRiccatiSolver<6, 3> cold(root, rc::RiccatiSolverOptions{});
      const auto reference = cold.solve(p, 1.0);
      if (damping == 0.0) {
        EXPECT_FALSE(reference.ok()) << reference.message;
        EXPECT_FALSE(answer.ok()) << "warm-started success on the imaginary axis";
      } else if (answer.ok() && reference.ok()) {
        EXPECT_LE(relative_difference(answer.K, reference.K),
                  10.0 * (answer.diagnostics.error_estimate + reference.diagnostics.error_estimate))
            << "damping " << damping;
      }
    }
    std::printf("warm-started answers on the way to the axis: %d of %zu\n", warm_answers, dampings.size() - 1);
    // the approach is the chord's, not the sign function's after refusals
    // (measured 114 and 119 of 120 for the two roots)
    EXPECT_GE(warm_answers, 100);
  }
}

// warm_start=off: every problem by the sign function (no chord answer).
TEST(ChordCareRoots, WarmStartOffSolvesEveryProblemByTheSignFunction) {
  for (const rc::WarmStart warm_start : {rc::WarmStart::On, rc::WarmStart::Off}) {
    rc::RiccatiSolverOptions options;
    options.warm_start = warm_start;
    rc::ClosedFormRiccatiSolver<6, 3> solver(rc::RootSign::AntiStabilizing, options);
    int warm = 0;
    for (int k = 0; k < 20; ++k) {
      const auto result = solver.solve(qt::orientation_along_trajectory(1e-3 * k), 1.0);
      ASSERT_TRUE(result.ok()) << result.message;
      warm += result.diagnostics.warm_started;
    }
    EXPECT_EQ(warm, warm_start == rc::WarmStart::On ? 19 : 0);
  }
}

}  // namespace
