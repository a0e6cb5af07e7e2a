#pragma once
// The bindings' one contact with numpy's memory: a Python object -> the
// ArrayDescription that python/converters checks and copies from. Everything
// else the bindings pass is converted by these two functions.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string_view>

#include "python/converters/array_conversion.hpp"

namespace qsddre::python {

/// Any object numpy turns into an array (an ndarray, nested lists, a scalar);
/// throws ArrayConversionError naming argument otherwise.
[[nodiscard]] pybind11::array as_array(const pybind11::handle& object, std::string_view argument);
[[nodiscard]] ArrayDescription describe(const pybind11::array& array);

[[nodiscard]] inline Eigen::MatrixXd matrix_argument(const pybind11::handle& object, std::string_view argument) {
  const pybind11::array array = as_array(object, argument);
  return to_matrix(describe(array), argument);
}

[[nodiscard]] inline Eigen::VectorXd vector_argument(const pybind11::handle& object, std::string_view argument,
                                                     std::int64_t expected_size = -1, std::string_view what = {}) {
  const pybind11::array array = as_array(object, argument);
  return to_vector(describe(array), argument, expected_size, what);
}

}  // namespace qsddre::python
