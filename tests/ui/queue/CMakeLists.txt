fs_add_test(NAME tst_queuemodel SOURCES tst_queuemodel.cpp LIBS ui_queue)
fs_add_test(NAME tst_modelpanel SOURCES tst_modelpanel.cpp LIBS ui_queue)
