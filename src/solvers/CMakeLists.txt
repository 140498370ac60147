# wm_solvers: the optimization problem and its backends (§4.2.4).
wm_add_library(wm_solvers
  SOURCES admm_solver.cpp anderson.cpp net_metrics.cpp optimize_net.cpp projections.cpp wire_mesh_problem.cpp
  PUBLIC_DEPS wm_model)
