#pragma once
// Names the Python side uses for the library's enums and option structs
// (the same spellings as the command-line tools and the scenario files).

#include <pybind11/pybind11.h>

#include <string>
#include <string_view>

#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

namespace qsddre::python {

/// Status by its to_string() name; throws std::invalid_argument naming the valid ones.
[[nodiscard]] riccati::RiccatiStatus riccati_status_from_name(std::string_view name, std::string_view argument);

/// The library's defaults, changed by the keys of options (the fields of
/// RiccatiSolverOptions by name); an unknown key or a wrong type throws
/// std::invalid_argument naming the valid keys.
[[nodiscard]] riccati::RiccatiSolverOptions solver_options_from_dict(const pybind11::dict& options);

}  // namespace qsddre::python
