# Every suite's environment. ctest -j2 already keeps both cores busy; Eigen's OpenMP team of two
# inside each suite would oversubscribe them, and its barriers then wait on descheduled threads
# (a suite pair measured 77 s and 51 s with two threads each, 56 s and 18 s with one;
# docs/performance.md).
set(FS_TEST_ENVIRONMENT "QT_QPA_PLATFORM=offscreen;OMP_NUM_THREADS=1")
# A sanitized tree (cmake/FsSanitizers.cmake) adds the sanitizers' options and suppressions.
list(APPEND FS_TEST_ENVIRONMENT ${FS_SANITIZER_ENVIRONMENT})

# fs_label_test(NAME): ctest labels for a suite: its folder under tests/ ("core", "store" for
# tests/core/store), so `ctest -L store` selects a part of the tree, and "threads" for the suites
# listed in FS_THREADED_SUITES (tests/CMakeLists.txt), the ones scripts/test --sanitize thread runs
# and builds (the target fs_threaded_suites).
function(fs_label_test name)
  file(RELATIVE_PATH folder "${PROJECT_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}")
  string(REPLACE "/" ";" labels "${folder}")
  if(name IN_LIST FS_THREADED_SUITES)
    list(APPEND labels threads)
    get_property(target GLOBAL PROPERTY FS_SUITE_TARGET_${name})
    if(target)
      add_dependencies(fs_threaded_suites ${target})
    endif()
  endif()
  if(labels)
    set_tests_properties(${name} PROPERTIES LABELS "${labels}")
  endif()
endfunction()

# The shared real data, passed to every suite as FS_SHARED_DATA_DIR.
set(FS_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder with the shared real data")

# A suite's moc is one file: its own .cpp (which includes the .moc) and at most a shared test
# header. AUTOMOC pays, per suite, a cmake_autogen run that scans every source and an empty
# collection file compiled on its own; one moc command per file that declares a Q_OBJECT does
# the same work (docs/performance.md, "Build and test"). A header shared by several suites of a
# bundle is moc'ed once for it.
option(FS_TEST_AUTOMOC "Run AUTOMOC for the suites built alone instead of one moc command per Q_OBJECT file" OFF)
function(fs_moc_suite name)
  set_target_properties(${name} PROPERTIES AUTOMOC OFF)
  set(folder "${CMAKE_CURRENT_BINARY_DIR}/${name}_moc")
  get_target_property(done ${name} FS_MOC_OUTPUTS)
  if(NOT done)
    set(done "") # not "done-NOTFOUND" as the first entry
  endif()
  foreach(source ${ARGN})
    get_filename_component(path "${source}" ABSOLUTE)
    file(STRINGS "${path}" declares REGEX "Q_OBJECT" LIMIT_COUNT 1)
    if(NOT declares)
      continue()
    endif()
    get_filename_component(base "${source}" NAME_WE)
    if(source MATCHES "[.]cpp$")
      set(output "${folder}/${base}.moc") # included by the .cpp itself
    else()
      set(output "${folder}/moc_${base}.cpp")
    endif()
    if(output IN_LIST done)
      continue()
    endif()
    list(APPEND done "${output}")
    qt6_generate_moc("${path}" "${output}" TARGET ${name})
    target_sources(${name} PRIVATE "${output}")
  endforeach()
  set_target_properties(${name} PROPERTIES FS_MOC_OUTPUTS "${done}")
  target_include_directories(${name} PRIVATE "${folder}")
endfunction()

# Suite bundles (tests/bundle/suitebundle.h): the suites of one tests/ folder that link the same
# libraries are one executable, compiled FS_SUITE_BUNDLE_BATCH_SIZE suites to a translation unit;
# ctest still runs each suite as its own test (`BUNDLE tst_x`), with its own timeout, labels and
# cost. The suites of a bundle share its include folders and compile definitions (the paths of
# the programs they run), which no suite tests for. Measured in docs/performance.md.
option(FS_SUITE_BUNDLES "Build the suites of a folder that link the same libraries as one executable, in unity batches" ON)
set(FS_SUITE_BUNDLE_BATCH_SIZE 6 CACHE STRING "Suites per translation unit of a suite bundle")
if(FS_SUITE_BUNDLES AND NOT FS_UNITY_BUILD)
  # The bundle's header replaces each suite's main() from the unity file.
  message(STATUS "FS_SUITE_BUNDLES needs FS_UNITY_BUILD; every suite is built alone")
  set(FS_SUITE_BUNDLES OFF)
endif()

# fs_suite_bundle(OUT LIBS): the bundle of this folder for suites linking LIBS, made on first use:
# suites_<folder> for the first set of libraries, suites_<folder>_2 for the next, and so on.
function(fs_suite_bundle out libs)
  file(RELATIVE_PATH folder "${PROJECT_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}")
  string(MAKE_C_IDENTIFIER "suites_${folder}" base)
  string(REPLACE ";" "," key "${libs}")
  get_directory_property(keys FS_SUITE_BUNDLE_KEYS)
  list(FIND keys "${key}" index)
  if(index EQUAL -1)
    list(LENGTH keys index)
    set_property(DIRECTORY APPEND PROPERTY FS_SUITE_BUNDLE_KEYS "${key}")
  endif()
  set(name ${base})
  if(index GREATER 0)
    math(EXPR number "${index} + 1")
    set(name ${base}_${number})
  endif()
  if(NOT TARGET ${name})
    add_executable(${name} "${PROJECT_SOURCE_DIR}/tests/bundle/bundlemain.cpp")
    target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/bundle")
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${FS_SUITE_BUNDLE_BATCH_SIZE}
      UNITY_BUILD_CODE_BEFORE_INCLUDE "#include \"suitebundle.h\"")
    fs_suite_executable(${name} "${libs}")
  endif()
  set(${out} ${name} PARENT_SCOPE)
