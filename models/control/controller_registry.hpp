#pragma once
// Controllers by name (sddre, sdre, pd, smc), for --controller and --help.
// Built-ins are added in controller_registry.cpp; add() your own.

#include "models/control/controller.hpp"
#include "models/control/controller_options.hpp"
#include "solvers/common/registry.hpp"

namespace qsddre::control {

using ControllerRegistry = Registry<Controller, ControllerOptions>;

/// The registry with the built-in controllers already added.
ControllerRegistry& controller_registry();

}  // namespace qsddre::control
