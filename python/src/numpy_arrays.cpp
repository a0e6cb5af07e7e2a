// Python object -> ArrayDescription (numpy_arrays.hpp).
#include "python/src/numpy_arrays.hpp"

#include <bit>
#include <string>

namespace py = pybind11;

namespace qsddre::python {

py::array as_array(const py::handle& object, std::string_view argument) {
  if (py::isinstance<py::array>(object)) return py::reinterpret_borrow<py::array>(object);
  py::array array = py::array::ensure(object);
  if (!array)
    throw ArrayConversionError(std::string(argument) + ": expected an array, got " +
                               py::str(py::type::handle_of(object).attr("__name__")).cast<std::string>());
  return array;
}

ArrayDescription describe(const py::array& array) {
  ArrayDescription d;
  d.data = array.data();
  const py::dtype dtype = array.dtype();
  switch (dtype.kind()) {
    case 'f':
      d.kind = ElementKind::Float;
      break;
    case 'i':
      d.kind = ElementKind::SignedInteger;
      break;
    case 'u':
      d.kind = ElementKind::UnsignedInteger;
      break;
    case 'b':
      d.kind = ElementKind::Bool;
      break;
    case 'c':
      d.kind = ElementKind::Complex;
      break;
    default:
      d.kind = ElementKind::Other;
      break;
  }
  d.item_size_bytes = static_cast<int>(dtype.itemsize());
  const char order = dtype.attr("byteorder").cast<std::string>().at(0);
  constexpr char kNative = std::endian::native == std::endian::little ? '<' : '>';
  d.native_byte_order = order == '=' || order == '|' || order == kNative;
  d.dimensions = static_cast<int>(array.ndim());
  for (int k = 0; k < d.dimensions && k < 2; ++k) {
    d.shape[k] = array.shape(k);
    d.strides_bytes[k] = array.strides(k);
  }
  d.dtype_name =
      py::str(py::handle(dtype)).cast<std::string>();  // "float64", "int32", ">f8" (a foreign byte order shows)
  return d;
}

}  // namespace qsddre::python
