# End-to-end tests of failurespot-cli: they run the real binary (see clirunner.h).
function(fs_add_cli_test name)
  fs_add_test(NAME ${name} SOURCES ${name}.cpp ../core/data/testfiles.cpp LIBS core)
  target_include_directories(${name} PRIVATE ../core/data)
  target_compile_definitions(${name} PRIVATE FS_CLI="$<TARGET_FILE:failurespot-cli>")
  add_dependencies(${name} failurespot-cli)
endfunction()

fs_add_cli_test(tst_clidata)
fs_add_cli_test(tst_climodel)
fs_add_cli_test(tst_clilabels)
fs_add_cli_test(tst_clievaluation)
fs_add_cli_test(tst_climodes)
find_package(Qt6 REQUIRED COMPONENTS Gui) # QImage checks the PNGs decode
target_link_libraries(tst_climodes PRIVATE Qt6::Gui)
# labels migrate against a throwaway PostgreSQL server (tests/core/store/pgtestserver.h).
fs_add_cli_test(tst_climigrate)
target_sources(tst_climigrate PRIVATE ../core/store/pgtestserver.cpp)
target_include_directories(tst_climigrate PRIVATE ../core/store)
