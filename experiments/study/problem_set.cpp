#include "experiments/study/problem_set.hpp"

#include <Eigen/Eigenvalues>
#include <random>

namespace qsddre::experiments {

namespace {
riccati::DynamicProblem identity_weights(Eigen::MatrixXd A, Eigen::MatrixXd B) {
  const auto n = A.rows(), m = B.cols();
  return {std::move(A), std::move(B), Eigen::MatrixXd::Identity(n, n), Eigen::MatrixXd::Identity(m, m),
          Eigen::MatrixXd::Identity(n, n)};
}
}  // namespace

StudyProblem scalar_problem() {
  riccati::DynamicProblem p{Eigen::MatrixXd::Constant(1, 1, 0.5), Eigen::MatrixXd::Constant(1, 1, 1.0),
                            Eigen::MatrixXd::Constant(1, 1, 2.0), Eigen::MatrixXd::Constant(1, 1, 1.0),
                            Eigen::MatrixXd::Constant(1, 1, 0.3)};
  return {"scalar", "a = 0.5, b = 1, q = 2, r = 1, f = 0.3 (analytic solution)", std::move(p)};
}

StudyProblem stiff_problem() {
  Eigen::VectorXd poles(6);
  poles << -1e-3, -1e-2, -1e-1, -1e1, -1e2, -1e3;
  return {"stiff", "A = diag(-1e-3 .. -1e3): eigenvalues over 6 decades, B = Q = R = F = I",
          identity_weights(poles.asDiagonal(), Eigen::MatrixXd::Identity(6, 6))};
}

StudyProblem davison_maki_hard_problem() {
  // Unstable fast mode (+100) and slow mode (+0.01): the Hamiltonian has
  // eigenvalues near +-100 and +-sqrt(1e-4 + 1), so exp(-H tau) mixes
  // e^{100 tau} with O(1) growth and X loses all digits within a fraction of
  // a second.
  Eigen::VectorXd poles(2);
  poles << 100.0, 0.01;
  return {"davison_maki_hard", "A = diag(100, 0.01), B = Q = R = F = I: Hamiltonian eigenvalues +-100 and +-1",
          identity_weights(poles.asDiagonal(), Eigen::MatrixXd::Identity(2, 2))};
}

StudyProblem random_problem(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed + static_cast<std::uint64_t>(n));
  std::normal_distribution<double> normal(0.0, 1.0);
  const int m = std::max(1, n / 3);
  auto draw = [&](int rows, int cols) {
    Eigen::MatrixXd X(rows, cols);
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < rows; ++i) X(i, j) = normal(rng);
    return X;
  };
  // Spectrum scaled to O(1) (entries ~ N(0, 1/n)): some unstable modes, all
  // controllable generically (random B), so the pair is stabilisable.
  Eigen::MatrixXd A = draw(n, n) / std::sqrt(static_cast<double>(n));
  Eigen::MatrixXd B = draw(n, m);
  Eigen::MatrixXd C = draw(n, n) / std::sqrt(static_cast<double>(n));
  riccati::DynamicProblem p{std::move(A), std::move(B), C.transpose() * C + 1e-2 * Eigen::MatrixXd::Identity(n, n),
                            Eigen::MatrixXd::Identity(m, m), Eigen::MatrixXd::Identity(n, n)};
  return {"random_n" + std::to_string(n),
          "random A ~ N(0, 1/n), B ~ N(0, 1) with m = n/3 inputs, Q = C^T C + 0.01 I, R = I, F = I", std::move(p)};
}

}  // namespace qsddre::experiments
