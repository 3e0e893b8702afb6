fs_add_test(NAME tst_simulator SOURCES tst_simulator.cpp simtestsupport.h LIBS core TIMEOUT 120)
fs_add_test(NAME tst_calibratedsimulator SOURCES tst_calibratedsimulator.cpp simtestsupport.h LIBS core TIMEOUT 900 COST 50)
