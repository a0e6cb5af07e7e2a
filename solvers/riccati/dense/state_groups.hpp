#pragma once
// The uncoupled groups of a Riccati problem's states: the connected
// components of the graph with an edge i - j wherever a caller-given
// predicate says states i and j are coupled (a nonzero (i, j) entry of A,
// S = B R^-1 B^T, Q, or F). A problem whose states fall into several groups
// is block diagonal up to a permutation, and so are its CARE roots, the
// finite-horizon K of Eq. (15) and every intermediate of Section 5: each
// group can be solved alone (care_solver.hpp: one CARE per group;
// closed_form_riccati_solver.hpp: one closed form per group).
//
// Union–find over the states with path halving, then a counting sort:
// groups are numbered in the order of their smallest state, and the states
// of a group are ascending. O(n^2) predicate calls. Fixed N: no allocation;
// dynamic size: allocates only when n changes.

#include <Eigen/Core>
#include <algorithm>
#include <string>

namespace qsddre::riccati {

template <int N>
class StateGroups {
 public:
  static constexpr int kCapacity = N == Eigen::Dynamic ? Eigen::Dynamic : N + 1;
  using Indices = Eigen::Matrix<int, N, 1>;

  /// The groups of n states under coupled(i, j) (called for every i != j;
  /// asymmetric predicates are fine: either direction joins i and j).
  /// Returns the number of groups; 1 as soon as every state is joined
  /// (the per-group lists are then not formed).
  template <class Coupled>
  int find(Eigen::Index n, Coupled&& coupled) {
    resize(n);
    auto& parent = group_of_state_;
    for (Eigen::Index i = 0; i < n; ++i) parent(i) = static_cast<int>(i);
    auto root_of = [&parent](int i) {
      while (parent(i) != i) i = parent(i) = parent(parent(i));  // path halving
      return i;
    };
    count_ = static_cast<int>(n);
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index i = 0; i < n; ++i) {
        if (i == j || !coupled(i, j)) continue;
        const int ri = root_of(static_cast<int>(i)), rj = root_of(static_cast<int>(j));
        if (ri == rj) continue;
        parent(std::max(ri, rj)) = std::min(ri, rj);  // the root is the group's smallest state
        if (--count_ == 1) return 1;
      }
    // Counting sort of the states by group.
    auto& group_of_root = cursor_;
    group_of_root.head(n).setConstant(-1);
    start_.setZero();
    int next_group = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const int r = parent(i) = root_of(static_cast<int>(i));  // parent(i) <= i: ascending i compresses fully
      if (group_of_root(r) < 0) group_of_root(r) = next_group++;
      ++start_(group_of_root(r) + 1);
    }
    for (Eigen::Index i = 0; i < n; ++i) parent(i) = group_of_root(parent(i));  // now: the group of state i
    for (int g = 0; g < count_; ++g) start_(g + 1) += start_(g);
    cursor_.head(count_) = start_.head(count_);  // each group's next free slot
    for (Eigen::Index i = 0; i < n; ++i) states_(cursor_(parent(i))++) = static_cast<int>(i);
    return count_;
  }

  /// The states of group g (0 <= g < count()), ascending; valid after find() > 1.
  [[nodiscard]] auto states(int g) const { return states_.segment(start_(g), start_(g + 1) - start_(g)); }
  [[nodiscard]] Eigen::Index size(int g) const { return start_(g + 1) - start_(g); }
  /// "decoupled group 2 of 3 (states 1, 4)": for messages (states 0-based).
  [[nodiscard]] std::string describe(int g) const {
    std::string names;
    for (const int state : states(g)) names += (names.empty() ? "" : ", ") + std::to_string(state);
    return "decoupled group " + std::to_string(g + 1) + " of " + std::to_string(count_) + " (states " + names + ")";
  }
  /// matrix's (g, g) block := its (h, h) block (groups of one size: a twin's
  /// answer copied). Entry by entry: the blocks are disjoint, so no temporary.
  template <class Matrix>
  void copy_block(int g, int h, Matrix& matrix) const {
    const auto sg = states(g), sh = states(h);
    for (Eigen::Index j = 0; j < sg.size(); ++j)
      for (Eigen::Index i = 0; i < sg.size(); ++i) matrix(sg(i), sg(j)) = matrix(sh(i), sh(j));
  }
  /// True if groups g and h have the same size and every matrix has the
  /// same entries on g's block as on h's (rows and columns in state order).
  template <class... Matrices>
  [[nodiscard]] bool same_blocks(int g, int h, const Matrices&... matrices) const {
    const auto sg = states(g), sh = states(h);
    if (sg.size() != sh.size()) return false;
    for (Eigen::Index j = 0; j < sg.size(); ++j)
      for (Eigen::Index i = 0; i < sg.size(); ++i)
        if (((matrices(sg(i), sg(j)) != matrices(sh(i), sh(j))) || ...)) return false;
    return true;
  }

 private:
  void resize(Eigen::Index n) {
    if constexpr (N == Eigen::Dynamic) {
      if (group_of_state_.size() == n) return;
      group_of_state_.resize(n);
      states_.resize(n);
      cursor_.resize(n);
      start_.resize(n + 1);
    }
  }

  Indices group_of_state_, states_, cursor_;
  Eigen::Matrix<int, kCapacity, 1> start_;
  int count_ = 1;
};

}  // namespace qsddre::riccati
