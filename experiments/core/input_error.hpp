#pragma once
// InputError: the input an experiment was given is unusable — a scenario or
// campaign file, a runs journal, a matrix file, a command-line value. The
// message names the source and the problem; the binaries answer it with
// exit status 2 (docs/architecture.md, section 5).

#include <stdexcept>

namespace qsddre::experiments {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace qsddre::experiments
