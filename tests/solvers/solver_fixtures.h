#pragma once
// Problems shared by the solver tests: exact nets on example guides (so the
// optimum is known to be a Chebyshev net near the start), perturbed starts,
// and a planar net whose Cauchy data are pinned (so the optimum is unique).

#include <QRandomGenerator>

#include <Eigen/Dense>

#include <memory>

#include "design/curve_tools.h"
#include "design/example_guides.h"
#include "design/integration.h"
#include "solvers/admm/admm_solver.h"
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

// ADMM alone (no Newton stage), one thread, until its own stopping rule.
inline AdmmResult admmToConvergence(const WireMeshProblem& p, const std::vector<Vec3>& start) {
  AdmmSettings s;
  s.maxIterations = 20000;
  s.newton = false;
  s.threads = 1;
  return AdmmSolver(p, s).solve(start);
}

inline double maxDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0;
  for (size_t v = 0; v < a.size(); ++v) d = std::max(d, (a[v] - b[v]).norm());
  return d;
}

// The brute-force KKT residual: ‖∇f + Jᵀλ‖ / ‖∇f‖ over the variables, λ by
// dense least squares (column-pivoted QR, no sign on the corners' λ), the
// rows every edge and every corner within `bandDeg` of γmax (10⁻³°: the
// active inequalities of a net the Newton stage converged).
inline double denseKktResidual(const WireMeshProblem& p, const std::vector<Vec3>& x, double bandDeg = 1e-3) {
  const int n = static_cast<int>(p.vertexOf.size());
  Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * n);
  auto add = [&](int v, const Vec3& d) {
    if (p.variableOf[v] >= 0) g.segment<3>(3 * p.variableOf[v]) += d;
  };
  const double w = p.settings.fairnessWeight;
  for (const auto& t : p.triples) {
    const Vec3 r = x[t[0]] - 2 * x[t[1]] + x[t[2]];
    add(t[0], 2 * w * r);
    add(t[1], -4 * w * r);
    add(t[2], 2 * w * r);
  }
  for (int k = 0; k < n; ++k) {
    const int v = p.vertexOf[k];
    const GuideFoot foot = p.projection.project(x[v]);
    add(v, 2 * p.settings.closenessWeight * foot.weight * (x[v] - foot.point));
  }
  std::vector<Eigen::VectorXd> rows;
  for (const auto& e : p.edges) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(3 * n);
    const Vec3 u = (x[e[0]] - x[e[1]]).normalized();
    if (p.variableOf[e[0]] >= 0) r.segment<3>(3 * p.variableOf[e[0]]) = u;
    if (p.variableOf[e[1]] >= 0) r.segment<3>(3 * p.variableOf[e[1]]) = -u;
    rows.push_back(r);
  }
  for (const auto& c : p.corners) {
    const Vec3 a = x[c[0]] - x[c[1]], b = x[c[2]] - x[c[1]];
    const double f = a.dot(b) / (a.norm() * b.norm());
    if (std::asin(std::min(1.0, std::abs(f))) < p.settings.shearLimit - bandDeg * kPi / 180) continue;
    const Vec3 fa = b / (a.norm() * b.norm()) - f * a / a.squaredNorm(), fb = a / (a.norm() * b.norm()) - f * b / b.squaredNorm();
    Eigen::VectorXd r = Eigen::VectorXd::Zero(3 * n);
    const int idx[3] = {c[0], c[1], c[2]};
    const Vec3 grads[3] = {fa, -(fa + fb), fb};
    for (int q = 0; q < 3; ++q)
      if (p.variableOf[idx[q]] >= 0) r.segment<3>(3 * p.variableOf[idx[q]]) += grads[q];
    rows.push_back(r);
  }
  Eigen::MatrixXd jt(3 * n, static_cast<int>(rows.size()));
  for (size_t k = 0; k < rows.size(); ++k) jt.col(static_cast<int>(k)) = rows[k];
  // An SVD, not a pivoted QR: the corner rows are nearly dependent on the
  // edges' where a quad is almost a rhombus at γmax, and QR's rank guess
  // left a residual 28% above the least-squares one there.
  const Eigen::VectorXd lambda = jt.bdcSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(-g);
  return (g + jt * lambda).norm() / g.norm();
}

}  // namespace wm::test
