// See solver_options.hpp.
#include "solvers/riccati/solver_options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "solvers/riccati/solver_registry.hpp"

namespace qsddre::riccati {
namespace {

std::invalid_argument bad_value(std::string_view key, std::string_view value, const std::string& accepted) {
  return std::invalid_argument("solver option " + std::string(key) + "=" + std::string(value) + ": " + accepted);
}

/// A finite number >= min (and > 0 when positive), the whole text.
double number(std::string_view key, std::string_view value, double min, bool positive) {
  const std::string text(value);
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(text.c_str(), &end);
  const bool parsed = !text.empty() && end == text.c_str() + text.size() && errno == 0 && std::isfinite(x);
  if (!parsed || x < min || (positive && !(x > 0.0)))
    throw bad_value(key, value, positive ? "must be a finite number > 0" : "must be a finite number >= 0");
  return x;
}

bool on_off(std::string_view key, std::string_view value) {
  if (value != "on" && value != "off") throw bad_value(key, value, "valid choices: on, off");
  return value == "on";
}

long count(std::string_view key, std::string_view value) {
  const double x = number(key, value, 1.0, true);
  if (x != std::floor(x) || x > static_cast<double>(std::numeric_limits<long>::max()))
    throw bad_value(key, value, "must be a whole number >= 1");
  return static_cast<long>(x);
}

}  // namespace

void set_solver_option(RiccatiSolverOptions& o, std::string_view key, std::string_view value) {
  if (key == "care_method") {
    if (value == "sign-function")
      o.care_method = CareMethod::SignFunction;
    else if (value == "schur")
      o.care_method = CareMethod::Schur;
    else if (value == "newton")
      o.care_method = CareMethod::Newton;
    else
      throw bad_value(key, value, "valid choices: sign-function, schur, newton");
  } else if (key == "warm_start") {
    o.warm_start = on_off(key, value) ? WarmStart::On : WarmStart::Off;
  } else if (key == "verification") {
    if (value == "auto")
      o.verification = Verification::Auto;
    else if (value == "always")
      o.verification = Verification::Always;
    else if (value == "off")
      o.verification = Verification::Off;
    else
      throw bad_value(key, value, "valid choices: auto, always, off");
  } else if (key == "decoupling") {
    o.decoupling = on_off(key, value) ? Decoupling::On : Decoupling::Off;
  } else if (key == "imaginary_axis_tolerance") {
    o.imaginary_axis_tolerance = number(key, value, 0.0, true);
  } else if (key == "max_error_estimate") {
    o.max_error_estimate = number(key, value, 0.0, true);
  } else if (key == "max_step_s") {
    o.backward.max_step_s = number(key, value, 0.0, true);
  } else if (key == "max_integration_steps") {
    o.backward.max_integration_steps = count(key, value);
  } else if (key == "relative_tolerance") {
    o.backward.relative_tolerance = number(key, value, 0.0, true);
  } else if (key == "absolute_tolerance") {
    o.backward.absolute_tolerance = number(key, value, 0.0, true);
  } else if (key == "subinterval_s") {
    o.stepped.subinterval_s = number(key, value, 0.0, false);  // 0 = chosen from the spectrum
  } else if (key == "max_subintervals") {
    o.stepped.max_subintervals = count(key, value);
  } else {
    o.extra[std::string(key)] = std::string(value);
  }
}

void apply_solver_options(RiccatiSolverOptions& options, const std::vector<SolverOptionSetting>& settings,
                          const std::vector<std::string>& solvers) {
  const auto& registry = riccati_solver_registry();
  for (const auto& [key, value] : settings) {
    for (const auto& solver : solvers) {
      const std::vector<std::string> keys = registry.option_keys(solver);
      bool declared = false;
      std::string listing;
      for (const auto& k : keys) {
        declared = declared || k == key;
        listing += (listing.empty() ? "" : ", ") + k;
      }
      if (!declared)
        throw std::invalid_argument("solver option " + key + "=" + value + ": riccati solver \"" + solver +
                                    "\" has no option \"" + key + "\"; " +
                                    (keys.empty() ? std::string("it declares none") : "its options: " + listing));
    }
    set_solver_option(options, key, value);
  }
}

SolverOptionSetting parse_solver_option(std::string_view text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos || equals == 0)
    throw std::invalid_argument("solver option \"" + std::string(text) + "\": expected KEY=VALUE");
  return {std::string(text.substr(0, equals)), std::string(text.substr(equals + 1))};
}

void apply_solver_option_texts(RiccatiSolverOptions& options, const std::vector<std::string>& texts,
                               const std::vector<std::string>& solvers) {
  std::vector<SolverOptionSetting> settings;
  settings.reserve(texts.size());
  for (const auto& text : texts) settings.push_back(parse_solver_option(text));
  apply_solver_options(options, settings, solvers);
}

}  // namespace qsddre::riccati
