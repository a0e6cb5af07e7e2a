// See plugin_arguments.hpp.
#include "experiments/core/plugin_arguments.hpp"

#include <CLI/CLI.hpp>
#include <ostream>

#include "experiments/core/command_line.hpp"
#include "solvers/common/plugin_loader.hpp"

namespace qsddre::experiments {

std::vector<std::string> plugin_arguments(int argc, const char* const* argv) {
  std::vector<std::string> out;
  constexpr std::string_view flag = "--plugin";
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--") break;
    if (arg == flag && i + 1 < argc)
      out.emplace_back(argv[++i]);
    else if (arg.substr(0, flag.size() + 1) == "--plugin=")
      out.emplace_back(arg.substr(flag.size() + 1));
  }
  return out;
}

std::optional<int> load_plugins(int argc, const char* const* argv, std::string_view program, std::ostream& err) {
  std::vector<std::string> paths = environment_plugin_paths();
  const std::vector<std::string> arguments = plugin_arguments(argc, argv);
  paths.insert(paths.end(), arguments.begin(), arguments.end());
  try {
    for (const auto& path : paths) (void)load_plugin(path);
  } catch (const PluginError& e) {
    err << program << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  return std::nullopt;
}

void add_plugin_option(CLI::App& app) {
  if (app.get_option_no_throw("--plugin") != nullptr) return;
  static std::vector<std::string> already_loaded;  // parsed again only so that CLI11 accepts the flag
  app.add_option("--plugin", already_loaded,
                 "shared library registering solvers, integrators or controllers (repeatable; also "
                 "QSDDRE_PLUGIN_PATH, colon-separated files or directories); see solvers/riccati/README.md")
      ->type_name("PATH");
}

}  // namespace qsddre::experiments
