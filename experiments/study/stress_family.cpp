// The stress family (see stress_family.hpp).
#include "experiments/study/stress_family.hpp"

#include <Eigen/QR>
#include <cmath>
#include <random>

#include "experiments/core/scenario.hpp"
#include "experiments/core/table.hpp"
#include "experiments/study/quadrotor_problems.hpp"

namespace qsddre::experiments {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double decade(double lo, double hi) { return std::pow(10.0, uniform(lo, hi)); }  ///< 10^U[lo, hi]
  MatrixXd gaussian(Eigen::Index rows, Eigen::Index cols) {
    std::normal_distribution<double> normal(0.0, 1.0);
    MatrixXd X(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j)
      for (Eigen::Index i = 0; i < rows; ++i) X(i, j) = normal(rng_);
    return X;
  }
  MatrixXd orthogonal(Eigen::Index n) { return Eigen::HouseholderQR<MatrixXd>(gaussian(n, n)).householderQ(); }

 private:
  std::mt19937_64 rng_;
};

MatrixXd identity(Eigen::Index n) {
  return MatrixXd::Identity(n, n);
}
MatrixXd symmetric(const MatrixXd& X) {
  return 0.5 * (X + X.transpose());
}
Eigen::Index inputs_for(int n) {
  return std::max(1, n / 3);
}

// A benign stabilisable problem: A ~ N(0, 1/n), B ~ N(0, 1), Q = C^T C + 0.01 I, R = I, F = I.
riccati::DynamicProblem benign(Draw& d, int n) {
  const Eigen::Index m = inputs_for(n);
  const MatrixXd C = d.gaussian(n, n) / std::sqrt(static_cast<double>(n));
  return {d.gaussian(n, n) / std::sqrt(static_cast<double>(n)), d.gaussian(n, m),
          symmetric(C.transpose() * C + 0.01 * identity(n)), identity(m), identity(n)};
}

riccati::DynamicProblem unit_weights(MatrixXd A, MatrixXd B) {
  const Eigen::Index n = A.rows(), m = B.cols();
  return {std::move(A), std::move(B), identity(n), identity(m), identity(n)};
}

StudyProblem non_normal(Draw& d, int n) {
  const double coupling = d.decade(1.0, 3.0);
  VectorXd rates(n);
  for (int i = 0; i < n; ++i) rates(i) = d.decade(-1.0, 1.0);
  MatrixXd A =
      -MatrixXd(rates.asDiagonal()) + coupling * MatrixXd(d.gaussian(n, n).triangularView<Eigen::StrictlyUpper>());
  return {"", "upper triangular, strictly upper part scaled by " + Table::number(coupling, 3),
          unit_weights(std::move(A), d.gaussian(n, inputs_for(n)))};
}

StudyProblem stiff(Draw& d, int n, int index) {
  const double decades = d.uniform(3.0, 6.0);
  VectorXd rates(n);
  for (int i = 0; i < n; ++i) rates(i) = std::pow(10.0, n == 1 ? decades : decades * i / (n - 1.0));
  MatrixXd A;
  if (index % 2 == 0) {  // symmetric, random orthogonal eigenvectors
    const MatrixXd U = d.orthogonal(n);
    A = -U * rates.asDiagonal() * U.transpose();
  } else {  // a chain: fastest mode first, each state driven by the previous one
    A = -MatrixXd(rates.reverse().asDiagonal());
    for (int i = 1; i < n; ++i) A(i, i - 1) = 1.0;
  }
  MatrixXd B = index % 2 == 0 ? d.gaussian(n, inputs_for(n)) : MatrixXd(identity(n).leftCols(inputs_for(n)));
  return {"", "eigenvalues -1 .. -1e" + Table::number(decades, 2) + (index % 2 == 0 ? ", symmetric" : ", chain"),
          unit_weights(std::move(A), std::move(B))};
}

