fs_add_test(NAME tst_auroc SOURCES tst_auroc.cpp LIBS core)
fs_add_test(NAME tst_metrics SOURCES tst_metrics.cpp LIBS core)
fs_add_test(NAME tst_logpzo SOURCES tst_logpzo.cpp LIBS core)
fs_add_test(NAME tst_experiment SOURCES tst_experiment.cpp LIBS core TIMEOUT 600)
