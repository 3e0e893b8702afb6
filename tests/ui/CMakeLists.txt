fs_add_test(NAME tst_figures SOURCES tst_figures.cpp LIBS figures)
foreach(folder ${FS_UI_PANEL_FOLDERS}) # ui/CMakeLists.txt
  add_subdirectory(${folder})
endforeach()
