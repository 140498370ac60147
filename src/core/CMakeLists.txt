# wm_core: the value types of the paper — geometry, ChebyshevNet (§3), the
# guide surface and curves on it. No Qt; OpenMesh holds the guide's triangles.
wm_add_library(wm_core
  SOURCES atomic_file.cpp chebyshev_net.cpp length_unit.cpp guide_curve.cpp guide_surface.cpp guide_weights.cpp
  PUBLIC_DEPS Eigen3::Eigen OpenMeshCore)
target_compile_definitions(wm_core PUBLIC _USE_MATH_DEFINES)
