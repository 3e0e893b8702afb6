add_subdirectory(figures)
# The only place that finds Widgets and Charts.
find_package(Qt6 REQUIRED COMPONENTS Widgets Charts)
add_library(ui STATIC
  datasetwindow.cpp
  trajectorylistmodel.cpp
)
target_include_directories(ui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ui PUBLIC fs_common core Qt6::Widgets Qt6::Charts)
