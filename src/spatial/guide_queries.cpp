#include "spatial/guide_queries.h"

#include "core/guide_mesh.h"
#include "core/guide_surface.h"

namespace wm {

GuideQueries::GuideQueries(const GuideSurface& guide, double hashCellSize)
    : guide_(guide), bvh_(guide), hashCellSize_(hashCellSize) {
  const GuideMesh& m = guide.mesh();
  boundaryVertex_.assign(m.n_vertices(), 0);
  for (auto v : m.vertices()) boundaryVertex_[v.idx()] = m.is_boundary(v) ? 1 : 0;
  boundaryEdgeOpposite_.assign(m.n_faces(), {0, 0, 0});
  for (auto f : m.faces()) {
    const auto t = guide.faceVertices(f.idx());
    for (auto he : m.fh_range(f)) {
      if (!m.is_boundary(m.opposite_halfedge_handle(he))) continue;
      const int a = m.from_vertex_handle(he).idx(), b = m.to_vertex_handle(he).idx();
      for (int c = 0; c < 3; ++c)
        if (t[c] != a && t[c] != b) boundaryEdgeOpposite_[f.idx()][c] = 1;
    }
  }
}

const TriangleHash& GuideQueries::hash() const {
  std::call_once(hashBuilt_, [this] { hash_ = std::make_unique<TriangleHash>(guide_, hashCellSize_); });
  return *hash_;
}

bool GuideQueries::isBoundaryEdge(int face, int corner) const { return boundaryEdgeOpposite_[face][corner] != 0; }

bool GuideQueries::onBoundary(const SurfacePoint& p, double tol) const {
  if (!p.valid()) return false;
  const auto t = guide_.faceVertices(p.face);
  for (int c = 0; c < 3; ++c) {
    if (p.barycentric[c] <= tol && isBoundaryEdge(p.face, c)) return true;
    if (p.barycentric[c] >= 1 - tol && boundaryVertex_[t[c]]) return true;
  }
  return false;
}

}  // namespace wm
