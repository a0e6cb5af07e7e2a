#pragma once
// dst = a * b for the Riccati solvers' small matrices (no aliasing).
//
// At fixed size (6 x 6, 12 x 12) Eigen's default product goes through the
// cache-blocked GEMM kernel, which spends more on packing than on arithmetic;
// the coefficient-based lazy product is ~3x faster there (measured in the
// sign-function CARE). Dynamic sizes keep the cache-blocked kernel.
// The runtime-dispatched 6 x 6 product (dense/kernels/kernel_dispatch.hpp) is
// not used here: its indirect call costs what AVX2 saves at this size
// (bench_riccati_core kernels:<set>/multiply-6x6 against inline/multiply-6x6:
// 21.2 ns AVX2 + FMA, 22.4 ns baseline, 21.0 ns inline; bench/README.md).

#include <Eigen/Core>

namespace qsddre::riccati {

template <class Dst, class Lhs, class Rhs>
void multiply(Dst& dst, const Lhs& a, const Rhs& b) {
  if constexpr (Dst::RowsAtCompileTime == Eigen::Dynamic)
    dst.noalias() = a * b;
  else
    dst.noalias() = a.lazyProduct(b);
}

/// dst += a * b (no aliasing), with the same choice of kernel as multiply().
template <class Dst, class Lhs, class Rhs>
void multiply_add(Dst& dst, const Lhs& a, const Rhs& b) {
  if constexpr (Dst::RowsAtCompileTime == Eigen::Dynamic)
    dst.noalias() += a * b;
  else
    dst.noalias() += a.lazyProduct(b);
}

/// dst -= a * b (no aliasing), with the same choice of kernel as multiply().
template <class Dst, class Lhs, class Rhs>
void multiply_subtract(Dst& dst, const Lhs& a, const Rhs& b) {
  if constexpr (Dst::RowsAtCompileTime == Eigen::Dynamic)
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
