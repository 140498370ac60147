# wm_operations: what a user does to a design, as document operations shared by
# the GUI, the CLI and recipes: import, curves and integration, net edits,
# painting, optimize, and the recipe runner over them.
wm_add_library(wm_operations
  SOURCES design_tools.cpp seed_sweep.cpp document_actions.cpp net_operations.cpp operation_registry.cpp paint_weights.cpp recipe.cpp
  PUBLIC_DEPS wm_fabrication)
