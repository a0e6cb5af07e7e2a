// numpy arrays -> Eigen (array_conversion.hpp).
#include "python/converters/array_conversion.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

namespace qsddre::python {
namespace {

// 2^53: every integer of at most this magnitude is a double. Compared as an
// integer: 2^53 + 1 rounds to 2^53 as a double and would pass a double test.
constexpr std::int64_t kLargestExactInteger = std::int64_t{1} << 53;

std::string shape_text(const ArrayDescription& a) {
  std::ostringstream os;
  os << "(";
  for (int d = 0; d < a.dimensions && d < 2; ++d) os << (d ? ", " : "") << a.shape[d];
  if (a.dimensions == 1) os << ",";
  os << ")";
  return os.str();
}

[[noreturn]] void fail(std::string_view argument, const std::string& problem) {
  throw ArrayConversionError(std::string(argument) + ": " + problem);
}

void check_element_type(const ArrayDescription& a, std::string_view argument) {
  const bool supported =
      (a.kind == ElementKind::Float && (a.item_size_bytes == 8 || a.item_size_bytes == 4)) ||
      ((a.kind == ElementKind::SignedInteger || a.kind == ElementKind::UnsignedInteger) &&
       (a.item_size_bytes == 1 || a.item_size_bytes == 2 || a.item_size_bytes == 4 || a.item_size_bytes == 8));
  if (!supported)
    fail(argument, "dtype " + a.dtype_name +
                       " is not supported; valid dtypes: float64, float32, (unsigned) integers up to 2^53 in "
                       "magnitude");
  if (!a.native_byte_order) fail(argument, "dtype " + a.dtype_name + " is not in the machine's byte order");
}

/// The element at byte offset `offset` from data, as a double.
double element(const ArrayDescription& a, std::int64_t offset, std::string_view argument) {
  const auto* bytes = static_cast<const unsigned char*>(a.data) + offset;
  auto read = [bytes](auto value) {
    std::memcpy(&value, bytes, sizeof(value));
    return value;
  };
  switch (a.kind) {
    case ElementKind::Float:
      return a.item_size_bytes == 8 ? read(double{}) : static_cast<double>(read(float{}));
    case ElementKind::SignedInteger: {
      std::int64_t v = 0;
      switch (a.item_size_bytes) {
        case 1:
          v = read(std::int8_t{});
          break;
        case 2:
          v = read(std::int16_t{});
          break;
        case 4:
          v = read(std::int32_t{});
          break;
        default:
          v = read(std::int64_t{});
          break;
      }
      if (v > kLargestExactInteger || v < -kLargestExactInteger)
        fail(argument, "integer entry " + std::to_string(v) + " is beyond 2^53 and has no exact double");
      return static_cast<double>(v);
    }
    case ElementKind::UnsignedInteger: {
      std::uint64_t v = 0;
      switch (a.item_size_bytes) {
        case 1:
          v = read(std::uint8_t{});
          break;
        case 2:
          v = read(std::uint16_t{});
          break;
        case 4:
          v = read(std::uint32_t{});
          break;
        default:
          v = read(std::uint64_t{});
          break;
      }
      if (v > static_cast<std::uint64_t>(kLargestExactInteger))
        fail(argument, "integer entry " + std::to_string(v) + " is beyond 2^53 and has no exact double");
      return static_cast<double>(v);
    }
    default:
      break;
  }
  fail(argument, "dtype " + a.dtype_name + " is not supported");
}

}  // namespace

Eigen::MatrixXd to_matrix(const ArrayDescription& array, std::string_view argument) {
  if (array.dimensions != 2)
    fail(argument, "must be a 2-D array, got " + std::to_string(array.dimensions) + "-D" +
                       (array.dimensions == 1 ? " with shape " + shape_text(array) : std::string()));
  check_element_type(array, argument);
  if (array.shape[0] < 0 || array.shape[1] < 0) fail(argument, "has a negative extent");
  Eigen::MatrixXd out(array.shape[0], array.shape[1]);
  for (std::int64_t i = 0; i < array.shape[0]; ++i)
    for (std::int64_t j = 0; j < array.shape[1]; ++j)
      out(i, j) = element(array, i * array.strides_bytes[0] + j * array.strides_bytes[1], argument);
  return out;
}

Eigen::VectorXd to_vector(const ArrayDescription& array, std::string_view argument, std::int64_t expected_size,
                          std::string_view what) {
  if (array.dimensions != 1)
    fail(argument, "must be a 1-D array, got " + std::to_string(array.dimensions) + "-D" +
                       (array.dimensions == 2 ? " with shape " + shape_text(array) : std::string()));
  check_element_type(array, argument);
  if (array.shape[0] < 0) fail(argument, "has a negative extent");
  if (expected_size >= 0 && array.shape[0] != expected_size)
    fail(argument, "has " + std::to_string(array.shape[0]) + " entries, must have " + std::to_string(expected_size) +
                       (what.empty() ? std::string() : " (" + std::string(what) + ")"));
  Eigen::VectorXd out(array.shape[0]);
  for (std::int64_t i = 0; i < array.shape[0]; ++i) out(i) = element(array, i * array.strides_bytes[0], argument);
  return out;
}

void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& values, std::string_view argument) {
  for (Eigen::Index j = 0; j < values.cols(); ++j)
    for (Eigen::Index i = 0; i < values.rows(); ++i)
      if (!std::isfinite(values(i, j))) {
        std::ostringstream os;
        os << "entry " << (values.cols() == 1 ? std::to_string(i) : std::to_string(i) + ", " + std::to_string(j))
           << " is " << values(i, j) << " (must be finite)";
        fail(argument, os.str());
      }
}

}  // namespace qsddre::python
