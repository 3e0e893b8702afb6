fs_add_test(NAME tst_labelstore SOURCES tst_labelstore.cpp LIBS core)
