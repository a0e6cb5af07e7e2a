// Plain-text matrix reader and writer; see matrix_file.hpp.
#include "experiments/core/matrix_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace qsddre::experiments {
namespace {

[[noreturn]] void fail(const std::string& source, long line, const std::string& what) {
  throw MatrixFileError(source + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

}  // namespace

Eigen::MatrixXd parse_matrix_text(std::string_view text, const std::string& source_name) {
  std::vector<double> values;
  long columns = -1, first_row_line = 0, rows = 0, line_number = 0;
  std::size_t position = 0;
  while (position <= text.size()) {
    const std::size_t end = std::min(text.find('\n', position), text.size());
    std::string_view line = text.substr(position, end - position);
    position = end + 1;
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    long entries = 0;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_space(line[i])) ++i;
      if (i == line.size()) break;
      std::size_t j = i;
      while (j < line.size() && !is_space(line[j])) ++j;
      const std::string token(line.substr(i, j - i));
      char* parsed_end = nullptr;
      errno = 0;
      const double value = std::strtod(token.c_str(), &parsed_end);
      if (parsed_end != token.c_str() + token.size() || token.empty())
        fail(source_name, line_number, "'" + token + "' (entry " + std::to_string(entries + 1) + ") is not a number");
      if (errno == ERANGE && (value == HUGE_VAL || value == -HUGE_VAL))
        fail(source_name, line_number,
             "'" + token + "' (entry " + std::to_string(entries + 1) + ") overflows a double");
      if (!std::isfinite(value))  // "nan", "inf": strtod reads them, no matrix input may hold them
        fail(source_name, line_number, "'" + token + "' (entry " + std::to_string(entries + 1) + ") is not finite");
      values.push_back(value);
      ++entries;
      i = j;
    }
    if (entries == 0) continue;
    if (columns < 0) {
      columns = entries;
      first_row_line = line_number;
    } else if (entries != columns) {
      fail(source_name, line_number,
           "row has " + std::to_string(entries) + " entries, but the first row (line " +
               std::to_string(first_row_line) + ") has " + std::to_string(columns) + " (ragged rows)");
    }
    ++rows;
    if (end == text.size()) break;
  }
  if (rows == 0) fail(source_name, 0, "no numbers found (empty matrix)");
  Eigen::MatrixXd matrix(rows, columns);
  for (long r = 0; r < rows; ++r)
    for (long c = 0; c < columns; ++c) matrix(r, c) = values[static_cast<std::size_t>(r * columns + c)];
  return matrix;
}

Eigen::MatrixXd read_matrix_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path.string(), 0, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) fail(path.string(), 0, "read error");
  return parse_matrix_text(contents.str(), path.string());
}

std::string format_matrix(const Eigen::MatrixXd& matrix) {
  std::string out;
  char buffer[32];
  for (Eigen::Index r = 0; r < matrix.rows(); ++r) {
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) {
      std::snprintf(buffer, sizeof buffer, "%.17g", matrix(r, c));
      if (c > 0) out += ' ';
      out += buffer;
    }
    out += '\n';
  }
  return out;
}

}  // namespace qsddre::experiments
