# End-to-end tests of failurespot-cli: they run the real binary (see clirunner.h).
function(fs_add_cli_test name)
  fs_add_test(NAME ${name} SOURCES ${name}.cpp LIBS core fs_testfiles ${ARGN}
              INCLUDES ../core/data ../core/store DEFINES FS_CLI="$<TARGET_FILE:failurespot-cli>" DEPENDS failurespot-cli)
endfunction()

fs_add_cli_test(tst_clidata)
fs_add_cli_test(tst_climodel)
fs_add_cli_test(tst_clilabels)
fs_add_cli_test(tst_clievaluation)
find_package(Qt6 REQUIRED COMPONENTS Gui) # QImage checks the PNGs decode
fs_add_cli_test(tst_climodes Qt6::Gui)
# Real statistics-only data (the shared pi0.5 RoboCasa files), one file and their folder.
fs_add_cli_test(tst_climultifile)
set_tests_properties(tst_climultifile PROPERTIES COST 16)
fs_add_cli_test(tst_clirealism)
set_tests_properties(tst_clirealism PROPERTIES COST 40)
# The real LeRobot v2.1 dataset (../shared/data/lerobot-g1), opened as it is.
fs_add_cli_test(tst_clilerobot)
# kill -9 at random points of `labels import` and `experiment` (tests/core/store/crashtrials.h).
fs_add_cli_test(tst_clicrashpoints)
set_tests_properties(tst_clicrashpoints PROPERTIES COST 30)
# labels migrate against a throwaway PostgreSQL server (tests/core/store/pgtestserver.h).
fs_add_cli_test(tst_climigrate fs_pgtestserver)
# The real workbench binary on every real dataset of the shared data folder (issue: the README's
# first command crashed on the real pi0 data and no test opened it).
fs_add_test(NAME tst_workbenchrealdata SOURCES tst_workbenchrealdata.cpp LIBS core Qt6::Gui TIMEOUT 1500 COST 60
            DEFINES FS_GUI="$<TARGET_FILE:failurespot>" FS_CLI="$<TARGET_FILE:failurespot-cli>" FS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
            DEPENDS failurespot failurespot-cli)
# A real one-node SLURM cluster runs a sharded experiment through scripts/slurm/submit.
add_test(NAME tst_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tst_slurm.sh $<TARGET_FILE:failurespot-cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(tst_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 COST 24 ENVIRONMENT "${FS_TEST_ENVIRONMENT}")
add_test(NAME tst_cliexperimentshards COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tst_cliexperimentshards.sh $<TARGET_FILE:failurespot-cli>)
set_tests_properties(tst_cliexperimentshards PROPERTIES TIMEOUT 300 ENVIRONMENT "${FS_TEST_ENVIRONMENT}")
fs_label_test(tst_slurm)
fs_label_test(tst_cliexperimentshards)
