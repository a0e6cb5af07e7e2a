#pragma once
// Named readings of the paper where it is ambiguous (papers/nekoo2022): each
// changes one choice of the SDDRE factorisation or of the SMC law from the
// default. A scenario selects them with its optional "variants" list, a
// command line with --variant NAME (repeatable); `ambiguities` flies each.

#include <string>
#include <vector>

#include "models/control/controller_options.hpp"

namespace qsddre::experiments {

struct Reading {
  std::string name;
  std::string controller;  ///< the registered controller whose law it changes ("sddre" or "smc")
  std::string description;
  void (*apply)(control::ControllerOptions&);
};

/// Every named reading, the SDDRE's first; "baseline" (the defaults) is not one.
[[nodiscard]] const std::vector<Reading>& readings();

/// The reading called `name`, or nullptr.
[[nodiscard]] const Reading* find_reading(const std::string& name);

/// "a, b, c": the valid names, for error messages.
[[nodiscard]] std::string reading_names();

/// What the defaults read, per controller (the ambiguity table's baseline rows).
[[nodiscard]] std::string default_reading_description(const std::string& controller);

}  // namespace qsddre::experiments
