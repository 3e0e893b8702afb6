find_package(Qt6 REQUIRED COMPONENTS Test Widgets Charts)
include(FsTest)
# Two precompiled headers for the suites, with and without Qt Widgets. QTest stays out: Qt defines
# QT_TESTCASE_SOURCEDIR per folder, so the owners do not link Qt Test: a macro defined differently
# from when the header was made invalidates it.
fs_pch_owner(fs_pch_tests EXECUTABLE HEADERS ${FS_PCH_CORE}
  LIBS core)
fs_pch_owner(fs_pch_tests_ui EXECUTABLE HEADERS ${FS_PCH_UI}
  LIBS core Qt6::Widgets)
add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
if(FS_BUILD_PYTHON)
  add_subdirectory(python)
endif()
