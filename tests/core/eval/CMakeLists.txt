fs_add_test(NAME tst_auroc SOURCES tst_auroc.cpp LIBS core)
