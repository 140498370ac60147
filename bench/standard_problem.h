#pragma once
// The optimizer's standard problem (docs/performance.md), shared by the
// benchmarks so their results compare: an N×N grid over (u, v) ∈ [−0.69,
// 0.69]² lifted onto the unit sphere z = √(1 − u² − v²), ℓ = the mean
// starting edge length, the guide a triangulated unit sphere.

#include <cmath>

#include "core/chebyshev_net.h"
#include "core/guide_surface.h"
#include "design/example_guides.h"
#include "solvers/problem/wire_mesh_problem.h"
#include "spatial/guide_bvh.h"

namespace wm::bench {

inline GuideSurface unitSphereGuide() {
  TriangleSoup soup = makeExampleGuide("sphere", 200).toSoup();
  for (Vec3& p : soup.vertices) p /= kExampleSphereRadius;
  return GuideSurface::fromSoup(soup, "unit sphere");
}

inline ChebyshevNet sphereGridNet(int n) {
  std::vector<Vec3> pos;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = -0.69 + 1.38 * i / (n - 1), v = -0.69 + 1.38 * j / (n - 1);
      pos.emplace_back(u, v, std::sqrt(1 - u * u - v * v));
    }
  double sum = 0;
  int count = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n) sum += (pos[j * n + i + 1] - pos[j * n + i]).norm(), ++count;
      if (j + 1 < n) sum += (pos[(j + 1) * n + i] - pos[j * n + i]).norm(), ++count;
    }
  ChebyshevNet net(sum / count);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) net.addVertex(pos[j * n + i], i, j);
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) net.addCell({j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i}, i, j);
  return net;
}

// The guide with its BVH, built once per run.
struct StandardGuide {
  GuideSurface guide = unitSphereGuide();
  GuideBvh bvh{guide};
};

// The problem on `net`: w_fair = 0.1, closeness weight 1, γmax = π/4; and
// the start positions (the net's own).
inline WireMeshProblem standardProblem(const ChebyshevNet& net, const StandardGuide& g, std::vector<Vec3>* start) {
  WireMeshProblem p;
  p.net = &net;
  p.guide = &g.guide;
  p.bvh = &g.bvh;
  p.settings.fairnessWeight = 0.1;
  p.settings.closenessWeight = 1.0;
  p.build();
  start->clear();
  for (const NetVertex& v : net.vertices()) start->push_back(v.position);
  return p;
}

}  // namespace wm::bench
