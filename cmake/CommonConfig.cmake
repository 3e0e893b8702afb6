# One INTERFACE target carries the language standard, warnings and strict Qt defines; every
# target of the project links it, so no target can drift from the shared settings.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_AUTOMOC ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_library(fs_common INTERFACE)
# GCC 12 reports false "may be used uninitialized" warnings from inside Eigen's AVX-512 packet
# code, and OpenCV's headers mix enum types; both are third-party noise that would bury ours.
target_compile_options(fs_common INTERFACE -Wall -Wextra -Wpedantic -Wno-deprecated-enum-enum-conversion -Wno-maybe-uninitialized)
target_compile_definitions(fs_common INTERFACE
  QT_NO_CAST_FROM_ASCII
  QT_NO_CONTEXTLESS_CONNECT
  QT_NO_KEYWORDS
  QT_NO_FOREACH
  EIGEN_MPL2_ONLY)
if(FS_NATIVE_ARCH)
  target_compile_options(fs_common INTERFACE -march=native)
endif()
# LLVM's lld (Debian's lld, installed by scripts/setup) links the hundred-odd test executables
# in a third of GNU ld's time: a one-file change rebuilds in 15 s instead of 40 s
# (docs/performance.md). GNU ld stays the fallback where lld is absent. Executables only: the
# Python module is built with GCC's link-time optimisation, whose objects lld cannot read.
option(FS_USE_LLD "Link with lld when it is installed" ON)
if(FS_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=lld" FS_HAVE_LLD)
  if(FS_HAVE_LLD)
    target_link_options(fs_common INTERFACE $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-fuse-ld=lld>)
  endif()
endif()
