#pragma once
// provenance.json (DESIGN.md section 4): what produced a result — git
// revision, build type, compiler, flags, command line, seed, date.

#include <cstdint>
#include <string>
#include <vector>

namespace qsddre::experiments {

struct Provenance {
  std::string experiment;
  std::vector<std::string> command_line;
  std::uint64_t seed = 0;
};

/// The JSON text of provenance.json for this build and this invocation.
[[nodiscard]] std::string provenance_json(const Provenance& provenance);

}  // namespace qsddre::experiments
