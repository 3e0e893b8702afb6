# What every panel shares: the action registry, typed settings, palettes, the preferences dialog.
add_library(ui_common STATIC
  actionregistry.cpp
  actionregistry.h
  workbenchactions.cpp
  workbenchactions.h
  textinputshortcutguard.cpp
  textinputshortcutguard.h
  settingvalue.h
  queuedcall.h
  workbenchsettings.cpp
  workbenchsettings.h
  shortcutseditor.cpp
  shortcutseditor.h
  preferencesdialog.cpp
  preferencesdialog.h
  palette.cpp
  palette.h
)
target_include_directories(ui_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ui_common PUBLIC fs_common core Qt6::Widgets)
fs_use_pch(ui_common fs_pch_ui)
fs_use_unity(ui_common)
