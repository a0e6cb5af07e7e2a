#pragma once
// numpy arrays -> Eigen, without Python: the checks the Python bindings make on
// an array argument before the library sees it, written against a plain
// description of the array (element kind, item size, shape, byte strides) so
// that they are unit-tested and fuzzed under ASan/UBSan (which cannot load
// into the interpreter) and the bindings stay a thin shell around them.
//
// Accepted: any memory layout numpy produces (C order, Fortran order, slices
// with any stride, negative and zero strides, unaligned data: every element is
// read with memcpy through its byte offset), element types float64, float32
// (widened exactly) and integers whose values double represents exactly
// (|v| <= 2^53). Rejected with an ArrayConversionError naming the argument:
// the wrong number of dimensions, bool, complex and any other element type
// (valid choices named), an integer past 2^53 (rounding would silently change
// the problem). Shapes and finiteness of Riccati problems are NOT checked
// here: the library's own validation does that (validate_problem), so that
// Python reports the same text as the command-line tools.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace qsddre::python {

/// numpy's dtype.kind, reduced to what the conversion distinguishes.
enum class ElementKind { Float, SignedInteger, UnsignedInteger, Bool, Complex, Other };

/// What the bindings know about an array argument (numpy's buffer protocol).
/// data must cover every element the shape and strides address.
struct ArrayDescription {
  const void* data = nullptr;
  ElementKind kind = ElementKind::Float;
  int item_size_bytes = 8;
  bool native_byte_order = true;
  int dimensions = 2;                               ///< ndim
  std::array<std::int64_t, 2> shape{0, 0};          ///< first `dimensions` entries used
  std::array<std::int64_t, 2> strides_bytes{0, 0};  ///< may be negative or zero
  std::string dtype_name = "float64";               ///< for messages (numpy's dtype.name)
};

class ArrayConversionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A 2-D array as a matrix (a copy, in Eigen's column-major order).
[[nodiscard]] Eigen::MatrixXd to_matrix(const ArrayDescription& array, std::string_view argument);

/// A 1-D array as a vector; expected_size >= 0 also checks its length
/// (the message names the expected layout, e.g. "13 = the quaternion state").
[[nodiscard]] Eigen::VectorXd to_vector(const ArrayDescription& array, std::string_view argument,
                                        std::int64_t expected_size = -1, std::string_view what = {});

/// Throws ArrayConversionError naming argument and the first non-finite
/// entry (for inputs the library does not validate itself: plant states).
void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& values, std::string_view argument);

}  // namespace qsddre::python
