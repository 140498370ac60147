# wm_io: mesh readers and writers (OBJ, OFF, PLY, STL through OpenMesh's IO,
# treated as untrusted input) and the JSON field reader.
wm_add_library(wm_io
  SOURCES mesh_io.cpp
  PUBLIC_DEPS wm_core Qt6::Core)
