#pragma once
// §4.1 "Drawing curves": the three ways to put a curve on the guide, and the
// equidistant (extrinsic) resampling that turns a curve into initial data for
// integration (§3.3).

#include <vector>

#include "core/guide_curve.h"

namespace wm {

class GuideSurface;
class GuideQueries;

// (i) Every connected component of the guide's intersection with the plane
// through `origin` with normal `normal`, as polylines (closed where the
// section closes).
std::vector<GuideCurve> planeSections(const GuideSurface& guide, const Vec3& origin, const Vec3& normal);
// The component passing nearest to `near`. Throws WireMeshError(Usage) if the
// plane misses the guide.
GuideCurve planeSectionNear(const GuideSurface& guide, const Vec3& origin, const Vec3& normal, const Vec3& near);

// (ii) The straightest geodesic from `start` (projected onto the guide) in
// `direction` (projected into the tangent plane) for `length`, traced across
// triangles by unfolding; it ends early at the guide's boundary.
GuideCurve traceGeodesic(const GuideQueries& q, const Vec3& start, const Vec3& direction, double length);

// The most samples a curve tool makes (a polyline sampled at ℓ, a geodesic).
inline constexpr long long kMaxCurveSamples = 1000000;

// (iii) Picked points projected onto the guide; segments longer than
// `maxSegment` (> 0) are subdivided and projected too, so the curve follows
// the surface between picks. Throws WireMeshError(Usage) for a pick farther
// than kFarFromGuide diagonals from the guide, or more than kMaxCurveSamples.
GuideCurve projectPolyline(const GuideQueries& q, const std::vector<Vec3>& picks, bool closed,
                           double maxSegment = 0);

// A position on a polyline: segment index and fraction along it.
struct PolylinePosition {
  int segment = 0;
  double t = 0;
};

// The point on `curve` closest to x.
PolylinePosition closestPosition(const GuideCurve& curve, const Vec3& x);
Vec3 pointAt(const GuideCurve& curve, const PolylinePosition& p);

// Walks along the curve from `start` (forward when `forward`, else backward)
// and returns samples whose consecutive chords have exactly the lengths
// `chords[0], chords[1], …` (the last length repeats) in 3-space: Cauchy data
// use one length ℓ; diagonal data use d_k = 2ℓ·sin(θ_k/2). The first sample is
// the start point. Stops at an open curve's end, after `maxSamples`, or — on a
// closed curve — before passing the start again.
std::vector<Vec3> sampleByChords(const GuideCurve& curve, const PolylinePosition& start, bool forward,
                                 const std::vector<double>& chords, int maxSamples = 100000);

}  // namespace wm
