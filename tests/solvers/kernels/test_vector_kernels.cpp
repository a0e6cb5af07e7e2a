// The two kernel sets of solvers/riccati/dense/kernels (baseline and
// AVX2 + FMA, chosen at run time) give the same results to rounding: the same
// pivots, determinant and singularity verdicts, inverses and solves within the
// backward-error bound of either, products (and the chord step's packed
// product) within the classical error bound against a long-double
// reference, and the same finite-horizon gains on the
// quadrotor's subsystems. Also the QSDDRE_KERNELS override's bad input.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "solvers/riccati/dense/kernels/kernel_dispatch.hpp"
#include "solvers/riccati/dense/small_inverse.hpp"
#include "solvers/riccati/dense/small_product.hpp"
#include "solvers/riccati/solver_registry.hpp"
#include "tests/support/quadrotor_problems.hpp"
#include "tests/support/random_matrices.hpp"

namespace {

namespace k = qsddre::riccati::kernels;
namespace qr = qsddre::riccati;
constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;

// Every test leaves the automatic choice behind it.
class VectorKernels : public ::testing::Test {
 protected:
  void TearDown() override { k::set_kernel_set(k::best_kernel_set()); }
};

using qsddre::testing::random_matrix_with_spread;

// The raw kernel of one set on a copy of a (row-major inversion).
template <int N>
struct RawInversion {
  Eigen::Matrix<double, N, N, Eigen::RowMajor> inverse;
  double pivots[N];
  int count;
};
template <int N>
RawInversion<N> raw_invert(k::KernelSet set, const Eigen::Matrix<double, N, N>& a) {
  k::set_kernel_set(set);
  RawInversion<N> out{a, {}, 0};
  if constexpr (N == 6)
    out.count = k::active_kernels().invert_row_major_6(out.inverse.data(), out.pivots);
  else if constexpr (N == 12)
    out.count = k::active_kernels().invert_row_major_12(out.inverse.data(), out.pivots);
  else
    out.count = k::active_kernels().invert_row_major_24(out.inverse.data(), out.pivots);
  return out;
}

// Both sets against each other and against Eigen's LU (an independent
// implementation): pivots, count, inverse.
template <int N>
void expect_same_inversion(const Eigen::Matrix<double, N, N>& a, const std::string& label) {
  const Eigen::PartialPivLU<Eigen::Matrix<double, N, N>> lu(a);
  const Eigen::Matrix<double, N, N> reference = lu.inverse();
  const double condition = a.norm() * reference.norm();
  // Each result is backward stable, hence within ~n u cond(A) of A^-1 (and of
  // each other); 100 covers the constant of the bound (Higham, section 14.3).
  const double tolerance = 1e2 * N * kUnitRoundoff * condition;
  const auto baseline = raw_invert<N>(k::KernelSet::Baseline, a);
  ASSERT_EQ(baseline.count, N) << label;
  for (k::KernelSet set : k::supported_kernel_sets()) {
    const auto other = raw_invert<N>(set, a);
    const std::string where = label + " (" + std::string(k::to_string(set)) + ")";
    ASSERT_EQ(other.count, N) << where;
    for (int i = 0; i < N; ++i) {
      // Pivots are Schur-complement entries: the same pivot rows give the same
      // values to n u cond(A) relative; a different pivot row would differ by O(1).
      EXPECT_NEAR(other.pivots[i], baseline.pivots[i], tolerance * std::abs(baseline.pivots[i])) << where;
      EXPECT_NEAR(std::abs(other.pivots[i]), std::abs(lu.matrixLU()(i, i)), tolerance * std::abs(baseline.pivots[i]))
          << where;
    }
    EXPECT_LE((Eigen::Matrix<double, N, N>(other.inverse) - reference).norm(), tolerance * reference.norm()) << where;
    EXPECT_LE((Eigen::Matrix<double, N, N>(other.inverse) - Eigen::Matrix<double, N, N>(baseline.inverse)).norm(),
              tolerance * reference.norm())
        << where;
  }
}

TEST_F(VectorKernels, ThisX86MachineRunsBothSets) {
#if defined(__x86_64__)
  __builtin_cpu_init();
  const bool cpu = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  // Otherwise every comparison below would compare the baseline with itself.
  EXPECT_EQ(k::kernel_set_supported(k::KernelSet::Avx2Fma), cpu);
  EXPECT_EQ(k::best_kernel_set(), cpu ? k::KernelSet::Avx2Fma : k::KernelSet::Baseline);
  if (!cpu) GTEST_SKIP() << "this CPU has no AVX2 + FMA: only the baseline set is tested";
  EXPECT_EQ(k::supported_kernel_sets().size(), 2u);
#else
  EXPECT_EQ(k::supported_kernel_sets().size(), 1u);
#endif
}

TEST_F(VectorKernels, InversesAgreeOnRandomMatrices) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    for (double decades : {0.0, 4.0, 8.0}) {
      const std::string label = "trial " + std::to_string(trial) + ", cond 1e" + std::to_string(decades);
      expect_same_inversion<6>(random_matrix_with_spread<6>(rng, decades), "6x6 " + label);
      expect_same_inversion<12>(random_matrix_with_spread<12>(rng, decades), "12x12 " + label);
      expect_same_inversion<24>(random_matrix_with_spread<24>(rng, decades), "24x24 " + label);
    }
  }
}

