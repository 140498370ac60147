# The Ceres reference backend: the problem of §4.2.4 as penalized nonlinear
# least squares (docs/solvers.md), solved by Levenberg–Marquardt with sparse
# normal Cholesky through SuiteSparse.
wm_add_plugin(wm_ceres_backend SOURCES ceres_backend.cpp ceres_backend.json LIBS wm_solvers Ceres::ceres Qt6::Core)
