fs_add_test(NAME tst_selection SOURCES tst_selection.cpp LIBS core)
fs_add_test(NAME tst_activelearning SOURCES tst_activelearning.cpp LIBS core)
# testfiles (tests/core/data) removes a file's outcomes, which the writer always records.
fs_add_test(NAME tst_roundmodel SOURCES tst_roundmodel.cpp outcomeonlyfile.h LIBS core fs_testfiles INCLUDES ../data)
fs_add_test(NAME tst_auditset SOURCES tst_auditset.cpp outcomeonlyfile.h LIBS core)
fs_add_test(NAME tst_auditestimates SOURCES tst_auditestimates.cpp outcomeonlyfile.h LIBS core)
