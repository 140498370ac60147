#include "analysis/curvature.h"

#include <cmath>

#include "core/guide_mesh.h"

namespace wm {

VertexCurvature vertexCurvature(const GuideSurface& guide) {
  const GuideMesh& mesh = guide.mesh();
  const int n = guide.vertexCount();
  std::vector<double> angleSum(n, 0.0);
  for (int f = 0; f < guide.faceCount(); ++f) {
    const auto t = guide.faceVertices(f);
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = guide.position(t[k]);
      angleSum[t[k]] += angleBetween(guide.position(t[(k + 1) % 3]) - p, guide.position(t[(k + 2) % 3]) - p);
    }
  }
  VertexCurvature out;
  out.angleDefect.assign(n, 0.0);
  out.boundaryTurn.assign(n, 0.0);
  out.onBoundary.assign(n, 0);
  for (int v = 0; v < n; ++v) {
    if (mesh.is_boundary(GuideMesh::VertexHandle(v))) {
      out.onBoundary[v] = 1;
      out.boundaryTurn[v] = kPi - angleSum[v];
    } else {
      out.angleDefect[v] = 2 * kPi - angleSum[v];
    }
  }
  return out;
}

CurvatureTotals curvatureTotals(const GuideSurface& guide, const VertexCurvature& k,
                                const std::vector<char>& mask) {
  CurvatureTotals t;
  for (size_t v = 0; v < k.angleDefect.size(); ++v) {
    if (!mask.empty() && !mask[v]) continue;
    const double d = k.angleDefect[v];
    t.total += d;
    t.positive += std::max(d, 0.0);
    t.negative += std::min(d, 0.0);
    t.absolute += std::abs(d);
    t.boundaryTurning += k.boundaryTurn[v];
  }
  const GuideMesh& m = guide.mesh();
  t.eulerCharacteristic =
      static_cast<int>(m.n_vertices()) - static_cast<int>(m.n_edges()) + static_cast<int>(m.n_faces());
  return t;
}

}  // namespace wm
