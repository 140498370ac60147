#include "solvers/problem/net_metrics.h"

#include <algorithm>
#include <cmath>

namespace wm {

NetMetrics computeNetMetrics(const ChebyshevNet& net, double shearLimit) {
  NetMetrics m;
  const auto edges = net.wireEdges();
  m.wireEdges = static_cast<int>(edges.size());
  double sumErr = 0;
  for (const WireEdge& e : edges) {
    const double err = std::abs(net.edgeLengthError(e));
    m.maxEdgeError = std::max(m.maxEdgeError, err);
    sumErr += err;
  }
  if (!edges.empty()) m.meanEdgeError = sumErr / static_cast<double>(edges.size());

  double sumShear = 0;
  int corners = 0;
  for (int c = 0; c < net.cellCount(); ++c) {
    if (!net.cell(c).live) continue;
    ++m.liveCells;
    for (double g : net.cornerShear(c)) {
      const double a = std::abs(g);
      m.maxAbsShear = std::max(m.maxAbsShear, a);
      sumShear += a;
      ++corners;
      if (a > shearLimit) {
        ++m.cornersOverLimit;
        m.maxShearViolation = std::max(m.maxShearViolation, a - shearLimit);
      }
    }
  }
  if (corners) m.meanAbsShear = sumShear / corners;
  const auto live = net.liveVertexMask();
  m.liveVertices = static_cast<int>(std::count(live.begin(), live.end(), 1));
  return m;
}

}  // namespace wm
