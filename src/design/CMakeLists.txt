# wm_design: the paper's tools as pure functions (§3.3 integration, §4.1 curve
# tools, §4.2 net edits and selection, §4.2.4 the weight brush) and the example
# guides. Net in, net out: no document, no Qt.
wm_add_library(wm_design
  SOURCES curve_tools.cpp example_guides.cpp integration.cpp net_edits.cpp net_selection.cpp weight_brush.cpp
  PUBLIC_DEPS wm_spatial)
