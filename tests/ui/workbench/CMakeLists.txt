fs_add_test(NAME tst_workbenchlabeling SOURCES tst_workbenchlabeling.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_workbenchretraining SOURCES tst_workbenchretraining.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_workbenchchart SOURCES tst_workbenchchart.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_workbencherrors SOURCES tst_workbencherrors.cpp workbenchtestdata.h LIBS ui)
