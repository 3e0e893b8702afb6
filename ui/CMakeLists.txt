# The only place that finds Widgets and Charts. One static library per folder: panels that do
# not know each other, and the workbench that hosts and wires them.
find_package(Qt6 REQUIRED COMPONENTS Widgets Charts)
fs_pch_owner(fs_pch_ui LIBRARY HEADERS ${FS_PCH_UI}
  LIBS core Qt6::Widgets)
add_subdirectory(figures)
add_subdirectory(common)
add_subdirectory(video)
add_subdirectory(score)
add_subdirectory(queue)
add_subdirectory(features)
add_subdirectory(workbench)
