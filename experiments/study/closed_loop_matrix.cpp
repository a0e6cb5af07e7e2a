#include "experiments/study/closed_loop_matrix.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <sstream>

#include "experiments/core/flight.hpp"
#include "experiments/study/quadrotor_problems.hpp"
#include "solvers/riccati/finite_horizon/reference_solution.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace qsddre::experiments {

namespace {

Eigen::MatrixXd gain(const riccati::DynamicProblem& p, const Eigen::MatrixXd& K) {
  return p.R.llt().solve(p.B.transpose() * K);
}

// Largest gain difference of `solver_name` against the reference over
// `samples` logged states spread evenly along the series, relative to the
// largest reference gain along the way: max ||G - G_ref||_F / max ||G_ref||_F.
// (Pointwise relative errors are meaningless where G_ref = 0, as for the
// orientation subsystem at tf, where K = F_o has no rate block.)
std::pair<double, double> gain_difference_along(const Scenario& s, const TimeSeries& series,
                                                const std::string& solver_name, int samples) {
  auto& registry = riccati::riccati_solver_registry();
  auto solver = registry.create<riccati::DynamicRiccatiSolver>(solver_name, s.controller.sddre.solver_options);
  const std::size_t t_col = series.column_index("t_s");
  struct Worst {
    double difference = 0.0, scale = 0.0;
    void add(const riccati::DynamicProblem& problem, const riccati::ReferenceSolution& ref, const Eigen::MatrixXd& K,
             bool ok) {
      const Eigen::MatrixXd g_ref = gain(problem, ref.K);
      scale = std::max(scale, g_ref.norm());
      difference = ok && ref.ok ? std::max(difference, (gain(problem, K) - g_ref).norm())
                                : std::numeric_limits<double>::infinity();
    }
    [[nodiscard]] double relative() const { return scale > 0.0 ? difference / scale : difference; }
  } translation, orientation;
  const std::size_t rows = series.row_count();
  for (int k = 0; k < samples && rows > 0; ++k) {
    const std::size_t r = (rows - 1) * static_cast<std::size_t>(k) / std::max(1, samples - 1);
    const quadrotor::QuaternionState x = logged_quaternion_state(series, r);
    const double horizon_s = std::max(s.final_time_s - series.value(r, t_col), 0.0);
    const SubsystemProblems p = subsystem_problems_at(s, x);
    for (auto [problem, worst] : {std::pair{&p.translation, &translation}, std::pair{&p.orientation, &orientation}}) {
      const auto ref = riccati::reference_riccati_solution(*problem, horizon_s);
      const auto got = solver->solve(*problem, horizon_s);
      worst->add(*problem, ref, got.K, got.ok());
    }
  }
  return {translation.relative(), orientation.relative()};
}

// Which solves failed, from the flight's typed per-status counts: per
// subsystem, each failure status with its count and the horizon range.
std::string solver_failure_detail(const FlightOutcome& flown) {
  std::ostringstream os;
  os.precision(3);
  for (const auto& [subsystem, stats] :
       {std::pair{"translation", &flown.translation_solves}, std::pair{"orientation", &flown.orientation_solves}}) {
    if (stats->failures() == 0) continue;
    if (os.tellp() > 0) os << "; ";
    os << subsystem;
    for (std::size_t i = 0; i < riccati::kRiccatiStatusCount; ++i) {
      const auto status = static_cast<riccati::RiccatiStatus>(i);
      if (status != riccati::RiccatiStatus::Success && stats->statuses[status] > 0)
        os << " " << riccati::to_string(status) << " x" << stats->statuses[status];
    }
    os << " at tau " << stats->min_failed_horizon_s << ".." << stats->max_failed_horizon_s << " s";
  }
  return os.str();
}

}  // namespace

std::vector<MatrixRow> run_closed_loop_matrix(const Scenario& scenario, const MatrixOptions& options) {
  std::vector<MatrixRow> rows;
  for (const auto& solver : options.solvers) {
    for (const auto& integrator : options.integrators) {
      Scenario s = scenario;
      s.controller.sddre.translation_solver = s.controller.sddre.orientation_solver = solver;
      s.integrator = integrator;
      const FlightOutcome flown = fly(s, "sddre");
      MatrixRow row;
      row.scenario = scenario.name;
      row.solver = solver;
      row.integrator = integrator;
      row.status = std::string(to_string(flown.status));
      row.position_error_mm = flown.metrics.position_error_mm;
      row.energy = flown.metrics.energy;
      row.solver_failures = flown.solver_failures;
      row.solver_failure_detail = solver_failure_detail(flown);
      row.last_solver_failure = flown.last_solver_failure;
      row.solver_fallbacks = flown.solver_fallbacks;
      row.wall_time_per_simulated_s = flown.wall_time_s / std::max(flown.stop_time_s, 1e-9);
      std::tie(row.max_translation_gain_difference, row.max_orientation_gain_difference) =
          gain_difference_along(s, flown.series, solver, options.gain_samples);
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

Table closed_loop_matrix_table(const std::vector<MatrixRow>& rows) {
  Table t({"scenario", "solver", "integrator", "status", "position_error_mm", "energy",
           "max_translation_gain_difference", "max_orientation_gain_difference", "solver_failures",
           "solver_failure_detail", "solver_fallbacks", "wall_time_per_simulated_s"});
  for (const auto& r : rows)
    t.add_row({r.scenario, r.solver, r.integrator, r.status, Table::number(r.position_error_mm, 4),
               Table::number(r.energy, 6), Table::number(r.max_translation_gain_difference, 3),
               Table::number(r.max_orientation_gain_difference, 3), std::to_string(r.solver_failures),
               r.solver_failure_detail, std::to_string(r.solver_fallbacks),
               Table::number(r.wall_time_per_simulated_s, 3)});
  return t;
}

}  // namespace qsddre::experiments
