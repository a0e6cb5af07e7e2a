#pragma once
// Fuzz entry points (tests/fuzz/README.md): one plain function per input path, compiled
// both into a libFuzzer target (clang, -fsanitize=fuzzer; fuzz_main.cpp) and
// into the regression replay (replay_regressions.cpp, built by every compiler
// and preset), so an input the fuzzer found is replayed by ctest through the
// same code. Each returns 0 for any input the code under test handled
// correctly (a result or a documented error) and aborts (std::abort via
// fuzz_require) when a property is violated: an undocumented exception, a
// non-finite K reported as success, a round trip that changes a value.

#include <cstddef>
#include <cstdint>

namespace qsddre::fuzz {

/// Bytes as matrix-file text (experiments/core/matrix_file): parse, and on
/// success check the %.17g format reads back bit for bit.
int fuzz_matrix_file(const std::uint8_t* data, std::size_t size);

/// Bytes as scenario JSON (experiments/core/scenario): parse_scenario either
/// returns a scenario whose numbers are finite or throws InputError.
int fuzz_scenario(const std::uint8_t* data, std::size_t size);

/// Bytes as campaign JSON (experiments/monte_carlo/campaign): parse_campaign
/// either returns a campaign within its documented ranges or throws
/// InputError naming the source.
int fuzz_campaign(const std::uint8_t* data, std::size_t size);

/// Bytes -> a small Riccati problem (n 1..8, m 1..n, arbitrary doubles incl.
/// NaN/Inf/huge/tiny) and a horizon, solved by every registered
/// finite-horizon solver (dynamic size): each returns a status, and a success
/// status carries a finite n x n K.
int fuzz_riccati(const std::uint8_t* data, std::size_t size);

/// Bytes -> an array description (element kind, item size, dimensions, shape,
/// signed strides, alignment) over the remaining bytes, converted as the
/// Python bindings convert numpy arguments (python/converters): a matrix or
/// vector of the described shape with the bytes' values, or
/// ArrayConversionError naming the argument.
int fuzz_array_conversion(const std::uint8_t* data, std::size_t size);

/// Aborts with a message on stderr when `condition` is false (works with
/// NDEBUG, unlike assert).
void fuzz_require(bool condition, const char* what);

}  // namespace qsddre::fuzz
