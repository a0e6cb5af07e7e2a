// The controller registry. A new built-in controller is one class plus one
// registration line in add_builtins() below.
#include "models/control/controller_registry.hpp"

namespace qsddre::control {
namespace {

void add_builtins(ControllerRegistry& registry) {
  (void)registry;
}

}  // namespace

ControllerRegistry& controller_registry() {
  static ControllerRegistry registry = [] {
    ControllerRegistry r("controller");
    add_builtins(r);
    return r;
  }();
  return registry;
}

}  // namespace qsddre::control