// The sign iteration's first matrix on the quadrotor: H = [[A, -S], [-Q, -A^T]]
// of the translation subsystem and of orientation problems along a manoeuvre.
TEST_F(VectorKernels, InversesAgreeOnQuadrotorHamiltonians) {
  std::vector<qr::SubsystemProblem> problems{qsddre::testing::translation_problem()};
  for (double t_s = 0.0; t_s < 5.0; t_s += 0.7) problems.push_back(qsddre::testing::orientation_along_trajectory(t_s));
  for (std::size_t p = 0; p < problems.size(); ++p) {
    const auto& problem = problems[p];
    const Eigen::Matrix<double, 6, 6> S = problem.B * problem.R.llt().solve(problem.B.transpose());
    Eigen::Matrix<double, 12, 12> H;
    H << problem.A, -S, -problem.Q, -problem.A.transpose();
    expect_same_inversion<12>(H, "Hamiltonian " + std::to_string(p));
    // Two 6 x 6 blocks of it: Q + S (positive definite) and A - S - Q.
    expect_same_inversion<6>(Eigen::Matrix<double, 6, 6>(problem.Q + S), "Q + S " + std::to_string(p));
    expect_same_inversion<6>(Eigen::Matrix<double, 6, 6>(problem.A - S - problem.Q), "A - S - Q " + std::to_string(p));
  }
}

// The report callers use (small_inverse.hpp): log|det|, pivot ratio and the
// singular verdict agree between the sets.
TEST_F(VectorKernels, ReportsAgree) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Matrix<double, 12, 12> a = random_matrix_with_spread<12>(rng, 6.0);
    k::set_kernel_set(k::KernelSet::Baseline);
    Eigen::Matrix<double, 12, 12> inverse = a;
    const auto baseline = qr::invert_in_place(inverse);
    for (k::KernelSet set : k::supported_kernel_sets()) {
      k::set_kernel_set(set);
      inverse = a;
      const auto other = qr::invert_in_place(inverse);
      EXPECT_EQ(other.singular, baseline.singular);
      // A sum of 12 logs of pivots each within 12 * 100 u cond relative (see above).
      EXPECT_NEAR(other.log_abs_determinant, baseline.log_abs_determinant, 12 * 1e2 * 12 * kUnitRoundoff * 1e6);
      EXPECT_NEAR(other.pivot_ratio(), baseline.pivot_ratio(), 1e2 * 12 * kUnitRoundoff * 1e6 * baseline.pivot_ratio());
    }
  }
}

