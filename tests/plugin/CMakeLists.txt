# An outside project that extends the INSTALLED qsddre package with a plugin
# (a Riccati solver, an integrator and a controller in one shared library),
# built with the package's qsddre_add_plugin(). Built, and the installed
# experiment binaries run with --plugin, by the plugin_package CTest test
# (run_plugin_test.cmake).
cmake_minimum_required(VERSION 3.25)
project(qsddre_plugin_test LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(qsddre 0.1 REQUIRED)
qsddre_add_plugin(qsddre_test_plugin SOURCES plugin.cpp)
