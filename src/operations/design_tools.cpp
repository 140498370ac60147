#include "operations/design_tools.h"

#include <limits>

#include "core/format.h"
#include "core/error.h"
#include "design/curve_tools.h"
#include "document/commands.h"

namespace wm {

GuideCurve buildCurve(const GuideQueries& q, const CurveRequest& r, double edgeLength) {
  GuideCurve c;
  switch (r.kind) {
    case CurveRequest::Kind::PlaneSection:
      c = planeSectionNear(q.guide(), r.origin, r.normal, r.near);
      break;
    case CurveRequest::Kind::Geodesic:
      c = traceGeodesic(q, r.origin, r.direction, r.length);
      break;
    case CurveRequest::Kind::Polyline:
      c = projectPolyline(q, r.points, r.closed, r.maxSegment > 0 ? r.maxSegment : 0.25 * edgeLength);
      break;
  }
  c.angles = r.angles;
  return c;
}

int addCurve(Document& doc, GuideCurve curve, const std::string& name) {
  const int index = static_cast<int>(doc.curves().size());
  doc.push(new AddCurveCommand(&doc, CurveLayer{name, std::move(curve), true}));
  return index;
}

const char* integrationMethodName(IntegrationMethod m) {
  switch (m) {
    case IntegrationMethod::Cauchy: return "cauchy";
    case IntegrationMethod::ZigZag: return "zigzag";
    case IntegrationMethod::Translation: return "translation";
  }
  return "cauchy";
}

bool integrationMethodFromName(const std::string& name, IntegrationMethod* m) {
  for (IntegrationMethod k : {IntegrationMethod::Cauchy, IntegrationMethod::ZigZag, IntegrationMethod::Translation})
    if (name == integrationMethodName(k)) {
      *m = k;
      return true;
    }
  return false;
}

IntegrationOptions integrationOptionsFrom(const DesignSettings& s) {
  IntegrationOptions o;
  o.edgeLength = s.edgeLength;
  o.shearLimit = s.shearLimit;
  o.respectShearLimit = s.respectShearLimit;
  return o;
}

IntegrationResult runIntegration(const DocumentState& state, const GuideContext* context,
                                 const IntegrationRequest& r, const ProgressCallback& progress) {
  const int n = static_cast<int>(state.curves.size());
  auto curve = [&](int k, const char* role) -> const GuideCurve& {
    if (k < 0 || k >= n)
      throw WireMeshError(ErrorKind::Usage, std::string("integration: ") + role + " curve " + std::to_string(k) +
                                                " does not exist (the design has " + std::to_string(n) + " curves)");
    return state.curves[k].curve;
  };
  // ℓ against the curves: a curve shorter than 2ℓ gives fewer than two
  // samples each way and the net no cell (a unit-size scan under ℓ = 10 said
  // only "made no cells … 1 samples"). Say which curve, and an ℓ that fits.
  if (r.method != IntegrationMethod::Translation) {
    const double ell = r.options.edgeLength;
    std::vector<int> used{r.curveA};
    if (r.method == IntegrationMethod::Cauchy) used.push_back(r.curveB);
    double shortest = std::numeric_limits<double>::infinity();
    int shortestCurve = -1;
    for (int k : used)
      if (curve(k, "first").length() < shortest) shortest = curve(k, "first").length(), shortestCurve = k;
    // A Cauchy axis runs both ways from the crossing, a zig-zag diagonal one way: two chords either way.
    if (shortestCurve >= 0 && ell > 0 && shortest < 2 * ell)
      throw WireMeshError(ErrorKind::Usage,
                          "integration: ℓ = " + numberText(ell) + " is too long for curve '" + state.curves[shortestCurve].name +
                              "' (length " + numberText(shortest) + "): it makes no cell; use ℓ ≤ " +
                              numberText(shortest / 20) + " (a twentieth of the curve) or longer curves");
  }
  // The most cells the data can make (each curve sampled at ℓ; a front grows
  // at most maxExtent rows), checked before anything is integrated.
  if (!(r.options.maxCells > 0 && r.options.maxCells <= kMaxNetCells))
    throw WireMeshError(ErrorKind::Usage, "integration: the cell limit must lie within 1…" + std::to_string(kMaxNetCells));
  {
    const double ell = r.options.edgeLength, extent = 2.0 * r.options.maxExtent + 1;
    auto samples = [&](int k) { return std::min(extent, std::ceil(curve(k, "first").length() / ell) + 1); };
    const bool twoCurves = r.method != IntegrationMethod::ZigZag;
    const double estimate = twoCurves ? samples(r.curveA) * samples(r.curveB) : 0.5 * samples(r.curveA) * samples(r.curveA);
    if (ell > 0 && estimate > static_cast<double>(r.options.maxCells)) {
      const double suggested = ell * std::sqrt(estimate / static_cast<double>(r.options.maxCells));
      throw WireMeshError(ErrorKind::Usage,
                          "integration: at ℓ = " + numberText(ell) + " these curves could make up to " +
                              std::to_string(static_cast<long long>(estimate)) + " cells, more than the limit of " +
                              std::to_string(r.options.maxCells) + "; use ℓ ≥ " + numberText(suggested) +
                              ", a smaller maxExtent, or raise maxCells (up to " + std::to_string(kMaxNetCells) + ")");
    }
  }
  if (r.method == IntegrationMethod::Translation) return integrateTranslation(curve(r.curveA, "first"), curve(r.curveB, "second"), r.options);
  if (!context || !context->queries) throw WireMeshError(ErrorKind::Usage, "integration: there is no guide surface");
  if (r.method == IntegrationMethod::ZigZag) return integrateZigZag(*context->queries, curve(r.curveA, "diagonal"), r.options, progress);
  if (r.curveA == r.curveB) throw WireMeshError(ErrorKind::Usage, "Cauchy integration needs two different curves");
  return integrateCauchy(*context->queries, curve(r.curveA, "first"), curve(r.curveB, "second"), r.options, progress);
}

int addIntegratedNet(Document& doc, const IntegrationResult& result, const std::string& name) {
  if (result.net.cellCount() == 0)
    throw WireMeshError(ErrorKind::Usage, "integration made no cells: " + result.summary());
  const int index = static_cast<int>(doc.nets().size());
  doc.push(new AddNetCommand(&doc, NetLayer{name, result.net, true}));
  return index;
}

}  // namespace wm
