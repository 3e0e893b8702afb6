# `import failurespot`: pybind11 bindings over core/ (never ui/). Built into
# build/python/failurespot/ next to the package's Python files, so
# PYTHONPATH=build/python python3 -c "import failurespot" works without installing.
# Debian's python3 (with python3-numpy) is the interpreter: pybind11-dev builds against it.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(FS_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/failurespot)
pybind11_add_module(_failurespot
  src/module.cpp
  src/numpyarrays.cpp
  src/pydataset.cpp
  src/pywriter.cpp
  src/pydetector.cpp
  src/pylabels.cpp)
target_link_libraries(_failurespot PRIVATE fs_common core)
# One translation unit for the six binding files: each includes pybind11 and numpy's headers, and
# pybind11's link-time optimisation of one object is far shorter than of six (docs/performance.md).
fs_use_unity(_failurespot)
set_target_properties(_failurespot PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FS_PYTHON_PACKAGE})

set(FS_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(file ${FS_PYTHON_FILES})
  configure_file(failurespot/${file} ${FS_PYTHON_PACKAGE}/${file} COPYONLY)
endforeach()

set(FS_PYTHON_PATH ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
set(FS_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
