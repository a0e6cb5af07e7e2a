// Steady-state root with warm start and reuse (see care_root_tracker.hpp).
#include "solvers/riccati/finite_horizon/care_root_tracker.hpp"

namespace qsddre::riccati {

template <int N, int M>
CareRootTracker<N, M>::CareRootTracker(RootSign root, const RiccatiSolverOptions& options)
    : method_(options.care_method), warm_start_(options.warm_start) {
  options_.root = root;
  options_.imaginary_axis_tolerance = options.imaginary_axis_tolerance;
}

template <int N, int M>
bool CareRootTracker<N, M>::same_as_last(const Problem& p) const {
  return have_root_ && p.A.rows() == last_A_.rows() && p.B.cols() == last_B_.cols() && p.A == last_A_ &&
         p.B == last_B_ && p.Q == last_Q_ && p.R == last_R_;
}

template <int N, int M>
CareReport CareRootTracker<N, M>::solve_by_sign(const Problem& p, const MatN& S) {
  const SignCareReport sign = sign_.solve(p.A, S, p.Q, options_);
  sign_iterations_ = sign.iterations;
  if (!sign.ok()) {  // the CARE driver decides (Schur or pencil, FERR), and names the reason if it fails too
    if constexpr (kChord) chord_.forget();  // the driver gives one root: no pair to start from
    CareDriverOptions driver_options;
    driver_options.root = options_.root;
    driver_options.kernel.imaginary_axis_tolerance = options_.imaginary_axis_tolerance;
    // validate_problem has checked the data the driver would check again.
    const CareSolution solution = driver_.solve_validated(p.A, p.B, p.Q, p.R, driver_options);
    CareReport report = solution.report;
    if (solution.ok()) candidate_ = solution.X;
    report.iterations = sign.iterations;
    report.fell_back = true;
    return report;
  }
  const bool stabilizing = options_.root == RootSign::Stabilizing;
  candidate_ = stabilizing ? sign_.stabilizing() : sign_.anti_stabilizing();
  // (X- - X+)^-1 for the stabilising root, (X+ - X-)^-1 for the anti-stabilising one
  if (stabilizing)
    root_gap_inverse_ = -sign_.inverse_root_gap();
  else
    root_gap_inverse_ = sign_.inverse_root_gap();
  other_root_ = stabilizing ? sign_.anti_stabilizing() : sign_.stabilizing();
  have_root_gap_inverse_ = true;
  if constexpr (kChord)
    if (warm_start_ == WarmStart::On) chord_.remember(sign_.stabilizing(), sign_.anti_stabilizing());
  CareReport report;
  report.iterations = sign.iterations;
  report.relative_residual = stabilizing ? sign.stabilizing_relative_residual : sign.anti_stabilizing_relative_residual;
  report.rcond_u11 = sign.basis_conditioning;
  return report;
}

template <int N, int M>
bool CareRootTracker<N, M>::solve_by_chord(const Problem& p, const MatN& S, CareReport& report) {
  if constexpr (kChord) {
    if (warm_start_ != WarmStart::On) return false;
    if (!chord_.ready()) {
      chord_.skip();  // the back-off after a refusal, if any
      return false;
    }
    const ChordCareReport chord = chord_.solve(p.A, S, p.Q, options_);
    if (!chord.ok) return false;
    const bool stabilizing = options_.root == RootSign::Stabilizing;
    candidate_ = stabilizing ? chord_.stabilizing() : chord_.anti_stabilizing();
    other_root_ = stabilizing ? chord_.anti_stabilizing() : chord_.stabilizing();
    // (X- - X+)^-1 for the stabilising root, (X+ - X-)^-1 for the anti-stabilising one
    if (stabilizing)
      root_gap_inverse_ = -chord_.inverse_root_gap();
    else
      root_gap_inverse_ = chord_.inverse_root_gap();
    have_root_gap_inverse_ = true;
    report = CareReport{};
    report.iterations = chord.corrections;
    report.warm_started = true;
    report.relative_residual =
        stabilizing ? chord.stabilizing_relative_residual : chord.anti_stabilizing_relative_residual;
    report.rcond_u11 = chord.gap_conditioning;
    return true;
  } else {
    (void)p;
    (void)S;
    (void)report;
    return false;
  }
}

template <int N, int M>
CareReport CareRootTracker<N, M>::solve(const Problem& p, const MatN& S) {
  const auto n = p.A.rows();
  candidate_.resize(n, n);
  have_root_gap_inverse_ = false;
  CareReport report;
  if (method_ == CareMethod::SignFunction) {
    if (!solve_by_chord(p, S, report)) report = solve_by_sign(p, S);
  } else if (method_ == CareMethod::Newton && warm_start_ == WarmStart::On && have_root_ && root_.rows() == n) {
    report = care_.solve_newton(p.A, S, p.Q, root_, options_, candidate_);
    report.warm_started = true;
  } else {
    report = care_.solve_schur(p.A, S, p.Q, options_, candidate_);
  }
  if (!report.ok()) {
    have_root_ = false;
    have_root_gap_inverse_ = false;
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
template class CareRootTracker<1, 3>;  // DecoupledClosedForm's group sizes
template class CareRootTracker<2, 3>;
template class CareRootTracker<3, 3>;

}  // namespace qsddre::riccati
