#pragma once
// Numbers in status messages: six significant digits, the one format every
// solver's message uses ("min eigenvalue -0.0312").

#include <sstream>
#include <string>

namespace qsddre {

[[nodiscard]] inline std::string format_number(double value) {
  std::ostringstream os;
  os.precision(6);
  os << value;
  return os.str();
}

}  // namespace qsddre
