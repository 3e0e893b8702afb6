# Precompiled headers, one set per kind of target, each compiled once and reused by every
# target of that kind (REUSE_FROM). GCC accepts a precompiled header only with the flags it was
# made with (-fPIC or -fPIE) and with every macro it saw defined the same way, so each kind has
# its own owner target, linking the least its users link: a user may define more Qt module
# macros (QT_CHARTS_LIB), not fewer. Measured in docs/performance.md ("Build and test").
option(FS_PRECOMPILED_HEADERS "Precompile the heavy third-party headers once per kind of target" ON)

set(FS_PCH_STD <algorithm> <cmath> <functional> <map> <memory> <optional> <set> <string> <vector>)
set(FS_PCH_CORE ${FS_PCH_STD} <QtCore/QString> <QtCore/QStringList> <QtCore/QList> <QtCore/QHash>
    <QtCore/QObject> <QtCore/QDateTime> <QtCore/QFile> <QtCore/QDir> <QtCore/QJsonObject>
    <QtCore/QJsonArray> <QtCore/QJsonDocument> <Eigen/Dense>)
set(FS_PCH_UI ${FS_PCH_CORE} <QtWidgets/QWidget> <QtWidgets/QMainWindow> <QtWidgets/QDialog>
    <QtWidgets/QLabel> <QtWidgets/QPushButton> <QtWidgets/QVBoxLayout> <QtGui/QPainter>)

# fs_pch_owner(NAME KIND HEADERS ... LIBS ...): an object library that only makes the header, for
# users of KIND LIBRARY or EXECUTABLE.
function(fs_pch_owner name kind)
  cmake_parse_arguments(ARG "" "" "HEADERS;LIBS" ${ARGN})
  set(stub "${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp")
  if(NOT EXISTS "${stub}")
    file(WRITE "${stub}" "// Compiles ${name}'s precompiled header and nothing else.\n")
  endif()
  add_library(${name} OBJECT "${stub}")
  if(kind STREQUAL "EXECUTABLE")
    # Executables compile with -fPIE, libraries with -fPIC; GCC rejects a header made with the other.
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE OFF)
    target_compile_options(${name} PRIVATE -fPIE)
  endif()
  set_target_properties(${name} PROPERTIES AUTOMOC OFF)
  target_link_libraries(${name} PRIVATE fs_common ${ARG_LIBS})
  target_precompile_headers(${name} PRIVATE ${ARG_HEADERS})
endfunction()

# fs_use_pch(TARGET OWNER): `TARGET` reuses `OWNER`'s header when the option is on.
function(fs_use_pch target owner)
  if(FS_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} REUSE_FROM ${owner})
  endif()
endfunction()

# Unity builds: a library's sources compiled a few at a time as one translation unit, so each
# batch parses the project's own headers once. Sources that clash (two files' file-local helpers
# of the same name) get distinct names rather than an exclusion list.
option(FS_UNITY_BUILD "Compile each library's sources in batches (unity build)" ON)
set(FS_UNITY_BATCH_SIZE 8 CACHE STRING "Sources per unity batch")
function(fs_use_unity target)
  if(FS_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${FS_UNITY_BATCH_SIZE})
  endif()
endfunction()
