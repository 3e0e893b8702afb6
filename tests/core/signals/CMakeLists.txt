fs_add_test(NAME tst_actionsignals SOURCES tst_actionsignals.cpp LIBS core)
fs_add_test(NAME tst_weaksupervision SOURCES tst_weaksupervision.cpp LIBS core)
