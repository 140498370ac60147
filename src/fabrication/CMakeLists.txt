# wm_fabrication: what leaves the workbench for the shop floor and FE — the
# flattened pattern as geometry and DXF (dxflib), roll layouts, FE meshes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET GLOBAL dxflib)
wm_add_library(wm_fabrication
  SOURCES fe_export.cpp flat_pattern.cpp pattern_dxf.cpp roll_layout.cpp
  PUBLIC_DEPS wm_analysis
  PRIVATE_DEPS PkgConfig::DXFLIB)