// A zero pivot (a zero column), a NaN and an infinity stop both sets at the
// same pivot with the same verdict.
TEST_F(VectorKernels, SingularAndNonFiniteInputsStopAtTheSamePivot) {
  std::mt19937 rng(3);
  Eigen::Matrix<double, 12, 12> zero_column = random_matrix_with_spread<12>(rng, 0.0);
  zero_column.col(4).setZero();
  Eigen::Matrix<double, 12, 12> with_nan = random_matrix_with_spread<12>(rng, 0.0);
  with_nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix<double, 12, 12> with_infinity = random_matrix_with_spread<12>(rng, 0.0);
  with_infinity(7, 2) = std::numeric_limits<double>::infinity();
  for (const auto* a : {&zero_column, &with_nan, &with_infinity}) {
    const auto baseline = raw_invert<12>(k::KernelSet::Baseline, *a);
    EXPECT_LT(baseline.count, 12);
    for (k::KernelSet set : k::supported_kernel_sets()) {
      const auto other = raw_invert<12>(set, *a);
      EXPECT_EQ(other.count, baseline.count) << k::to_string(set);
      k::set_kernel_set(set);
      Eigen::Matrix<double, 12, 12> inverse = *a;
      EXPECT_TRUE(qr::invert_in_place(inverse).singular) << k::to_string(set);
    }
  }
  EXPECT_EQ(raw_invert<12>(k::KernelSet::Baseline, zero_column).count, 4);  // columns 0-3 are generic
}

// b <- a^-1 b (the exponential's Pade denominator) against Eigen's LU solve.
TEST_F(VectorKernels, SolvesAgree) {
  std::mt19937 rng(11);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, 6, 6> a = random_matrix_with_spread<6>(rng, 6.0);
    Eigen::Matrix<double, 6, 6> b;
    for (double& x : b.reshaped()) x = gauss(rng);
    const Eigen::Matrix<double, 6, 6> reference = a.partialPivLu().solve(b);
    // Backward stable solves: forward error ~ n u cond(A) relative (Higham, section 9.4).
    const double tolerance = 1e2 * 6 * kUnitRoundoff * a.norm() * a.inverse().norm();
    for (k::KernelSet set : k::supported_kernel_sets()) {
      k::set_kernel_set(set);
      Eigen::Matrix<double, 6, 6> work = a, x = b;
      ASSERT_FALSE(qr::solve_in_place(work, x).singular);
      EXPECT_LE((x - reference).norm(), tolerance * reference.norm()) << k::to_string(set) << " trial " << trial;
    }
  }
}

// dst (+|-)= a b against a long-double reference, within the classical bound
// |fl(dst + a b) - (dst + a b)| <= gamma_{n+1} (|dst| + |a| |b|) entrywise
// (Higham, Eq. (3.13)), gamma_k = k u / (1 - k u): fused or not, every set
// must meet it.
TEST_F(VectorKernels, ProductsMeetTheErrorBound) {
  std::mt19937 rng(23);
  std::normal_distribution<double> gauss;
  using Mat = Eigen::Matrix<double, 6, 6>;
  const double gamma = 7 * kUnitRoundoff / (1 - 7 * kUnitRoundoff);
  for (int trial = 0; trial < 50; ++trial) {
    Mat a, b, c;
    for (Mat* m : {&a, &b, &c})
      for (double& x : m->reshaped()) x = gauss(rng) * std::pow(10.0, gauss(rng));
    const Eigen::Matrix<long double, 6, 6> product = a.cast<long double>() * b.cast<long double>();
    const Mat bound_set = gamma * (a.cwiseAbs() * b.cwiseAbs());
    const Mat bound_accumulate = gamma * (c.cwiseAbs() + a.cwiseAbs() * b.cwiseAbs());
    for (k::KernelSet set : k::supported_kernel_sets()) {
      k::set_kernel_set(set);
      const k::KernelTable& kernels = k::active_kernels();
      Mat dst;
      kernels.multiply_6(dst.data(), a.data(), b.data());
      EXPECT_TRUE(((dst.cast<long double>() - product).cwiseAbs().cast<double>().array() <= bound_set.array()).all())
          << k::to_string(set);
      dst = c;
      kernels.multiply_add_6(dst.data(), a.data(), b.data());
      EXPECT_TRUE(((dst.cast<long double>() - (c.cast<long double>() + product)).cwiseAbs().cast<double>().array() <=
                   bound_accumulate.array())
                      .all())
          << k::to_string(set);
      dst = c;
      kernels.multiply_subtract_6(dst.data(), a.data(), b.data());
      EXPECT_TRUE(((dst.cast<long double>() - (c.cast<long double>() - product)).cwiseAbs().cast<double>().array() <=
                   bound_accumulate.array())
                      .all())
          << k::to_string(set);
    }
  }
}