StudyProblem badly_scaled(Draw& d, int n) {
  riccati::DynamicProblem p = benign(d, n);
  VectorXd units(n);
  for (int i = 0; i < n; ++i) units(i) = d.decade(-5.0, 5.0);
  const MatrixXd T = units.asDiagonal(), T_inverse = units.cwiseInverse().asDiagonal();
  // x' = T x: A' = T A T^-1, B' = T B, Q' = T^-1 Q T^-1, F' likewise (the same cost).
  p.A = T * p.A * T_inverse;
  p.B = T * p.B;
  p.Q = symmetric(T_inverse * p.Q * T_inverse);
  p.F = symmetric(T_inverse * p.F * T_inverse);
  return {"", "benign problem in state units spanning " + Table::number(units.maxCoeff() / units.minCoeff(), 2),
          std::move(p)};
}

StudyProblem weak_modes(Draw& d, int n) {
  const MatrixXd U = d.orthogonal(n);
  VectorXd eigenvalues(n);
  for (int i = 0; i < n; ++i) eigenvalues(i) = d.uniform(-2.0, 0.5);
  eigenvalues(0) = -d.uniform(0.1, 1.0);  // the weakly reached mode is stable (stabilisable pair)
  const double weakness = d.decade(-10.0, -6.0);
  MatrixXd modal_B = d.gaussian(n, inputs_for(n));
  modal_B.row(0) *= weakness;
  const Eigen::Index rank = std::max(1, n - 1);
  const MatrixXd C = d.gaussian(rank, n);
  riccati::DynamicProblem p{U * eigenvalues.asDiagonal() * U.transpose(), U * modal_B, symmetric(C.transpose() * C),
                            identity(inputs_for(n)), identity(n)};
  return {"",
          "one mode reached through B entries " + Table::number(weakness, 2) + ", rank(Q) = " + std::to_string(rank),
          std::move(p)};
}

StudyProblem ill_conditioned_r(Draw& d, int n) {
  riccati::DynamicProblem p = benign(d, n);
  const Eigen::Index m = std::max<Eigen::Index>(2, inputs_for(n));
  p.B = d.gaussian(n, m);
  const double smallest = d.decade(-10.0, -6.0);
  VectorXd weights(m);
  for (Eigen::Index i = 0; i < m; ++i) weights(i) = std::pow(smallest, static_cast<double>(i) / (m - 1.0));
  const MatrixXd V = d.orthogonal(m);
  p.R = symmetric(V * weights.asDiagonal() * V.transpose());
  return {"", "cond(R) = " + Table::number(1.0 / smallest, 2), std::move(p)};
}

StudyProblem terminal_extreme(Draw& d, int n, int index) {
  riccati::DynamicProblem p = benign(d, n);
  if (index % 2 == 0) {
    p.F.setZero();
    return {"", "benign problem, F = 0", std::move(p)};
  }
  const double size = d.decade(6.0, 10.0);
  p.F = size * identity(n);
  return {"", "benign problem, F = " + Table::number(size, 2) + " I", std::move(p)};
}

StudyProblem fast_unstable(Draw& d, int n) {
  const double fastest = d.decade(1.0, 3.0);
  VectorXd eigenvalues(n);
  for (int i = 0; i < n; ++i) eigenvalues(i) = fastest * d.uniform(-1.0, 1.0);
  eigenvalues(0) = fastest;
  const MatrixXd V = d.orthogonal(n);
  MatrixXd A = V * eigenvalues.asDiagonal() * V.transpose() + d.gaussian(n, n);
  return {"", "unstable open loop, fastest eigenvalue ~ +" + Table::number(fastest, 3),
          unit_weights(std::move(A), d.gaussian(n, inputs_for(n)))};
}

StudyProblem lightly_damped(Draw& d, int n, int index) {
  MatrixXd A = MatrixXd::Zero(n, n);
  double least_damping = 1.0;
  for (int i = 0; i + 1 < n; i += 2) {
    const double omega = d.decade(-1.0, 2.0), zeta = d.decade(-4.0, -2.0);
    least_damping = std::min(least_damping, zeta);
    A(i, i + 1) = 1.0;
    A(i + 1, i) = -omega * omega;
    A(i + 1, i + 1) = -2.0 * zeta * omega;
  }
  if (n % 2 == 1) A(n - 1, n - 1) = -d.decade(-3.0, -1.0);
  const double q = d.decade(-6.0, -3.0);
  riccati::DynamicProblem p{std::move(A), d.gaussian(n, inputs_for(n)), q * identity(n), identity(inputs_for(n)),
                            index % 2 == 0 ? MatrixXd(MatrixXd::Zero(n, n)) : identity(n)};
  return {"",
          "oscillators, damping ratio >= " + Table::number(least_damping, 2) + ", Q = " + Table::number(q, 2) + " I" +
              (index % 2 == 0 ? ", F = 0" : ", F = I"),
          std::move(p)};
}

