# wm_solvers: the optimization problem and its backends (§4.2.4).
wm_add_library(wm_solvers
  SOURCES admm_backend.cpp admm_solver.cpp anderson.cpp linear/dissected_cholesky.cpp linear/ordering.cpp constraint_polish.cpp guide_projection.cpp net_metrics.cpp optimize_net.cpp projections.cpp solver_backend.cpp
          solver_plugins.cpp wire_mesh_problem.cpp wire_separation.cpp
  PUBLIC_DEPS wm_document wm_spatial)
# The plugins this build produces, so a search path without them is reported.
target_compile_definitions(wm_solvers PRIVATE WM_EXPECTED_SOLVER_PLUGINS="${WM_EXPECTED_SOLVER_PLUGINS}")
