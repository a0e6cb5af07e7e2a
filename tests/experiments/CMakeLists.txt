qsddre_add_test(test_output SOURCES test_output.cpp LIBS qsddre::experiments)
qsddre_add_test(test_metrics SOURCES test_metrics.cpp LIBS qsddre::experiments)
qsddre_add_test(test_closed_loop_runner SOURCES test_closed_loop_runner.cpp LIBS qsddre::experiments)
qsddre_add_test(test_runner_allocations SOURCES test_runner_allocations.cpp LIBS qsddre::experiments)
