fs_add_test(NAME tst_auroc SOURCES tst_auroc.cpp LIBS core)
fs_add_test(NAME tst_metrics SOURCES tst_metrics.cpp LIBS core)
fs_add_test(NAME tst_detectionoutcome SOURCES tst_detectionoutcome.cpp LIBS core)
fs_add_test(NAME tst_auditestimate SOURCES tst_auditestimate.cpp LIBS core)
