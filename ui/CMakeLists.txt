# The only place that finds Widgets and Charts. One static library per folder: panels that do
# not know each other, and the workbench that hosts and wires them.
find_package(Qt6 REQUIRED COMPONENTS Widgets Charts)
fs_pch_owner(fs_pch_ui LIBRARY HEADERS ${FS_PCH_UI}
  LIBS core Qt6::Widgets)
# The panels' folders, lowest first; tests/ui has a folder of suites for each.
set(FS_UI_PANEL_FOLDERS common video score queue features workbench CACHE INTERNAL "ui's panel folders")
add_subdirectory(figures)
foreach(folder ${FS_UI_PANEL_FOLDERS})
  add_subdirectory(${folder})
endforeach()
