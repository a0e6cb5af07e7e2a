// A measured lead, not a solver of the toolkit: both CARE roots and
// E = (X- - X+)^-1 of Eq. (22) by the structure-preserving doubling
// algorithm (SDA; Chu, Fan and Lin, Linear Algebra Appl. 396, 2005) at
// 6 x 6, against the sign function the closed-form solvers use
// (sign_function_care.hpp), on the orientation subsystem along the
// benchmark's attitude trajectory (a new problem at every call, as
// lyapunov-negative/orientation/warm in bench_riccati_core).
//
// SDA works on n x n blocks only. With the Cayley parameter gamma > 0 and
// A_g = A - gamma I, W = A_g^T + Q A_g^-1 S:
//
//     E_0 = I + 2 gamma W^-T,  G_0 = 2 gamma A_g^-1 S W^-1,  H_0 = 2 gamma W^-1 Q A_g^-1
//     E_{k+1} = E_k (I + G_k H_k)^-1 E_k
//     G_{k+1} = G_k + E_k (I + G_k H_k)^-1 G_k E_k^T
//     H_{k+1} = H_k + E_k^T (I + H_k G_k)^-1 H_k E_k,   (I + H G)^-1 = ((I + G H)^-1)^T
//
// H_k -> X+ and G_k -> Y, the stabilising root of the dual equation, whose
// inverse gives the other root: X- = -Y^-1, so E = -(I + Y X+)^-1 Y. The
// error falls like rho^(2^k), rho = max |(lambda + gamma) / (lambda - gamma)|
// over the closed-loop eigenvalues lambda of A - S X+: each step is one 6 x 6
// inverse and 7 products, where a Newton step of the sign function inverts
// the 12 x 12 Hamiltonian. Counters: steps, and the largest relative
// difference of X+, X- and E from the ordered Schur method (CareSolver, an
// independent method) over every 97th sample, for SDA and for the sign
// function. bench/README.md, "The doubling algorithm", has the figures.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/care/sign_function_care.hpp"
#include "solvers/riccati/dense/small_inverse.hpp"
#include "solvers/riccati/dense/small_product.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace rc = qsddre::riccati;

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

struct CareInput {
  Mat6 A, S, Q;
};

const std::vector<CareInput>& trajectory_samples() {
  static const std::vector<CareInput> samples = [] {
    std::vector<CareInput> out;
    for (int k = 0; k < 4000; ++k) {
      const auto p = qsddre::testing::orientation_along_trajectory(1e-3 * k);
      out.push_back({p.A, qsddre::testing::input_weight_s(p.B, p.R), p.Q});
    }
    return out;
  }();
  return samples;
}

struct RootPair {
  Mat6 stabilizing, anti_stabilizing, gap_inverse;  ///< X+, X-, E = (X- - X+)^-1
  int steps = 0;
};

// Relative change of H below which the iteration is quadratic: one more
// step reaches rounding level (1e-8 squared), as the sign iteration's rule.
constexpr double kQuadraticRegime = 1e-8;
constexpr int kMaxSteps = 20;

void doubling_step(Mat6& E, Mat6& G, Mat6& H, double* relative_change) {
  Mat6 inverse = Mat6::Identity(), e_inverse, h_e, g_et, product, next_h, next_e;
  rc::multiply_add(inverse, G, H);
  rc::invert_in_place(inverse);  // (I + G H)^-1
  rc::multiply(e_inverse, E, inverse);
  rc::multiply(h_e, H, E);
  rc::multiply(g_et, G, E.transpose());
  rc::multiply(product, inverse.transpose(), h_e);
  next_h = H;
  rc::multiply_add(next_h, E.transpose(), product);
  rc::multiply(next_e, e_inverse, E);
  rc::multiply(product, e_inverse, g_et);
  if (relative_change) *relative_change = (next_h - H).lpNorm<1>() / next_h.lpNorm<1>();
  G += product;
  G = (0.5 * (G + G.transpose())).eval();
  H = 0.5 * (next_h + next_h.transpose());
  E = next_e;
}

RootPair care_by_doubling(const CareInput& in, double gamma) {
  const Mat6 identity = Mat6::Identity();
  const Mat6 shifted = in.A - gamma * identity;  // A_g
  Mat6 shifted_inverse = shifted, q_shifted, w, w_inverse, s_w;
  rc::invert_in_place(shifted_inverse);  // A_g^-1
  rc::multiply(q_shifted, in.Q, shifted_inverse);
  w = shifted.transpose();
  rc::multiply_add(w, q_shifted, in.S);  // W = A_g^T + Q A_g^-1 S
  w_inverse = w;
  rc::invert_in_place(w_inverse);
  Mat6 E = identity + 2.0 * gamma * w_inverse.transpose(), G, H;
  rc::multiply(s_w, in.S, w_inverse);
  rc::multiply(G, shifted_inverse, s_w);
  G *= 2.0 * gamma;
  rc::multiply(H, w_inverse, q_shifted);
  H *= 2.0 * gamma;
  RootPair out;
  double change = 1.0;
  while (out.steps < kMaxSteps) {
    ++out.steps;
    doubling_step(E, G, H, &change);
    if (change <= kQuadraticRegime) break;
  }
  ++out.steps;
  doubling_step(E, G, H, nullptr);  // the step from the quadratic regime to rounding level
  out.stabilizing = H;
  out.anti_stabilizing = G;
  rc::invert_in_place(out.anti_stabilizing);
  out.anti_stabilizing = -out.anti_stabilizing;  // X- = -Y^-1
  Mat6 system = identity;
  rc::multiply_add(system, G, H);  // I + Y X+
  out.gap_inverse = -G;
  rc::solve_in_place(system, out.gap_inverse);  // E = -(I + Y X+)^-1 Y
  return out;
}

