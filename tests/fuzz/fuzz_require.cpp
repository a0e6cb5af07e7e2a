// fuzz_require: the abort every fuzz entry point uses for a violated property.
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/fuzz_entry_points.hpp"

namespace qsddre::fuzz {

void fuzz_require(bool condition, const char* what) {
  if (condition) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

}  // namespace qsddre::fuzz
