// Fuzz entry point: the Python bindings' numpy -> Eigen conversion
// (python/converters/array_conversion.hpp; see fuzz_entry_points.hpp).
//
// Byte layout (missing bytes read as 0):
//   byte 0: element kind (% 6: float, int, uint, bool, complex, other)
//   byte 1: item size (% 5 -> 1, 2, 4, 8, 16 bytes)
//   byte 2: dimensions (% 4 -> 0..3);  byte 3: byte order (bit 0 set: foreign)
//   bytes 4, 5: shape (% 6 each)
//   bytes 6, 7: strides in items (signed: (b % 17) - 8) plus, bit 7 of
//           byte 8, one extra byte of offset (unaligned data)
//   the rest: the array's bytes.
// The description is made consistent with the buffer (data placed so that
// every addressed element lies inside it) as numpy guarantees; an input whose
// shape and strides need more bytes than it has is skipped. Properties: a
// conversion either succeeds with the described shape, float64 entries equal
// bit for bit to the bytes at their offsets and integer entries exactly, or
// throws ArrayConversionError naming the argument; nothing else escapes.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "python/converters/array_conversion.hpp"
#include "tests/fuzz/fuzz_entry_points.hpp"

namespace qsddre::fuzz {
namespace {

std::uint8_t at(const std::uint8_t* data, std::size_t size, std::size_t i) {
  return i < size ? data[i] : 0;
}

}  // namespace

int fuzz_array_conversion(const std::uint8_t* data, std::size_t size) {
  namespace qp = qsddre::python;
  constexpr std::size_t kHeader = 9;
  static const qp::ElementKind kinds[6] = {qp::ElementKind::Float,           qp::ElementKind::SignedInteger,
                                           qp::ElementKind::UnsignedInteger, qp::ElementKind::Bool,
                                           qp::ElementKind::Complex,         qp::ElementKind::Other};
  static const int item_sizes[5] = {1, 2, 4, 8, 16};
  qp::ArrayDescription d;
  d.kind = kinds[at(data, size, 0) % 6];
  d.item_size_bytes = item_sizes[at(data, size, 1) % 5];
  d.dimensions = at(data, size, 2) % 4;
  d.native_byte_order = (at(data, size, 3) & 1) == 0;
  d.shape = {at(data, size, 4) % 6, at(data, size, 5) % 6};
  d.strides_bytes = {((at(data, size, 6) % 17) - 8) * std::int64_t{d.item_size_bytes},
                     ((at(data, size, 7) % 17) - 8) * std::int64_t{d.item_size_bytes}};
  const std::int64_t unaligned = (at(data, size, 8) & 0x80) ? 1 : 0;
  d.dtype_name = "fuzzed";
  const std::vector<std::uint8_t> payload(data + std::min(size, kHeader), data + size);

  // Byte range the description addresses (first two dimensions; to_matrix /
  // to_vector reject other dimension counts before reading).
  const int used = std::clamp(d.dimensions, 1, 2);
  std::int64_t low = 0, high = 0;
  for (int k = 0; k < used; ++k) {
    if (d.shape[k] == 0) {
      low = high = 0;
      break;
    }
    const std::int64_t reach = (d.shape[k] - 1) * d.strides_bytes[k];
    (reach < 0 ? low : high) += reach;
  }
  const std::int64_t needed = high - low + d.item_size_bytes + unaligned;
  if (needed > static_cast<std::int64_t>(payload.size())) return 0;
  std::vector<std::uint8_t> buffer(payload);
  const std::uint8_t* origin = buffer.data() + unaligned - low;
  d.data = origin;

  auto expected_float64 = [&](std::int64_t offset) {
    double v;
    std::memcpy(&v, origin + offset, sizeof v);
    return v;
  };
  auto check_entry = [&](double got, std::int64_t offset) {
    if (d.kind == qp::ElementKind::Float && d.item_size_bytes == 8) {
      const double want = expected_float64(offset);
      fuzz_require(std::memcmp(&want, &got, sizeof got) == 0, "float64 entry not copied bit for bit");
    } else if (d.kind == qp::ElementKind::SignedInteger || d.kind == qp::ElementKind::UnsignedInteger) {
      fuzz_require(got == std::floor(got) && std::abs(got) <= 9007199254740992.0, "integer entry not exact");
    }
  };
  try {
    const Eigen::MatrixXd m = qp::to_matrix(d, "A");
    fuzz_require(d.dimensions == 2 && m.rows() == d.shape[0] && m.cols() == d.shape[1], "matrix of the wrong shape");
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j) check_entry(m(i, j), i * d.strides_bytes[0] + j * d.strides_bytes[1]);
  } catch (const qp::ArrayConversionError& e) {
    fuzz_require(std::strncmp(e.what(), "A: ", 3) == 0, "conversion error does not name the argument");
  }
  try {
    const Eigen::VectorXd v = qp::to_vector(d, "x", d.shape[1] == 5 ? -1 : d.shape[1], "the expected length");
    fuzz_require(d.dimensions == 1 && v.size() == d.shape[0], "vector of the wrong length");
    for (Eigen::Index i = 0; i < v.size(); ++i) check_entry(v(i), i * d.strides_bytes[0]);
    try {
      qp::require_finite(v, "x");
      fuzz_require(v.allFinite(), "non-finite entry passed require_finite");
    } catch (const qp::ArrayConversionError& e) {
      fuzz_require(!v.allFinite() && std::strncmp(e.what(), "x: entry ", 9) == 0, "require_finite misreported");
    }
  } catch (const qp::ArrayConversionError& e) {
    fuzz_require(std::strncmp(e.what(), "x: ", 3) == 0, "conversion error does not name the argument");
  }
  return 0;
}

}  // namespace qsddre::fuzz
