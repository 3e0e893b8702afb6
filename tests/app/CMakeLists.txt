# End-to-end tests of failurespot-cli: they run the real binary.
fs_add_test(NAME tst_clidata SOURCES tst_clidata.cpp ../core/data/testfiles.cpp LIBS core)
target_include_directories(tst_clidata PRIVATE ../core/data)
target_compile_definitions(tst_clidata PRIVATE FS_CLI="$<TARGET_FILE:failurespot-cli>")
add_dependencies(tst_clidata failurespot-cli)
fs_add_test(NAME tst_climodel SOURCES tst_climodel.cpp ../core/data/testfiles.cpp LIBS core)
target_include_directories(tst_climodel PRIVATE ../core/data)
target_compile_definitions(tst_climodel PRIVATE FS_CLI="$<TARGET_FILE:failurespot-cli>")
add_dependencies(tst_climodel failurespot-cli)
