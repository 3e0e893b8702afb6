fs_add_test(NAME tst_scorepanel SOURCES tst_scorepanel.cpp scorepaneltest.h scoretestcurves.h LIBS ui_score)
fs_add_test(NAME tst_scorechartview SOURCES tst_scorechartview.cpp scorepaneltest.h scoretestcurves.h LIBS ui_score)
