#include "experiments/study/riccati_accuracy.hpp"

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include "experiments/study/breakdown_theory.hpp"
#include "experiments/study/quadrotor_problems.hpp"
#include "solvers/riccati/finite_horizon/reference_solution.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qsddre::experiments {

std::vector<double> log_horizon_grid(int per_decade, double first_s, double last_s) {
  std::vector<double> grid;
  const double decades = std::log10(last_s / first_s);
  const int points = static_cast<int>(std::lround(decades * per_decade));
  for (int i = 0; i <= points; ++i) grid.push_back(first_s * std::pow(10.0, static_cast<double>(i) / per_decade));
  return grid;
}

namespace {

bool is_symmetric(const Eigen::MatrixXd& K) {
  // 1e-12 relative: the solvers symmetrise; anything larger was lost.
  return (K - K.transpose()).norm() <= 1e-12 * std::max(1.0, K.norm());
}

bool is_positive_definite(const Eigen::MatrixXd& K) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (K + K.transpose()), Eigen::EigenvaluesOnly);
  return eig.info() == Eigen::Success && eig.eigenvalues().minCoeff() > 0.0;
}

}  // namespace

std::vector<StudyProblem> accuracy_problem_set(bool quick) {
  std::vector<StudyProblem> problems{scalar_problem(), stiff_problem(), davison_maki_hard_problem()};
  for (auto& p : flown_quadrotor_problems(quick)) problems.push_back(std::move(p));
  for (int n : quick ? std::vector<int>{6, 12} : std::vector<int>{6, 12, 24, 48})
    problems.push_back(random_problem(n, 20221101));
  return problems;
}

riccati::RiccatiSolverOptions study_solver_options() {
  riccati::RiccatiSolverOptions options;
  options.backward.max_integration_steps = 200'000;
  return options;
}

std::vector<AccuracyRow> run_accuracy_study(const std::vector<StudyProblem>& problems,
                                            const std::vector<std::string>& solvers,
                                            const std::vector<double>& horizons_s,
                                            const riccati::RiccatiSolverOptions& options) {
  auto& registry = riccati::riccati_solver_registry();
  std::vector<AccuracyRow> rows;
  for (const auto& problem : problems) {
    std::vector<Eigen::MatrixXd> reference;
    reference.reserve(horizons_s.size());
    for (double tau : horizons_s) {
      const auto ref = riccati::reference_riccati_solution(problem.problem, tau);
      reference.push_back(ref.ok ? ref.K : Eigen::MatrixXd());
    }
    for (const auto& name : solvers) {
      auto solver = registry.create<riccati::DynamicRiccatiSolver>(
          name, options);  // one object per problem: warm starts act along the horizon grid
      // Integrating the dense DRE costs O(n^3) per RHS over n(n+1)/2 unknowns
      // (and CVODE's finite-difference Jacobian O(n^2) RHS): beyond n = 12 the
      // backward-* solvers would take hours on the grid, so they are skipped.
      const bool skipped = name.rfind("backward-", 0) == 0 && problem.problem.A.rows() > kMaxBackwardIntegrationSize;
      for (size_t h = 0; h < horizons_s.size(); ++h) {
        if (skipped) {
          rows.push_back({name, problem.name, horizons_s[h], std::nan(""), "skipped", false, false, 0.0});
          continue;
        }
        const auto start = std::chrono::steady_clock::now();
        const auto result = solver->solve(problem.problem, horizons_s[h]);
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        AccuracyRow row{
            name,  problem.name, horizons_s[h], std::nan(""), std::string(riccati::to_string(result.status)),
            false, false,        elapsed};
        if (result.K.size() == reference[h].size() && result.K.allFinite() && reference[h].size() > 0) {
          row.relative_error = (result.K - reference[h]).norm() / reference[h].norm();
          row.symmetric = is_symmetric(result.K);
          row.positive_definite = is_positive_definite(result.K);
        }
        rows.push_back(std::move(row));
      }
    }
  }
  return rows;
}

