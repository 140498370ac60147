#include "analysis/distributions.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "solvers/problem/net_metrics.h"
#include "spatial/guide_bvh.h"

namespace wm {

Histogram makeHistogram(const std::vector<double>& values, int bins, double lo, double hi) {
  Histogram h;
  h.total = static_cast<int>(values.size());
  bins = std::max(1, bins);
  if (values.empty()) {
    h.counts.assign(bins, 0);
    h.lo = lo;
    h.hi = hi;
    return h;
  }
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  h.min = sorted.front();
  h.max = sorted.back();
  h.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
  for (size_t k = 0; k < h.percentiles.size(); ++k) {
    // Nearest rank: the smallest value with at least p% of the data at or below it.
    const size_t rank = static_cast<size_t>(std::ceil(Histogram::kPercentiles[k] / 100.0 * static_cast<double>(sorted.size())));
    h.percentiles[k] = sorted[std::clamp<size_t>(rank, 1, sorted.size()) - 1];
  }
  if (!(lo < hi)) {
    lo = h.min;
    hi = h.max > h.min ? h.max : h.min + 1;
  }
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(bins, 0);
  for (double v : values) {
    const int b = static_cast<int>(std::floor((v - lo) / (hi - lo) * bins));
    ++h.counts[std::clamp(b, 0, bins - 1)];
  }
  return h;
}

NetDistributions netDistributions(const ChebyshevNet& net, double shearLimit, const GuideBvh* bvh, int bins) {
  NetDistributions d;
  for (int c = 0; c < net.cellCount(); ++c) {
    if (!net.cell(c).live) continue;
    for (double g : net.cornerShear(c)) {
      ++d.corners;
      if (std::abs(g) > shearLimit) ++d.cornersOverLimit;
    }
  }
  const std::vector<double> meanShear = meanAbsShearPerVertex(net);
  const std::vector<char> liveMask = net.liveVertexMask();
  std::vector<int> live;
  for (int v = 0; v < net.vertexCount(); ++v)
    if (liveMask[v]) {
      live.push_back(v);
      d.shearDeg.push_back(meanShear[v] * 180 / kPi);
    }
  if (bvh) {
    d.deviation.resize(live.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (int k = 0; k < static_cast<int>(live.size()); ++k) d.deviation[k] = bvh->closestPoint(net.position(live[k])).distance;
  }
  // Shear bins over [0°, max(γmax, the data) ], so the limit is a bin edge's neighbourhood.
  const double shearTop = std::max(shearLimit * 180 / kPi, d.shearDeg.empty() ? 0.0 : *std::max_element(d.shearDeg.begin(), d.shearDeg.end()));
  d.shear = makeHistogram(d.shearDeg, bins, 0, shearTop > 0 ? shearTop : 1);
  d.deviationHistogram = makeHistogram(d.deviation, bins);
  const NetMetrics m = computeNetMetrics(net, shearLimit);
  d.maxEdgeError = m.maxEdgeError;
  d.meanEdgeError = m.meanEdgeError;
  d.maxShearViolationDeg = m.maxShearViolation * 180 / kPi;
  return d;
}

Table1Row table1Row(const ChebyshevNet& net, double shearLimit) {
  Table1Row r;
  r.curvature = netCurvature(net).total;
  r.shearLimitDeg = shearLimit * 180 / kPi;
  r.edgeLength = net.edgeLength();
  r.cells = net.liveCellCount();
  const std::vector<char> live = net.liveVertexMask();
  for (int v = 0; v < net.vertexCount(); ++v) r.vertices += live[v] != 0;
  // The sheet from the live cells' own (i, j), as the flattened pattern lays
  // them: on a cylinder the seam's vertices carry one copy's coordinates, and
  // their extent came out one cell short of the pattern's sheet.
  bool any = false;
  int iMin = 0, iMax = 0, jMin = 0, jMax = 0;
  for (const NetCell& c : net.cells()) {
    if (!c.live) continue;
    if (!any) iMin = c.i, iMax = c.i + 1, jMin = c.j, jMax = c.j + 1, any = true;
    iMin = std::min(iMin, c.i), iMax = std::max(iMax, c.i + 1), jMin = std::min(jMin, c.j), jMax = std::max(jMax, c.j + 1);
  }
  if (any) {
    r.sheetWidth = (iMax - iMin) * net.edgeLength();
    r.sheetHeight = (jMax - jMin) * net.edgeLength();
  }
  return r;
}

}  // namespace wm
