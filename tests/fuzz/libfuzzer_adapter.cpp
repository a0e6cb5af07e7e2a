// libFuzzer's entry point for one fuzz target; QSDDRE_FUZZ_ENTRY names the
// function of fuzz_entry_points.hpp (set per target in CMakeLists.txt).
#include "tests/fuzz/fuzz_entry_points.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return qsddre::fuzz::QSDDRE_FUZZ_ENTRY(data, size);
}
