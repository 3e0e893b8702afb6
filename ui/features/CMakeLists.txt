# The features view: a dataset's principal components fitted off the GUI thread, and the
# heatmap and line plot of one trajectory on the score chart's time axis.
find_package(Qt6 REQUIRED COMPONENTS Concurrent)
add_library(ui_features STATIC
  featurecolours.cpp
  colourscalebar.cpp
  timestripview.cpp
  featureheatmapview.cpp
  componentplotview.cpp
  featureoverviewloader.cpp
  featuretext.cpp
  featurespanel.cpp
)
target_include_directories(ui_features PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ui_features PUBLIC fs_common core Qt6::Widgets PRIVATE Qt6::Concurrent)
fs_use_pch(ui_features fs_pch_ui)
fs_use_unity(ui_features)