// gamma near the closed loop's eigenvalue modulus (12.7 .. 17.1 rad/s at
// hover): rho = 0.44 there; the 45-degree eigenvalues keep rho >= 0.414 for
// every real gamma, so 6 steps.
constexpr double kGamma = 15.0;

void doubling_trajectory(benchmark::State& state) {
  const auto& samples = trajectory_samples();
  std::size_t k = 0;
  long calls = 0, steps = 0;
  for (auto _ : state) {
    const RootPair roots = care_by_doubling(samples[k], kGamma);
    benchmark::DoNotOptimize(roots.gap_inverse.data());
    steps += roots.steps;
    ++calls;
    k = k + 1 < samples.size() ? k + 1 : 0;
  }
  state.counters["steps"] = static_cast<double>(steps) / static_cast<double>(calls);
}

void sign_trajectory(benchmark::State& state) {
  const auto& samples = trajectory_samples();
  rc::SignFunctionCare<6> sign;
  std::size_t k = 0;
  long calls = 0, steps = 0;
  for (auto _ : state) {
    const auto report = sign.solve(samples[k].A, samples[k].S, samples[k].Q, {});
    benchmark::DoNotOptimize(sign.stabilizing().data());
    steps += report.iterations;
    ++calls;
    k = k + 1 < samples.size() ? k + 1 : 0;
  }
  state.counters["steps"] = static_cast<double>(steps) / static_cast<double>(calls);
}

double relative_difference(const Mat6& x, const Eigen::MatrixXd& reference) {
  return (x - reference).norm() / reference.norm();
}

// Both methods against the ordered Schur method on every 97th sample.
void accuracy_against_schur(benchmark::State& state) {
  double doubling[3] = {0, 0, 0}, sign_worst[3] = {0, 0, 0};
  for (auto _ : state) {
    const auto& samples = trajectory_samples();
    for (std::size_t k = 0; k < samples.size(); k += 97) {
      const CareInput& in = samples[k];
      rc::CareSolver care(6);
      rc::CareOptions anti;
      anti.root = rc::RootSign::AntiStabilizing;
      Eigen::MatrixXd x_plus(6, 6), x_minus(6, 6);
      if (!care.solve_schur(in.A, in.S, in.Q, {}, x_plus).ok() ||
          !care.solve_schur(in.A, in.S, in.Q, anti, x_minus).ok()) {
        state.SkipWithError("the Schur reference failed on a trajectory sample");
        return;
      }
      const Eigen::MatrixXd gap_inverse = (x_minus - x_plus).inverse();
      const RootPair roots = care_by_doubling(in, kGamma);
      rc::SignFunctionCare<6> sign;
      (void)sign.solve(in.A, in.S, in.Q, {});
      const Mat6 sign_gap_inverse = -sign.inverse_root_gap();  // inverse_root_gap() is (X+ - X-)^-1
      const double d[3] = {relative_difference(roots.stabilizing, x_plus),
                           relative_difference(roots.anti_stabilizing, x_minus),
                           relative_difference(roots.gap_inverse, gap_inverse)};
      const double s[3] = {relative_difference(sign.stabilizing(), x_plus),
                           relative_difference(sign.anti_stabilizing(), x_minus),
                           relative_difference(sign_gap_inverse, gap_inverse)};
      for (int i = 0; i < 3; ++i)
        doubling[i] = std::max(doubling[i], d[i]), sign_worst[i] = std::max(sign_worst[i], s[i]);
    }
  }
  state.counters["doubling_x_plus"] = doubling[0];
  state.counters["doubling_x_minus"] = doubling[1];
  state.counters["doubling_e"] = doubling[2];
  state.counters["sign_x_plus"] = sign_worst[0];
  state.counters["sign_x_minus"] = sign_worst[1];
  state.counters["sign_e"] = sign_worst[2];
}

const bool registered = [] {
  benchmark::RegisterBenchmark("care-doubling/orientation/warm", doubling_trajectory);
  benchmark::RegisterBenchmark("care-sign/orientation/warm", sign_trajectory);
  benchmark::RegisterBenchmark("care-doubling/accuracy-against-schur", accuracy_against_schur)->Iterations(1);
  return true;
}();

}  // namespace
