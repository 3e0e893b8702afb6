# The fuzz targets (docs/reliability.md "Fuzzing"), one file each: fuzz_<name>.cpp. The normal
# build links them all into tst_fuzzregressions, which replays the inputs kept under
# regressions/<name>/ and seeds/<name>/ (one ctest per target, label "fuzz"); a clang tree
# configured with -DFS_FUZZ=ON (cmake/FsFuzz.cmake, scripts/fuzz) also builds each as a libFuzzer
# executable fuzz_<name>.
set(FS_FUZZ_CORE_TARGETS hdf5_bytes hdf5_structure pi0_jsonl label_csv label_json ground_truth
    model_file band_file experiment_manifest experiment_cell lerobot_meta parquet)
# Settings and shortcut files are read by ui/common, so these link ui_common and a QGuiApplication.
set(FS_FUZZ_UI_TARGETS settings shortcuts)

add_library(fs_fuzz_support STATIC fuzzsupport.cpp datasetwalk.cpp hdf5generator.cpp labelfixture.cpp
            experimentfixture.cpp)
target_link_libraries(fs_fuzz_support PUBLIC fs_common core)
target_include_directories(fs_fuzz_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
add_library(fs_fuzz_ui_support STATIC settingsfixture.cpp)
target_link_libraries(fs_fuzz_ui_support PUBLIC fs_fuzz_support ui_common Qt6::Gui)

set(sources "")
foreach(name ${FS_FUZZ_CORE_TARGETS} ${FS_FUZZ_UI_TARGETS})
  list(APPEND sources fuzz_${name}.cpp)
endforeach()
add_executable(tst_fuzzregressions fuzzreplay.cpp ${sources})
target_compile_definitions(tst_fuzzregressions PRIVATE FS_FUZZ_REPLAY FS_FUZZ_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tst_fuzzregressions PRIVATE fs_fuzz_ui_support)
# The targets and their fixtures in unity batches: each is small beside the headers it includes
# (66 -> 19 CPU s to rebuild them, docs/performance.md); a fuzzing tree still builds each alone.
fs_use_unity(tst_fuzzregressions)
fs_use_unity(fs_fuzz_support)
foreach(name ${FS_FUZZ_CORE_TARGETS} ${FS_FUZZ_UI_TARGETS})
  add_test(NAME fuzz_${name} COMMAND tst_fuzzregressions ${name})
  set_tests_properties(fuzz_${name} PROPERTIES ENVIRONMENT "${FS_TEST_ENVIRONMENT}" TIMEOUT 120 LABELS fuzz)
endforeach()

if(FS_FUZZ)
  foreach(name ${FS_FUZZ_CORE_TARGETS})
    fs_add_fuzz_target(fuzz_${name} fuzz_${name}.cpp fs_fuzz_support)
  endforeach()
  foreach(name ${FS_FUZZ_UI_TARGETS})
    fs_add_fuzz_target(fuzz_${name} fuzz_${name}.cpp fs_fuzz_ui_support)
  endforeach()
  add_executable(fuzz_seeds fuzzseeds.cpp)
  target_link_libraries(fuzz_seeds PRIVATE fs_common core)
  add_dependencies(fuzz_all fuzz_seeds)
endif()
