# wm_io: mesh readers and writers (OBJ, OFF, PLY, STL: our own strict parsers,
# bounded, for untrusted input) and the JSON field reader.
wm_add_library(wm_io
  SOURCES mesh_io.cpp mesh_parsers.cpp net_export.cpp
  PUBLIC_DEPS wm_core Qt6::Core)