std::vector<AccuracySummary> summarise_accuracy(const std::vector<AccuracyRow>& rows) {
  std::vector<AccuracySummary> out;
  std::map<std::pair<std::string, std::string>, size_t> index;
  std::map<size_t, bool> still_accurate;
  for (const auto& row : rows) {
    const auto key = std::make_pair(row.solver, row.problem);
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, out.size()).first;
      out.push_back({row.solver, row.problem, 0.0, "none", std::numeric_limits<double>::infinity(), std::nan(""), 0,
                     std::nan(""), "n/a", "n/a", std::nan(""), std::nan("")});
      still_accurate[it->second] = true;
    }
    AccuracySummary& s = out[it->second];
    const bool success = row.status == "success";
    const bool accurate =
        success && row.relative_error <= kAccurateRelativeError && row.symmetric && row.positive_definite;
    // Silent failure: the solver said success but the number is wrong (1e-6:
    // two orders looser than "accurate", so it is unambiguous).
    if (success && row.solver != kInfiniteHorizonBaseline &&
        !(row.relative_error <= 1e-6 && row.symmetric && row.positive_definite))
      ++s.silent_failures;
    // Rows arrive in increasing horizon: an inaccurate row resets the tail.
    if (!accurate)
      s.accurate_from_s = std::nan("");
    else if (std::isnan(s.accurate_from_s))
      s.accurate_from_s = row.horizon_s;
    if (!still_accurate[it->second]) continue;
    if (accurate) {
      s.max_accurate_horizon_s = row.horizon_s;
    } else {
      still_accurate[it->second] = false;
      s.first_failure_horizon_s = row.horizon_s;
      s.first_failure =
          !success ? row.status + " at " + Table::number(row.horizon_s, 3) + " s"
                   : "error " + Table::number(row.relative_error, 2) + " at " + Table::number(row.horizon_s, 3) + " s";
    }
  }
  return out;
}

void add_breakdown_predictions(std::vector<AccuracySummary>& summary, const std::vector<StudyProblem>& problems,
                               const riccati::RiccatiSolverOptions& options) {
  std::map<std::string, std::pair<const StudyProblem*, HamiltonianRates>> by_name;
  for (const auto& p : problems) by_name.emplace(p.name, std::make_pair(&p, hamiltonian_rates(p.problem)));
  for (auto& s : summary) {
    const auto it = by_name.find(s.problem);
    if (it == by_name.end()) throw std::invalid_argument("add_breakdown_predictions: unknown problem " + s.problem);
    const BreakdownPrediction p = predicted_breakdown(s.solver, it->second.first->problem, it->second.second, options);
    s.predicted_breakdown_horizon_s = p.horizon_s;
    s.predicted_mechanism = p.mechanism;
    // A solver the study did not run (status skipped) has no measured breakdown.
    if (s.first_failure.rfind("skipped", 0) == 0) continue;
    if (!std::isnan(p.horizon_s))
      s.prediction_brackets =
          s.max_accurate_horizon_s <= p.horizon_s && p.horizon_s <= s.first_failure_horizon_s ? "yes" : "no";
    if (s.max_accurate_horizon_s > 0.0 && std::isfinite(s.first_failure_horizon_s)) {
      s.measured_breakdown_horizon_s = std::sqrt(s.max_accurate_horizon_s * s.first_failure_horizon_s);
      s.prediction_ratio = p.horizon_s / s.measured_breakdown_horizon_s;
    }
  }
}

Table problem_table(const std::vector<StudyProblem>& problems) {
  Table t({"problem", "n", "m", "fastest_rate_per_s", "slowest_rate_per_s", "description"});
  for (const auto& p : problems) {
    const HamiltonianRates r = hamiltonian_rates(p.problem);
    t.add_row({p.name, std::to_string(p.problem.A.rows()), std::to_string(p.problem.B.cols()),
               Table::number(r.fastest_per_s, 4), Table::number(r.slowest_per_s, 4), p.description});
  }
  return t;
}

Table accuracy_table(const std::vector<AccuracyRow>& rows) {
  Table t(
      {"solver", "problem", "horizon_s", "relative_error", "status", "symmetric", "positive_definite", "solve_time_s"});
  for (const auto& r : rows)
    t.add_row({r.solver, r.problem, Table::number(r.horizon_s, 4), Table::number(r.relative_error, 3), r.status,
               r.symmetric ? "true" : "false", r.positive_definite ? "true" : "false",
               Table::number(r.solve_time_s, 3)});
  return t;
}

Table accuracy_summary_table(const std::vector<AccuracySummary>& summary) {
  Table t({"solver", "problem", "max_accurate_horizon_s", "first_failure", "accurate_from_s", "silent_failures",
           "first_failure_horizon_s", "predicted_breakdown_horizon_s", "predicted_mechanism", "prediction_brackets",
           "measured_breakdown_horizon_s", "prediction_ratio"});
  for (const auto& s : summary)
    t.add_row({s.solver, s.problem, Table::number(s.max_accurate_horizon_s, 4), s.first_failure,
               Table::number(s.accurate_from_s, 4), std::to_string(s.silent_failures),
               Table::number(s.first_failure_horizon_s, 4), Table::number(s.predicted_breakdown_horizon_s, 3),
               s.predicted_mechanism, s.prediction_brackets, Table::number(s.measured_breakdown_horizon_s, 3),
               Table::number(s.prediction_ratio, 3)});
  return t;
}

}  // namespace qsddre::experiments
