# FS_SANITIZE=address,undefined or FS_SANITIZE=thread: every target of the tree, the precompiled
# headers' owners included (GCC accepts a header only with the flags it was made with), compiled
# and linked with the sanitizers. Meant for a tree of its own (scripts/test --sanitize makes
# build-asan/ or build-tsan/); the normal build leaves it empty and gets none of this.
set(FS_SANITIZE "" CACHE STRING "Sanitizers for this tree: address,undefined or thread (empty: none)")
set(FS_SANITIZER_ENVIRONMENT "")
set(FS_SANITIZER_PYTHON_ENVIRONMENT "")
# How much slower a sanitized suite runs: its ctest timeout, Qt Test's watchdog
# (QTEST_FUNCTION_TIMEOUT; fs_add_test sets it per suite, this value is for the other tests)
# and a suite's own time budgets (FS_TEST_TIME_FACTOR) are multiplied.
set(FS_SANITIZER_TIME_FACTOR 1)
if(FS_SANITIZE STREQUAL "")
  return()
endif()
if(NOT FS_SANITIZE MATCHES "^(address,undefined|undefined,address|address|undefined|thread)$")
  message(FATAL_ERROR "FS_SANITIZE=${FS_SANITIZE}: expected address,undefined, address, undefined or thread")
endif()

# Frame pointers make the reports' stacks whole; -g1 gives them file:line for our frames without
# the full debug information's build cost. -fno-sanitize-recover: an UndefinedBehaviorSanitizer
# report ends the process, so the suite that hit it fails instead of printing and passing.
add_compile_options(-fsanitize=${FS_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all -g1)
add_link_options(-fsanitize=${FS_SANITIZE})
# The sanitizers' documentation gives about 2 times for AddressSanitizer and 5 to 15 for
# ThreadSanitizer; the factors leave room for a machine that other jobs share.
if(FS_SANITIZE STREQUAL "thread")
  set(FS_SANITIZER_TIME_FACTOR 10)
else()
  set(FS_SANITIZER_TIME_FACTOR 4)
endif()
math(EXPR qtest_timeout_ms "300000 * ${FS_SANITIZER_TIME_FACTOR}")
list(APPEND FS_SANITIZER_ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=${qtest_timeout_ms}" "FS_TEST_TIME_FACTOR=${FS_SANITIZER_TIME_FACTOR}")

set(supp "${PROJECT_SOURCE_DIR}/tests/sanitizers")
if(FS_SANITIZE MATCHES "address")
  # detect_stack_use_after_return: a lambda or a queued call that kept a reference to a caller's
  # local is exactly the bug a threaded Qt program makes. Leaks are checked at every exit; the
  # suppressions name only libraries that are not ours, each with its reason in the file.
  list(APPEND FS_SANITIZER_ENVIRONMENT
    "ASAN_OPTIONS=detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1:detect_leaks=1"
    "LSAN_OPTIONS=suppressions=${supp}/lsan.supp:print_suppressions=0")
  # Debian's python3 is not built with AddressSanitizer: the runtime must be loaded before
  # anything else for the module to load at all, so the Python suites preload it, and the C++
  # runtime with it (python3 does not link libstdc++, and without it the runtime finds no
  # __cxa_throw to intercept: "CHECK failed: real___cxa_throw", at the module's first exception).
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE FS_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
    OUTPUT_VARIABLE FS_LIBSTDCXX OUTPUT_STRIP_TRAILING_WHITESPACE)
  get_filename_component(FS_LIBASAN "${FS_LIBASAN}" REALPATH)
  get_filename_component(FS_LIBSTDCXX "${FS_LIBSTDCXX}" REALPATH)
  # The interpreter and numpy keep objects until the process ends. Their leaks are told from the
  # module's by the allocation's three innermost frames (malloc_context_size=3): a leak that
  # the module's C++ code allocated shows its own frames there and is reported
  # (tests/sanitizers/lsan-python.supp).
  list(APPEND FS_SANITIZER_PYTHON_ENVIRONMENT "LD_PRELOAD=${FS_LIBASAN}:${FS_LIBSTDCXX}"
    "LSAN_OPTIONS=suppressions=${supp}/lsan-python.supp:print_suppressions=0:malloc_context_size=3")
endif()
if(FS_SANITIZE MATCHES "undefined")
  list(APPEND FS_SANITIZER_ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
if(FS_SANITIZE STREQUAL "thread")
  list(APPEND FS_SANITIZER_ENVIRONMENT
    "TSAN_OPTIONS=suppressions=${supp}/tsan.supp:halt_on_error=1:second_deadlock_stack=1")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libtsan.so
    OUTPUT_VARIABLE FS_LIBTSAN OUTPUT_STRIP_TRAILING_WHITESPACE)
  get_filename_component(FS_LIBTSAN "${FS_LIBTSAN}" REALPATH)
  # QProcess's clone(CLONE_VM) would switch the runtime off in the thread that started a process
  # (tests/sanitizers/tsanclone.c says why): every suite, and every program it runs, preloads the
  # shim, built here at configure time like the runtime lookups above; it comes before the
  # runtime in the Python suites' list so that its clone is the one Qt calls.
  set(FS_TSAN_CLONE "${CMAKE_BINARY_DIR}/tsanclone.so")
  execute_process(COMMAND ${CMAKE_C_COMPILER} -O1 -shared -fPIC -o "${FS_TSAN_CLONE}" "${supp}/tsanclone.c" -ldl
    RESULT_VARIABLE clone_status)
  if(NOT clone_status EQUAL 0)
    message(FATAL_ERROR "could not build ${FS_TSAN_CLONE} from ${supp}/tsanclone.c")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${supp}/tsanclone.c")
  list(APPEND FS_SANITIZER_ENVIRONMENT "LD_PRELOAD=${FS_TSAN_CLONE}")
  list(APPEND FS_SANITIZER_PYTHON_ENVIRONMENT "LD_PRELOAD=${FS_TSAN_CLONE}:${FS_LIBTSAN}")
  # Debian's QtCore is not instrumented, so the runtime would not see Qt's own hand-offs between
  # threads and would report their two sides in our code as races: the suites, and every program
  # they start, load the instrumented QtCore and QtConcurrent that scripts/tsan-qtcore builds
  # (scripts/test --sanitize thread runs it first, into this tree).
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-multiarch OUTPUT_VARIABLE multiarch OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(FS_TSAN_QT_LIBDIR "${CMAKE_BINARY_DIR}/qtcore-tsan/build/lib/${multiarch}" CACHE PATH
      "Folder of the ThreadSanitizer-instrumented libQt6Core.so.6 (scripts/tsan-qtcore)")
  if(NOT EXISTS "${FS_TSAN_QT_LIBDIR}/libQt6Core.so.6")
    message(WARNING "no instrumented libQt6Core.so.6 in ${FS_TSAN_QT_LIBDIR}: run scripts/tsan-qtcore "
                    "${CMAKE_BINARY_DIR}/qtcore-tsan (scripts/test --sanitize thread does), or the suites "
                    "will report Qt's own hand-offs as races")
  endif()
  list(APPEND FS_SANITIZER_ENVIRONMENT "LD_LIBRARY_PATH=${FS_TSAN_QT_LIBDIR}")
endif()
message(STATUS "FS_SANITIZE=${FS_SANITIZE}: ${FS_SANITIZER_ENVIRONMENT}")
