fs_add_test(NAME tst_scorepanel SOURCES tst_scorepanel.cpp scoretestcurves.h LIBS ui_score)
fs_add_test(NAME tst_scorechartview SOURCES tst_scorechartview.cpp scoretestcurves.h LIBS ui_score)
