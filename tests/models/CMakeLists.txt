qsddre_add_test(test_quaternion SOURCES test_quaternion.cpp LIBS qsddre::models)
qsddre_add_test(test_sdc SOURCES test_sdc.cpp LIBS qsddre::models)
qsddre_add_test(test_plants SOURCES test_plants.cpp LIBS qsddre::models)
qsddre_add_test(test_controllers SOURCES test_controllers.cpp LIBS qsddre::models)
