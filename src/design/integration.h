#pragma once
// Phase I: building discrete Chebyshev nets by integration (§3.3, §4.1).
//
// Interpolating integration grows the net cell by cell: from three corners
// p, p1, p2 of a cell, the fourth p3 is the point of the guide on the circle
// of the two spheres of radius ℓ around p1 and p2, other than p (Fig. 4); of
// several candidates the one nearest the parallelogram prediction p1 + p2 − p
// wins. Translation-surface integration uses the planar rhombus p1 + p2 − p
// instead and does not follow the guide.
//
// Fronts stop for the paper's three reasons — (i) the circle meets the guide
// only at p, (ii) the shear limit would be violated, (iii) the guide's
// boundary is reached — or when the parametric extent is used up.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/chebyshev_net.h"
#include "core/guide_curve.h"
#include "core/progress.h"
#include "spatial/guide_bvh.h"

namespace wm {

class GuideQueries;

struct IntegrationOptions {
  double edgeLength = 10.0;       // ℓ, model units
  double shearLimit = kPi / 4;    // γmax, radians
  bool respectShearLimit = true;  // stop a front where a cell would exceed γmax
  int maxExtent = 1000;           // wavefront generations outward from the initial data
  // Zig-zag: the rhombus angle θ_k opposite each diagonal segment (radians).
  // Empty: the diagonal curve's own angles, else `angle` everywhere.
  std::vector<double> angles;
  double angle = kPi / 2;
  // The most cells an integration may make (estimated from the curves and ℓ
  // before it starts): a mistyped ℓ is refused instead of filling the
  // machine. Raise it (up to kMaxNetCells) when a net this large is meant.
  long long maxCells = 1000000;
  // Cauchy data whose curves cross more than once (two plane sections of a
  // closed guide cross twice): the net starts at the crossing nearest this
  // point; without it, at the first crossing along curve A from its first
  // point (a rule that rounding cannot flip, as the closest pair could).
  std::optional<Vec3> cauchyAt;
};

enum class FrontStop { NoIntersection, ShearLimit, GuideBoundary, ExtentReached, SeamMismatch };
const char* frontStopName(FrontStop s);  // "no second intersection", …

struct FrontReport {
  std::string name;  // "quadrant I", "right of the diagonal", …
  int cells = 0;
  std::map<FrontStop, int> stops;
};

struct StopMarker {
  FrontStop reason;
  int front;
  int i, j;          // parameter coordinates of the vertex that could not be made
  Vec3 position;     // where it would have been (the parallelogram prediction)
};

struct IntegrationResult {
  ChebyshevNet net;
  std::vector<FrontReport> fronts;
  std::vector<StopMarker> markers;
  std::vector<std::string> notes;  // adjustments made (e.g. to close a loop)
  int cellCount() const { return net.cellCount(); }
  // "412 cells; quadrant I: 103 cells, stopped: 12 × guide boundary; …"
  std::string summary() const;
};

// §3.3 Fig. 4: the fourth corner of a rhombus on the guide. Returns nothing
// when the circle meets the guide only at p (or not at all).
std::optional<SurfacePoint> completeRhombusOnGuide(const GuideQueries& q, const Vec3& p, const Vec3& p1,
                                                   const Vec3& p2, double ell);

// Cauchy tool (§4.1): two curves crossing at a point; all four quadrants.
IntegrationResult integrateCauchy(const GuideQueries& q, const GuideCurve& a, const GuideCurve& b,
                                  const IntegrationOptions& options, const ProgressCallback& progress = {});

// Zig-zag tool (§4.1, Fig. 6 bottom): a diagonal curve with an angle per
// segment; a closed diagonal gives a cylindrical net (Fig. 7 right).
IntegrationResult integrateZigZag(const GuideQueries& q, const GuideCurve& diagonal,
                                  const IntegrationOptions& options, const ProgressCallback& progress = {});

// Translation-surface integration (§3.3): planar rhombi from two crossing curves.
IntegrationResult integrateTranslation(const GuideCurve& a, const GuideCurve& b, const IntegrationOptions& options);

}  // namespace wm
