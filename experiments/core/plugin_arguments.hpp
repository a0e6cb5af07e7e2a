#pragma once
// --plugin PATH (repeatable) on every experiment binary: the libraries of
// QSDDRE_PLUGIN_PATH, then those of --plugin ("--plugin PATH" or
// "--plugin=PATH"), loaded before the command line is parsed
// (solvers/common/plugin_loader.hpp), so that --help, the defaults and the
// name checks see the plugins' solvers, integrators and controllers.

#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace qsddre::experiments {

/// The --plugin values of argv.
[[nodiscard]] std::vector<std::string> plugin_arguments(int argc, const char* const* argv);

/// Loads QSDDRE_PLUGIN_PATH's and argv's plugins. std::nullopt when all
/// loaded; otherwise prints "<program>: <problem>" on err and returns the
/// exit code (2, bad input). Call it first in main(), before reading a registry.
[[nodiscard]] std::optional<int> load_plugins(int argc, const char* const* argv, std::string_view program,
                                              std::ostream& err);

/// Adds --plugin to app (for --help and so that CLI11 accepts it; the
/// libraries were loaded by load_plugins already). parse_command_line calls it.
void add_plugin_option(CLI::App& app);

}  // namespace qsddre::experiments
