#include "analysis/curvature_budget.h"

#include <cmath>

#include "analysis/hazzidakis.h"

namespace wm {

NetCurvature netCurvature(const ChebyshevNet& net) {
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
  for (int v = 0; v < net.vertexCount(); ++v) {
    if (cells[v] != 4) continue;
    const double K = 2 * kPi - angleSum[v];
    out.total += K;
    (K > 0 ? out.positive : out.negative) += K;
    ++out.interiorVertices;
  }
  return out;
}

CurvatureBudget curvatureBudget(const GuideSurface& guide, const ChebyshevNet* net, double shearLimit,
                                const std::vector<char>& region, const VertexCurvature* kGiven,
                                const std::vector<int>* nearestGiven) {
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
    b.net = netCurvature(*net);
  }
  if (!region.empty()) b.region = curvatureTotals(guide, k, region);
  const double K = std::abs(b.covered ? b.covered->total : b.guide.total);
  b.fractionOfHazzidakis = K / b.hazzidakisBudget;
  b.fractionOfShearBudget = b.shearBudget > 0 ? K / b.shearBudget : 0;
  return b;
}

}  // namespace wm
