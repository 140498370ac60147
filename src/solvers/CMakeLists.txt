# wm_solvers: the optimization problem and its backends (§4.2.4).
wm_add_library(wm_solvers
  SOURCES net_metrics.cpp
  PUBLIC_DEPS wm_model)
