qsddre_add_test(test_output SOURCES test_output.cpp LIBS qsddre::experiments)
qsddre_add_test(test_metrics SOURCES test_metrics.cpp LIBS qsddre::experiments)
