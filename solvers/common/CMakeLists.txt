# registry.hpp and plugin.hpp are header-only; plugin_loader.cpp loads plugins (dlopen).
target_sources(qsddre_solvers PRIVATE plugin_loader.cpp)
target_link_libraries(qsddre_solvers PUBLIC ${CMAKE_DL_LIBS})