// One chord step (chord_care_roots.hpp): step = -unpack(L^-1 pack(R)) on
// symmetric 6 x 6 matrices, the upper triangle packed column by column.
// Each set within the classical bound gamma_21 |L^-1| |pack(R)| of a
// long-double reference, and the step exactly symmetric.
TEST_F(VectorKernels, SymmetricOperatorStepsMeetTheErrorBound) {
  std::mt19937 rng(41);
  std::normal_distribution<double> gauss;
  using Mat = Eigen::Matrix<double, 6, 6>;
  const double gamma = 21 * kUnitRoundoff / (1 - 21 * kUnitRoundoff);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix<double, 24, 21> inverse_operator = Eigen::Matrix<double, 24, 21>::Zero();
    for (double& x : inverse_operator.topRows<21>().reshaped()) x = gauss(rng) * std::pow(10.0, gauss(rng));
    Mat residual;
    for (double& x : residual.reshaped()) x = gauss(rng);
    residual = (residual + residual.transpose()).eval();
    Eigen::Matrix<double, 21, 1> packed;
    for (int j = 0, c = 0; j < 6; ++j)
      for (int i = 0; i <= j; ++i) packed(c++) = residual(i, j);
    const Eigen::Matrix<long double, 21, 1> exact =
        -(inverse_operator.topRows<21>().cast<long double>() * packed.cast<long double>());
    const Eigen::Matrix<double, 21, 1> bound = gamma * (inverse_operator.topRows<21>().cwiseAbs() * packed.cwiseAbs());
    for (k::KernelSet set : k::supported_kernel_sets()) {
      k::set_kernel_set(set);
      Mat step;
      k::active_kernels().apply_symmetric_operator_6(step.data(), inverse_operator.data(), residual.data());
      EXPECT_TRUE(step == step.transpose()) << k::to_string(set);
      for (int j = 0, c = 0; j < 6; ++j)
        for (int i = 0; i <= j; ++i, ++c)
          EXPECT_LE(std::abs(static_cast<long double>(step(i, j)) - exact(c)), bound(c))
              << k::to_string(set) << " entry (" << i << ", " << j << ")";
    }
  }
}