endfunction()

# What every suite executable, alone or a bundle, links and is compiled with.
function(fs_suite_executable target libs)
  target_link_libraries(${target} PRIVATE fs_common Qt6::Test ${libs})
  target_compile_definitions(${target} PRIVATE
    FS_SHARED_DATA_DIR="${FS_SHARED_DATA_DIR}"
    FS_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  if(libs MATCHES "(^|;)(ui|figures)")
    fs_use_pch(${target} fs_pch_tests_ui)
  else()
    fs_use_pch(${target} fs_pch_tests)
  endif()
endfunction()

# fs_add_test(NAME tst_x SOURCES tst_x.cpp ... LIBS ... [INCLUDES dirs] [DEFINES defs] [DEPENDS targets]
#             [TIMEOUT s] [COST s]): one Qt Test suite registered with ctest, run offscreen, with
# the shared data folder passed as a compile definition rather than relying on the working
# directory. In a bundle, or alone (FS_SUITE_BUNDLES=OFF) as the executable tst_x; INCLUDES,
# DEFINES and DEPENDS go to whichever it is, so say them here rather than on a target.
function(fs_add_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT;COST" "SOURCES;LIBS;INCLUDES;DEFINES;DEPENDS" ${ARGN})
  list(GET ARG_SOURCES 0 main)
  get_filename_component(main "${main}" NAME_WE)
  if(FS_SUITE_BUNDLES)
    if(NOT main STREQUAL ARG_NAME)
      # A bundle knows a suite by the file its QTEST_MAIN is in.
      message(FATAL_ERROR "fs_add_test(NAME ${ARG_NAME}): the first source must be ${ARG_NAME}.cpp")
    endif()
    fs_suite_bundle(target "${ARG_LIBS}")
    target_sources(${target} PRIVATE ${ARG_SOURCES})
    fs_moc_suite(${target} ${ARG_SOURCES})
    add_test(NAME ${ARG_NAME} COMMAND ${target} ${ARG_NAME})
  else()
    set(target ${ARG_NAME})
    add_executable(${target} ${ARG_SOURCES})
    fs_suite_executable(${target} "${ARG_LIBS}")
    if(FS_TEST_AUTOMOC)
      # A suite includes its own .moc, so AUTOMOC's collection file is empty: loading the
      # precompiled header would triple its cost.
      set_source_files_properties("${CMAKE_CURRENT_BINARY_DIR}/${target}_autogen/mocs_compilation.cpp"
        PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    else()
      fs_moc_suite(${target} ${ARG_SOURCES})
    endif()
    add_test(NAME ${ARG_NAME} COMMAND ${target})
  endif()
  set_property(GLOBAL PROPERTY FS_SUITE_TARGET_${ARG_NAME} ${target})
  if(ARG_INCLUDES)
    target_include_directories(${target} PRIVATE ${ARG_INCLUDES})
  endif()
  if(ARG_DEFINES)
    target_compile_definitions(${target} PRIVATE ${ARG_DEFINES})
  endif()
  if(ARG_DEPENDS)
    add_dependencies(${target} ${ARG_DEPENDS})
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * ${FS_SANITIZER_TIME_FACTOR}")
  set(environment ${FS_TEST_ENVIRONMENT})
  if(FS_SANITIZER_TIME_FACTOR GREATER 1)
    # Qt 6.4's watchdog restarts its clock only if it wakes between two test functions, and it
    # does not (they follow at once; tests/sanitizers/watchdogclock.cpp shows it), so
    # QTEST_FUNCTION_TIMEOUT bounds the whole suite. A sanitized suite gets its ctest TIMEOUT,
    # less 5% so that Qt's watchdog, which prints the stacks, fires before ctest kills silently.
    math(EXPR qtest_timeout_ms "${ARG_TIMEOUT} * 950")
    list(APPEND environment "QTEST_FUNCTION_TIMEOUT=${qtest_timeout_ms}")
  endif()
  set_tests_properties(${ARG_NAME} PROPERTIES
    ENVIRONMENT "${environment}"
    TIMEOUT ${ARG_TIMEOUT})
  fs_label_test(${ARG_NAME})
  # COST: the suite's seconds, roughly. A fresh clone has no timing history, and ctest -j2 would
  # start the longest suites last; with a cost it starts them first.
  if(ARG_COST)
    set_tests_properties(${ARG_NAME} PROPERTIES COST ${ARG_COST})
  endif()
endfunction()
