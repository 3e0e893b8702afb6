fs_add_test(NAME tst_workbenchlabeling SOURCES tst_workbenchlabeling.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_annotationcontroller SOURCES tst_annotationcontroller.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_workbenchretraining SOURCES tst_workbenchretraining.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_workbenchchart SOURCES tst_workbenchchart.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_workbencherrors SOURCES tst_workbencherrors.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_workbenchwindow SOURCES tst_workbenchwindow.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_workbenchcameras SOURCES tst_workbenchcameras.cpp workbenchtestdata.h LIBS ui)
# The workbench against a throwaway PostgreSQL server (tests/core/store/pgtestserver.h).
fs_add_test(NAME tst_workbenchteam SOURCES tst_workbenchteam.cpp workbenchtestdata.h LIBS ui fs_pgtestserver
            INCLUDES ../../core/store)
# It asserts the GUI thread never stalls for 100 ms while a retrain runs: a measurement that
# needs the machine to itself, not shared with the 20-process team load test.
set_tests_properties(tst_workbenchretraining PROPERTIES RUN_SERIAL TRUE)
fs_add_test(NAME tst_workbenchfeatures SOURCES tst_workbenchfeatures.cpp workbenchtestdata.h LIBS ui)
# The session, the controllers and the workbench's words, each without a window.
fs_add_test(NAME tst_workbenchsession SOURCES tst_workbenchsession.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_workbenchcontroller SOURCES tst_workbenchcontroller.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_workbenchtext SOURCES tst_workbenchtext.cpp LIBS ui)
fs_add_test(NAME tst_resumecontroller SOURCES tst_resumecontroller.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_projectopener SOURCES tst_projectopener.cpp workbenchtestdata.h LIBS ui)
# The LeRobot features column, on a folder the core tests' fixture writes.
fs_add_test(NAME tst_featurecolumncontroller SOURCES tst_featurecolumncontroller.cpp workbenchtestdata.h
            ../../core/data/lerobotfixture.cpp ../../core/data/parquettestwriter.cpp LIBS ui PkgConfig::FS_PARQUET_CODECS
            INCLUDES ../../core/data)
fs_add_test(NAME tst_retrainingcontroller SOURCES tst_retrainingcontroller.cpp workbenchtestdata.h LIBS ui)
fs_add_test(NAME tst_pendingedits SOURCES tst_pendingedits.cpp workbenchtestdata.h LIBS ui)
# kill -9 at random points of the labeling loop (retrainworker: label, retrain, save, record).
add_executable(retrainworker retrainworker.cpp workbenchtestdata.h)
target_link_libraries(retrainworker PRIVATE fs_common ui Qt6::Test) # workbenchtestdata.h: useTestSettings
target_include_directories(retrainworker PRIVATE ../../core/store)
fs_add_test(NAME tst_workbenchcrash SOURCES tst_workbenchcrash.cpp workbenchtestdata.h LIBS ui COST 30
            INCLUDES ../../core/store DEFINES FS_RETRAIN_WORKER="$<TARGET_FILE:retrainworker>" DEPENDS retrainworker)
