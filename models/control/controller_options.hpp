#pragma once
// What a scenario (experiments/scenarios/*.json) gives the controllers: the
// controller's model of the plant, the Cobra pitch override of the cascade,
// and one options struct per controller class. The controller registry hands
// this to every factory; each factory passes its controller only the parts
// that controller reads (a PD controller never sees the SDDRE's solvers).

#include "models/control/cascade.hpp"
#include "models/control/pd_gains.hpp"
#include "models/control/sddre_options.hpp"
#include "models/control/smc_gains.hpp"
#include "models/quadrotor/parameters.hpp"

namespace qsddre::control {

struct ControllerOptions {
  quadrotor::QuadrotorParameters plant;  ///< the controller's model of the plant
  PitchOverride pitch_override;          ///< of the cascade, shared by every controller through it
  PdGains pd;
  SmcGains smc;
  SddreOptions sddre;
};

}  // namespace qsddre::control
