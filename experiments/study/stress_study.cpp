// The stress study (see stress_study.hpp).
#include "experiments/study/stress_study.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "experiments/study/breakdown_theory.hpp"
#include "experiments/study/riccati_accuracy.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qsddre::experiments {

double StressPoint::ratio() const {
  if (status != "success" || !std::isfinite(relative_error)) return std::numeric_limits<double>::quiet_NaN();
  if (!(error_estimate > 0.0)) return relative_error > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  return relative_error / error_estimate;
}

namespace {

std::string verdict_of(const StressPoint& p, bool have_reference) {
  if (p.status == "skipped") return "skipped";
  if (p.status != "success") return "failure";
  if (!have_reference) return "no-reference";
  if (!(p.relative_error <= kStressLieError)) return "lie";
  return p.relative_error <= kStressAccurateError ? "accurate" : "middling";
}

}  // namespace

std::vector<StressPoint> run_stress_study(const std::vector<StressProblem>& problems,
                                          const std::vector<std::string>& solvers,
                                          const std::vector<double>& horizons_s, const StressReference& reference,
                                          const riccati::RiccatiSolverOptions& options) {
  auto& registry = riccati::riccati_solver_registry();
  std::vector<StressPoint> points;
  for (const StressProblem& problem : problems) {
    const riccati::DynamicProblem& p = problem.study.problem;
    const std::vector<Eigen::MatrixXd> K_ref = reference(p, horizons_s);
    for (const std::string& name : solvers) {
      auto solver = registry.create<riccati::DynamicRiccatiSolver>(name, options);
      const bool skipped = name.rfind("backward-", 0) == 0 && p.A.rows() > kMaxBackwardIntegrationSize;
      for (std::size_t h = 0; h < horizons_s.size(); ++h) {
        StressPoint point{name,
                          problem.study.name,
                          problem.problem_class,
                          static_cast<int>(p.A.rows()),
                          horizons_s[h],
                          "skipped",
                          std::nan(""),
                          std::nan(""),
                          ""};
        const bool have_reference = h < K_ref.size() && K_ref[h].size() > 0;
        if (!skipped) {
          const auto result = solver->solve(p, horizons_s[h]);
          point.status = std::string(riccati::to_string(result.status));
          point.error_estimate = result.diagnostics.error_estimate;
          if (have_reference && result.K.size() == K_ref[h].size() && result.K.allFinite())
            point.relative_error = (result.K - K_ref[h]).norm() / K_ref[h].norm();
        }
        point.verdict = verdict_of(point, have_reference);
        points.push_back(std::move(point));
      }
    }
  }
  return points;
}

namespace {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size()))) - 1;
  return values[std::min(index, values.size() - 1)];
}

}  // namespace

Table stress_summary_table(const std::vector<StressPoint>& points, bool by_class) {
  Table table(by_class ? std::vector<std::string>{"class", "solver", "points", "accurate", "middling", "failure", "lie",
                                                  "ratio_median", "ratio_p99", "ratio_max", "share_ratio_le_10",
                                                  "share_ratio_le_100"}
                       : std::vector<std::string>{"solver", "points", "accurate", "middling", "failure", "lie",
                                                  "ratio_median", "ratio_p99", "ratio_max", "share_ratio_le_10",
                                                  "share_ratio_le_100"});
  struct Tally {
    int points = 0, accurate = 0, middling = 0, failure = 0, lie = 0;
    std::vector<double> ratios;
  };
  std::map<std::pair<std::string, std::string>, Tally> tallies;
  std::vector<std::pair<std::string, std::string>> order;
  for (const StressPoint& p : points) {
    if (p.verdict == "skipped" || p.verdict == "no-reference") continue;
    const auto key = std::make_pair(by_class ? p.problem_class : std::string(), p.solver);
    if (!tallies.count(key)) order.push_back(key);
    Tally& t = tallies[key];
    ++t.points;
    t.accurate += p.verdict == "accurate";
    t.middling += p.verdict == "middling";
    t.failure += p.verdict == "failure";
    t.lie += p.verdict == "lie";
    if (const double ratio = p.ratio(); !std::isnan(ratio)) t.ratios.push_back(ratio);
  }
  for (const auto& key : order) {
    const Tally& t = tallies[key];
    auto share = [&](double bound) {
      if (t.ratios.empty()) return std::nan("");
      return static_cast<double>(
                 std::count_if(t.ratios.begin(), t.ratios.end(), [&](double r) { return r <= bound; })) /
             static_cast<double>(t.ratios.size());
    };
    std::vector<std::string> row;
    if (by_class) row.push_back(key.first);
    for (const std::string& cell :
         {key.second, std::to_string(t.points), std::to_string(t.accurate), std::to_string(t.middling),
          std::to_string(t.failure), std::to_string(t.lie), Table::number(quantile(t.ratios, 0.5), 3),
          Table::number(quantile(t.ratios, 0.99), 3), Table::number(quantile(t.ratios, 1.0), 3),
          Table::number(share(10.0), 4), Table::number(share(100.0), 4)})
      row.push_back(cell);
    table.add_row(row);
  }
  return table;
}

Table stress_points_table(const std::vector<StressPoint>& points) {
  Table table(
      {"solver", "problem", "class", "n", "horizon_s", "status", "relative_error", "error_estimate", "verdict"});
  for (const StressPoint& p : points)
    table.add_row({p.solver, p.problem, p.problem_class, std::to_string(p.n), Table::number(p.horizon_s, 4), p.status,
                   Table::number(p.relative_error, 4), Table::number(p.error_estimate, 4), p.verdict});
  return table;
}

double departure_from_normality(const Eigen::MatrixXd& A) {
  const double norm2 = A.squaredNorm();
  return norm2 > 0.0 ? (A.transpose() * A - A * A.transpose()).norm() / norm2 : 0.0;
}

Table stress_breakdown_table(const std::vector<StressProblem>& problems, const std::vector<StressPoint>& points,
                             const riccati::RiccatiSolverOptions& options) {
  Table table({"solver", "problem", "class", "departure", "predicted_breakdown_horizon_s", "max_accurate_horizon_s",
               "prediction_holds"});
  for (const std::string solver : {"lyapunov-positive", "state-transition"}) {
    for (const StressProblem& problem : problems) {
      const riccati::DynamicProblem& p = problem.study.problem;
      const BreakdownPrediction prediction = predicted_breakdown(solver, p, hamiltonian_rates(p), options);
      // points of this solver and problem, in horizon order
      double max_accurate = 0.0;
      bool broken = false, holds = true, any = false;
      for (const StressPoint& point : points) {
        if (point.solver != solver || point.problem != problem.study.name || point.verdict == "no-reference") continue;
        any = true;
        const bool accurate = point.verdict == "accurate";
        if (!accurate && point.horizon_s < prediction.horizon_s) holds = false;
        if (!accurate) broken = true;
        if (accurate && !broken) max_accurate = point.horizon_s;
      }
      if (!any) continue;
      table.add_row({solver, problem.study.name, problem.problem_class, Table::number(departure_from_normality(p.A), 3),
                     Table::number(prediction.horizon_s, 3), Table::number(max_accurate, 4), holds ? "yes" : "no"});
    }
  }
  return table;
}

}  // namespace qsddre::experiments
