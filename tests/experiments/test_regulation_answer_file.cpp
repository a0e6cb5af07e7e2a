// Answer-file test (SUNDIALS' .out habit): a 2 s Section 7.1 regulation of
// every controller is compared with the CSVs stored in
// tests/experiments/expected/regulation_2s, so an accidental change of
// behaviour fails CI. Regenerate deliberately with
//   build/release/bin/regulation --scenario tests/experiments/data/regulation_2s.json
//       --out /tmp/r --no-plots
//   cp /tmp/r/regulation_*.csv tests/experiments/expected/regulation_2s/
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "experiments/core/flight.hpp"
#include "models/control/controller_registry.hpp"

namespace qe = qsddre::experiments;

namespace {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  Csv csv;
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::vector<double> row;
    for (std::string cell; std::getline(ls, cell, ',');) row.push_back(std::stod(cell));
    csv.rows.push_back(row);
  }
  return csv;
}

}  // namespace

class RegulationAnswerFile : public ::testing::TestWithParam<std::string> {};

TEST_P(RegulationAnswerFile, MatchesTheStoredTimeSeries) {
  const std::string data = QSDDRE_TEST_DATA_DIR;
  const qe::Scenario s = qe::load_scenario(data + "/data/regulation_2s.json");
  const qe::FlightOutcome f = qe::fly(s, GetParam());
  ASSERT_EQ(f.status, qe::RunStatus::Completed) << f.message;
  const Csv expected = read_csv(data + "/expected/regulation_2s/regulation_" + GetParam() + ".csv");
  ASSERT_EQ(f.series.row_count(), expected.rows.size());
  for (const char* column :
       {"t_s", "x_m", "y_m", "z_m", "vx_m_per_s", "vy_m_per_s", "vz_m_per_s", "p_rad_per_s", "q_rad_per_s",
        "r_rad_per_s", "qw", "qx", "qy", "qz", "thrust_n", "torque_x_nm", "torque_y_nm", "torque_z_nm"}) {
    const auto at = std::find(expected.header.begin(), expected.header.end(), column);
    ASSERT_NE(at, expected.header.end()) << column;
    const auto j = static_cast<std::size_t>(at - expected.header.begin());
    const std::vector<double> ours = f.series.column(column);
    for (std::size_t i = 0; i < ours.size(); ++i) {
      const double want = expected.rows[i][j];
      // The file holds 12 significant digits; another compiler or libm changes
      // the last bits, which 400 closed-loop steps amplify little: 1e-7
      // relative plus 1e-10 absolute (values that pass through zero).
      EXPECT_NEAR(ours[i], want, 1e-10 + 1e-7 * std::abs(want)) << column << " row " << i;
      if (std::abs(ours[i] - want) > 1e-10 + 1e-7 * std::abs(want)) return;  // one report per run is enough
    }
  }
}

// Every registered controller: a new one needs its answer file (expected/regulation_2s/).
INSTANTIATE_TEST_SUITE_P(EveryController, RegulationAnswerFile,
                         ::testing::ValuesIn(qsddre::control::controller_registry().names()));
