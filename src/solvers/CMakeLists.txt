# wm_solvers: the optimization problem and its backends (§4.2.4).
#   problem/  the problem every backend solves: variables, index sets, P(x), metrics
#   linear/   the global step's linear algebra: ordering, factor, blocked solves
#   admm/     the ADMM solver, Anderson acceleration, the wire contacts, its backend
#   backend/  the backend interface and registry (plugins), running a request, the polish
wm_add_library(wm_solvers
  SOURCES
    problem/guide_projection.cpp problem/net_coarsening.cpp problem/net_metrics.cpp problem/projections.cpp problem/wire_mesh_problem.cpp
    linear/dissected_cholesky.cpp linear/ordering.cpp
    admm/admm_backend.cpp admm/admm_solver.cpp admm/coarse_to_fine.cpp admm/anderson.cpp admm/wire_separation.cpp
    backend/constraint_polish.cpp backend/newton_refinement.cpp backend/optimize_net.cpp backend/serial_openmp_scope.cpp backend/solver_backend.cpp backend/solver_plugins.cpp backend/stationarity.cpp
  PUBLIC_DEPS wm_document wm_spatial)
# The Newton refinement's factor: CHOLMOD's supernodal Cholesky (Debian's libsuitesparse-dev).
find_path(WM_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(WM_CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(wm_solvers SYSTEM PRIVATE ${WM_CHOLMOD_INCLUDE_DIR})
target_link_libraries(wm_solvers PRIVATE ${WM_CHOLMOD_LIBRARY})
# The plugins this build produces, so a search path without them is reported.
target_compile_definitions(wm_solvers PRIVATE WM_EXPECTED_SOLVER_PLUGINS="${WM_EXPECTED_SOLVER_PLUGINS}")
