#include "operations/design_tools.h"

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
