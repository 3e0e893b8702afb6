fs_add_test(NAME tst_frameprefetcher SOURCES tst_frameprefetcher.cpp LIBS ui_video)
fs_add_test(NAME tst_videopanel SOURCES tst_videopanel.cpp LIBS ui_video)
fs_add_test(NAME tst_playbackcontroller SOURCES tst_playbackcontroller.cpp LIBS ui_video)
