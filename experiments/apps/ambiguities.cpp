// ambiguities: the measured effect of every reading of the paper we had to
// choose (papers/nekoo2022/choices.md, experiments/core/readings.hpp). Flies
// the Section 7.1 regulation and the Section 7.2 Cobra once per reading of
// the SDDRE and of the SMC law, each differing from the default in one choice
// (and the two SMC readings that each lower the error, together), and writes
//   table.csv    every reading: status, error, energy, Cobra metrics
//   table_i.csv  Table I both ways: one row per controller and reading (the
//                default and the literal readings), the paper's number beside
//   closest.csv  per controller and number of the paper, which reading comes
//                closest (|log(measured / paper)|) and what the default gives
#include <cmath>
#include <iostream>
#include <limits>

#include "experiments/core/experiment_cli.hpp"
#include "experiments/core/flight.hpp"
#include "experiments/core/paper_numbers.hpp"
#include "experiments/core/readings.hpp"

namespace qe = qsddre::experiments;
namespace qc = qsddre::control;

namespace {

struct Row {
  std::string name;        ///< "baseline", a reading, or readings joined by "+"
  std::string controller;  ///< "sddre", "smc", "pd"
  std::string description;
  qe::FlightOutcome regulation, cobra;
};

// The two SMC readings that each bring the regulation error down, together.
const std::vector<std::vector<std::string>> kSmcCombinations = {
    {"smc_literal_newtons", "smc_orientation_torque"},
};

Row fly_row(const qe::Scenario& regulation, const qe::Scenario& cobra, const std::string& controller,
            const std::vector<std::string>& names) {
  Row row{names.empty() ? "baseline" : "",
          controller,
          names.empty() ? qe::default_reading_description(controller) : "",
          {},
          {}};
  qe::Scenario r = regulation, c = cobra;
  for (const auto& n : names) {
    const qe::Reading* reading = qe::find_reading(n);
    reading->apply(r.controller);
    reading->apply(c.controller);
    row.name += (row.name.empty() ? "" : "+") + n;
    row.description += (row.description.empty() ? "" : "; ") + reading->description;
  }
  row.regulation = qe::fly(r, controller);
  row.cobra = qe::fly(c, controller);
  return row;
}

double distance_to_paper(double measured, double paper) {
  return measured > 0.0 && std::isfinite(measured) ? std::abs(std::log(measured / paper))
                                                   : std::numeric_limits<double>::infinity();
}

bool is_literal(const std::string& name) {
  return name == "b_t_literal" || name == "smc_literal_newtons";
}

qe::ExperimentOutput run(const qe::Scenario& regulation, const qe::ExperimentOptions& options) {
  qe::Scenario cobra = qe::load_scenario(qe::builtin_scenario_directory() / "cobra.json");
  apply_overrides(options, cobra);
  cobra.control_rate_hz = regulation.control_rate_hz;
  cobra.log_rate_hz = regulation.log_rate_hz;

  std::vector<Row> rows;
  for (const std::string controller : {"sddre", "smc"}) {
    rows.push_back(fly_row(regulation, cobra, controller, {}));
    for (const auto& reading : qe::readings())
      if (reading.controller == controller) rows.push_back(fly_row(regulation, cobra, controller, {reading.name}));
  }
  for (const auto& combination : kSmcCombinations) rows.push_back(fly_row(regulation, cobra, "smc", combination));
  rows.push_back(fly_row(regulation, cobra, "pd", {}));

  qe::Table table({"variant", "controller", "regulation_status", "regulation_position_error_mm", "regulation_energy",
                   "cobra_status", "cobra_position_error_mm", "cobra_peak_pitch_deg", "cobra_altitude_loss_m",
                   "description"});
  qe::ExperimentOutput out(table);
  qe::Table table_i({"controller", "reading", "regulation_status", "position_error_mm", "paper_position_error_mm",
                     "energy", "paper_energy", "cobra_status", "cobra_position_error_mm",
                     "paper_cobra_position_error_mm"});
  for (const auto& row : rows) {
    const auto& fr = row.regulation;
    const auto& fc = row.cobra;
    if (row.controller != "pd")
      out.table.add_row({row.name, row.controller, qe::reported_status(fr), qe::reported_position_error(fr, 4),
                         qe::reported_metric(fr, fr.metrics.energy, 6), qe::reported_status(fc),
                         qe::reported_position_error(fc, 4), qe::reported_metric(fc, fc.metrics.peak_pitch_deg, 4),
                         qe::reported_metric(fc, fc.metrics.altitude_loss_m, 4), row.description});
    if (row.name == "baseline" || is_literal(row.name) || row.name == "b_t_force") {
      const auto paper = qe::paper::table_i(row.controller);
      table_i.add_row({row.controller, row.name == "baseline" ? "default" : row.name, qe::reported_status(fr),
                       qe::reported_position_error(fr, 4), paper ? qe::Table::number(paper->position_error_mm, 6) : "",
                       qe::reported_metric(fr, fr.metrics.energy, 6), paper ? qe::Table::number(paper->energy, 6) : "",
                       qe::reported_status(fc), qe::reported_position_error(fc, 4),
                       row.controller == "sddre" ? qe::Table::number(qe::paper::kCobraSddrePositionErrorMm, 3) : ""});
    }
    if (!fr.message.empty())
      out.notes.push_back(row.name + " " + row.controller + " regulation stopped: " + fr.message);
    if (!fc.message.empty()) out.notes.push_back(row.name + " " + row.controller + " cobra stopped: " + fc.message);
  }

  // Which reading comes closest to each number of the paper.
  qe::Table closest(
      {"controller", "number", "paper", "default", "literal_reading", "literal", "closest_reading", "closest"});
  struct Number {
    std::string controller, label;
    double paper;
    double qe::FlightMetrics::*metric;
    bool cobra;
  };
  std::vector<Number> numbers;
  for (const std::string c : {"pd", "smc", "sddre"}) {
    const auto p = *qe::paper::table_i(c);
    numbers.push_back(
        {c, "Table I position error (mm)", p.position_error_mm, &qe::FlightMetrics::position_error_mm, false});
    numbers.push_back({c, "Table I energy", p.energy, &qe::FlightMetrics::energy, false});
  }
  numbers.push_back({"sddre", "Cobra position error (mm)", qe::paper::kCobraSddrePositionErrorMm,
                     &qe::FlightMetrics::position_error_mm, true});
  for (const auto& n : numbers) {
    const Row* best = nullptr;
    const Row* fallback = nullptr;
    const Row* literal = nullptr;
    for (const auto& row : rows) {
      if (row.controller != n.controller) continue;
      if (row.name == "baseline") fallback = &row;
      if (is_literal(row.name)) literal = &row;
      const auto value = [&](const Row* r) { return (n.cobra ? r->cobra : r->regulation).metrics.*n.metric; };
      if (best == nullptr || distance_to_paper(value(&row), n.paper) < distance_to_paper(value(best), n.paper))
        best = &row;
    }
    const auto cell = [&](const Row* r) {
      if (r == nullptr) return std::string("-");
      const qe::FlightOutcome& f = n.cobra ? r->cobra : r->regulation;
      return n.metric == &qe::FlightMetrics::energy ? qe::reported_metric(f, f.metrics.energy, 6)
                                                    : qe::reported_position_error(f, 4);
    };
    closest.add_row({n.controller, n.label, qe::Table::number(n.paper, 6), cell(fallback),
                     literal ? literal->name : "-", cell(literal), best->name == "baseline" ? "default" : best->name,
                     cell(best)});
  }
  if (!options.paper_scenario) {
    out.notes.push_back("not the paper's scenario: no Table I comparison (table_i.csv, closest.csv) written");
    return out;
  }
  out.files.emplace_back("table_i.csv", table_i.csv());
  out.files.emplace_back("table_i.md", table_i.markdown());
  out.files.emplace_back("closest.csv", closest.csv());
  out.files.emplace_back("closest.md", closest.markdown());
  out.notes.push_back("Table I both ways:\n\n" + table_i.markdown() + "\nClosest reading per number of the paper:\n\n" +
                      closest.markdown());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  // The scenario option names the regulation scenario; the Cobra is always cobra.json.
  const qe::ExperimentSpec spec{
      "ambiguities", "Measured effect of each ambiguous reading of the paper (SDDRE and SMC) on Table I and the Cobra",
      qe::quarter_rate_quick, "regulation.json"};
  return qe::run_experiment_main(argc, argv, spec, run, std::cout, std::cerr);
}
