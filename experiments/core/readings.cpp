#include "experiments/core/readings.hpp"

namespace qsddre::experiments {

namespace qc = control;
namespace qq = quadrotor;

const std::vector<Reading>& readings() {
  static const std::vector<Reading> all = {
      {"a_o_exact_half", "sddre", "A_o block 1/2 Q(2:4,2:4), exact Eq. (4)",
       [](qc::ControllerOptions& o) { o.sddre.sdc.quaternion_rate_factor = qq::QuaternionRateFactor::Exact; }},
      {"b_t_literal", "sddre",
       "B_t = [0; I/m] with R_t = I in the Riccati, u_t used as printed (an acceleration, no division by m)",
       [](qc::ControllerOptions& o) { o.sddre.sdc.translation_input = qq::TranslationInput::PrintedMassScaled; }},
      {"b_t_force", "sddre", "B_t = [0; I/m], u_t a force (N), divided by m before the cascade",
       [](qc::ControllerOptions& o) { o.sddre.sdc.translation_input = qq::TranslationInput::Force; }},
      {"a_t_rotation", "sddre", "A_t top-right block R(q) as printed (no hover identity)",
       [](qc::ControllerOptions& o) {
         o.sddre.sdc.translation_kinematics = qq::TranslationKinematics::RotationMatrix;
       }},
      {"a_o_cross_identity", "sddre", "A_o rate block -J^-1 [nu2 x] (I read as identity)",
       [](qc::ControllerOptions& o) { o.sddre.sdc.orientation_rate_block = qq::OrientationRateBlock::CrossIdentity; }},
      {"e_q_body_frame", "sddre", "e_q = q_des* (x) q (body-frame error)",
       [](qc::ControllerOptions& o) { o.sddre.quaternion_error = qc::QuaternionErrorConvention::BodyFrame; }},
      {"e_q_unnegated", "sddre", "e_q = +q_des (x) q* (sign flipped)",
       [](qc::ControllerOptions& o) { o.sddre.quaternion_error = qc::QuaternionErrorConvention::Unnegated; }},
      {"smc_literal_newtons", "smc",
       "u_t = B_t^-1 (...) = D xi1' - m K_t tanh(s_t / sigma) in N fed as printed, as the acceleration",
       [](qc::ControllerOptions& o) { o.smc.translation_output = qc::SmcTranslationOutput::AsPrinted; }},
      {"smc_surface_error_only", "smc", "s = e + Lambda e, the printed surface taken literally (no rate term)",
       [](qc::ControllerOptions& o) { o.smc.surface = qc::SmcSurface::ErrorOnly; }},
      {"smc_tanh_plus", "smc", "+K tanh(s / sigma) (sign of the correction flipped)",
       [](qc::ControllerOptions& o) { o.smc.tanh_sign = qc::SmcTanhSign::Plus; }},
      {"smc_orientation_torque", "smc",
       "K_o tanh(s_o / sigma) a generalised torque (N m) outside B_o^-1 = J_c, mapped by W^-T",
       [](qc::ControllerOptions& o) { o.smc.orientation_units = qc::SmcOrientationUnits::Torque; }},
  };
  return all;
}

const Reading* find_reading(const std::string& name) {
  for (const auto& r : readings())
    if (r.name == name) return &r;
  return nullptr;
}

std::string reading_names() {
  std::string out;
  for (const auto& r : readings()) out += (out.empty() ? "" : ", ") + r.name;
  return out;
}

std::string default_reading_description(const std::string& controller) {
  if (controller == "smc")
    return "s = e' + Lambda e, -K tanh(s / sigma), u_t (N) divided by m, K_o tanh an angular acceleration inside "
           "J_c";
  return "A_o block Q(2:4,2:4) (no 1/2), B_t = [0; I] (u_t an acceleration), hover identity in A_t, gyroscopic rate "
         "block, e_q = -q_des (x) q*";
}

}  // namespace qsddre::experiments
