// The controller registry. A new built-in controller is one class plus one
// registration line in add_builtins() below.
#include "models/control/controller_registry.hpp"

#include "models/control/euler_pd_controller.hpp"
#include "models/control/euler_smc_controller.hpp"
#include "models/control/sddre_controller.hpp"

namespace qsddre::control {
namespace {

void add_builtins(ControllerRegistry& registry) {
  using Options = ControllerOptions;
  registry.add("pd", "PD baseline of Section 7.1 on the Euler-angle model, through the cascade",
               [](const Options& o) { return std::make_unique<EulerPdController>(o.plant, o.pd, o.pitch_override); });
  registry.add(
      "sddre", "quaternion SDDRE cascade of Section 6 (Eqs. 25-28), finite horizon tf - t",
      [](const Options& o) { return std::make_unique<SddreController>("sddre", o.plant, o.sddre, o.pitch_override); });
  registry.add("sdre", "the same cascade with the infinite-horizon steady-state solver on both subsystems",
               [](const Options& o) {
                 SddreOptions steady = o.sddre;
                 steady.translation_solver = steady.orientation_solver = "steady-state";
                 return std::make_unique<SddreController>("sdre", o.plant, steady, o.pitch_override);
               });
  registry.add("smc", "sliding-mode baseline of Section 7.1 on the Euler-angle model, through the cascade",
               [](const Options& o) { return std::make_unique<EulerSmcController>(o.plant, o.smc, o.pitch_override); });
}

}  // namespace

ControllerRegistry& controller_registry() {
  return registry_instance<ControllerRegistry>("controller", add_builtins);
}

}  // namespace qsddre::control
