// The closed form group by group (see decoupled_closed_form.hpp).
#include "solvers/riccati/finite_horizon/decoupled_closed_form.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace qsddre::riccati {

namespace {
double nan_aware_max(double a, double b) {
  return std::isnan(a) ? b : std::isnan(b) ? a : std::max(a, b);
}
double nan_aware_min(double a, double b) {
  return std::isnan(a) ? b : std::isnan(b) ? a : std::min(a, b);
}
}  // namespace

DecoupledClosedForm::DecoupledClosedForm(RootSign root, const RiccatiSolverOptions& options) {
  for (auto& slot : ones_.slots) slot.solver = std::make_unique<ClosedFormRiccatiSolver<1, 3>>(root, options);
  for (auto& slot : twos_.slots) slot.solver = std::make_unique<ClosedFormRiccatiSolver<2, 3>>(root, options);
  for (auto& slot : threes_.slots) slot.solver = std::make_unique<ClosedFormRiccatiSolver<3, 3>>(root, options);
}

DecoupledClosedForm::~DecoupledClosedForm() = default;

void DecoupledClosedForm::reset() {
  for (auto& slot : ones_.slots) slot.solver->reset();
  for (auto& slot : twos_.slots) slot.solver->reset();
  for (auto& slot : threes_.slots) slot.solver->reset();
  have_plan_ = false;
}

// The group's problem (a principal block of A, Q, F, its rows of B, all of
// R, and its block of S) through the pool's solver `slot`; its K scattered into result.K and its
// report into part. False (result's status and message set, naming the
// group) if the group failed.
template <int G>
bool DecoupledClosedForm::solve_group(Pool<G>& pool, int slot, int group, const Problem& p,
                                      const Eigen::Matrix<double, 6, 6>& S, bool load, double horizon_s, Result& result,
                                      RiccatiDiagnostics& part) {
  const auto states = groups_.states(group);
  auto& slot_state = pool.slots[static_cast<std::size_t>(slot)];
  RiccatiProblem<G, 3>& problem = slot_state.problem;
  ClosedFormRiccatiSolver<G, 3>& solver = *slot_state.solver;
  if (load) {
    problem.A = p.A(states, states);
    problem.B = p.B(states, Eigen::all);
    problem.Q = p.Q(states, states);
    problem.R = p.R;
    problem.F = p.F(states, states);
    solver.coupling_.adopt(S(states, states), problem.B, problem.R);  // the group's block of S
  }
  pool.result.status = RiccatiStatus::Success;
  pool.result.message.clear();
  pool.result.diagnostics = RiccatiDiagnostics{};
  solver.do_solve(problem, horizon_s, pool.result);  // the problem was validated as a whole
  part = pool.result.diagnostics;
  group_hardness_[static_cast<std::size_t>(group)] = &solver.hardness();
  terminal_is_root_ = terminal_is_root_ && solver.terminal_is_root_;
  if (!pool.result.ok()) {
    result.status = pool.result.status;
    result.message = groups_.describe(group) + ": " + pool.result.message;
    return false;
  }
  result.K(states, states) = pool.result.K;
  return true;
}

// The indicators of the assembled block-diagonal matrices from the groups'
// parts (twins counted once per copy), as the coupled solve would form them.
void DecoupledClosedForm::combine_hardness(int count) {
  hardness_ = ClosedFormHardness{};
  ClosedFormHardness::Parts& sum = hardness_.parts;
  for (int g = 0; g < count; ++g) {
    const ClosedFormHardness& h = *group_hardness_[static_cast<std::size_t>(g)];
    hardness_.sign_function = hardness_.sign_function && h.sign_function;
    hardness_.care_iterations = std::max(hardness_.care_iterations, h.care_iterations);
    hardness_.root_cancellation = std::max(hardness_.root_cancellation, h.root_cancellation);
    sum.closed_loop += h.parts.closed_loop;
    sum.commutator += h.parts.commutator;
    sum.gap_inverse += h.parts.gap_inverse;
    sum.input_weight += h.parts.input_weight;
    sum.terminal += h.parts.terminal;
    sum.terminal_inverse += h.parts.terminal_inverse;
    sum.root_diagonal_max = std::max(sum.root_diagonal_max, h.parts.root_diagonal_max);
    sum.root_diagonal_min = std::min(sum.root_diagonal_min, h.parts.root_diagonal_min);
  }
  constexpr double kTiny = std::numeric_limits<double>::min();
  hardness_.departure = sum.closed_loop > 0.0 ? std::sqrt(sum.commutator) / sum.closed_loop : 0.0;
  hardness_.root_spread = sum.root_diagonal_max / std::max(sum.root_diagonal_min, kTiny);
  hardness_.lyapunov_ratio =
      std::sqrt(sum.closed_loop) * std::sqrt(sum.gap_inverse) / std::max(std::sqrt(sum.input_weight), kTiny);
  if (sum.terminal > 0.0) hardness_.terminal_rcond = 1.0 / std::sqrt(sum.terminal * sum.terminal_inverse);
}

