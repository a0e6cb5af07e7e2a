#pragma once
// Solver options from the outside: `--solver-option KEY=VALUE` and a
// scenario's "solver_options" object, validated against what the chosen
// solvers declare (RiccatiSolverRegistry::declare_options).
//
// KEY is a field of RiccatiSolverOptions (riccati_solver_options.hpp:
// care_method = sign-function | schur | newton, warm_start = on | off,
// verification = auto | always | off, or a
// number: imaginary_axis_tolerance, max_error_estimate; of its backward group
// max_step_s, max_integration_steps, relative_tolerance, absolute_tolerance;
// of its stepped group subinterval_s, max_subintervals: a grouped field's KEY
// is its own name) or an outside solver's own key, stored as text in
// options.extra.

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "solvers/riccati/finite_horizon/riccati_solver_options.hpp"

namespace qsddre::riccati {

using SolverOptionSetting = std::pair<std::string, std::string>;  ///< KEY, VALUE

/// Sets KEY = VALUE in options (a field, else options.extra[KEY]). Throws
/// std::invalid_argument naming the key and what it accepts when VALUE is not
/// one (a number that does not parse, is not finite, or is out of range; an
/// unknown enum word).
void set_solver_option(RiccatiSolverOptions& options, std::string_view key, std::string_view value);

/// Checks that every solver in `solvers` declares every key, then sets them.
/// Throws std::invalid_argument: riccati solver "s" has no option "k"; its
/// options: a, b (or: it declares none).
void apply_solver_options(RiccatiSolverOptions& options, const std::vector<SolverOptionSetting>& settings,
                          const std::vector<std::string>& solvers);

/// "KEY=VALUE" -> {KEY, VALUE}; throws std::invalid_argument when there is
/// no '=' or KEY is empty.
[[nodiscard]] SolverOptionSetting parse_solver_option(std::string_view text);

/// parse_solver_option() of each text, then apply_solver_options(): the
/// `--solver-option KEY=VALUE` flags of a command line, checked against every
/// solver in `solvers`.
void apply_solver_option_texts(RiccatiSolverOptions& options, const std::vector<std::string>& texts,
                               const std::vector<std::string>& solvers);

}  // namespace qsddre::riccati
