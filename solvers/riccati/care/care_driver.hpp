#pragma once
// The CARE driver: A^T X + X A - X B R^-1 B^T X + Q = 0 (paper Eq. 16) from
// A, B, Q, R, by a method it chooses and reports, with a condition number and
// a forward error bound for every root, and acceptance by that bound.
//
// Methods (CareAlgorithm):
//   Schur  — ordered real Schur form of the Hamiltonian with balancing,
//            decoupled groups and Newton refinement (care_solver.hpp); needs
//            S = B R^-1 B^T, formed by an LU solve with R;
//   Pencil — generalized Schur form of the extended (2n + m) pencil
//            (extended_pencil_care.hpp); never forms S to find the root;
//   Sign   — matrix sign function of the Hamiltonian (sign_function_care.hpp);
//            every root (Schur, pencil, sign) then gets up to
//            kernel.max_refinement_steps Newton steps in correction form while
//            its residual is above rounding level, each kept only if it halves
//            the residual;
//   Auto   — Schur when R is well conditioned (rcond_1(R) >= min_rcond_r_for_schur),
//            the pencil otherwise; when the first method's root fails (or its
//            FERR exceeds the tolerance) the other one is tried; a success is
//            kept, else the first method's root unless the other's FERR is 10x
//            smaller (solution.tried_both).
//
// Data: Q and R symmetric, R nonsingular; neither needs to be definite (an
// indefinite Q, as in H-infinity and game Riccati equations, is solvable
// whenever the Hamiltonian has no eigenvalue on the imaginary axis and the
// requested invariant subspace is a graph; the failure statuses name which
// of the two fails). Bad shapes, non-finite or non-symmetric data throw
// std::invalid_argument naming the matrix.
//
// Acceptance: a root is Success when its forward error bound (FERR,
// care_condition.hpp) is at most forward_error_tolerance; otherwise
// InaccurateResult, with X still returned and the message naming FERR, the
// tolerance and the condition number. The residual stays in the report.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

#include "solvers/riccati/care/care_condition.hpp"
#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/care/extended_pencil_care.hpp"
#include "solvers/riccati/care/sign_function_care.hpp"

namespace qsddre::riccati {

enum class CareAlgorithm { Auto, Schur, Pencil, Sign };

[[nodiscard]] std::string_view to_string(CareAlgorithm algorithm);
/// "auto" | "schur" | "pencil" | "sign"; nullopt for anything else.
[[nodiscard]] std::optional<CareAlgorithm> care_algorithm_from_string(std::string_view name);
inline constexpr std::string_view kCareAlgorithmNames = "auto|schur|pencil|sign";

struct CareDriverOptions {
  CareAlgorithm algorithm = CareAlgorithm::Auto;
  RootSign root = RootSign::Stabilizing;
  /// Success needs FERR (max-entry relative forward error bound) <= this.
  /// 1e-6: six correct leading digits in the largest entries; the CAREX
  /// examples that SB02MD and SB02OD solve have FERR <= 1e-8 here except the
  /// ill-conditioned ones, whose bound then says how little the root is worth.
  double forward_error_tolerance = 1e-6;
  /// Auto: the Hamiltonian Schur method only when rcond_1(R) >= this. Forming
  /// S = B R^-1 B^T costs ~eps / rcond(R) in relative accuracy of S, so below
  /// 1e-6 the Schur root can lose more digits than the pencil's (CAREX 2.2).
  double min_rcond_r_for_schur = 1e-6;
  /// A closed-loop eigenvalue with |Re lambda| <= this * ||A - S X||_F is
  /// near the imaginary axis: a defective Hamiltonian eigenvalue pair on the
  /// axis (no stabilising root) is split by rounding to ~sqrt(eps) off it
  /// (CAREX 2.5 with eps = 0: -2e-9 +- i). Such a root is a success only if
  /// its FERR is at most this too (CAREX 1.6: -3.6e-3 against ||Ac|| = 1e6,
  /// FERR 3e-11, a genuine root); otherwise HamiltonianImaginaryAxis, the
  /// root still returned. Default sqrt(eps) ~ 1.5e-8.
  double closed_loop_axis_tolerance = 1.4901161193847656e-08;
  /// The kernels' own options (balancing, decoupling, imaginary-axis
  /// tolerance, refinement steps); root and algorithm are taken from above.
  /// min_rcond_u11 defaults to eps here (as SB02OD): only a basis singular to
  /// working precision is refused, an ill-conditioned one is judged by FERR.
  CareOptions kernel = [] {
    CareOptions o;
    o.min_rcond_u11 = std::numeric_limits<double>::epsilon();
    return o;
  }();
};

struct CareSolution {
  Eigen::MatrixXd X;  ///< the root (also on InaccurateResult); empty when no root was computed
  CareReport report;  ///< status, message, residual, rcond(U11), closed-loop abscissa of the reported root
  CareAlgorithm method = CareAlgorithm::Auto;                 ///< the method that produced X (never Auto once solved)
  bool tried_both = false;                                    ///< Auto tried the second method too
  double rcond_r = std::numeric_limits<double>::quiet_NaN();  ///< LU reciprocal condition estimate of R (1-norm)
  CareConditionReport condition;  ///< sep, condition, FERR, residual of X (when a root was computed)
  [[nodiscard]] bool ok() const { return report.ok(); }
  [[nodiscard]] bool has_root() const { return X.size() > 0; }
  [[nodiscard]] double condition_number() const { return 1.0 / condition.reciprocal_condition; }
  [[nodiscard]] double forward_error_bound() const { return condition.forward_error_bound; }
};

class CareDriver {
 public:
  using Matrix = Eigen::MatrixXd;
  CareSolution solve(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& B,
                     const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& R,
                     const CareDriverOptions& options);
  /// solve() for data already checked by the caller (shapes, finite entries,
  /// Q and R symmetric: the finite-horizon solvers' validate_problem does it).
  CareSolution solve_validated(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& B,
                               const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& R,
                               const CareDriverOptions& options);

 private:
  /// One method, then condition, FERR and acceptance.
  CareSolution run(CareAlgorithm method, const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& B,
                   const Eigen::Ref<const Matrix>& Q, const Eigen::Ref<const Matrix>& R,
                   const CareDriverOptions& options);

  /// Up to max_steps Newton steps in correction form on a root (any
  /// method), while the residual is above its rounding level; returns the steps kept.
  int refine(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Matrix>& Q, int max_steps, Matrix& X);

  CareSolver schur_;
  ExtendedPencilCare pencil_;
  SignFunctionCare<Eigen::Dynamic> sign_;
  CareConditionEstimator estimator_;
  LyapunovSolver lyapunov_;
  Matrix S_;
  bool have_S_ = false;
};

}  // namespace qsddre::riccati
