// main() of the GoogleTest suites that iterate the registries
// (qsddre_add_test(... PLUGINS ...)): the plugins named by QSDDRE_PLUGIN_PATH
// are loaded before the tests are registered, so an outside solver gets every
// generic check of the suite (solvers/riccati/README.md).
#include <gtest/gtest.h>

#include <cstdio>

#include "solvers/common/plugin_loader.hpp"

int main(int argc, char** argv) {
  try {
    for (const auto& path : qsddre::environment_plugin_paths()) {
      const auto& plugin = qsddre::load_plugin(path);
      std::printf("plugin %s loaded from %s\n", plugin.name.c_str(), plugin.file.c_str());
    }
  } catch (const qsddre::PluginError& e) {
    std::fprintf(stderr, "QSDDRE_PLUGIN_PATH: %s\n", e.what());
    return 2;
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
