#pragma once
// Brute-force references the spatial tests compare against.

#include "core/guide_surface.h"
#include "spatial/guide_bvh.h"

namespace wm::test {

// The closest point on the guide by testing every face.
inline SurfacePoint bruteClosest(const GuideSurface& g, const Vec3& q) {
  SurfacePoint best;
  for (int f = 0; f < g.faceCount(); ++f) {
    const auto t = g.faceVertices(f);
    Vec3 b;
    const Vec3 p = closestPointOnTriangle(q, g.position(t[0]), g.position(t[1]), g.position(t[2]), &b);
    const double d = (p - q).norm();
    if (d < best.distance) {
      best.distance = d;
      best.point = p;
      best.face = f;
      best.barycentric = b;
    }
  }
  return best;
}

}  // namespace wm::test
