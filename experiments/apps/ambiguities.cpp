// ambiguities: the measured effect of every reading of the paper we had to
// choose (DESIGN.md section 3, papers/nekoo2022/choices.md). Flies the
// Section 7.1 regulation and the Section 7.2 Cobra with the `sddre`
// controller once per variant, each differing from the baseline in one
// choice only, and tabulates what the choice changes.
#include <functional>
#include <iostream>

#include "experiments/core/experiment_cli.hpp"
#include "experiments/core/flight.hpp"

namespace qe = qsddre::experiments;
namespace qc = qsddre::control;
namespace qq = qsddre::quadrotor;

namespace {

struct Variant {
  std::string name;
  std::string description;
  std::function<void(qc::ControllerOptions&)> apply;
};

const std::vector<Variant>& variants() {
  static const std::vector<Variant> v = {
      {"baseline",
       "A_o block Q(2:4,2:4) (no 1/2), B_t = [0; I] (u_t an acceleration), hover identity in A_t, "
       "gyroscopic rate block, e_q = -q_des (x) q*",
       [](qc::ControllerOptions&) {}},
      {"a_o_exact_half", "A_o block 1/2 Q(2:4,2:4), exact Eq. (4)",
       [](qc::ControllerOptions& o) { o.sdc.quaternion_rate_factor = qq::QuaternionRateFactor::Exact; }},
      {"b_t_force", "B_t = [0; I/m], u_t a force (N), divided by m before the cascade",
       [](qc::ControllerOptions& o) { o.sdc.translation_input = qq::TranslationInput::Force; }},
      {"a_t_rotation", "A_t top-right block R(q) as printed (no hover identity)",
       [](qc::ControllerOptions& o) { o.sdc.translation_kinematics = qq::TranslationKinematics::RotationMatrix; }},
      {"a_o_cross_identity", "A_o rate block -J^-1 [nu2 x] (I read as identity)",
       [](qc::ControllerOptions& o) { o.sdc.orientation_rate_block = qq::OrientationRateBlock::CrossIdentity; }},
      {"e_q_body_frame", "e_q = q_des* (x) q (body-frame error)",
       [](qc::ControllerOptions& o) { o.quaternion_error = qc::QuaternionErrorConvention::BodyFrame; }},
      {"e_q_unnegated", "e_q = +q_des (x) q* (sign flipped)",
       [](qc::ControllerOptions& o) { o.quaternion_error = qc::QuaternionErrorConvention::Unnegated; }},
  };
  return v;
}

qe::ExperimentOutput run(const qe::Scenario& regulation, const qe::ExperimentOptions& options) {
  qe::Scenario cobra = qe::load_scenario(qe::builtin_scenario_directory() / "cobra.json");
  apply_overrides(options, cobra);
  cobra.control_rate_hz = regulation.control_rate_hz;
  cobra.log_rate_hz = regulation.log_rate_hz;
  qe::Table table({"variant", "regulation_status", "regulation_position_error_mm", "regulation_energy", "cobra_status",
                   "cobra_position_error_mm", "cobra_peak_pitch_deg", "cobra_altitude_loss_m", "description"});
  qe::ExperimentOutput out(table);
  for (const auto& v : variants()) {
    qe::Scenario r = regulation, c = cobra;
    v.apply(r.controller);
    v.apply(c.controller);
    const qe::FlightOutcome fr = qe::fly(r, "sddre");
    const qe::FlightOutcome fc = qe::fly(c, "sddre");
    out.table.add_row({v.name, std::string(qe::to_string(fr.status)),
                       qe::Table::number(fr.metrics.position_error_mm, 4), qe::Table::number(fr.metrics.energy, 6),
                       std::string(qe::to_string(fc.status)), qe::Table::number(fc.metrics.position_error_mm, 4),
                       qe::Table::number(fc.metrics.peak_pitch_deg, 4),
                       qe::Table::number(fc.metrics.altitude_loss_m, 4), v.description});
    if (!fr.message.empty()) out.notes.push_back(v.name + " regulation stopped: " + fr.message);
    if (!fc.message.empty()) out.notes.push_back(v.name + " cobra stopped: " + fc.message);
  }
  return out;
}

void make_quick(qe::Scenario& s) {
  s.control_rate_hz = 250.0;
  s.log_rate_hz = 50.0;
}

}  // namespace

int main(int argc, char** argv) {
  // The scenario option names the regulation scenario; the Cobra is always cobra.json.
  const qe::ExperimentSpec spec{
      "ambiguities", "Measured effect of each ambiguous reading of the paper on Table I and the Cobra (sddre)",
      make_quick, "regulation.json"};
  return qe::run_experiment_main(argc, argv, spec, run, std::cout, std::cerr);
}
