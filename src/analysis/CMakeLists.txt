# wm_analysis: measurements and reports (§3.1, §5).
wm_add_library(wm_analysis
  SOURCES analysis_json.cpp curvature.cpp curvature_budget.cpp design_analysis.cpp distributions.cpp hazzidakis.cpp solver_comparison.cpp
  PUBLIC_DEPS wm_solvers)
