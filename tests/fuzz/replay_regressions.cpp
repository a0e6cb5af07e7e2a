// Replays fuzz inputs through the fuzz entry points (fuzz_entry_points.hpp):
//   replay_fuzz_inputs TARGET DIR_OR_FILE...
// TARGET is matrix_file, scenario, campaign, riccati or array_conversion. Every regular file under each
// directory (sorted, recursively) is fed to the entry point once; a violated
// property aborts (the ctest fails, and the file name printed last is the
// culprit). Built by every compiler, so the release and sanitize presets
// replay the regressions and the seed corpora too.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "tests/fuzz/fuzz_entry_points.hpp"

namespace {

using EntryPoint = int (*)(const std::uint8_t*, std::size_t);

EntryPoint entry_point(std::string_view target) {
  if (target == "matrix_file") return qsddre::fuzz::fuzz_matrix_file;
  if (target == "scenario") return qsddre::fuzz::fuzz_scenario;
  if (target == "campaign") return qsddre::fuzz::fuzz_campaign;
  if (target == "riccati") return qsddre::fuzz::fuzz_riccati;
  if (target == "array_conversion") return qsddre::fuzz::fuzz_array_conversion;
  return nullptr;
}

std::vector<std::filesystem::path> inputs(const std::filesystem::path& root) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_regular_file(root)) return {root};
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
    if (entry.is_regular_file() && entry.path().filename() != "README.md") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  const EntryPoint run = argc >= 3 ? entry_point(argv[1]) : nullptr;
  if (run == nullptr) {
    std::fprintf(stderr,
                 "usage: replay_fuzz_inputs matrix_file|scenario|campaign|riccati|array_conversion DIR_OR_FILE...\n");
    return 2;
  }
  long count = 0;
  for (int i = 2; i < argc; ++i) {
    if (!std::filesystem::exists(argv[i])) {
      std::fprintf(stderr, "replay_fuzz_inputs: %s does not exist\n", argv[i]);
      return 2;
    }
    for (const auto& file : inputs(argv[i])) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::fprintf(stderr, "replay %s: %s (%zu bytes)\n", argv[1], file.string().c_str(), bytes.size());
      run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++count;
    }
  }
  std::fprintf(stderr, "replay %s: %ld inputs, every property held\n", argv[1], count);
  return 0;
}
