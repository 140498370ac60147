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
// closed curve — once it has walked every segment and one more: the last
// samples can lie up to a segment past the start.
//
// With `guide`: every sample is moved onto the guide at the same chord from
// the previous one (a polyline's samples otherwise lie on its chords, inside
// a curved guide), and an open curve whose end lies less than 5% of a chord
// short of the next sample still gets it, just past the end on the guide: the
// chords' drift over a curve n·ℓ long (each chord spans a little more than ℓ
// of the curve) would otherwise drop the last of its n + 1 samples (§3.3:
// Cauchy data whose ends are the drape's corners).
//
// `along`, when given, receives for each sample the length walked along the
// curve from the start to it (0 for the first; past a closed curve's start
// it goes on beyond the loop's length), which is what a caller needs to
// know where on a loop the samples end.
std::vector<Vec3> sampleByChords(const GuideCurve& curve, const PolylinePosition& start, bool forward,
                                 const std::vector<double>& chords, int maxSamples = 100000,
                                 const GuideQueries* guide = nullptr, std::vector<double>* along = nullptr);

// The point on the guide at distance `d` from `from`, nearest `guess` (a few
// fixed-point steps x ← P(from + d·(x − from)/|x − from|); they converge
// where the chord is nearly tangent to the guide, as every sample's is).
Vec3 onGuideAtDistance(const GuideQueries& q, const Vec3& from, const Vec3& guess, double d);

}  // namespace wm
