#include "analysis/design_analysis.h"

#include "core/error.h"
#include "spatial/guide_bvh.h"
#include "spatial/guide_cache.h"
#include "spatial/guide_queries.h"

namespace wm {

AnalysisResult analyzeDesign(const DocumentState& state, int netIndex, const std::optional<ParamRect>& rect) {
  AnalysisResult r;
  if (!state.guide) {
    r.hazzidakisError = "no guide surface";
    return r;
  }
  const GuideSurface& g = *state.guide;
  const double gammaMax = state.settings.shearLimit;
  const ChebyshevNet* net =
      netIndex >= 0 && netIndex < static_cast<int>(state.nets.size()) ? &state.nets[netIndex].net : nullptr;
  // The guide's curvature and the guide-vertex → cell assignment are the
  // expensive parts; both the budget and the check use them, computed once.
  const VertexCurvature k = vertexCurvature(g);
  const std::vector<int> nearest = net && net->liveCellCount() > 0 ? nearestCells(*net, g) : std::vector<int>{};
  r.budget = curvatureBudget(g, net, gammaMax, {}, &k, net ? &nearest : nullptr);
  std::vector<double> area(g.vertexCount(), 0);
  for (int f = 0; f < g.faceCount(); ++f) {
    const auto v = g.faceVertices(f);
    const double a = 0.5 * (g.position(v[1]) - g.position(v[0])).cross(g.position(v[2]) - g.position(v[0])).norm();
    for (int c : v) area[c] += a / 3;
  }
  r.curvatureDensity.resize(g.vertexCount());
  for (int v = 0; v < g.vertexCount(); ++v) r.curvatureDensity[v] = area[v] > 0 ? k.angleDefect[v] / area[v] : 0;
  if (!net) {
    r.hazzidakisError = "no net";
    return r;
  }
  const auto ctx = guideContext(state.guide);
  r.distributions = netDistributions(*net, gammaMax, &ctx->queries->bvh());
  r.table1 = table1Row(*net, gammaMax);
  if (rect) {
    try {
      r.hazzidakis = checkHazzidakis(*net, *rect, gammaMax, &g, &k, &nearest);
    } catch (const WireMeshError& e) {
      r.hazzidakisError = e.what();
    }
  }
  return r;
}

}  // namespace wm
