fs_add_test(NAME tst_datasetwindow SOURCES tst_datasetwindow.cpp LIBS ui)
