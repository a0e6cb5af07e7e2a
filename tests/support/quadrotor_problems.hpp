#pragma once
// Frozen Riccati problems for tests and benchmarks: the quadrotor's
// translation and orientation subsystems as the SDDRE controller builds them
// (the SDC factorisation of models/quadrotor/sdc_factorisation.hpp with the
// product's default options, the plant and the Section 7.1 weights of
// experiments/scenarios/regulation.json, the scenario the controller flies),
// a smooth attitude trajectory for warm-start runs, and random stabilisable
// systems. Nothing here restates the paper's numbers: a change to the model
// or the scenario changes the problems the solver tests and benchmarks solve.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "experiments/core/scenario.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

namespace qsddre::testing {

/// experiments/scenarios/regulation.json (Section 7.1), loaded once.
const experiments::Scenario& regulation_scenario();

/// The translation subsystem at hover (level, at rest): A_t, B_t of Section 6
/// and the scenario's Q_t, R_t, F_t.
riccati::SubsystemProblem translation_problem();

/// The orientation subsystem at attitude q = [q0, q1, q2, q3] (unit, scalar
/// first) and body rates rate_rad_s: A_o, B_o of Section 6 (default options:
/// the paper's rate factor, the gyroscopic rate block) and Q_o, R_o, F_o.
riccati::SubsystemProblem orientation_problem(const Eigen::Vector4d& q, const Eigen::Vector3d& rate_rad_s);

/// A smooth attitude manoeuvre: rotation by angle(t) about a slowly turning
/// axis, with smooth body rates; sampled at 1 kHz it gives a different,
/// nearby frozen orientation problem at every call.
inline riccati::SubsystemProblem orientation_along_trajectory(double t_s) {
  const double angle_rad = 0.6 * std::sin(1.3 * t_s);
  Eigen::Vector3d axis(std::cos(0.4 * t_s), std::sin(0.4 * t_s), 0.5);
  axis.normalize();
  Eigen::Vector4d q;
  q << std::cos(0.5 * angle_rad), std::sin(0.5 * angle_rad) * axis;
  const Eigen::Vector3d rate_rad_s(0.8 * std::cos(1.3 * t_s), 0.5 * std::sin(0.7 * t_s), 0.3 * std::cos(0.9 * t_s));
  return orientation_problem(q, rate_rad_s);
}

inline riccati::SubsystemProblem orientation_hover() {
  return orientation_problem(Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector3d::Zero());
}

inline riccati::DynamicProblem to_dynamic(const riccati::SubsystemProblem& p) {
  return {p.A, p.B, p.Q, p.R, p.F};
}

/// Random (A, B) with Gaussian entries (generically controllable, hence
/// stabilisable), Q = G G^T / n + 0.1 I (positive definite, so detectable),
/// R = I + H H^T / m, F = Q. Deterministic for a given seed.
inline riccati::DynamicProblem random_stabilizable_problem(int n, int m, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto randn = [&](int rows, int cols) {
    Eigen::MatrixXd X(rows, cols);
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < rows; ++i) X(i, j) = normal(gen);
    return X;
  };
  riccati::DynamicProblem p;
  p.A = randn(n, n) / std::sqrt(static_cast<double>(n));
  p.B = randn(n, m);
  const Eigen::MatrixXd G = randn(n, n);
  p.Q = G * G.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd H = randn(m, m);
  p.R = Eigen::MatrixXd::Identity(m, m) + H * H.transpose() / m;
  p.R = 0.5 * (p.R + p.R.transpose()).eval();
  p.Q = 0.5 * (p.Q + p.Q.transpose()).eval();
  p.F = p.Q;
  return p;
}

/// S = B R^-1 B^T
inline Eigen::MatrixXd input_weight_s(const Eigen::MatrixXd& B, const Eigen::MatrixXd& R) {
  return B * R.llt().solve(B.transpose());
}

}  // namespace qsddre::testing
