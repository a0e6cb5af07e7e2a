#pragma once
// Random fixed-size test matrices with a chosen conditioning.
#include <Eigen/Dense>
#include <cmath>
#include <random>

namespace qsddre::testing {

/// A = Q1 diag(sigma) Q2 with Q1, Q2 random orthogonal (Householder QR of
/// Gaussian matrices) and sigma_i = 10^(-decades i / (N - 1)): singular values
/// spread over `decades`, so cond_2(A) = 10^decades and |det A| = prod sigma_i
/// exactly. sigma is returned through `singular_values` when it is given.
template <int N>
Eigen::Matrix<double, N, N> random_matrix_with_spread(std::mt19937& rng, double decades,
                                                      Eigen::Matrix<double, N, 1>* singular_values = nullptr) {
  std::normal_distribution<double> gauss;
  using Mat = Eigen::Matrix<double, N, N>;
  Mat U, V;
  for (auto* m : {&U, &V})
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i) (*m)(i, j) = gauss(rng);
  const Mat Q1 = Eigen::HouseholderQR<Mat>(U).householderQ();
  const Mat Q2 = Eigen::HouseholderQR<Mat>(V).householderQ();
  Eigen::Matrix<double, N, 1> sigma;
  for (int i = 0; i < N; ++i) sigma(i) = std::pow(10.0, -decades * i / (N - 1));
  if (singular_values != nullptr) *singular_values = sigma;
  return Q1 * sigma.asDiagonal() * Q2;
}

}  // namespace qsddre::testing
