#pragma once
// The paper's Section 7.1 weights as controller options, for tests that build
// controllers without a scenario file (experiments/scenarios/regulation.json
// carries the same numbers for the experiments).
#include "models/control/controller_options.hpp"

namespace qsddre::testing {

inline control::ControllerOptions paper_controller_options() {
  control::ControllerOptions o;
  control::Vector6d qt, qo;
  qt << 0.1, 0.1, 0.1, 0.2, 0.2, 0.2;
  qo << 2, 2, 2, 0, 0, 0;
  o.translation.state_weight = qt.asDiagonal();
  o.translation.terminal_weight = 100 * o.translation.state_weight;
  o.orientation.state_weight = qo.asDiagonal();
  o.orientation.terminal_weight = 10 * o.orientation.state_weight;
  return o;
}

}  // namespace qsddre::testing
