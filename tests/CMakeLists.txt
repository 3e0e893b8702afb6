find_package(Qt6 REQUIRED COMPONENTS Test)
include(FsTest)
add_subdirectory(core)
add_subdirectory(ui)
