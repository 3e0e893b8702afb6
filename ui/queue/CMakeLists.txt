# The labeling queue and inspection table, and the model panel.
add_library(ui_queue STATIC
  queuemodel.cpp
  queuefilterproxy.cpp
  queuepanel.cpp
  modelpanel.cpp
  modetable.cpp
)
target_include_directories(ui_queue PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ui_queue PUBLIC fs_common core Qt6::Widgets Qt6::Charts)
fs_use_pch(ui_queue fs_pch_ui)
fs_use_unity(ui_queue)
