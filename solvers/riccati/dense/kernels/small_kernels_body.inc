// The small fixed-size kernels of the per-step hot path on raw storage: one
// source body, compiled once per instruction set (kernels_baseline.cpp,
// kernels_avx2_fma.cpp, each inside its own namespace) and, for the fixed
// sizes that have no entry point, inline by small_inverse.hpp.
//
// Rules that keep the AVX2 object from leaking into baseline code (the ABI
// note in docs/architecture.md, section "Vector kernels"): no #include here,
// no Eigen, no standard-library call (only compiler builtins), every helper
// in an unnamed namespace (internal linkage: no weak or COMDAT symbol another
// object could resolve to), entry points only in the includer's namespace.
//
// The arithmetic is that of the Eigen versions these replaced (same pivots,
// same order of updates), except that the inverse's pivot row is scaled by
// the reciprocal of the pivot, as LAPACK's dgetf2 does, instead of divided
// by it: one division per pivot instead of one per entry (at most one more
// rounding per entry of that row). bench_riccati_core, the same pinned
// run: kernels:avx2_fma/invert-12x12 0.90 of the division form (a vector
// division per 4 entries was the AVX2 loop's bottleneck), the baseline's
// 1.02 (SSE2 hides its divisions). A pivot below DBL_MIN, whose reciprocal
// would overflow, is still divided by. The AVX2 + FMA build differs from the baseline only
// where a multiply-add is fused.

