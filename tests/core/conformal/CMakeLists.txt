fs_add_test(NAME tst_functionalband SOURCES tst_functionalband.cpp LIBS core)
