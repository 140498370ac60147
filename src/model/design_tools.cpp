#include "model/design_tools.h"

#include <mutex>

#include "model/commands.h"
#include "model/curve_tools.h"
#include "model/error.h"

namespace wm {

std::shared_ptr<GuideContext> guideContext(const DocumentState& state) {
  if (!state.guide) throw WireMeshError(ErrorKind::Usage, "there is no guide surface: open or import one first");
  // The last guide's context is kept until another guide is asked for (one
  // guide's BVH and hash in memory): a weak cache rebuilt them for every
  // recipe operation, curve and brush dab once the last holder let go.
  static std::mutex mutex;
  static std::shared_ptr<GuideContext> cached;
  std::lock_guard<std::mutex> lock(mutex);
  if (cached && cached->guide == state.guide) return cached;
  cached.reset();
  auto c = std::make_shared<GuideContext>();
  c->guide = state.guide;
  c->queries = std::make_unique<GuideQueries>(*c->guide);
  cached = c;
  return c;
}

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
