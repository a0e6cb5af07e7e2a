// The fixed-size matrix exponential (solvers/riccati/exponential/matrix_exponential.cpp,
// Higham 2005 scaling and squaring on the small fixed-size kernels) against
// Eigen's MatrixFunctions exp() on the same inputs, in one run:
//   matrix-exponential/<n>x<n>/<input>/ours    matrix_exponential<n>(A, 1, E)
//   matrix-exponential/<n>x<n>/<input>/eigen   E = A.exp() (what the wrapper called before)
// Inputs: Gaussian matrices scaled to ||A||_1 = norm (one per Pade degree
// m = 3, 5, 7, 9, 13 and then 4 and 8 squarings), and -T tau with T the real
// Schur form of the quadrotor orientation closed loop at hover, the matrix the
// closed-form solver exponentiates (tau = 1 s and 5 s, the same-problem
// benchmark's range). Counters: degree m and squarings s of ours.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <limits>
#include <random>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/exponential/matrix_exponential.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

namespace rc = qsddre::riccati;

template <int N>
using Square = Eigen::Matrix<double, N, N>;

template <int N>
Square<N> random_with_norm(double norm_1) {
  std::mt19937 rng(1234u + static_cast<unsigned>(N));
  std::normal_distribution<double> gauss;
  Square<N> A;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) A(i, j) = gauss(rng);
  return A * (norm_1 / A.cwiseAbs().colwise().sum().maxCoeff());
}

Square<6> orientation_schur_exponent(double tau_s) {
  const auto p = qsddre::testing::orientation_hover();
  const Eigen::MatrixXd S = p.B * p.R.inverse() * p.B.transpose();
  rc::CareSolver care(6);
  Eigen::MatrixXd X(6, 6);
  (void)care.solve_schur(p.A, S, p.Q, {}, X);
  const Square<6> closed_loop = p.A - S * X;
  return -tau_s * Eigen::RealSchur<Square<6>>(closed_loop).matrixT();
}

template <int N>
void ours(benchmark::State& state, Square<N> A) {
  Square<N> E;
  rc::ExponentialReport report;
  for (auto _ : state) {
    benchmark::DoNotOptimize(A.data());
    report = rc::matrix_exponential<N>(A, 1.0, E, std::numeric_limits<double>::infinity());
    benchmark::DoNotOptimize(E.data());
  }
  state.counters["m"] = report.pade_degree;
  state.counters["s"] = report.squarings;
  if (!report.ok()) state.SkipWithError(report.message.c_str());
}

template <int N>
void eigen(benchmark::State& state, Square<N> A) {
  Square<N> E;
  for (auto _ : state) {
    benchmark::DoNotOptimize(A.data());
    E = A.exp();
    benchmark::DoNotOptimize(E.data());
  }
}

template <int N>
void register_pair(const std::string& input, const Square<N>& A) {
  const std::string prefix = "matrix-exponential/" + std::to_string(N) + "x" + std::to_string(N) + "/" + input;
  benchmark::RegisterBenchmark((prefix + "/ours").c_str(), ours<N>, A);
  benchmark::RegisterBenchmark((prefix + "/eigen").c_str(), eigen<N>, A);
}

const bool registered = [] {
  for (const char* norm : {"0.01", "0.2", "0.9", "2", "5", "50", "1000"})
    register_pair<6>(std::string("norm:") + norm, random_with_norm<6>(std::stod(norm)));
  register_pair<6>("orientation-schur/tau:1", orientation_schur_exponent(1.0));
  register_pair<6>("orientation-schur/tau:5", orientation_schur_exponent(5.0));
  for (const char* norm : {"0.2", "5", "50"})
    register_pair<12>(std::string("norm:") + norm, random_with_norm<12>(std::stod(norm)));
  return true;
}();

}  // namespace
