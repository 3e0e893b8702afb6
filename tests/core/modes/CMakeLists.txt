fs_add_test(NAME tst_modefeatures SOURCES tst_modefeatures.cpp LIBS core)
fs_add_test(NAME tst_modeclustering SOURCES tst_modeclustering.cpp LIBS core)
fs_add_test(NAME tst_permodemetrics SOURCES tst_permodemetrics.cpp LIBS core)
fs_add_test(NAME tst_failuremodediscovery SOURCES tst_failuremodediscovery.cpp LIBS core)
