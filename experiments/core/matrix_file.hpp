#pragma once
// Plain-text matrices in the format numpy.savetxt and Octave's `save -ascii`
// write: one row per line, entries separated by whitespace, `#` starts a
// comment that runs to the end of the line, blank lines are ignored. A file
// with one number per line is a column vector. Errors name the file and line.

#include <Eigen/Core>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace qsddre::experiments {

/// Unusable matrix input; what() reads "path:line: problem".
class MatrixFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses text; source_name prefixes every error message (usually the path).
/// Throws MatrixFileError for ragged rows, tokens that are not numbers,
/// non-finite entries (nan, inf, a literal beyond the double range), or no
/// numbers at all.
[[nodiscard]] Eigen::MatrixXd parse_matrix_text(std::string_view text, const std::string& source_name);

/// Reads and parses a file; also throws MatrixFileError when it cannot be read.
[[nodiscard]] Eigen::MatrixXd read_matrix_file(const std::filesystem::path& path);

/// The same format back, every entry as %.17g (round-trips doubles exactly).
[[nodiscard]] std::string format_matrix(const Eigen::MatrixXd& matrix);

}  // namespace qsddre::experiments