// The groups of a new problem, each group's earlier twin (or -1) and the
// slot of its pool's solver; false if the problem is coupled or has a group
// larger than kMaxGroupSize.
bool DecoupledClosedForm::plan(const Problem& p, const Eigen::Matrix<double, 6, 6>& S) {
  const auto coupled = [&](Eigen::Index i, Eigen::Index j) {
    return p.A(i, j) != 0.0 || p.A(j, i) != 0.0 || S(i, j) != 0.0 || p.Q(i, j) != 0.0 || p.F(i, j) != 0.0;
  };
  // Quick refusal of a connected coupling graph (the orientation
  // subsystem's, at every step of a flight): one pass over the states in
  // order, expanding those reached so far, stops once every state is reached
  // (the orientation subsystem: after rows 0 and 3). It reads A both ways and
  // S, Q, F one way (symmetric up to rounding); a state reached only after
  // its turn is not expanded. So the pass can miss a connection, never invent
  // one: when it does not reach every state, the union-find (every entry,
  // both ways) decides.
  unsigned reached = 1u;
  for (int k = 0; k < 6 && reached != 0x3fu; ++k) {
    if (!(reached & (1u << k))) continue;
    for (int j = 0; j < 6; ++j)
      if (!(reached & (1u << j)) && coupled(k, j)) reached |= 1u << j;
  }
  if (reached == 0x3fu) return false;
  const int count = groups_.find(6, coupled);
  if (count == 1) return false;
  for (int g = 0; g < count; ++g)
    if (groups_.size(g) > kMaxGroupSize) return false;
  std::array<int, kMaxGroupSize + 1> next_slot{};
  repeated_groups_ = 0;
  for (int g = 0; g < count; ++g) {
    int twin = 0;
    while (twin < g && !groups_.same_blocks(g, twin, p.A, S, p.Q, p.F)) ++twin;
    twin_[static_cast<std::size_t>(g)] = twin < g ? twin : -1;
    repeated_groups_ += twin < g;
    if (twin == g) slot_[static_cast<std::size_t>(g)] = next_slot[static_cast<std::size_t>(groups_.size(g))]++;
  }
  groups_solved_ = count;
  return true;
}

bool DecoupledClosedForm::solve(const Problem& p, const Eigen::Matrix<double, 6, 6>& S, double horizon_s,
                                Result& result) {
  // The same problem as the last success (in a flight: the translation
  // subsystem at every step, only tau changes): the same groups, and each
  // group's solver already holds its problem.
  const bool same_problem =
      have_plan_ && p.A == last_.A && p.B == last_.B && p.Q == last_.Q && p.R == last_.R && p.F == last_.F;
  if (!same_problem) {
    have_plan_ = false;
    if (!plan(p, S)) return false;
  }
  const int count = groups_solved_;
  terminal_is_root_ = true;
  result.K.setZero();
  RiccatiDiagnostics& d = result.diagnostics;
  d = RiccatiDiagnostics{};  // NaN: not yet seen (nan_aware_*)
  double exponential_norm_squared = 0.0;
  bool have_exponential_norm = false;
  std::array<double, 6> group_exponential_squared{};
  for (int g = 0; g < count; ++g) {
    const int twin = twin_[static_cast<std::size_t>(g)];
    if (twin >= 0) {  // the same problem as group `twin`: the same K, the same report
      groups_.copy_block(g, twin, result.K);
      exponential_norm_squared += group_exponential_squared[static_cast<std::size_t>(twin)];
      group_hardness_[static_cast<std::size_t>(g)] = group_hardness_[static_cast<std::size_t>(twin)];
      continue;
    }
    const auto size = groups_.size(g);
    const int slot = slot_[static_cast<std::size_t>(g)];
    const bool load = !same_problem;
    RiccatiDiagnostics part;
    const bool ok = size == 1   ? solve_group(ones_, slot, g, p, S, load, horizon_s, result, part)
                    : size == 2 ? solve_group(twos_, slot, g, p, S, load, horizon_s, result, part)
                                : solve_group(threes_, slot, g, p, S, load, horizon_s, result, part);
    if (!std::isnan(part.exponential_norm)) {
      have_exponential_norm = true;
      group_exponential_squared[static_cast<std::size_t>(g)] = part.exponential_norm * part.exponential_norm;
      exponential_norm_squared += group_exponential_squared[static_cast<std::size_t>(g)];
    }
    d.relative_residual = nan_aware_max(d.relative_residual, part.relative_residual);
    d.care_relative_residual = nan_aware_max(d.care_relative_residual, part.care_relative_residual);
    d.rcond_u11 = nan_aware_min(d.rcond_u11, part.rcond_u11);
    d.closed_loop_spectral_abscissa =
        nan_aware_max(d.closed_loop_spectral_abscissa, part.closed_loop_spectral_abscissa);
    d.error_estimate = nan_aware_max(d.error_estimate, part.error_estimate);
    d.iterations = std::max(d.iterations, part.iterations);
    d.rhs_evaluations += part.rhs_evaluations;
    d.warm_started = d.warm_started || part.warm_started;
    d.fell_back = d.fell_back || part.fell_back;
    if (!ok) {  // the group's status and message, naming it
      hardness_ = ClosedFormHardness{};
      return true;
    }
  }
  combine_hardness(count);
  if (have_exponential_norm) d.exponential_norm = std::sqrt(exponential_norm_squared);
  if (!same_problem) {
    last_ = p;
    have_plan_ = true;
  }
  return true;
}

}  // namespace qsddre::riccati
