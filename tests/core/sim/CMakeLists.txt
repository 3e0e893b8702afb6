fs_add_test(NAME tst_simulator SOURCES tst_simulator.cpp LIBS core TIMEOUT 120)
