# Frames on screen: a prefetching decoder thread, the playback clock and the video panel.
add_library(ui_video STATIC
  frameprefetcher.cpp
  frameview.cpp
  playbackcontroller.cpp
  videopanel.cpp
)
target_include_directories(ui_video PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ui_video PUBLIC fs_common core Qt6::Widgets)
fs_use_pch(ui_video fs_pch_ui)
fs_use_unity(ui_video)
