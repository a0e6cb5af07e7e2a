#pragma once
// What a plugin library defines: one QSDDRE_PLUGIN block that registers its
// Riccati solvers, integrators and controllers into the running program's
// registries. The experiment binaries load plugins with --plugin PATH
// (repeatable) or QSDDRE_PLUGIN_PATH (experiments/core/plugin_loader.hpp):
//
//     #include <solvers/common/plugin.hpp>
//     #include <solvers/riccati/solver_registry.hpp>
//
//     QSDDRE_PLUGIN("my-plugin") {
//       qsddre::riccati::riccati_solver_registry().add("my-solver", "what it is", make_my_solver);
//     }
//
// Build it with qsddre_add_plugin(NAME SOURCES ...) from find_package(qsddre):
// a shared library that does NOT link the qsddre static libraries; its
// references resolve against the executable that loads it (the executables
// export their symbols), so it registers into the executable's registries,
// the only copies. A registration that throws (a name already taken) is
// reported by the loader with the plugin's file name, and the program exits 2.

/// The plugin's name (for provenance.json) and its registration function.
#define QSDDRE_PLUGIN(plugin_name)              \
  extern "C" const char* qsddre_plugin_name() { \
    return plugin_name;                         \
  }                                             \
  extern "C" void qsddre_plugin_register();     \
  extern "C" void qsddre_plugin_register()
