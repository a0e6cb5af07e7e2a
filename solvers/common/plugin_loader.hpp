#pragma once
// Loading plugins: shared libraries that register Riccati solvers,
// integrators and controllers (solvers/common/plugin.hpp). A library is
// loaded once (by canonical path) with dlopen(RTLD_NOW), never unloaded, and
// its qsddre_plugin_register() called. The loaded plugins (name, file, GNU
// build id) go into provenance.json. The experiment binaries load
// QSDDRE_PLUGIN_PATH and --plugin PATH (experiments/core/plugin_arguments.hpp);
// the typed solver checks (qsddre_solver_checks) load QSDDRE_PLUGIN_PATH.

#include <stdexcept>
#include <string>
#include <vector>

namespace qsddre {

struct LoadedPlugin {
  std::string name;      ///< qsddre_plugin_name()
  std::string file;      ///< canonical path of the shared library
  std::string build_id;  ///< hex GNU build id of the library (empty if it has none)
};

/// A plugin that cannot be loaded or whose registration failed; the message
/// names the file and the problem.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads one plugin; throws PluginError. Loading the same file again is a no-op.
const LoadedPlugin& load_plugin(const std::string& path);

/// The plugins loaded so far, in load order.
[[nodiscard]] const std::vector<LoadedPlugin>& loaded_plugins();

/// The libraries QSDDRE_PLUGIN_PATH names: colon-separated entries; a file
/// is itself, a directory contributes its *.so files in name order.
[[nodiscard]] std::vector<std::string> environment_plugin_paths();

}  // namespace qsddre
