# wm_document: the design state, the undoable Document and its commands, and
# project files (atomic saves). Qt Core/Gui only (QUndoStack lives in QtGui).
wm_add_library(wm_document
  SOURCES commands.cpp document.cpp project_file.cpp
  PUBLIC_DEPS wm_design wm_io Qt6::Core Qt6::Gui)
