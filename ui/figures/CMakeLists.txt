# Paper figures as PNG. A library of its own so the CLI can render figures without linking the
# whole ui library (windows, models, controllers).
find_package(Qt6 REQUIRED COMPONENTS Widgets Charts)
add_library(figures STATIC
  figurecanvas.cpp
  heatmapfigure.cpp
  scorecurvesfigure.cpp
  tradeofffigure.cpp
  modefigures.cpp
  learningcurvefigure.cpp
)
target_include_directories(figures PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(figures PUBLIC fs_common core Qt6::Widgets Qt6::Charts)
fs_use_pch(figures fs_pch_ui)
fs_use_unity(figures)
