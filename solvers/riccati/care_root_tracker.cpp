// Steady-state root with warm start and reuse (see care_root_tracker.hpp).
#include "solvers/riccati/care_root_tracker.hpp"

namespace qsddre::riccati {

template <int N, int M>
CareRootTracker<N, M>::CareRootTracker(RootSign root, WarmStart warm_start, double imaginary_axis_tolerance)
    : warm_start_(warm_start) {
  options_.root = root;
  options_.imaginary_axis_tolerance = imaginary_axis_tolerance;
}

template <int N, int M>
bool CareRootTracker<N, M>::same_as_last(const Problem& p) const {
  return have_root_ && p.A.rows() == last_A_.rows() && p.B.cols() == last_B_.cols() && p.A == last_A_ &&
         p.B == last_B_ && p.Q == last_Q_ && p.R == last_R_;
}

template <int N, int M>
CareReport CareRootTracker<N, M>::solve(const Problem& p, const MatN& S) {
  const auto n = p.A.rows();
  const bool warm = warm_start_ == WarmStart::On && have_root_ && root_.rows() == n;
  candidate_.resize(n, n);
  CareReport report = warm ? care_.solve_newton(p.A, S, p.Q, root_, options_, candidate_)
                           : care_.solve_schur(p.A, S, p.Q, options_, candidate_);
  if (!report.ok()) {
    have_root_ = false;
    return report;
  }
  root_ = candidate_;
  last_A_ = p.A;
  last_B_ = p.B;
  last_Q_ = p.Q;
  last_R_ = p.R;
  have_root_ = true;
  return report;
}

template class CareRootTracker<Eigen::Dynamic, Eigen::Dynamic>;
template class CareRootTracker<6, 3>;

}  // namespace qsddre::riccati