StudyProblem quadrotor_sdc(Draw& d, const Scenario& scenario, int index) {
  namespace qs = quadrotor::quaternion_state;
  quadrotor::QuaternionState x = quadrotor::QuaternionState::Zero();
  x.segment<3>(qs::kPosition) = d.gaussian(3, 1);
  VectorXd q = d.gaussian(4, 1);
  x.segment<4>(qs::kQuaternion) = q / q.norm();          // uniform random attitude
  x.segment<3>(qs::kVelocity) = 2.0 * d.gaussian(3, 1);  // m/s
  x.segment<3>(qs::kBodyRate) = 3.0 * d.gaussian(3, 1);  // rad/s
  const SubsystemProblems problems = subsystem_problems_at(scenario, x);
  const bool translation = index % 2 == 0;
  return {"",
          std::string(translation ? "translation" : "orientation") +
              " SDC at a random attitude, velocity ~ 2 m/s, body rates ~ 3 rad/s (regulation weights)",
          translation ? problems.translation : problems.orientation};
}

}  // namespace

const std::vector<std::string>& stress_classes() {
  static const std::vector<std::string> classes{
      "non_normal",       "stiff",         "badly_scaled",   "weak_modes",   "ill_conditioned_r",
      "terminal_extreme", "fast_unstable", "lightly_damped", "quadrotor_sdc"};
  return classes;
}

std::vector<StressProblem> stress_family(const StressFamilyOptions& options) {
  // Sizes cycle through 1..12; classes that need n >= 2 (non-normality,
  // stiffness, a weak mode next to others, oscillators, m >= 2) start at 2.
  static constexpr int kSizes[] = {2, 3, 5, 8, 12, 4, 6, 10, 1, 7, 9, 11};
  const Scenario regulation = load_scenario(builtin_scenario_directory() / "regulation.json");
  std::vector<StressProblem> family;
  const auto& classes = stress_classes();
  for (std::size_t c = 0; c < classes.size(); ++c) {
    for (int i = 0; i < options.problems_per_class; ++i) {
      Draw d(options.seed + 1000 * c + static_cast<std::uint64_t>(i));
      int n = kSizes[i % 12];
      if (n == 1 && classes[c] != "badly_scaled" && classes[c] != "terminal_extreme" && classes[c] != "fast_unstable")
        n = 2;
      StudyProblem s;
      switch (c) {
        case 0:
          s = non_normal(d, n);
          break;
        case 1:
          s = stiff(d, n, i);
          break;
        case 2:
          s = badly_scaled(d, n);
          break;
        case 3:
          s = weak_modes(d, n);
          break;
        case 4:
          s = ill_conditioned_r(d, n);
          break;
        case 5:
          s = terminal_extreme(d, n, i);
          break;
        case 6:
          s = fast_unstable(d, n);
          break;
        case 7:
          s = lightly_damped(d, n, i);
          break;
        default:
          s = quadrotor_sdc(d, regulation, i);
          break;
      }
      s.name = classes[c] + "_" + std::to_string(i) + "_n" + std::to_string(s.problem.A.rows());
      family.push_back({classes[c], std::move(s)});
    }
  }
  if (options.named_problems) {
    MatrixXd A(2, 2);
    A << -1, 5, 0, -20;
    family.push_back(
        {"non_normal",
         {"non_normal_named_n2", "A = [[-1, 5], [0, -20]], B = Q = R = F = I", unit_weights(A, identity(2))}});
    MatrixXd chain(3, 3), e1 = MatrixXd::Zero(3, 1);
    chain << -1e4, 0, 0, 1, -1, 0, 0, 1, -0.01;
    e1(0, 0) = 1.0;
    family.push_back({"stiff",
                      {"stiff_named_chain_n3", "chain -1e4 -> -1 -> -0.01 driven at its fast end, unit weights",
                       unit_weights(chain, e1)}});
  }
  return family;
}

std::vector<double> stress_horizons_s() {
  return {1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0, 1e3};
}

}  // namespace qsddre::experiments
