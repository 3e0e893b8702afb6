fs_add_test(NAME tst_selection SOURCES tst_selection.cpp LIBS core)
fs_add_test(NAME tst_activelearning SOURCES tst_activelearning.cpp LIBS core)
fs_add_test(NAME tst_workbenchtraining SOURCES tst_workbenchtraining.cpp LIBS core)
