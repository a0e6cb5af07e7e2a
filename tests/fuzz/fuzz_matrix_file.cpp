// Fuzz entry point: the plain-text matrix reader (see fuzz_entry_points.hpp).
#include <cstring>
#include <string_view>

#include "experiments/core/matrix_file.hpp"
#include "tests/fuzz/fuzz_entry_points.hpp"

namespace qsddre::fuzz {

int fuzz_matrix_file(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Eigen::MatrixXd matrix;
  try {
    matrix = experiments::parse_matrix_text(text, "fuzz.txt");
  } catch (const experiments::MatrixFileError& e) {
    // A rejection must say where: "fuzz.txt[:line]: problem".
    fuzz_require(std::string_view(e.what()).substr(0, 8) == "fuzz.txt", "MatrixFileError names the source");
    return 0;
  }
  fuzz_require(matrix.rows() >= 1 && matrix.cols() >= 1, "a parsed matrix is not empty");
  fuzz_require(matrix.allFinite(), "a parsed matrix is finite (non-finite entries are rejected)");
  // %.17g round-trips every finite double exactly (bitwise, so -0.0 stays -0.0).
  const Eigen::MatrixXd back = experiments::parse_matrix_text(experiments::format_matrix(matrix), "round-trip");
  fuzz_require(back.rows() == matrix.rows() && back.cols() == matrix.cols(), "round trip keeps the shape");
  fuzz_require(std::memcmp(back.data(), matrix.data(), sizeof(double) * static_cast<std::size_t>(matrix.size())) == 0,
               "round trip keeps every bit");
  return 0;
}

}  // namespace qsddre::fuzz
