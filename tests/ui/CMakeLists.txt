fs_add_test(NAME tst_datasetwindow SOURCES tst_datasetwindow.cpp LIBS ui)
fs_add_test(NAME tst_figures SOURCES tst_figures.cpp LIBS figures)
