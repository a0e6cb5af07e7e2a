#pragma once
// Frozen Riccati problems for tests and benchmarks: the quadrotor's
// translation and orientation subsystems (paper Section 6, weights of Section
// 7.1), a smooth attitude trajectory for warm-start runs, and random
// stabilisable systems. Built here from the paper's numbers so that solvers/
// tests never depend on models/.
//
// Choices (documented once, here):
// - Translation: hover assumption R(q) = I in A_t, u_t is an acceleration
//   (B_t = [0; I], papers/nekoo2022/choices.md), D = 0.25 I kg/s, m = 0.468 kg.
// - Orientation: the attitude block of A_o is Qv(q) = 1/2 (q0 I + [qv x]),
//   i.e. rows/cols 2..4 of the quaternion product matrix Q(q) of Eq. (3)
//   WITH the 1/2 of Eq. (4), so that A_o x reproduces d(qv)/dt. The rate block
//   "-J^-1 [v2 x I]" is read as -J^-1 [w x] J, so that A_o x reproduces
//   -J^-1 (w x J w) of Eq. (9).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

namespace qsddre::testing {

inline Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

inline riccati::SubsystemProblem translation_problem() {
  constexpr double mass_kg = 0.468;
  constexpr double drag_kg_per_s = 0.25;
  riccati::SubsystemProblem p;
  p.A.setZero();
  p.A.topRightCorner<3, 3>().setIdentity();
  p.A.bottomRightCorner<3, 3>() = -(drag_kg_per_s / mass_kg) * Eigen::Matrix3d::Identity();
  p.B.setZero();
  p.B.bottomRows<3>().setIdentity();
  p.Q = Eigen::Matrix<double, 6, 1>(0.1, 0.1, 0.1, 0.2, 0.2, 0.2).asDiagonal();
  p.R.setIdentity();
  p.F = 100.0 * p.Q;
  return p;
}

/// q = [q0, q1, q2, q3] (unit, scalar first), rate_rad_s body rates.
inline riccati::SubsystemProblem orientation_problem(const Eigen::Vector4d& q, const Eigen::Vector3d& rate_rad_s) {
  const Eigen::Vector3d inertia_kg_m2(4.856e-3, 4.856e-3, 8.801e-3);
  const Eigen::Matrix3d J = inertia_kg_m2.asDiagonal();
  const Eigen::Matrix3d J_inv = inertia_kg_m2.cwiseInverse().asDiagonal();
  riccati::SubsystemProblem p;
  p.A.setZero();
  p.A.topRightCorner<3, 3>() = 0.5 * (q(0) * Eigen::Matrix3d::Identity() + cross_matrix(q.tail<3>()));
  p.A.bottomRightCorner<3, 3>() = -J_inv * cross_matrix(rate_rad_s) * J;
  p.B.setZero();
  p.B.bottomRows<3>() = J_inv;
  p.Q = Eigen::Matrix<double, 6, 1>(2, 2, 2, 0, 0, 0).asDiagonal();
  p.R.setIdentity();
  p.F = 10.0 * p.Q;
  return p;
}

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
