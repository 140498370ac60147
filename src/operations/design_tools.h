#pragma once
// Phase I tools as document operations shared by the GUI, the CLI and recipes:
// draw a curve on the guide (§4.1) and integrate a net from curves (§3.3).
//
// The heavy part is a pure function of the design (buildCurve, runIntegration)
// that a worker thread may run; the result enters the document through one
// undoable command (addCurve, addIntegratedNet).

#include <memory>
#include <string>
#include <vector>

#include "design/integration.h"
#include "document/document.h"
#include "spatial/guide_cache.h"

namespace wm {


struct CurveRequest {
  enum class Kind { PlaneSection, Geodesic, Polyline } kind = Kind::PlaneSection;
  // Plane section: plane through `origin` with `normal`; the component nearest `near`.
  Vec3 origin = Vec3::Zero(), normal = Vec3::UnitX(), near = Vec3::Zero();
  // Geodesic: from `origin` in `direction` for `length`.
  Vec3 direction = Vec3::UnitX();
  double length = 0;
  // Polyline: picked points, projected; segments subdivided to `maxSegment` (≤ 0: ℓ/4).
  std::vector<Vec3> points;
  bool closed = false;
  double maxSegment = 0;
  // Diagonal data for the zig-zag tool: angle per segment (radians); optional.
  std::vector<double> angles;
};

GuideCurve buildCurve(const GuideQueries& q, const CurveRequest& request, double edgeLength);
// Pushes an AddCurveCommand; returns the new curve's index.
int addCurve(Document& doc, GuideCurve curve, const std::string& name);

enum class IntegrationMethod { Cauchy, ZigZag, Translation };
const char* integrationMethodName(IntegrationMethod m);  // "cauchy", "zigzag", "translation"
bool integrationMethodFromName(const std::string& name, IntegrationMethod* m);

struct IntegrationRequest {
  IntegrationMethod method = IntegrationMethod::Cauchy;
  int curveA = 0, curveB = 1;  // curve indices (zig-zag uses curveA)
  IntegrationOptions options;
};

// The options a design's settings imply (ℓ, γmax, respect the limit).
IntegrationOptions integrationOptionsFrom(const DesignSettings& s);

// Pure: integrates from the state's curves. Throws WireMeshError naming the problem.
IntegrationResult runIntegration(const DocumentState& state, const GuideContext* context,
                                 const IntegrationRequest& request, const ProgressCallback& progress = {});
// Pushes an AddNetCommand with the result's net; returns its index.
int addIntegratedNet(Document& doc, const IntegrationResult& result, const std::string& name);

}  // namespace wm
