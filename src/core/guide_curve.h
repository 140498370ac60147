#pragma once
// GuideCurve: a polyline drawn on the guide surface (§4.1 "Drawing curves"),
// used as Cauchy or diagonal initial data for integration (§3.3).

#include <string>
#include <vector>

#include "core/geometry.h"

namespace wm {

enum class CurveKind {
  Polyline,       // picked points projected onto the guide
  PlaneSection,   // plane–surface intersection
  Geodesic,       // traced from a point, a direction and a length
};

const char* curveKindName(CurveKind kind);  // "polyline", "plane-section", "geodesic"
bool curveKindFromName(const std::string& name, CurveKind* kind);

struct GuideCurve {
  CurveKind kind = CurveKind::Polyline;
  std::vector<Vec3> points;   // model units, on (or near) the guide
  bool closed = false;        // a loop: the last point connects to the first
  // Diagonal initial data (§3.3): the rhombus angle θ_k (radians) opposite each
  // segment; empty for Cauchy data.
  std::vector<double> angles;

  bool operator==(const GuideCurve& o) const {
    return kind == o.kind && points == o.points && closed == o.closed && angles == o.angles;
  }
  // Sum of chord lengths, including the closing chord of a loop.
  double length() const;
};

}  // namespace wm
