# One INTERFACE target carries the language standard, warnings and strict Qt defines; every
# target of the project links it, so no target can drift from the shared settings.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_AUTOMOC ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_library(fs_common INTERFACE)
target_compile_options(fs_common INTERFACE -Wall -Wextra -Wpedantic -Wno-deprecated-enum-enum-conversion)
target_compile_definitions(fs_common INTERFACE
  QT_NO_CAST_FROM_ASCII
  QT_NO_CONTEXTLESS_CONNECT
  QT_NO_KEYWORDS
  QT_NO_FOREACH
  EIGEN_MPL2_ONLY)
if(FS_NATIVE_ARCH)
  target_compile_options(fs_common INTERFACE -march=native)
endif()
