#include "solvers/problem/wire_mesh_problem.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include <omp.h>

#include "core/format.h"
#include "core/error.h"
#include "core/guide_surface.h"
#include "spatial/guide_bvh.h"

namespace wm {

void WireMeshProblem::build() {
  if (!net || net->liveCellCount() == 0) throw WireMeshError(ErrorKind::Usage, "optimize: the net has no live cells");
  if (!bvh) throw WireMeshError(ErrorKind::Usage, "optimize: the problem has no guide (closest points need its BVH)");
  const auto& s = settings;
  if (!(s.shearLimit > 0 && s.shearLimit < kPi / 2))
    throw WireMeshError(ErrorKind::Usage, "optimize: γmax must lie in (0°, 90°), got " + degreesText(s.shearLimit));
  if (!(std::isfinite(s.fairnessWeight) && s.fairnessWeight >= 0) || !(std::isfinite(s.closenessWeight) && s.closenessWeight >= 0))
    throw WireMeshError(ErrorKind::Usage, "optimize: the fairness and closeness weights must be finite and ≥ 0");
  if (!(std::isfinite(net->edgeLength()) && net->edgeLength() > 0))
    throw WireMeshError(ErrorKind::Usage, "optimize: the net's edge length ℓ must be finite and > 0");
  const int nv = net->vertexCount();
  if (guide)
    for (int v = 0; v < nv; ++v)
      if (!guide->boundingBox().near(net->position(v), kFarFromGuide))
        throw WireMeshError(ErrorKind::Usage, "optimize: net vertex " + std::to_string(v) + " at " + pointText(net->position(v)) +
                                                  " lies more than " + numberText(kFarFromGuide) + " guide diagonals (" +
                                                  numberText(guide->boundingBox().diagonal()) + ") from the guide");
  vertexCount = nv;
  edgeLength = net->edgeLength();
  const auto live = net->liveVertexMask();
  isPinned.assign(nv, 0);
  for (int v : settings.pinned) {
    if (v < 0 || v >= nv) throw WireMeshError(ErrorKind::Usage, "optimize: pinned vertex " + std::to_string(v) + " is not in the net");
    isPinned[v] = 1;
  }
  variableOf.assign(nv, -1);
  vertexOf.clear();
  for (int v = 0; v < nv; ++v)
    if (live[v] && !isPinned[v]) {
      variableOf[v] = static_cast<int>(vertexOf.size());
      vertexOf.push_back(v);
    }
  edges.clear();
  for (const WireEdge& e : net->wireEdges()) edges.push_back({e.a, e.b});
  corners.clear();
  for (const NetCell& c : net->cells()) {
    if (!c.live) continue;
    for (int k = 0; k < 4; ++k) corners.push_back({c.v[(k + 1) % 4], c.v[k], c.v[(k + 3) % 4]});
  }
  // Consecutive triples along wires: at every vertex, the two wire
  // neighbours of the same direction on opposite sides. A cell edge's
  // direction and side are known from the cell's corner order.
  struct Arms {
    int iPrev = -1, iNext = -1, jPrev = -1, jNext = -1;
  };
  std::vector<Arms> arms(nv);
  for (const NetCell& c : net->cells()) {
    if (!c.live) continue;
    const auto& v = c.v;
    arms[v[0]].iNext = v[1]; arms[v[1]].iPrev = v[0];
    arms[v[3]].iNext = v[2]; arms[v[2]].iPrev = v[3];
    arms[v[0]].jNext = v[3]; arms[v[3]].jPrev = v[0];
    arms[v[1]].jNext = v[2]; arms[v[2]].jPrev = v[1];
  }
  triples.clear();
  for (int v = 0; v < nv; ++v) {
    if (arms[v].iPrev >= 0 && arms[v].iNext >= 0) triples.push_back({arms[v].iPrev, v, arms[v].iNext});
    if (arms[v].jPrev >= 0 && arms[v].jNext >= 0) triples.push_back({arms[v].jPrev, v, arms[v].jNext});
  }
  projection = GuideProjection(bvh, guide, weights);
}

SolverMetrics measure(const WireMeshProblem& p, const std::vector<Vec3>& x, std::vector<GuideFoot>* feet, int threads,
                      std::vector<FootCandidates>* candidates) {
  SolverMetrics m;
  const int nt = threads > 0 ? threads : omp_get_max_threads();
  const double ell = p.net->edgeLength();
  const int ne = static_cast<int>(p.edges.size()), nc = static_cast<int>(p.corners.size());
  double sum = 0, maxErr = 0;
#pragma omp parallel for schedule(static) num_threads(nt) reduction(+ : sum) reduction(max : maxErr)
  for (int k = 0; k < ne; ++k) {
    const auto& e = p.edges[k];
    const double err = std::abs((x[e[0]] - x[e[1]]).norm() - ell) / ell;
    maxErr = std::max(maxErr, err);
    sum += err;
  }
  m.maxEdgeError = maxErr;
  if (ne) m.meanEdgeError = sum / ne;
  // |π/2 − θ| > γmax ⟺ |cos θ| > sin γmax: compare cosines, take one asin at the end.
  double worstCos = 0;
#pragma omp parallel for schedule(static) num_threads(nt) reduction(max : worstCos)
  for (int k = 0; k < nc; ++k) {
    const auto& c = p.corners[k];
    const Vec3 a = x[c[0]] - x[c[1]], b = x[c[2]] - x[c[1]];
    const double den = a.norm() * b.norm();
    if (den > 0) worstCos = std::max(worstCos, std::abs(a.dot(b)) / den);
  }
  const double worstShear = std::asin(std::min(1.0, worstCos));
  m.maxShearViolationDeg = std::max(0.0, worstShear - p.settings.shearLimit) * 180 / kPi;
  double fair = 0;
  const int nTriples = static_cast<int>(p.triples.size());
#pragma omp parallel for schedule(static) num_threads(nt) reduction(+ : fair)
  for (int k = 0; k < nTriples; ++k) {
    const auto& t = p.triples[k];
    fair += (x[t[0]] - 2 * x[t[1]] + x[t[2]]).squaredNorm();
  }
  m.fairness = fair * p.settings.fairnessWeight;
  double dsum = 0, dmax = 0, close = 0;
  int count = 0;
  const int nv = p.net->vertexCount();
  if (feet && static_cast<int>(feet->size()) != nv) feet->assign(nv, GuideFoot{});
  if (!feet) candidates = nullptr;
  if (candidates && static_cast<int>(candidates->size()) != nv) candidates->assign(nv, FootCandidates{});
  const double reach = kFootCandidateReach * ell;
#pragma omp parallel for schedule(dynamic, 256) num_threads(nt) reduction(+ : dsum, close, count) reduction(max : dmax)
  for (int v = 0; v < nv; ++v) {
    if (p.variableOf[v] < 0 && !p.isPinned[v]) continue;
    GuideFoot foot;
    if (!feet) foot = p.projection.project(x[v]);
    else if ((*feet)[v].isFootOf(x[v])) foot = (*feet)[v];
    else if (candidates) foot = (*feet)[v] = p.projection.projectCached(x[v], (*feet)[v], (*candidates)[v], reach);
    else foot = (*feet)[v] = p.projection.project(x[v], (*feet)[v].face);
    const double d = foot.distance;
    close += p.settings.closenessWeight * foot.weight * d * d;
    dsum += d;
    dmax = std::max(dmax, d);
    ++count;
  }
  m.closeness = close;
  m.maxDeviation = dmax;
  if (count) m.meanDeviation = dsum / count;
  m.exactDeviation = true;
  return m;
}

}  // namespace wm
