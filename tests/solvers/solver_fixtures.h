#pragma once
// Problems shared by the solver tests: exact nets on example guides (so the
// optimum is known to be a Chebyshev net near the start), perturbed starts,
// and a planar net whose Cauchy data are pinned (so the optimum is unique).

#include <QRandomGenerator>

#include <memory>

#include "design/curve_tools.h"
#include "design/example_guides.h"
#include "design/integration.h"
#include "solvers/problem/wire_mesh_problem.h"
#include "spatial/guide_queries.h"

namespace wm::test {

struct Fixture {
  GuideSurface guide;
  std::unique_ptr<GuideQueries> q;
  ChebyshevNet net;
};

inline void attachGuide(Fixture& f, GuideSurface guide) {
  f.guide = std::move(guide);
  f.q = std::make_unique<GuideQueries>(f.guide);
}

// An exact interpolating net on the cap (Cauchy data on two meridians).
inline Fixture capFixture(double ell = 10) {
  Fixture f;
  attachGuide(f, makeExampleGuide("cap", 32));
  const GuideCurve a = planeSectionNear(f.guide, Vec3::Zero(), Vec3(0, 1, 0), Vec3(0, 0, 100));
  const GuideCurve b = planeSectionNear(f.guide, Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 0, 100));
  IntegrationOptions o;
  o.edgeLength = ell;
  f.net = integrateCauchy(*f.q, a, b, o).net;
  return f;
}

// An exact interpolating net on the saddle (Cauchy data on the diagonals, as
// data/recipes/saddle.json).
inline Fixture saddleFixture(double ell = 12) {
  Fixture f;
  attachGuide(f, makeExampleGuide("saddle", 40));
  const GuideCurve a = planeSectionNear(f.guide, Vec3::Zero(), Vec3(1, -1, 0), Vec3::Zero());
  const GuideCurve b = planeSectionNear(f.guide, Vec3::Zero(), Vec3(1, 1, 0), Vec3::Zero());
  IntegrationOptions o;
  o.edgeLength = ell;
  f.net = integrateCauchy(*f.q, a, b, o).net;
  return f;
}

// A planar rhombic net on a plane guide with its Cauchy data (the wires i = 0
// and j = 0) pinned: the discrete Cauchy problem has one solution, the net
// itself, so every solver must find exactly it (§3.3).
inline Fixture pinnedPlaneFixture(int n = 14, double ell = 5, double angle = kPi / 2 - 0.3) {
  Fixture f;
  TriangleSoup s;
  const double size = 2.5 * n * ell;
  s.vertices = {Vec3(-size, -size, 0), Vec3(size, -size, 0), Vec3(size, size, 0), Vec3(-size, size, 0)};
  s.faces = {{0, 1, 2}, {0, 2, 3}};
  attachGuide(f, GuideSurface::fromSoup(s, "plane"));
  f.net = makePlanarRhombicNet(n, n, ell, angle);
  return f;
}

inline std::vector<int> cauchyPins(const ChebyshevNet& net) {
  std::vector<int> pins;
  int iMin = INT_MAX, jMin = INT_MAX;
  for (const NetVertex& v : net.vertices()) iMin = std::min(iMin, v.i), jMin = std::min(jMin, v.j);
  for (int v = 0; v < net.vertexCount(); ++v)
    if (net.vertices()[v].i == iMin || net.vertices()[v].j == jMin) pins.push_back(v);
  return pins;
}

inline WireMeshProblem problemFor(const Fixture& f, const WireMeshProblemSettings& s = {}) {
  WireMeshProblem p;
  p.net = &f.net;
  p.guide = &f.guide;
  p.bvh = &f.q->bvh();
  p.settings = s;
  p.build();
  return p;
}

inline std::vector<Vec3> positions(const ChebyshevNet& net) {
  std::vector<Vec3> x;
  for (const NetVertex& v : net.vertices()) x.push_back(v.position);
  return x;
}

// Positions moved by uniform noise in [−amount/2, amount/2]³; `keep` stay put.
inline std::vector<Vec3> perturbed(const ChebyshevNet& net, double amount, int seed, const std::vector<int>& keep = {}) {
  QRandomGenerator rng(seed);
  std::vector<Vec3> x = positions(net);
  for (Vec3& p : x) p += amount * Vec3(rng.generateDouble() - 0.5, rng.generateDouble() - 0.5, rng.generateDouble() - 0.5);
  for (int v : keep) x[v] = net.position(v);
  return x;
}

// A second sheet of n × n square cells of side ℓ at height z, offset (dx,
// dy), added to `net` with parameters (100 + i, 100 + j) away from the
// first's; returns its vertices.
inline std::vector<int> addSquareSheet(ChebyshevNet& net, int n, double ell, double dx, double dy, double z) {
  std::vector<int> ids;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) ids.push_back(net.addVertex(Vec3(dx + i * ell, dy + j * ell, z), 100 + i, 100 + j));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      net.addCell({ids[j * (n + 1) + i], ids[j * (n + 1) + i + 1], ids[(j + 1) * (n + 1) + i + 1], ids[(j + 1) * (n + 1) + i]},
                  100 + i, 100 + j);
  return ids;
}

// The height of x[v] over a nearly flat lower sheet (the net's cells [0,
// lowerCells)): z minus the sheet's z interpolated at v's (x, y) on the
// triangle beneath it; NaN if none is.
inline double heightOverLowerSheet(const ChebyshevNet& net, const std::vector<Vec3>& x, int v, int lowerCells) {
  for (int c = 0; c < lowerCells; ++c) {
    const auto& q = net.cell(c).v;
    for (const std::array<int, 3> t : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      const Eigen::Vector2d a = x[t[0]].head<2>(), b = x[t[1]].head<2>(), c2 = x[t[2]].head<2>(), p = x[v].head<2>();
      Eigen::Matrix2d m;
      m << b - a, c2 - a;
      const Eigen::Vector2d w = m.inverse() * (p - a);
      if (w.minCoeff() < 0 || w.sum() > 1) continue;
      return x[v].z() - ((1 - w.sum()) * x[t[0]].z() + w[0] * x[t[1]].z() + w[1] * x[t[2]].z());
    }
  }
  return std::nan("");
}

inline GuideSurface planeGuide(double z, double size) {
  TriangleSoup s;
  s.vertices = {Vec3(-size, -size, z), Vec3(size, -size, z), Vec3(size, size, z), Vec3(-size, size, z)};
  s.faces = {{0, 1, 2}, {0, 2, 3}};
  return GuideSurface::fromSoup(s, "plane");
}

inline double maxDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0;
  for (size_t v = 0; v < a.size(); ++v) d = std::max(d, (a[v] - b[v]).norm());
  return d;
}

}  // namespace wm::test
