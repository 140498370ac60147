#pragma once
// GuideQueries: the spatial structures of one guide, built once and shared by
// the curve tools and integration: a BVH for exact closest points and rays,
// the triangle hash for circle intersections, and boundary bookkeeping.
// Immutable once built: any number of threads may query one instance (the
// guide cache hands the same one to the Phase I worker, the brush and the UI).
// The hash is built when first asked for (once, whichever thread asks): the
// optimizer and the analysis need only the BVH, and a one-shot `wiremesh-cli
// optimize` of the standard sphere spent 22 ms of its 0.5 s on a hash it never
// read.

#include <memory>
#include <mutex>
#include <vector>

#include "spatial/guide_bvh.h"
#include "spatial/triangle_hash.h"

namespace wm {

class GuideSurface;

class GuideQueries {
 public:
  explicit GuideQueries(const GuideSurface& guide, double hashCellSize = 0);

  const GuideSurface& guide() const { return guide_; }
  const GuideBvh& bvh() const { return bvh_; }
  const TriangleHash& hash() const;

  SurfacePoint closestPoint(const Vec3& q) const { return bvh_.closestPoint(q); }
  // Whether a point given by face + barycentric coordinates lies on the
  // guide's boundary (within `tolerance` in barycentric terms).
  bool onBoundary(const SurfacePoint& p, double tolerance = 1e-9) const;
  bool isBoundaryEdge(int face, int corner) const;  // edge opposite `corner`

 private:
  const GuideSurface& guide_;
  GuideBvh bvh_;
  double hashCellSize_;
  mutable std::once_flag hashBuilt_;
  mutable std::unique_ptr<TriangleHash> hash_;
  std::vector<char> boundaryVertex_;
  std::vector<std::array<char, 3>> boundaryEdgeOpposite_;  // per face, per corner
};

}  // namespace wm
