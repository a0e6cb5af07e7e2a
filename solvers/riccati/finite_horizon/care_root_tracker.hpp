#pragma once
// The steady-state root K_ss of a frozen problem, kept across calls: the
// piece the closed-form and steady-state solvers share.
//
// CareMethod::SignFunction (default): both roots from one sign function of
// the Hamiltonian (sign_function_care.hpp); root_gap_inverse() is then available too. When
// the sign iteration fails or is inaccurate, the CARE driver decides
// (care_driver.hpp: Schur or extended pencil, accepted by its forward error
// bound; report.fell_back) and only the requested root is known. With
// WarmStart::On at fixed size, a problem after a solved one is first given
// to the chord iteration from the last pair of roots (chord_care_roots.hpp:
// both roots and E, report.warm_started); when it refuses, the sign function
// solves the problem and its roots are the next starting point.
// CareMethod::Schur: ordered Schur method for every new problem.
// CareMethod::Newton with WarmStart::On: Newton–Kleinman from the previous
// root, which falls back to the Schur method when it does not converge to the
// requested root. Newton's own safeguards (closed-loop sign at every iterate,
// iteration limit, residual) decide whether the previous root was close
// enough, so no separate distance test on the matrices is made.
// In every method an identical problem (A, B, Q, R bitwise equal to the last
// successful one) reuses the root without solving.

#include <Eigen/Core>
#include <type_traits>

#include "solvers/riccati/care/care_driver.hpp"
#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/care/chord_care_roots.hpp"
#include "solvers/riccati/care/sign_function_care.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

namespace qsddre::riccati {

template <int N, int M>
class CareRootTracker {
 public:
  using MatN = Eigen::Matrix<double, N, N>;
  using Problem = RiccatiProblem<N, M>;

  CareRootTracker(RootSign root, const RiccatiSolverOptions& options);

  /// True if A, B, Q, R equal those of the last successful solve().
  [[nodiscard]] bool same_as_last(const Problem& problem) const;
  /// Computes K_ss for the problem (S = B R^-1 B^T given). On success the
  /// root is root(); on failure the previous state is forgotten.
  CareReport solve(const Problem& problem, const MatN& S);
  [[nodiscard]] const MatN& root() const { return root_; }
  /// (K_other - K_ss)^-1 with K_other the opposite root, i.e. E of Eq. (22),
  /// when the last successful solve found it (sign method: read off the sign
  /// function, sign_function_care.hpp); otherwise nullptr.
  [[nodiscard]] const MatN* root_gap_inverse() const { return have_root_gap_inverse_ ? &root_gap_inverse_ : nullptr; }
  /// The opposite root of the last successful solve() when the sign method
  /// gave both (the stabilising one for an anti-stabilising tracker); otherwise nullptr.
  [[nodiscard]] const MatN* other_root() const { return have_root_gap_inverse_ ? &other_root_ : nullptr; }
  /// Sign-function steps of the solve the current roots descend from (the
  /// last sign solve; chord solves keep it): what the closed forms' hardness
  /// indicator reads, a property of the problem's spectrum, not of the warm start.
  [[nodiscard]] int sign_iterations() const { return sign_iterations_; }
  void reset() {
    have_root_ = false;
    if constexpr (kChord) chord_.forget();
  }

 private:
  static constexpr bool kChord = N != Eigen::Dynamic;
  struct NoChord {};
  /// Both roots by the chord iteration, true when it accepted them.
  bool solve_by_chord(const Problem& problem, const MatN& S, CareReport& report);
  CareReport solve_by_sign(const Problem& problem, const MatN& S);

  CareOptions options_;
  CareMethod method_;
  WarmStart warm_start_;
  CareSolver care_;
  CareDriver driver_;  ///< the sign method's fallback
  SignFunctionCare<N> sign_;
  std::conditional_t<kChord, ChordCareRoots<N == Eigen::Dynamic ? 1 : N>, NoChord> chord_;
  int sign_iterations_ = 0;
  bool have_root_ = false;
  bool have_root_gap_inverse_ = false;
  MatN root_, root_gap_inverse_, other_root_, candidate_;
  Eigen::Matrix<double, N, N> last_A_, last_Q_;
  Eigen::Matrix<double, N, M> last_B_;
  Eigen::Matrix<double, M, M> last_R_;
};

extern template class CareRootTracker<Eigen::Dynamic, Eigen::Dynamic>;
extern template class CareRootTracker<6, 3>;
extern template class CareRootTracker<1, 3>;
extern template class CareRootTracker<2, 3>;
extern template class CareRootTracker<3, 3>;

}  // namespace qsddre::riccati
