qsddre_add_test(test_riccati_accuracy_claims SOURCES test_riccati_accuracy_claims.cpp LIBS qsddre::experiments)
qsddre_add_test(test_breakdown_theory SOURCES test_breakdown_theory.cpp LIBS qsddre::experiments)
if(QSDDRE_BUILD_EXPERIMENTS)
  qsddre_add_test(test_study_outputs SOURCES test_study_outputs.cpp LIBS qsddre::experiments)
  target_compile_definitions(test_study_outputs PRIVATE
    QSDDRE_RICCATI_ACCURACY="$<TARGET_FILE:riccati_accuracy>"
    QSDDRE_INTEGRATOR_STUDY="$<TARGET_FILE:integrator_study>"
    QSDDRE_CLOSED_LOOP_MATRIX="$<TARGET_FILE:closed_loop_matrix>"
    QSDDRE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(test_study_outputs riccati_accuracy integrator_study closed_loop_matrix)
  # --solver-option reaches the studied solver and the breakdown prediction:
  # backward-rk4 at 10 ms steps stays accurate on the scalar problem up to
  # 1000 s (at its default 0.1 ms steps the work limit stops it at 10 s), and
  # the work-limit prediction made with the same options brackets that.
  add_test(NAME riccati_accuracy_solver_option
    COMMAND riccati_accuracy --quick --no-plots --solver backward-rk4 --solver-option max_step_s=1e-2
      --out ${CMAKE_CURRENT_BINARY_DIR}/solver_option)
  set_tests_properties(riccati_accuracy_solver_option PROPERTIES PASS_REGULAR_EXPRESSION
    "\\| backward-rk4 \\| scalar +\\| 1000 +\\|[^|]*\\|[^|]*\\|[^|]*\\|[^|]*\\|[^|]*\\| work-limit +\\| yes ")
endif()

# scripts/bench_summary.py's cost-growth fits on synthetic input.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME bench_summary_fit COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_summary.py)
endif()

# The stress family against the multiprecision oracle; a smaller subset under
# the sanitizers (QSDDRE_SANITIZED_BUILD; see the file's header).
qsddre_add_test(test_stress_family SOURCES test_stress_family.cpp LIBS qsddre::experiments qsddre_multiprecision)
if(QSDDRE_SANITIZE)
  target_compile_definitions(test_stress_family PRIVATE QSDDRE_SANITIZED_BUILD)
endif()
