#pragma once
// Result files (docs/architecture.md, section 5): written to a temporary name in the same
// directory and renamed into place, so that a failed run never leaves a
// half-written file where a good one was.

#include <filesystem>
#include <string>
#include <string_view>

namespace qsddre::experiments {

/// Writes contents to path atomically (temporary file + rename). Creates the
/// parent directory. Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace qsddre::experiments
