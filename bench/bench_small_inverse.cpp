// Part of the bench_riccati_core binary: the inverses of the sign iteration's
// Newton steps (sign_function_care.cpp), on the symmetric J H of the
// orientation subsystem at hover (fixed 12 x 12) and on random symmetric
// indefinite matrices with a small diagonal (dynamic 2n x 2n):
//   kernel/inverse/gauss-jordan/12         invert_in_place (fixed size, what the 6 x 3 solvers use)
//   kernel/inverse/bunch-kaufman/12        invert_symmetric_indefinite at fixed size
//   kernel/inverse/eigen-lu/n2:<2n>        invert_with_pivots at dynamic size (Eigen's PartialPivLU)
//   kernel/inverse/bunch-kaufman/n2:<2n>   invert_symmetric_indefinite at dynamic size (what dynamic sizes use)
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <random>
#include <string>

#include "solvers/riccati/dense/small_inverse.hpp"
#include "solvers/riccati/dense/symmetric_indefinite_inverse.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

namespace rc = qsddre::riccati;
namespace qt = qsddre::testing;
using Mat12 = Eigen::Matrix<double, 12, 12>;

Mat12 orientation_j_h() {
  const rc::SubsystemProblem p = qt::orientation_hover();
  const Eigen::Matrix<double, 6, 6> S = qt::input_weight_s(p.B, p.R);
  Mat12 JH;
  JH << -p.Q, -p.A.transpose(), -p.A, S;  // J H for H = [[A, -S], [-Q, -A^T]]
  return JH;
}

Eigen::MatrixXd random_symmetric(int n) {
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss;
  Eigen::MatrixXd Y(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= j; ++i) Y(i, j) = Y(j, i) = gauss(rng) * (i == j ? 0.01 : 1.0);
  return Y;
}

void gauss_jordan_12(benchmark::State& state) {
  const Mat12 Y = orientation_j_h();
  Mat12 X;
  for (auto _ : state) {
    X = Y;
    benchmark::DoNotOptimize(rc::invert_in_place(X));
    benchmark::DoNotOptimize(X.data());
  }
}

void bunch_kaufman_12(benchmark::State& state) {
  const Mat12 Y = orientation_j_h();
  Mat12 X;
  rc::SymmetricInverseWorkspace<12> work;
  for (auto _ : state) {
    X = Y;
    benchmark::DoNotOptimize(rc::invert_symmetric_indefinite(X, work));
    benchmark::DoNotOptimize(X.data());
  }
}

void eigen_lu_dynamic(benchmark::State& state, int n2) {
  const Eigen::MatrixXd Y = random_symmetric(n2);
  Eigen::MatrixXd X(Y.rows(), Y.cols());
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(Y.rows());
  for (auto _ : state) {
    benchmark::DoNotOptimize(rc::invert_with_pivots(Y, X, lu));
    benchmark::DoNotOptimize(X.data());
  }
}

void bunch_kaufman_dynamic(benchmark::State& state, int n2) {
  const Eigen::MatrixXd Y = random_symmetric(n2);
  Eigen::MatrixXd X(Y.rows(), Y.cols());
  rc::SymmetricInverseWorkspace<Eigen::Dynamic> work;
  for (auto _ : state) {
    X = Y;
    benchmark::DoNotOptimize(rc::invert_symmetric_indefinite(X, work));
    benchmark::DoNotOptimize(X.data());
  }
}

const bool registered = [] {
  benchmark::RegisterBenchmark("kernel/inverse/gauss-jordan/12", gauss_jordan_12);
  benchmark::RegisterBenchmark("kernel/inverse/bunch-kaufman/12", bunch_kaufman_12);
  for (const int n2 : {12, 24, 48, 96}) {
    const std::string size = "/n2:" + std::to_string(n2);
    benchmark::RegisterBenchmark(("kernel/inverse/eigen-lu" + size).c_str(), eigen_lu_dynamic, n2);
    benchmark::RegisterBenchmark(("kernel/inverse/bunch-kaufman" + size).c_str(), bunch_kaufman_dynamic, n2);
  }
  return true;
}();

}  // namespace
