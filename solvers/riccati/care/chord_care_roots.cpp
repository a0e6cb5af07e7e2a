// Both CARE roots by a warm-started chord iteration (see chord_care_roots.hpp).
#include "solvers/riccati/care/chord_care_roots.hpp"

#include <algorithm>
#include <cmath>

#include "solvers/riccati/care/care_residual.hpp"
#include "solvers/riccati/dense/small_cholesky.hpp"
#include "solvers/riccati/dense/small_inverse.hpp"
#include "solvers/riccati/dense/small_product.hpp"

namespace qsddre::riccati {

namespace {
constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon();
// The inverse operator's pivots: below this spread L is singular to working
// precision (the sign function's test on its Newton steps' pivots).
constexpr double kMinPivotRatio = 1e2 * kUnitRoundoff;
// A step that no longer contracts but is within this factor of the rounding
// level n u ||X||_F is noise: the iteration has reached its floor.
constexpr double kFloorSteps = 4.0;

// Position of entry (i, j), i <= j, of a symmetric N x N matrix among its
// independent entries (the upper triangle, column by column).
constexpr int upper_index(int i, int j) {
  return j * (j + 1) / 2 + i;
}

}  // namespace

template <int N>
void ChordCareRoots<N>::remember(const MatN& stabilizing, const MatN& anti_stabilizing) {
  roots_[0].X = stabilizing;
  roots_[1].X = anti_stabilizing;
  have_roots_ = true;
  history_ = 0;  // the prediction errors measured so far stay: they describe how the problems move
}

template <int N>
int ChordCareRoots<N>::prediction_degree() const {
  int best = 0;
  for (int degree = 1; degree <= history_; ++degree) {
    const double error = prediction_error_[degree];
    if (error < 0.0 || error <= prediction_error_[best]) best = degree;
  }
  return best;
}

// A degree-d prediction X + sum_{k<d} differences[k] misses the new root by
// its (d+1)-th backward difference: new_1 = X_new - X, then new_(k+1) =
// new_k - differences[k-1]. One pass over the entries, two at a time (the
// differences of degree above the history are formed but not used).
template <int N>
void ChordCareRoots<N>::record_accepted_roots() {
  static_assert(kMaxPredictionDegree == 2, "the pass below forms the differences up to the third");
  using Pair = Eigen::Array2d;
  using ConstPairMap = Eigen::Map<const Pair>;
  using PairMap = Eigen::Map<Pair>;
  Pair sums[kMaxPredictionDegree + 1] = {Pair::Zero(), Pair::Zero(), Pair::Zero()};
  const auto update = [&sums](const auto& new_root, auto&& x, auto&& first, auto&& second) {
    const auto new_first = (new_root - x).eval();
    const auto new_second = (new_first - first).eval();
    const auto new_third = (new_second - second).eval();
    sums[0].head(new_first.size()) += new_first * new_first;
    sums[1].head(new_first.size()) += new_second * new_second;
    sums[2].head(new_first.size()) += new_third * new_third;
    x = new_root;
    first = new_first;
    second = new_second;
  };
  for (int r = 0; r < 2; ++r) {
    Root& root = roots_[r];
    double* x = root.X.data();
    double* first = root.differences[0].data();
    double* second = root.differences[1].data();
    const double* new_root = trials_[r].data();
    int e = 0;
    for (; e + 1 < N * N; e += 2)
      update(ConstPairMap(new_root + e), PairMap(x + e), PairMap(first + e), PairMap(second + e));
    if (e < N * N) {  // an odd number of entries (N = 1, 3)
      using One = Eigen::Map<Eigen::Array<double, 1, 1>>;
      update(Eigen::Map<const Eigen::Array<double, 1, 1>>(new_root + e), One(x + e), One(first + e), One(second + e));
    }
  }
  for (int degree = 0; degree <= history_; ++degree) {
    const double squared_error = sums[degree].sum();
    double& average = prediction_error_[degree];
    average = average < 0.0 ? squared_error : average + (squared_error - average) / kPredictionAveraging;
  }
  history_ = std::min(history_ + 1, kMaxPredictionDegree);
}

// L(Y) = M^T Y + Y M on the upper triangle: column (k, l) is the image of the
// symmetric basis matrix e_k e_l^T + e_l e_k^T (halved when k = l), whose
// entry (i, j) is M_ki [j = l] + M_li [j = k] + [i = k] M_lj + [i = l] M_kj.
template <int N>
bool ChordCareRoots<N>::form_operator(Root& root, const MatN& X, const MatN& A, const MatN& S) {
  work_ = A;
  multiply_subtract(work_, S, X);  // M = A - S X
  const MatN& M = work_;
  PaddedOperator& padded = root.inverse_operator;  // diag(L, I), then inverted in place
  padded.setZero();
  for (int p = kUnknowns; p < kPadded; ++p) padded(p, p) = 1.0;
  for (int l = 0; l < N; ++l) {
    for (int k = 0; k <= l; ++k) {
      MatN& image = step_;  // scratch
      image.setZero();
      for (int i = 0; i < N; ++i) {
        image(i, l) += M(k, i);
        image(i, k) += M(l, i);
        image(k, i) += M(l, i);
        image(l, i) += M(k, i);
      }
      const double half = k == l ? 0.5 : 1.0;
      const int column = upper_index(k, l);
      for (int j = 0; j < N; ++j)
        for (int i = 0; i <= j; ++i) padded(upper_index(i, j), column) = half * image(i, j);
    }
  }
  // In place, as invert_in_place does (column-major storage read as
  // row-major), but with the report of L's own pivots only
  double pivots[kPadded];
  const int accepted = detail::eliminate_row_major<kPadded>(padded.data(), pivots);
  // L's own pivots (the block diagonal keeps the identity's out of L's columns)
  const SmallInverseReport inverse = detail::report_of_pivots<kUnknowns>(pivots, std::min(accepted, kUnknowns));
  root.operator_valid = accepted == kPadded && !inverse.singular && inverse.pivot_ratio() > kMinPivotRatio;
  return root.operator_valid;
}

// One chord step on raw storage: at 6 x 6 through the runtime-dispatched
// kernels (AVX2 + FMA where the CPU has them; kernel_dispatch.hpp), at the
// group sizes from the same body compiled inline.
template <int N>
void ChordCareRoots<N>::apply_inverse(const Root& root) {
  if constexpr (N == 6)
    kernels::active_kernels().apply_symmetric_operator_6(step_.data(), root.inverse_operator.data(), residual_.data());
  else
    detail::inline_kernels::apply_symmetric_operator<N, kPadded>(step_.data(), root.inverse_operator.data(),
                                                                 residual_.data());
}

template <int N>
bool ChordCareRoots<N>::converge(Root& root, MatN& X, const MatN& A, const MatN& S, const MatN& Q,
                                 ChordCareReport& report, double& relative_residual) {
  const double n = static_cast<double>(N);
  // the residual at which a root is as accurate as its rounding to double
  // allows: 2n u, the sign function's rounding level for the 2n x 2n Hamiltonian
  const double target_residual = 2.0 * n * kUnitRoundoff;
  double previous_step = std::numeric_limits<double>::infinity();
  bool formed = false;
  bool converged = false;
  for (int corrections = 0;; ++corrections) {
    relative_residual = care_relative_residual(A, S, Q, X, work_, residual_);  // work_ = S X
    if (!std::isfinite(relative_residual)) {
      report.refusal = "the residual is not finite";
      return false;
    }
    if (corrections == 0) report.start_relative_residual = std::fmax(report.start_relative_residual, relative_residual);
    if (converged || relative_residual <= target_residual) return true;
    if (corrections == kMaxCorrections) {
      report.refusal = "no convergence in kMaxCorrections chord steps";
      return false;
    }
    const double x_norm = X.norm();
    const auto form_at_this_iterate = [&] {
      ++report.rebuilds;
      formed = true;
      root.calls_served = 0;
      if (form_operator(root, X, A, S)) return true;
      report.refusal = "the Lyapunov operator of the closed loop is singular to working precision";
      return false;
    };
    if (!root.operator_valid && !form_at_this_iterate()) return false;
    apply_inverse(root);
    double step = step_.norm();
    const double rounding_level = n * kUnitRoundoff * x_norm;
    if (step > kMaxContraction * previous_step) {  // contracting too slowly
      // At the floor the residual's rounding sets, the steps are noise: an
      // iterate that has stopped improving with its residual within
      // kWellSolvedCareResidual, or whose step is within kFloorSteps of the
      // rounding level, is the answer (with the residual measured).
      const bool stagnating = step > kMaxSlowContraction * previous_step;
      if (stagnating && relative_residual <= kWellSolvedCareResidual) return true;
      if (step <= kFloorSteps * rounding_level) {
        X += step_;
        converged = true;
        continue;  // the residual of the result is measured at the top
      }
      // Above it: L at this iterate (a Newton step). Forming L costs about
      // what the sign function does, so only an operator that has served
      // kMinCallsPerOperator calls is formed again; without that a step that
      // still contracts by kMaxSlowContraction goes on with the operator as it is.
      if (!formed && root.calls_served >= kMinCallsPerOperator) {
        if (!form_at_this_iterate()) return false;
        apply_inverse(root);
        step = step_.norm();
        previous_step = std::numeric_limits<double>::infinity();
      } else if (stagnating) {
        report.refusal =
            formed ? "the chord steps do not contract"
                   : "the problems change too fast for the chord: its operator would be formed again too soon";
        return false;
      }
    }
    if (!std::isfinite(step)) {
      report.refusal = "a chord step is not finite";
      return false;
    }
    X += step_;
    ++report.corrections;
    previous_step = step;
  }
}

template <int N>
ChordCareReport ChordCareRoots<N>::solve(const MatN& A, const MatN& S, const MatN& Q, const CareOptions& options) {
  ChordCareReport report;
  if (!have_roots_) {
    report.refusal = "no previous roots";
    return report;
  }
  for (Root& root : roots_) ++root.calls_served;  // this call, whatever its outcome
  const bool accepted = solve_pair(A, S, Q, options, report);
  // the work of this call, in chord steps (a refusal: plus the sign function after it)
  const double work = report.corrections + kFormationWork * report.rebuilds + kFixedWork + (accepted ? 0.0 : kSignWork);
  average_work_ += (work - average_work_) / kWorkAveraging;
  if (!accepted || average_work_ > kSignWork) {  // refused, or dearer than the sign function lately: back off
    skip_ = backoff_;
    backoff_ = std::min(2 * backoff_, kMaxBackoff);
  } else {
    backoff_ = kBackoff;
  }
  if (!accepted) return report;
  record_accepted_roots();
  report.ok = true;
  return report;
}

template <int N>
bool ChordCareRoots<N>::solve_pair(const MatN& A, const MatN& S, const MatN& Q, const CareOptions& options,
                                   ChordCareReport& report) {
  double residuals[2];
  const int degree = prediction_degree();
  report.prediction_degree = degree;
  for (int r = 0; r < 2; ++r) {
    trials_[r] = roots_[r].X;  // the polynomial extrapolation of the last roots (see the header)
    for (int k = 0; k < degree; ++k) trials_[r] += roots_[r].differences[k];
    if (!converge(roots_[r], trials_[r], A, S, Q, report, residuals[r])) return false;
    if (!(residuals[r] <= options.max_relative_residual)) {
      report.refusal = "a root's relative residual exceeds max_relative_residual";
      return false;
    }
  }
  report.stabilizing_relative_residual = residuals[0];
  report.anti_stabilizing_relative_residual = residuals[1];
  gap_ = trials_[0] - trials_[1];  // D = X+ - X-
  if (!certainly_positive_definite<N>(gap_)) {
    report.refusal = "X+ - X- is not positive definite: the roots are not the stabilising and anti-stabilising pair";
    return false;
  }
  inverse_root_gap_ = gap_;
  if (invert_in_place(inverse_root_gap_).singular) {
    report.refusal = "X+ - X- is singular";
    return false;
  }
  report.gap_conditioning = 1.0 / (gap_.norm() * inverse_root_gap_.norm());
  if (!(report.gap_conditioning >= options.min_rcond_u11)) {
    report.refusal = "X+ - X- is ill-conditioned (min_rcond_u11)";
    return false;
  }
  work_ = 0.5 * (inverse_root_gap_ + inverse_root_gap_.transpose());
  inverse_root_gap_ = work_;
  return true;
}

template class ChordCareRoots<6>;
template class ChordCareRoots<1>;  // DecoupledClosedForm's group sizes
template class ChordCareRoots<2>;
template class ChordCareRoots<3>;

}  // namespace qsddre::riccati
