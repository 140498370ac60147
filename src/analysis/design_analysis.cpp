#include "analysis/design_analysis.h"

#include "core/error.h"
#include "design/net_edits.h"
#include "solvers/backend/optimize_net.h"
#include "spatial/self_intersections.h"
#include "spatial/guide_bvh.h"
#include "spatial/guide_cache.h"
#include "spatial/guide_queries.h"

namespace wm {

namespace {

bool cacheHolds(const NetAnalysisCache& c, const DocumentState& state, const NetLayer* layer, const AnalysisExtras& extras) {
  return c.valid && c.guide == state.guide && c.hasNet == (layer != nullptr) &&
         (!layer || (c.net == layer->net && c.guardHeld == layer->guardHeld)) && c.settings == state.settings &&
         c.weights == state.weights && c.region == extras.region;
}

}  // namespace

AnalysisResult analyzeDesign(const DocumentState& state, int netIndex, const std::optional<ParamRect>& rect,
                             const AnalysisExtras& extras, NetAnalysisCache* cache) {
  AnalysisResult r;
  if (!state.guide) {
    r.hazzidakisError = "no guide surface";
    return r;
  }
  const GuideSurface& g = *state.guide;
  const double gammaMax = state.settings.shearLimit;
  const NetLayer* layer = netIndex >= 0 && netIndex < static_cast<int>(state.nets.size()) ? &state.nets[netIndex] : nullptr;
  const ChebyshevNet* net = layer ? &layer->net : nullptr;
  const auto ctx = guideContext(state.guide);
  NetAnalysisCache local;
  NetAnalysisCache& c = cache ? *cache : local;
  if (cacheHolds(c, state, layer, extras)) {
    r = c.netParts;
    ++c.reused;
  } else {
    c.valid = false;
    // The guide's curvature and the guide-vertex → cell assignment are the
    // expensive parts; both the budget and the check use them, computed once.
    c.curvature = vertexCurvature(g);
    const VertexCurvature& k = c.curvature;
    c.nearest = net && net->liveCellCount() > 0 ? nearestCells(*net, g) : std::vector<int>{};
    r.budget = curvatureBudget(g, net, gammaMax, extras.region, &k, net ? &c.nearest : nullptr, &ctx->queries->bvh());
    std::vector<double> area(g.vertexCount(), 0);
    for (int f = 0; f < g.faceCount(); ++f) {
      const auto v = g.faceVertices(f);
      const double a = 0.5 * (g.position(v[1]) - g.position(v[0])).cross(g.position(v[2]) - g.position(v[0])).norm();
      for (int q : v) area[q] += a / 3;
    }
    r.curvatureDensity.resize(g.vertexCount());
    for (int v = 0; v < g.vertexCount(); ++v) r.curvatureDensity[v] = area[v] > 0 ? k.angleDefect[v] / area[v] : 0;
    if (net) {
      r.distributions = netDistributions(*net, gammaMax, &ctx->queries->bvh());
      r.table1 = table1Row(*net, gammaMax);
      SelfIntersectionReport si;
      si.pairs = findSelfIntersections(*net);
      for (const auto& pr : si.pairs) {
        si.locations.push_back(crossingLocation(*net, pr));
        const NetCell &a = net->cell(pr.first), &b = net->cell(pr.second);
        si.ij.push_back({a.i, a.j, b.i, b.j});
      }
      si.cells = static_cast<int>(selfIntersectingCells(si.pairs).size());
      r.selfIntersections = std::move(si);
      r.parametricOverlapCells = static_cast<int>(overlappingCells(*net).size());
      try {
        const Stationarity st = savedNetStationarity(state, netIndex, &r.selfIntersections->pairs);
        if (st.measured) {
          r.stationarity = st;
          for (int v : st.mostUnbalanced) r.unbalancedLocations.push_back(net->position(v));
        }
        else r.stationarityError = "the multipliers could not be found (a degenerate net)";
      } catch (const WireMeshError& e) {
        r.stationarityError = e.what();
      }
    }
    if (cache) {
      c.guide = state.guide;
      c.hasNet = net != nullptr;
      c.net = net ? *net : ChebyshevNet{};
      c.guardHeld = layer ? layer->guardHeld : std::vector<int>{};
      c.settings = state.settings;
      c.weights = state.weights;
      c.region = extras.region;
      c.netParts = r;
      c.valid = true;
    }
  }
  if (!net) {
    r.hazzidakisError = "no net";
    return r;
  }
  if (extras.scanFrom) {
    r.scanAsked = true;
    r.scanned = largestRealizableRectangle(*net, extras.scanFrom->first, extras.scanFrom->second, gammaMax);
  }
  if (rect) {
    try {
      r.hazzidakis = checkHazzidakis(*net, *rect, gammaMax, &g, &c.curvature, &c.nearest, &ctx->queries->bvh());
    } catch (const WireMeshError& e) {
      r.hazzidakisError = e.what();
    }
  }
  return r;
}

}  // namespace wm
