#pragma once
// dst = a * b for the Riccati solvers' small matrices (no aliasing).
//
// At fixed size (6 x 6, 12 x 12) Eigen's default product goes through the
// cache-blocked GEMM kernel, which spends more on packing than on arithmetic;
// the coefficient-based lazy product is ~3x faster there (measured in the
// sign-function CARE). Dynamic sizes keep the cache-blocked kernel.
// Plain column-major 6 x 6 operands (no transpose, no block) go through the
// runtime-dispatched kernels (dense/kernels/kernel_dispatch.hpp). The AVX2 +
// FMA product forms all six columns at once by row blocks (15 ns against
// Eigen's inline 24 ns, bench_riccati_core kernels:avx2_fma/multiply-6x6
// against inline/multiply-6x6; bench/README.md, "Unrolled pivot loops and the
// Newton–Schulz phase on blocks"); the baseline set's product costs about
// what Eigen's does (26.6 against 24.5 ns in the same run). Other fixed-size
// operands keep Eigen's inline lazy product.

#include <Eigen/Core>
#include <type_traits>

#include "solvers/riccati/dense/kernels/kernel_dispatch.hpp"

namespace qsddre::riccati {

namespace detail {
/// Whether dst, a and b are all plain column-major 6 x 6 matrices: the
/// operands of the runtime-dispatched kernels (kernel_dispatch.hpp).
template <class Dst, class Lhs, class Rhs>
constexpr bool dispatched_6x6() {
  using Plain = Eigen::Matrix<double, 6, 6>;
  return std::is_same_v<Dst, Plain> && std::is_same_v<Lhs, Plain> && std::is_same_v<Rhs, Plain>;
}
}  // namespace detail

template <class Dst, class Lhs, class Rhs>
void multiply(Dst& dst, const Lhs& a, const Rhs& b) {
  if constexpr (detail::dispatched_6x6<Dst, Lhs, Rhs>())
    kernels::active_kernels().multiply_6(dst.data(), a.data(), b.data());
  else if constexpr (Dst::RowsAtCompileTime == Eigen::Dynamic)
    dst.noalias() = a * b;
  else
    dst.noalias() = a.lazyProduct(b);
}

/// dst += a * b (no aliasing), with the same choice of kernel as multiply().
template <class Dst, class Lhs, class Rhs>
void multiply_add(Dst& dst, const Lhs& a, const Rhs& b) {
  if constexpr (detail::dispatched_6x6<Dst, Lhs, Rhs>())
    kernels::active_kernels().multiply_add_6(dst.data(), a.data(), b.data());
  else if constexpr (Dst::RowsAtCompileTime == Eigen::Dynamic)
    dst.noalias() += a * b;
  else
    dst.noalias() += a.lazyProduct(b);
}

/// dst -= a * b (no aliasing), with the same choice of kernel as multiply().
template <class Dst, class Lhs, class Rhs>
void multiply_subtract(Dst& dst, const Lhs& a, const Rhs& b) {
  if constexpr (detail::dispatched_6x6<Dst, Lhs, Rhs>())
    kernels::active_kernels().multiply_subtract_6(dst.data(), a.data(), b.data());
  else if constexpr (Dst::RowsAtCompileTime == Eigen::Dynamic)
    dst.noalias() -= a * b;
  else
    dst.noalias() -= a.lazyProduct(b);
}

/// dst = t x t^T, formed as (t x) t^T through work (no aliasing among the three).
template <class Dst, class T, class X, class Work>
void congruence(Dst& dst, const T& t, const X& x, Work& work) {
  multiply(work, t, x);
  multiply(dst, work, t.transpose());
}

}  // namespace qsddre::riccati
