# wm_spatial: queries on the guide and the net — BVH closest points and rays,
# the triangle hash, the distance field, box pairs and self-intersections, and
# the guide cache that owns a guide's structures. No Qt.
find_package(OpenMP REQUIRED)
wm_add_library(wm_spatial
  SOURCES distance_field.cpp guide_bvh.cpp guide_cache.cpp guide_queries.cpp self_intersections.cpp triangle_hash.cpp
  PUBLIC_DEPS wm_core OpenMP::OpenMP_CXX)
