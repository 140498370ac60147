#pragma once
// GuideBvh: exact closest-point and ray queries on a guide surface through a
// bounding-volume hierarchy over its triangles (§4.1 picking, §4.2.4 exact
// deviation metrics, and the boundary test of §3.3's failure modes).
//
// Our own BVH rather than CGAL's AABB tree or Embree: it is a few hundred
// lines, header-light (CGAL's tree costs minutes of compile time per
// translation unit), returns the barycentric coordinates and face we need,
// and meets the targets in docs/performance.md (1M queries well under 1 s on
// 2 cores for a 100k-triangle guide).

#include <array>
#include <limits>
#include <vector>

#include "core/geometry.h"

namespace wm {

class GuideSurface;

struct SurfacePoint {
  Vec3 point = Vec3::Zero();             // the closest point / hit point on the guide
  int face = -1;                         // guide face index; -1: none
  Vec3 barycentric = Vec3::Zero();       // weights of the face's corners (faceVertices order)
  double distance = std::numeric_limits<double>::infinity();  // |query − point|, or ray t
  bool valid() const { return face >= 0; }
};

// Exact closest point on triangle (a, b, c) to q, with barycentric coordinates.
Vec3 closestPointOnTriangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, Vec3* barycentric);

class GuideBvh {
 public:
  explicit GuideBvh(const GuideSurface& guide);

  // From this many faces the root's two subtrees are built on two threads
  // (the same tree as one thread builds).
  static constexpr int kParallelBuildFaces = 20000;

  // The exact closest point on the guide. `maxDistance` bounds the search
  // (returns an invalid SurfacePoint when nothing is that close).
  SurfacePoint closestPoint(const Vec3& q, double maxDistance = std::numeric_limits<double>::infinity()) const;

  // The same exact closest point, warm-started at `hintFace` (a guide face
  // index, e.g. the foot's face at the previous iteration; −1: none): the
  // distance to that face bounds the search, so for a point that moved a
  // little only the few nodes around it are visited. The optimizer's P(x)
  // (§4.2.4) runs this for every vertex every iteration.
  SurfacePoint closestPointNear(const Vec3& q, int hintFace) const;

  // The guide faces whose distance from q is at most `radius`, written to
  // `out` (at most `capacity` of them). Returns how many, or −1 when there
  // are more than `capacity`: the caller then has no complete list. The
  // optimizer's foot cache (GuideProjection::projectCached) is made of these.
  int facesWithin(const Vec3& q, double radius, int* out, int capacity) const;

  // The closest point to q on the given faces only (exact on them; a tie
  // keeps the first). Invalid when `count` is 0.
  SurfacePoint closestPointAmong(const Vec3& q, const int* faces, int count) const;

  // First hit of the ray origin + t·direction, t ∈ (0, tMax]; direction need not be unit
  // (distance is then in units of |direction|).
  SurfacePoint raycast(const Vec3& origin, const Vec3& direction,
                       double tMax = std::numeric_limits<double>::infinity()) const;

  int faceCount() const { return static_cast<int>(tris_.size()); }
  // The corners of guide face `face` (faceVertices order), as the BVH holds them.
  std::array<Vec3, 3> triangle(int face) const {
    const Tri& t = tris_[slotOfFace_[face]];
    return {t.a, t.b, t.c};
  }

 private:
  struct Node {
    Vec3 lo, hi;
    int first;  // leaf: first triangle in order_; inner: index of the left child (right = first + 1)
    int count;  // > 0: leaf with `count` triangles
  };
  struct Tri {
    Vec3 a, b, c;
    int face;
  };
  // The build (guide_bvh.cpp): splitNode sets a node's box and partitions
  // its triangles, returning where (−1: it is a leaf); build recurses.
  int splitNode(int node, int begin, int end, Tri* scratch, int depth, std::vector<Node>& nodes);
  static int appendChildren(int node, std::vector<Node>& nodes);
  void build(int node, int begin, int end, Tri* scratch, int depth, std::vector<Node>& nodes);

  std::vector<Node> nodes_;
  std::vector<Tri> tris_;  // reordered so each leaf's triangles are contiguous
  std::vector<int> slotOfFace_;  // guide face → its index in tris_
};

}  // namespace wm
