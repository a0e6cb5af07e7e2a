// qsddre._qsddre: the compiled half of the qsddre Python package
// (python/qsddre/ is the other half, which users import).
#include <pybind11/pybind11.h>

#include "experiments/core/scenario.hpp"
#include "python/converters/array_conversion.hpp"
#include "python/src/bindings.hpp"
#include "solvers/common/registry.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_qsddre, m) {
  m.doc() = "qsddre C++ core (use the qsddre package, not this module)";
  // Bad input raises ValueError subclasses carrying the library's message.
  py::register_exception<qsddre::UnknownNameError>(m, "UnknownNameError", PyExc_ValueError);
  py::register_exception<qsddre::python::ArrayConversionError>(m, "ArrayError", PyExc_ValueError);
  py::register_exception<qsddre::experiments::InputError>(m, "InputError", PyExc_ValueError);
  auto riccati = m.def_submodule("riccati", "finite-horizon Riccati solvers and the CARE");
  qsddre::python::bind_riccati(riccati);
  auto plant = m.def_submodule("plant", "the two quadrotor plants, the SDC factorisations, quaternions");
  qsddre::python::bind_plant(plant);
  auto experiments = m.def_submodule("experiments", "closed-loop flights of a scenario; the Riccati accuracy study");
  qsddre::python::bind_experiments(experiments);
}
