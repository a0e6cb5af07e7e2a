// The study binaries' quick runs (the CI variant): their CSVs parse, carry the
// documented columns, and contain every registered solver and integrator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "solvers/ode/integrator.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/solver_registry.hpp"

namespace fs = std::filesystem;

namespace {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  [[nodiscard]] std::set<std::string> column(const std::string& name) const {
    std::set<std::string> out;
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) return out;
    const auto c = static_cast<std::size_t>(it - header.begin());
    for (const auto& r : rows) out.insert(r.at(c));
    return out;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

Csv read_csv(const fs::path& path) {
  std::ifstream in(path);
  Csv csv;
  std::string line;
  if (std::getline(in, line)) csv.header = split(line);
  while (std::getline(in, line)) {
    csv.rows.push_back(split(line));
    EXPECT_EQ(csv.rows.back().size(), csv.header.size()) << path << ": ragged row " << line;
  }
  return csv;
}

fs::path run_quick(const std::string& binary, const std::string& name) {
  const fs::path out = fs::path(QSDDRE_TEST_OUTPUT_DIR) / name;
  fs::remove_all(out);
  const std::string command = binary + " --quick --out " + out.string() + " > " + out.string() + ".log 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

void expect_columns(const Csv& csv, const std::vector<std::string>& columns) {
  for (const auto& c : columns)
    EXPECT_NE(std::find(csv.header.begin(), csv.header.end(), c), csv.header.end()) << "missing column " << c;
}

std::set<std::string> as_set(const std::vector<std::string>& v) {
  return {v.begin(), v.end()};
}

}  // namespace

TEST(StudyOutputs, RiccatiAccuracyCoversEverySolver) {
  const fs::path out = run_quick(QSDDRE_RICCATI_ACCURACY " --no-plots", "riccati_accuracy");
  const Csv table = read_csv(out / "table.csv");
  expect_columns(table,
                 {"solver", "problem", "horizon_s", "relative_error", "status", "symmetric", "positive_definite"});
  EXPECT_EQ(table.column("solver"), as_set(qsddre::riccati::riccati_solver_registry().names()));
  expect_columns(read_csv(out / "summary.csv"),
                 {"solver", "problem", "max_accurate_horizon_s", "first_failure", "first_failure_horizon_s",
                  "predicted_breakdown_horizon_s", "predicted_mechanism", "prediction_brackets"});
  // problems.csv: descriptions may hold quoted commas, so only its header is checked.
  std::ifstream problems(out / "problems.csv");
  std::string header;
  std::getline(problems, header);
  EXPECT_EQ(header, "problem,n,m,fastest_rate_per_s,slowest_rate_per_s,description");
  EXPECT_TRUE(fs::exists(out / "provenance.json"));
}

TEST(StudyOutputs, IntegratorStudyCoversEveryIntegrator) {
  const fs::path out = run_quick(QSDDRE_INTEGRATOR_STUDY " --no-plots", "integrator_study");
  const Csv plant = read_csv(out / "plant.csv");
  expect_columns(plant, {"flight", "integrator", "final_state_error", "observed_order", "rhs_evaluations_per_s",
                         "wall_time_per_simulated_s", "max_quaternion_norm_drift", "renormalisation"});
  EXPECT_EQ(plant.column("integrator"), as_set(qsddre::ode::integrator_registry().names()));
  EXPECT_EQ(plant.column("renormalisation"), (std::set<std::string>{"every-control-step", "none"}));
  const Csv riccati = read_csv(out / "riccati.csv");
  EXPECT_EQ(riccati.column("solver"), (std::set<std::string>{"backward-cvode", "backward-rk4"}));
}

// RK4's theoretical order is 4. Where the study measures an order (both
// errors >= 100 x the reference floor) it must be 4 within +-0.3: the floor
// moves it by <= 0.03, and the rest allows the h^5 term of the error to be up
// to ~60 % of the h^4 term at the coarser step (log2(1.6 / 1.3) = 0.3).
TEST(StudyOutputs, IntegratorStudyShowsRk4FourthOrder) {
  const fs::path out = run_quick(QSDDRE_INTEGRATOR_STUDY " --no-plots", "integrator_study_order");
  const Csv plant = read_csv(out / "plant.csv");
  expect_columns(plant, {"flight", "integrator", "observed_order", "order_note"});
  auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(plant.header.begin(), plant.header.end(), name) - plant.header.begin());
  };
  const std::size_t flight = col("flight"), integrator = col("integrator"), order = col("observed_order"),
                    note = col("order_note");
  ASSERT_LT(note, plant.header.size());
  std::set<std::string> flights_with_order;
  for (const auto& r : plant.rows) {
    const double observed = std::stod(r.at(order));
    if (std::isnan(observed)) {
      EXPECT_FALSE(r.at(note).empty()) << "observed_order nan without a reason: " << r.at(flight);
      continue;
    }
    EXPECT_EQ(r.at(integrator), "rk4");
    EXPECT_NEAR(observed, 4.0, 0.3) << r.at(flight);
    flights_with_order.insert(r.at(flight));
  }
  // Open loop (tumble at 10 Hz, spinning hover at 50 Hz) and closed loop at 20 Hz.
  EXPECT_EQ(flights_with_order,
            (std::set<std::string>{"closed_loop_regulation_sddre_20hz", "open_loop_tumble", "spinning_hover"}));
}

TEST(StudyOutputs, ClosedLoopMatrixCoversEverySolverAndIntegrator) {
  const fs::path out = run_quick(QSDDRE_CLOSED_LOOP_MATRIX, "closed_loop_matrix");
  const Csv table = read_csv(out / "table.csv");
  expect_columns(table,
                 {"scenario", "solver", "integrator", "position_error_mm", "energy", "max_orientation_gain_difference",
                  "solver_failures", "solver_fallbacks", "wall_time_per_simulated_s"});
  EXPECT_EQ(table.column("solver"), as_set(qsddre::riccati::riccati_solver_registry().names()));
  EXPECT_EQ(table.column("integrator"), as_set(qsddre::ode::integrator_registry().names()));
  EXPECT_EQ(table.column("scenario"), (std::set<std::string>{"cobra", "regulation"}));

  // Every failure is accounted for: solver_failure_detail's counts ("... x39 at
  // tau ...", one per subsystem and status) add up to solver_failures, so the
  // table says which status and which horizons; failures.md gives the messages.
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(table.header.begin(), table.header.end(), name) - table.header.begin());
  };
  const std::size_t failures = col("solver_failures"), detail = col("solver_failure_detail");
  ASSERT_LT(detail, table.header.size());
  long flights_with_failures = 0;
  for (const auto& r : table.rows) {
    const std::string& d = r.at(detail);
    long counted = 0;
    for (std::size_t at = d.find(" x"); at != std::string::npos; at = d.find(" x", at + 2))
      counted += std::stol(d.substr(at + 2));
    EXPECT_EQ(counted, std::stol(r.at(failures))) << r.at(1) << " " << r.at(2) << ": " << d;
    flights_with_failures += counted > 0;
  }
  // backward-rk4 at 1 ms refuses the orientation transient near tf (the
  // quick flights are 0.5 s, all within it), so the check is exercised.
  EXPECT_GT(flights_with_failures, 0);
  EXPECT_TRUE(fs::exists(out / "failures.md"));
}
