# Installs qsddre from the build tree into a private prefix, builds
# tests/plugin against it (qsddre_add_plugin), then runs the INSTALLED
# experiment binaries with --plugin and checks that the plugin's solver,
# integrator and controller rows appear in their tables and the plugin in
# provenance.json. Inputs: QSDDRE_BINARY_DIR, PLUGIN_SOURCE_DIR,
# PLUGIN_BINARY_DIR, BUILD_TYPE, CXX_COMPILER, CXX_FLAGS, CXX_FLAGS_CONFIG (the build type's flags), LINKER_FLAGS.
string(TOUPPER "${BUILD_TYPE}" build_type_upper)
set(config_flags)
if(build_type_upper)
  set(config_flags "-DCMAKE_CXX_FLAGS_${build_type_upper}=${CXX_FLAGS_CONFIG}")
endif()
set(prefix ${PLUGIN_BINARY_DIR}/prefix)
set(out ${PLUGIN_BINARY_DIR}/out)
file(REMOVE_RECURSE ${PLUGIN_BINARY_DIR})

function(run)  # run(<command...>): must exit 0
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(rc)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n--- stdout\n${stdout}\n--- stderr\n${stderr}")
  endif()
  set(last_stdout "${stdout}" PARENT_SCOPE)
  set(last_stderr "${stderr}" PARENT_SCOPE)
endfunction()

function(expect_text what contents text)  # contents contains text
  string(FIND "${contents}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what} does not contain \"${text}\":\n${contents}")
  endif()
endfunction()

function(expect_in file text)  # the file contains text
  file(READ ${file} contents)
  expect_text(${file} "${contents}" "${text}")
endfunction()

run(${CMAKE_COMMAND} --install ${QSDDRE_BINARY_DIR} --prefix ${prefix})
run(${CMAKE_COMMAND} -S ${PLUGIN_SOURCE_DIR} -B ${PLUGIN_BINARY_DIR}/build
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" ${config_flags} "-DCMAKE_MODULE_LINKER_FLAGS=${LINKER_FLAGS}")
run(${CMAKE_COMMAND} --build ${PLUGIN_BINARY_DIR}/build --parallel 2)
set(plugin ${PLUGIN_BINARY_DIR}/build/libqsddre_test_plugin.so)
set(bin ${prefix}/bin)

# regulation: the plugin's controller flies, and the SDDRE cascade flies the
# plugin's (dynamic-size) solver at 6x3 on the plugin's integrator.
run(${bin}/regulation --plugin ${plugin} --solver plugin-davison-maki --integrator plugin-heun
  --controller sddre --controller plugin-altitude-pd --quick --no-plots --out ${out}/regulation)
expect_in(${out}/regulation/table.csv "plugin-altitude-pd,euler,")
expect_in(${out}/regulation/table.csv "sddre,quaternion,completed")
expect_in(${out}/regulation/provenance.json "\"name\": \"qsddre-test-plugin\"")
expect_in(${out}/regulation/provenance.json "\"file\": \"${plugin}\"")
expect_text("regulation's stderr" "${last_stderr}" "translation_solver=plugin-davison-maki")

# riccati_accuracy: the plugin's solver gets its rows against the reference.
run(${bin}/riccati_accuracy --plugin ${plugin} --quick --no-plots --solver plugin-davison-maki
  --solver lyapunov-negative --out ${out}/riccati_accuracy)
expect_in(${out}/riccati_accuracy/table.csv "plugin-davison-maki")
expect_in(${out}/riccati_accuracy/provenance.json "qsddre-test-plugin")

# closed_loop_matrix: every solver x every integrator, the plugin's among them.
run(${bin}/closed_loop_matrix --plugin ${plugin} --quick --out ${out}/closed_loop_matrix)
expect_in(${out}/closed_loop_matrix/table.csv "plugin-davison-maki,plugin-heun")
expect_in(${out}/closed_loop_matrix/table.csv "lyapunov-negative,plugin-heun")
expect_in(${out}/closed_loop_matrix/provenance.json "qsddre-test-plugin")

# monte_carlo: the installed standard campaign, SDDRE with the plugin's solver.
run(${bin}/monte_carlo --plugin ${plugin} --runs 2 --tf 1 --quick --no-plots
  --controller sddre/plugin-davison-maki --out ${out}/monte_carlo)
expect_in(${out}/monte_carlo/table.csv "plugin-davison-maki")
expect_in(${out}/monte_carlo/provenance.json "qsddre-test-plugin")

# QSDDRE_PLUGIN_PATH (a directory), seen by --help of riccati_solve.
run(${CMAKE_COMMAND} -E env QSDDRE_PLUGIN_PATH=${PLUGIN_BINARY_DIR}/build ${bin}/riccati_solve --help)
expect_text("riccati_solve --help" "${last_stdout}" "plugin-davison-maki")

# The typed checks every registered solver gets, run on the plugin's solver
# by the installed suite (solvers/riccati/README.md).
run(${CMAKE_COMMAND} -E env QSDDRE_PLUGIN_PATH=${plugin} ${bin}/qsddre_solver_checks
  --gtest_filter=*plugin_davison_maki*)
expect_text("qsddre_solver_checks" "${last_stdout}" "plugin qsddre-test-plugin loaded")
if(NOT last_stdout MATCHES "\\[  PASSED  \\] ([0-9]+) test" OR CMAKE_MATCH_1 LESS 8)
  message(FATAL_ERROR "qsddre_solver_checks ran fewer than the 8 generic checks on the plugin's solver:\n${last_stdout}")
endif()

# A file that is not a plugin is bad input: exit 2, naming the file.
execute_process(COMMAND ${bin}/regulation --plugin ${prefix}/share/qsddre/scenarios/regulation.json --quick
  --out ${out}/not_a_plugin RESULT_VARIABLE rc ERROR_VARIABLE stderr)
if(NOT rc EQUAL 2 OR NOT stderr MATCHES "regulation.json: cannot be loaded" OR EXISTS ${out}/not_a_plugin)
  message(FATAL_ERROR "a non-plugin --plugin: expected exit 2 naming the file and nothing written, got ${rc}: ${stderr}")
endif()
message(STATUS "plugin_package: the installed binaries ran the plugin's solver, integrator and controller")
