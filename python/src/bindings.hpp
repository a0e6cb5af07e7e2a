#pragma once
// The submodules of qsddre._qsddre, one binding file each (module.cpp joins them).

#include <pybind11/pybind11.h>

namespace qsddre::python {

void bind_riccati(pybind11::module_& m);      ///< riccati_bindings.cpp
void bind_plant(pybind11::module_& m);        ///< plant_bindings.cpp
void bind_experiments(pybind11::module_& m);  ///< experiment_bindings.cpp

}  // namespace qsddre::python
