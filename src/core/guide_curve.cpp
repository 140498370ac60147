#include "core/guide_curve.h"

namespace wm {

const char* curveKindName(CurveKind kind) {
  switch (kind) {
    case CurveKind::Polyline: return "polyline";
    case CurveKind::PlaneSection: return "plane-section";
    case CurveKind::Geodesic: return "geodesic";
  }
  return "polyline";
}

bool curveKindFromName(const std::string& name, CurveKind* kind) {
  for (CurveKind k : {CurveKind::Polyline, CurveKind::PlaneSection, CurveKind::Geodesic}) {
    if (name == curveKindName(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

double GuideCurve::length() const {
  double sum = 0;
  for (size_t k = 1; k < points.size(); ++k) sum += (points[k] - points[k - 1]).norm();
  if (closed && points.size() > 2) sum += (points.front() - points.back()).norm();
  return sum;
}

}  // namespace wm