namespace {

// PivotRecord's test (small_inverse.hpp): a zero, infinite or NaN pivot stops
// the elimination. NaN fails both comparisons.
inline bool usable_pivot(double pivot) {
  const double magnitude = __builtin_fabs(pivot);
  return magnitude > 0.0 && magnitude <= 1.7976931348623157e308;
}

inline void swap_entries(double& x, double& y) {
  const double t = x;
  x = y;
  y = t;
}

// The first row i >= k of largest |column(i)| (partial pivoting; the first
// of equal candidates, as Eigen's maxCoeff); entry(i) reads column k's row i.
template <int kN, int kRowStride, int kColumnStride>
inline int pivot_row_index(const double* a, int k) {
  int p = k;
  double largest = __builtin_fabs(a[k * kRowStride + k * kColumnStride]);
  for (int i = k + 1; i < kN; ++i) {
    const double candidate = __builtin_fabs(a[i * kRowStride + k * kColumnStride]);
    if (candidate > largest) {
      largest = candidate;
      p = i;
    }
  }
  return p;
}

// GCC / Clang vector extensions: kWidth doubles per vector, 4 where the
// includer is compiled for AVX (kernels_avx2_fma.cpp), else 2 (SSE2). Loads
// and stores go through __builtin_memcpy (no alignment assumed), vectors
// never cross a function boundary by value (no -Wpsabi: an AVX vector
// argument would change the calling convention in the baseline object).
#if defined(__AVX__)
constexpr int kWidth = 4;
#else
constexpr int kWidth = 2;
#endif
template <int kLanes>
struct VectorOf;
template <>
struct VectorOf<2> {
  typedef double type __attribute__((vector_size(16)));
};
#if defined(__AVX__)
template <>
struct VectorOf<4> {
  typedef double type __attribute__((vector_size(32)));
};
#endif
template <class V>
inline void load(V& v, const double* p) {
  __builtin_memcpy(&v, p, sizeof v);
}
template <class V>
inline void store(double* p, const V& v) {
  __builtin_memcpy(p, &v, sizeof v);
}
// The widest vector that divides a row of kN entries: kWidth, else 2 (a 6-entry
// row under AVX is 3 two-lane vectors), else 1 (entry by entry).
template <int kN>
constexpr int row_vector_width() {
  return kN % kWidth == 0 ? kWidth : (kN % 2 == 0 ? 2 : 1);
}

// Rows x and y of kN entries exchanged, by whole vectors where kWidthHere > 1
// (they are read as vectors next: see invert_row_major).
template <int kN, int kWidthHere>
inline void swap_rows(double* x, double* y) {
  if constexpr (kWidthHere > 1) {
    using Vector = typename VectorOf<kWidthHere>::type;
    for (int c = 0; c < kN / kWidthHere; ++c) {
      Vector u, v;
      load(u, x + c * kWidthHere);
      load(v, y + c * kWidthHere);
      store(x + c * kWidthHere, v);
      store(y + c * kWidthHere, u);
    }
  } else {
    for (int j = 0; j < kN; ++j) swap_entries(x[j], y[j]);
  }
}

// Whether invert_row_major eliminates by the unrolled steps below (AVX
// builds) or by the loop (SSE2: the unrolled form ran 1.08x (6 x 6) and 1.17x
// (12 x 12) the loop's time there; under AVX2 0.58x and 0.87x).
#if defined(__AVX__)
constexpr bool kUnrolledPivots = true;
#else
constexpr bool kUnrolledPivots = false;
#endif

// Pivot k of the vector form of invert_row_major, then (recursively) pivots
// k + 1 .. kN - 1: k is a compile-time constant, so column k + 1 is taken out
// of the updated vectors by a fixed lane (column[i] = a(i, k) on entry)
// instead of being read back from the rows just stored, which the store
// buffer cannot forward to a scalar load without a stall. Its loops are
// unrolled by pragma: GCC 12 at -O3 left them rolled from about the fifth
// pivot on, with q[] and lane[] on the stack, and every pivot-row vector
// stored as two 16-byte halves and reloaded whole (a failed store
// forwarding). Unrolled, the 12 x 12 inverse alone ran 0.66x the time
// (scratch timing of the kernel on 64 random matrices; bench/README.md,
// "Unrolled pivot loops and the Newton–Schulz phase on blocks").
template <int kN, int kLanes, int k>
int gauss_jordan_vector_step(double* a, double* pivots, int* row_of_pivot, double* column) {
  using Vector = typename VectorOf<kLanes>::type;
  constexpr int kVectors = kN / kLanes;
  constexpr int kNext = k + 1 < kN ? k + 1 : k;  // column read for the next pivot
  constexpr int kNextVector = kNext / kLanes, kNextLane = kNext % kLanes;
  const int p = pivot_row_index<kN, 1, 0>(column, k);  // on the column copy
  row_of_pivot[k] = p;
  if (p != k) {
    swap_rows<kN, kLanes>(a + k * kN, a + p * kN);
    swap_entries(column[k], column[p]);
  }
  const double pivot = column[k];
  pivots[k] = pivot;
  if (!usable_pivot(pivot)) return k;
  const double inverse_pivot = 1.0 / pivot;
  const bool scale_by_reciprocal = __builtin_fabs(pivot) >= 2.2250738585072014e-308;  // DBL_MIN
  double* pivot_row = a + k * kN;
  Vector q[kVectors], lane[kVectors];
  _Pragma("GCC unroll 16") for (int c = 0; c < kVectors; ++c)
    for (int l = 0; l < kLanes; ++l) lane[c][l] = c * kLanes + l;
  const double column_index = k;
  _Pragma("GCC unroll 16") for (int c = 0; c < kVectors; ++c) {
    load(q[c], pivot_row + c * kLanes);
    q[c] = scale_by_reciprocal ? q[c] * inverse_pivot : q[c] / pivot;
    q[c] = lane[c] == column_index ? Vector{} + inverse_pivot : q[c];
  }
  double next_column[kN];
  _Pragma("GCC unroll 16") for (int i = 0; i < kN; ++i) {
    if (i == k) continue;
    double* row = a + i * kN;
    const double multiplier = column[i];
    const Vector entry_k = Vector{} - multiplier * inverse_pivot;
    _Pragma("GCC unroll 16") for (int c = 0; c < kVectors; ++c) {
      Vector updated;
      load(updated, row + c * kLanes);
      updated -= multiplier * q[c];
      updated = lane[c] == column_index ? entry_k : updated;
      store(row + c * kLanes, updated);
      if (c == kNextVector) next_column[i] = updated[kNextLane];
    }
  }
  _Pragma("GCC unroll 16") for (int c = 0; c < kVectors; ++c) store(pivot_row + c * kLanes, q[c]);
  if constexpr (k + 1 < kN) {
    next_column[k] = q[kNextVector][kNextLane];
    return gauss_jordan_vector_step<kN, kLanes, k + 1>(a, pivots, row_of_pivot, next_column);
  } else {
    return kN;
  }
}

// a <- a^-1 for a row-major kN x kN a by Gauss–Jordan with partial (row)
// pivoting. pivots[k] receives the k-th pivot (that of LU with partial
// pivoting). Returns kN, or the index k of the first unusable pivot (a is then
// partly overwritten).
//
// Per pivot k: row k becomes q = row_k / pivot with q_k = 1 / pivot (the
// pivot row of the inverse), and every other row i loses m_i q, m_i = a(i, k),
// its entry k becoming -m_i / pivot (column k turns into the k-th column of
// the inverse). Whole vectors only (entry k by a lane mask, not a scalar
// store): a vector load of memory just written by scalar stores cannot be
// forwarded from the store buffer and stalls (~12 cycles a row, measured:
// the scalar form ran 1.6x slower under AVX2). Each entry gets the
// operations of the scalar form in the same order, so the results are the
// same to the bit.
// kUnrolled: the unrolled pivot steps where the build has them (6 x 6,
// 12 x 12); the vector loop for larger orders, whose unrolled code would be
// tens of kilobytes (24 x 24: the chord's Lyapunov operator).
template <int kN, bool kUnrolled = kUnrolledPivots>
int invert_row_major(double* a, double* pivots) {
  constexpr int kLanes = row_vector_width<kN>();
  int row_of_pivot[kN];
  if constexpr (kLanes > 1 && kUnrolled) {
    double column[kN];
    for (int i = 0; i < kN; ++i) column[i] = a[i * kN];
    const int count = gauss_jordan_vector_step<kN, kLanes, 0>(a, pivots, row_of_pivot, column);
    if (count < kN) return count;
  } else {
    for (int k = 0; k < kN; ++k) {
      const int p = pivot_row_index<kN, kN, 1>(a, k);
      row_of_pivot[k] = p;
      if (p != k) swap_rows<kN, kLanes>(a + k * kN, a + p * kN);
      const double pivot = a[k * kN + k];
      pivots[k] = pivot;
      if (!usable_pivot(pivot)) return k;
      const double inverse_pivot = 1.0 / pivot;
      const bool scale_by_reciprocal = __builtin_fabs(pivot) >= 2.2250738585072014e-308;  // DBL_MIN
      double* pivot_row = a + k * kN;
      if constexpr (kLanes > 1) {
        using Vector = typename VectorOf<kLanes>::type;
        constexpr int kVectors = kN / kLanes;
        Vector q[kVectors], lane[kVectors];
        for (int c = 0; c < kVectors; ++c)
          for (int l = 0; l < kLanes; ++l) lane[c][l] = c * kLanes + l;
        const double column_index = k;
        for (int c = 0; c < kVectors; ++c) {
          load(q[c], pivot_row + c * kLanes);
          q[c] = scale_by_reciprocal ? q[c] * inverse_pivot : q[c] / pivot;
          q[c] = lane[c] == column_index ? Vector{} + inverse_pivot : q[c];
        }
        for (int i = 0; i < kN; ++i) {
          if (i == k) continue;
          double* row = a + i * kN;
          const double multiplier = row[k];
          const Vector entry_k = Vector{} - multiplier * inverse_pivot;
          for (int c = 0; c < kVectors; ++c) {
            Vector updated;
            load(updated, row + c * kLanes);
            updated -= multiplier * q[c];
            updated = lane[c] == column_index ? entry_k : updated;
            store(row + c * kLanes, updated);
          }
        }
        for (int c = 0; c < kVectors; ++c) store(pivot_row + c * kLanes, q[c]);
      } else {  // sizes that are no whole number of vectors: the same operations, entry by entry
        pivot_row[k] = 1.0;
        for (int j = 0; j < kN; ++j)
          pivot_row[j] = scale_by_reciprocal ? pivot_row[j] * inverse_pivot : pivot_row[j] / pivot;
        for (int i = 0; i < kN; ++i) {
          if (i == k) continue;
          double* row = a + i * kN;
          const double multiplier = row[k];
          row[k] = 0.0;
          for (int j = 0; j < kN; ++j) row[j] -= multiplier * pivot_row[j];
        }
      }
    }
  }
  // Undo the row interchanges as column interchanges, last first.
  for (int k = kN - 1; k >= 0; --k)
    if (row_of_pivot[k] != k)
      for (int i = 0; i < kN; ++i) swap_entries(a[i * kN + k], a[i * kN + row_of_pivot[k]]);
  return kN;
}

// b <- a^-1 b for column-major a (kN x kN, destroyed: workspace) and b
// (kN x kRhs), by Gauss–Jordan with partial pivoting on [a | b]; pivots and
// return value as invert_row_major. The pivot row is scaled by the reciprocal
// (as LAPACK's dgetf2), and only the columns of a right of the pivot are
// updated (a ends as the identity only there).
template <int kN, int kRhs>
int solve_column_major(double* a, double* b, double* pivots) {
  for (int k = 0; k < kN; ++k) {
    const int p = pivot_row_index<kN, 1, kN>(a, k);
    if (p != k) {
      for (int j = 0; j < kN; ++j) swap_entries(a[j * kN + k], a[j * kN + p]);
      for (int j = 0; j < kRhs; ++j) swap_entries(b[j * kN + k], b[j * kN + p]);
    }
    const double pivot = a[k * kN + k];
    pivots[k] = pivot;
    if (!usable_pivot(pivot)) return k;
    const double inverse_pivot = 1.0 / pivot;
    for (int j = k + 1; j < kN; ++j) a[j * kN + k] *= inverse_pivot;
    for (int j = 0; j < kRhs; ++j) b[j * kN + k] *= inverse_pivot;
    double multipliers[kN];
    for (int i = 0; i < kN; ++i) multipliers[i] = a[k * kN + i];
    multipliers[k] = 0.0;
    for (int j = k + 1; j < kN; ++j) {
      const double pivot_row_entry = a[j * kN + k];
      for (int i = 0; i < kN; ++i) a[j * kN + i] -= multipliers[i] * pivot_row_entry;
    }
    for (int j = 0; j < kRhs; ++j) {
      const double pivot_row_entry = b[j * kN + k];
      for (int i = 0; i < kN; ++i) b[j * kN + i] -= multipliers[i] * pivot_row_entry;
    }
  }
  return kN;
}

// dst = value (kAccumulate 0), dst += value (+1) or dst -= value (-1): the
// last operation of every product below, on an entry or a vector of them.
template <int kAccumulate, class T>
inline void accumulate_into(T& dst, const T& value) {
  if constexpr (kAccumulate == 0)
    dst = value;
  else if constexpr (kAccumulate > 0)
    dst += value;
  else
    dst -= value;
}

// Rows [kRow, kRow + kLanes) of dst (+|-)= a b (see multiply_column_major),
// every column at once: kN independent accumulators, each the chain of its
// entry's products in ascending k, so the multiply-adds of different columns
// overlap instead of waiting on one column's chain.
template <int kN, int kAccumulate, int kLanes, int kRow>
inline void multiply_row_block(double* dst, const double* a, const double* b) {
  using Vector = typename VectorOf<kLanes>::type;
  Vector a_rows[kN], sum[kN];
  _Pragma("GCC unroll 16") for (int k = 0; k < kN; ++k) load(a_rows[k], a + k * kN + kRow);
  _Pragma("GCC unroll 16") for (int j = 0; j < kN; ++j) sum[j] = a_rows[0] * b[j * kN];
  _Pragma("GCC unroll 16") for (int k = 1; k < kN; ++k)
    _Pragma("GCC unroll 16") for (int j = 0; j < kN; ++j) sum[j] += a_rows[k] * b[j * kN + k];
  _Pragma("GCC unroll 16") for (int j = 0; j < kN; ++j) {
    Vector out;
    if constexpr (kAccumulate != 0) load(out, dst + j * kN + kRow);
    accumulate_into<kAccumulate>(out, sum[j]);
    store(dst + j * kN + kRow, out);
  }
}

// dst (+|-)= a b for column-major kN x kN matrices (no aliasing), each entry
// the sum over k in ascending order (Eigen's coefficient-based product), then
// added to or subtracted from dst. accumulate: 0 set, +1 add, -1 subtract.
// 6 x 6 under AVX: by row blocks of 4 and 2 rows, the same operations on
// every entry (bench_riccati_core, kernels:avx2_fma/multiply-6x6: 0.68 of the
// column loop; under SSE2 three 2-row blocks ran 1.5x the loop's time, so
// the baseline keeps the loop).
template <int kN, int kAccumulate>
void multiply_column_major(double* dst, const double* a, const double* b) {
  if constexpr (kN == 6 && kWidth == 4) {
    multiply_row_block<kN, kAccumulate, 4, 0>(dst, a, b);
    multiply_row_block<kN, kAccumulate, 2, 4>(dst, a, b);
  } else {
    for (int j = 0; j < kN; ++j) {
      double column[kN];
      for (int i = 0; i < kN; ++i) column[i] = a[i] * b[j * kN];
      for (int k = 1; k < kN; ++k)
        for (int i = 0; i < kN; ++i) column[i] += a[k * kN + i] * b[j * kN + k];
      for (int i = 0; i < kN; ++i) accumulate_into<kAccumulate>(dst[j * kN + i], column[i]);
    }
  }
}

// step = -unpack(L^-1 pack(residual)) for symmetric kN x kN matrices in
// column-major storage, L^-1 column-major with kPadded rows (a whole number of
// kWidth-entry vectors, rows kUnknowns.. zero) and kUnknowns = kN (kN + 1) / 2
// columns; pack takes the upper triangle column by column (entry (i, j),
// i <= j, at j (j + 1) / 2 + i) and unpack writes it to both triangles
// (chord_care_roots.hpp: one chord step). The product goes column by column,
// each column a chain of whole-vector multiply-adds in ascending column order.
template <int kN, int kPadded>
void apply_symmetric_operator(double* step, const double* inverse_operator, const double* residual) {
  constexpr int kUnknowns = kN * (kN + 1) / 2;
  constexpr int kLanes = kPadded % kWidth == 0 ? kWidth : (kPadded % 2 == 0 ? 2 : 1);
  static_assert(kPadded >= kUnknowns && kPadded % kLanes == 0, "padded rows: whole vectors");
  double packed[kUnknowns];
  _Pragma("GCC unroll 8") for (int j = 0; j < kN; ++j)
    _Pragma("GCC unroll 8") for (int i = 0; i <= j; ++i) packed[j * (j + 1) / 2 + i] = residual[j * kN + i];
  double result[kPadded];
  if constexpr (kLanes > 1) {
    using Vector = typename VectorOf<kLanes>::type;
    constexpr int kVectors = kPadded / kLanes;
    Vector sum[kVectors];
    _Pragma("GCC unroll 16") for (int v = 0; v < kVectors; ++v) {
      load(sum[v], inverse_operator + v * kLanes);
      sum[v] *= packed[0];
    }
    _Pragma("GCC unroll 32") for (int c = 1; c < kUnknowns; ++c) {
      _Pragma("GCC unroll 16") for (int v = 0; v < kVectors; ++v) {
        Vector column;
        load(column, inverse_operator + c * kPadded + v * kLanes);
        sum[v] += column * packed[c];
      }
    }
    _Pragma("GCC unroll 16") for (int v = 0; v < kVectors; ++v) store(result + v * kLanes, sum[v]);
  } else {
    for (int r = 0; r < kPadded; ++r) result[r] = inverse_operator[r] * packed[0];
    for (int c = 1; c < kUnknowns; ++c)
      for (int r = 0; r < kPadded; ++r) result[r] += inverse_operator[c * kPadded + r] * packed[c];
  }
  _Pragma("GCC unroll 8") for (int j = 0; j < kN; ++j)
    _Pragma("GCC unroll 8") for (int i = 0; i <= j; ++i)
      step[j * kN + i] = step[i * kN + j] = -result[j * (j + 1) / 2 + i];
}

}  // namespace
