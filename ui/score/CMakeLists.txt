# The score panel: p_t, the conformal band, pseudo-labels, alarms and the annotated segment.
add_library(ui_score STATIC
  scorechartview.cpp
  scorecurvestyle.cpp
  scorepanel.cpp
)
target_include_directories(ui_score PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ui_score PUBLIC fs_common core Qt6::Widgets Qt6::Charts)
fs_use_pch(ui_score fs_pch_ui)
fs_use_unity(ui_score)