// small_product.hpp routes plain 6 x 6 operands through the active set (bit
// for bit its kernel's result), and computes every other shape (a transposed
// operand, 12 x 12) within the same classical bound as the kernels.
TEST_F(VectorKernels, SmallProductsUseTheActiveSetForPlain6x6Operands) {
  std::mt19937 rng(31);
  std::normal_distribution<double> gauss;
  using Mat = Eigen::Matrix<double, 6, 6>;
  Mat a, b, c;
  for (Mat* m : {&a, &b, &c})
    for (double& x : m->reshaped()) x = gauss(rng);
  const auto same_bits = [](const Mat& x, const Mat& y) {
    return std::memcmp(x.data(), y.data(), sizeof(double) * 36) == 0;
  };
  for (k::KernelSet set : k::supported_kernel_sets()) {
    k::set_kernel_set(set);
    const k::KernelTable& kernels = k::active_kernels();
    Mat expected, dst;
    kernels.multiply_6(expected.data(), a.data(), b.data());
    qr::multiply(dst, a, b);
    EXPECT_TRUE(same_bits(dst, expected)) << k::to_string(set);
    expected = dst = c;
    kernels.multiply_add_6(expected.data(), a.data(), b.data());
    qr::multiply_add(dst, a, b);
    EXPECT_TRUE(same_bits(dst, expected)) << k::to_string(set);
    expected = dst = c;
    kernels.multiply_subtract_6(expected.data(), a.data(), b.data());
    qr::multiply_subtract(dst, a, b);
    EXPECT_TRUE(same_bits(dst, expected)) << k::to_string(set);
    // Not a plain operand: Eigen's product. It and the reference are each within
    // gamma_7 (|a^T| |b|) of the exact product, so within twice that of each other.
    const double gamma = 7 * kUnitRoundoff / (1 - 7 * kUnitRoundoff);
    qr::multiply(dst, a.transpose(), b);
    EXPECT_TRUE(
        ((dst - a.transpose() * b).cwiseAbs().array() <= 2 * gamma * (a.transpose().cwiseAbs() * b.cwiseAbs()).array())
            .all())
        << k::to_string(set);
  }
}

// The whole step the kernels serve: lyapunov-negative's gain K on the
// quadrotor's subsystems, with each set. The sets may differ only by what the
// solver itself owns up to: its error estimate (of each answer) plus rounding.
TEST_F(VectorKernels, FiniteHorizonGainsAgreeOnTheQuadrotor) {
  std::vector<qr::SubsystemProblem> problems{qsddre::testing::translation_problem()};
  for (double t_s = 0.0; t_s < 5.0; t_s += 0.5) problems.push_back(qsddre::testing::orientation_along_trajectory(t_s));
  for (double horizon_s : {0.05, 1.0, 5.0}) {
    for (std::size_t p = 0; p < problems.size(); ++p) {
      std::vector<qr::RiccatiResult<6>> results;
      for (k::KernelSet set : k::supported_kernel_sets()) {
        k::set_kernel_set(set);
        auto solver = qr::riccati_solver_registry().create<qr::SubsystemRiccatiSolver>("lyapunov-negative");
        results.push_back(solver->solve(problems[p], horizon_s));
      }
      for (std::size_t s = 1; s < results.size(); ++s) {
        const std::string where = "problem " + std::to_string(p) + ", tau " + std::to_string(horizon_s);
        ASSERT_EQ(results[s].status, results[0].status) << where;
        ASSERT_TRUE(results[0].ok()) << where << ": " << results[0].message;
        const double estimates = results[0].diagnostics.error_estimate + results[s].diagnostics.error_estimate;
        ASSERT_TRUE(std::isfinite(estimates)) << where;
        // Each answer is within its estimate (relative to ||K||) of the
        // true K, so the two within the sum; 1e3 u for the rounding of the
        // comparison itself (a few dozen flops per entry).
        EXPECT_LE((results[s].K - results[0].K).norm(), (estimates + 1e3 * kUnitRoundoff) * results[0].K.norm())
            << where;
      }
    }
  }
}

TEST_F(VectorKernels, UnknownOverrideNamesTheValidChoices) {
  try {
    (void)k::parse_kernel_set("avx512");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("QSDDRE_KERNELS=avx512"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("valid choices: auto, baseline, avx2_fma"), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(k::parse_kernel_set("baseline"), k::KernelSet::Baseline);
  EXPECT_EQ(k::parse_kernel_set("auto"), k::best_kernel_set());
}

TEST(VectorKernelsDeathTest, UnknownEnvironmentValueExitsWithStatus2) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setenv("QSDDRE_KERNELS", "sse9", 1);
        (void)k::kernel_set_from_environment();
      },
      ::testing::ExitedWithCode(2), "QSDDRE_KERNELS=sse9: unknown kernel set; valid choices: auto, baseline, avx2_fma");
}

}  // namespace
