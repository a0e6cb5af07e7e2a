#pragma once
// The closed form of Section 5 group by group, for the fixed 6 x 3 solvers.
//
// When the states of a frozen problem fall into uncoupled groups (no nonzero
// entry of A, S = B R^-1 B^T, Q or F between two groups; state_groups.hpp),
// the problem is block diagonal up to a permutation, and so is everything the
// closed form computes: both CARE roots, Acl, E of Eq. (22), exp(-Acl tau),
// P of Eq. (21) and K. Each group is then solved alone, by a closed-form
// solver of the group's size, and K is assembled from the groups' answers.
// The translation subsystem at hover is three 2-state problems (one per axis,
// all three identical); the orientation subsystem at rest (q = 1, zero body
// rates) is three 2-state problems too (one per body axis; the x and y axes
// are identical for the airframe's Ixx = Iyy). A group whose A, S, Q and F equal an earlier
// group's entry for entry (K depends on B and R only through S) gets a copy
// of that group's K and report.
//
// Groups of at most kMaxGroupSize states are served; a problem with a larger
// group is solved coupled. The combined report is the conservative one: the
// first failing group's status (its message names the group and its states;
// the groups after it are not solved), the
// largest relative residual and error estimate (for block-diagonal matrices
// max_g ||X_g|| / ||Y_g|| bounds ||X||_F / ||Y||_F), the smallest rcond, the
// largest spectral abscissa, the Frobenius norm of the block-diagonal
// exponential, and the most iterations. The indicators that decide the
// perturbation check (ClosedFormHardness) are those of the assembled
// block-diagonal matrices, formed from the groups' parts, so the check runs
// on the problems the coupled solve would have checked.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>

#include "solvers/riccati/dense/state_groups.hpp"
#include "solvers/riccati/finite_horizon/closed_form_riccati_solver.hpp"

namespace qsddre::riccati {

class DecoupledClosedForm {
 public:
  using Problem = RiccatiProblem<6, 3>;
  using Result = RiccatiResult<6>;
  static constexpr int kMaxGroupSize = 3;

  DecoupledClosedForm(RootSign root, const RiccatiSolverOptions& options);
  ~DecoupledClosedForm();

  /// Solves a validated problem group by group (S = B R^-1 B^T) and returns
  /// true, or returns false without writing anything when the states do not
  /// split into groups of at most kMaxGroupSize states.
  bool solve(const Problem& problem, const Eigen::Matrix<double, 6, 6>& S, double horizon_s, Result& result);
  /// Forgets every group solver's warm-start state.
  void reset();
  /// Groups of the last solve() that returned true (1: the last problem was coupled).
  [[nodiscard]] int groups() const { return groups_solved_; }
  /// Of those, groups identical to an earlier one, whose K was copied.
  [[nodiscard]] int repeated_groups() const { return repeated_groups_; }
  /// The groups' indicators combined (see the top of this file).
  [[nodiscard]] const ClosedFormHardness& hardness() const { return hardness_; }
  /// True when every group's F equals its root (K = F for every horizon).
  [[nodiscard]] bool terminal_is_root() const { return terminal_is_root_; }

 private:
  /// The solvers for groups of G states, each with the group problem it was last given.
  template <int G>
  struct Pool {
    struct Slot {
      std::unique_ptr<ClosedFormRiccatiSolver<G, 3>> solver;
      RiccatiProblem<G, 3> problem;
    };
    std::array<Slot, 6 / G> slots;
    RiccatiResult<G> result;
  };
  bool plan(const Problem& problem, const Eigen::Matrix<double, 6, 6>& S);
  /// load: give the slot's solver the group's problem (false: it holds it already).
  template <int G>
  bool solve_group(Pool<G>& pool, int slot, int group, const Problem& problem, const Eigen::Matrix<double, 6, 6>& S,
                   bool load, double horizon_s, Result& result, RiccatiDiagnostics& part);
  void combine_hardness(int count);

  StateGroups<6> groups_;
  Pool<1> ones_;
  Pool<2> twos_;
  Pool<3> threes_;
  int groups_solved_ = 1;
  int repeated_groups_ = 0;
  // The plan of the last successful solve: per group its earlier twin (-1:
  // none) and its pool slot; the problem it was made for.
  std::array<int, 6> twin_{}, slot_{};
  bool have_plan_ = false;
  Problem last_;
  std::array<const ClosedFormHardness*, 6> group_hardness_{};  ///< per group (twins: their twin's)
  ClosedFormHardness hardness_;
  bool terminal_is_root_ = false;
};

}  // namespace qsddre::riccati
