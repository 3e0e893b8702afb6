fs_add_test(NAME tst_selection SOURCES tst_selection.cpp LIBS core)
fs_add_test(NAME tst_activelearning SOURCES tst_activelearning.cpp LIBS core)
# testfiles (tests/core/data) removes a file's outcomes, which the writer always records.
fs_add_test(NAME tst_workbenchtraining SOURCES tst_workbenchtraining.cpp outcomeonlyfile.h ../data/testfiles.cpp LIBS core)
target_include_directories(tst_workbenchtraining PRIVATE ../data)
fs_add_test(NAME tst_workbenchaudit SOURCES tst_workbenchaudit.cpp outcomeonlyfile.h LIBS core)
fs_add_test(NAME tst_workbenchestimates SOURCES tst_workbenchestimates.cpp outcomeonlyfile.h LIBS core)
