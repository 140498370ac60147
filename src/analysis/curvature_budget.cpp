#include "analysis/curvature_budget.h"

#include <cmath>

#include "analysis/hazzidakis.h"
#include "spatial/guide_bvh.h"

namespace wm {

SurfaceNormal guideNormalField(const GuideSurface& guide, const GuideBvh& bvh) {
  return [&guide, &bvh](const Vec3& x) -> Vec3 {
    const SurfacePoint s = bvh.closestPoint(x);
    if (!s.valid()) return Vec3::Zero();
    const auto v = guide.faceVertices(s.face);
    const Vec3 n = s.barycentric[0] * guide.vertexNormal(v[0]) + s.barycentric[1] * guide.vertexNormal(v[1]) +
                   s.barycentric[2] * guide.vertexNormal(v[2]);
    return n.squaredNorm() > 0 ? Vec3(n.normalized()) : guide.faceNormal(s.face);
  };
}

NetCurvature netCurvature(const ChebyshevNet& net, const SurfaceNormal& normal) {
  std::vector<double> angleSum(net.vertexCount(), 0);
  std::vector<int> cells(net.vertexCount(), 0);
  NetCurvature out;
  for (const NetCell& c : net.cells()) {
    if (!c.live) continue;
    double cellSum = 0;
    for (int k = 0; k < 4; ++k) {
      const Vec3 p = net.position(c.v[k]);
      const double theta = angleBetween(net.position(c.v[(k + 1) % 4]) - p, net.position(c.v[(k + 3) % 4]) - p);
      angleSum[c.v[k]] += theta;
      cellSum += theta;
      ++cells[c.v[k]];
    }
    out.cellDeficit += 2 * kPi - cellSum;
  }
  // The boundary corners again, in the tangent plane: Σθ' − Σθ is what the
  // wires' dip below it took from the turning (docs/analysis.md).
  double tangentCorrection = 0;
  if (normal) {
    std::vector<Vec3> n(net.vertexCount(), Vec3::Zero());
    for (int v = 0; v < net.vertexCount(); ++v)
      if (cells[v] > 0 && cells[v] < 4) n[v] = normal(net.position(v));
    for (const NetCell& c : net.cells()) {
      if (!c.live) continue;
      for (int k = 0; k < 4; ++k) {
        const int v = c.v[k];
        if (cells[v] == 4 || n[v].squaredNorm() == 0) continue;
        const Vec3 p = net.position(v);
        const Vec3 a = net.position(c.v[(k + 1) % 4]) - p, b = net.position(c.v[(k + 3) % 4]) - p;
        const Vec3 ta = a - a.dot(n[v]) * n[v], tb = b - b.dot(n[v]) * n[v];
        tangentCorrection += angleBetween(ta, tb) - angleBetween(a, b);
      }
    }
  }
  for (int v = 0; v < net.vertexCount(); ++v) {
    if (cells[v] == 0) continue;
    if (cells[v] < 4) {
      out.boundaryTurning += kPi - angleSum[v];
      ++out.boundaryVertices;
      continue;
    }
    const double K = 2 * kPi - angleSum[v];
    out.total += K;
    (K > 0 ? out.positive : out.negative) += K;
    ++out.interiorVertices;
  }
  // Σ K_v − Σ D_c rather than 2πχ − Σ turning: the same number for a disk,
  // and it needs no χ of the live region (docs/analysis.md).
  out.covered = out.total - out.cellDeficit + tangentCorrection;
  out.boundaryTurning -= tangentCorrection;
  return out;
}

CurvatureBudget curvatureBudget(const GuideSurface& guide, const ChebyshevNet* net, double shearLimit,
                                const std::vector<char>& region, const VertexCurvature* kGiven,
                                const std::vector<int>* nearestGiven, const GuideBvh* bvhGiven) {
  CurvatureBudget b;
  std::optional<VertexCurvature> ownCurvature;
  if (!kGiven) ownCurvature = vertexCurvature(guide);
  const VertexCurvature& k = kGiven ? *kGiven : *ownCurvature;
  b.guide = curvatureTotals(guide, k);
  b.shearLimit = shearLimit;
  b.hazzidakisBudget = 2 * kPi;
  b.shearBudget = 4 * shearLimit;
  if (net && net->liveCellCount() > 0) {
    std::vector<int> ownNearest;
    if (!nearestGiven) ownNearest = nearestCells(*net, guide);
    const std::vector<int>& nearest = nearestGiven ? *nearestGiven : ownNearest;
    std::vector<char> mask(nearest.size());
    for (size_t g = 0; g < nearest.size(); ++g) mask[g] = nearest[g] >= 0;
    b.covered = curvatureTotals(guide, k, mask);
    std::optional<GuideBvh> ownBvh;
    if (!bvhGiven) ownBvh.emplace(guide);
    b.net = netCurvature(*net, guideNormalField(guide, bvhGiven ? *bvhGiven : *ownBvh));
    const ParameterDomainCorners d = parameterDomainCorners(*net);
    b.domainCorners = d.corners;
    b.domainIsRectangle = d.rectangle;
    b.domainShearBound = static_cast<double>(d.corners) * shearLimit;
    b.domainHazzidakisBound = static_cast<double>(d.corners) * kPi / 2;
  }
  if (!region.empty()) b.region = curvatureTotals(guide, k, region);
  const double K = std::abs(b.covered ? b.covered->total : b.guide.total);
  b.fractionOfHazzidakis = K / b.hazzidakisBudget;
  b.fractionOfShearBudget = b.shearBudget > 0 ? K / b.shearBudget : 0;
  if (b.domainShearBound > 0) b.fractionOfDomainBound = K / b.domainShearBound;
  return b;
}

}  // namespace wm
