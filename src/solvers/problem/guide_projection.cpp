#include "solvers/problem/guide_projection.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/guide_surface.h"

namespace wm {

GuideProjection::GuideProjection(const GuideBvh* bvh, const GuideSurface* guide, const GuideWeights& weights) : bvh_(bvh) {
  if (!guide || !weights.isPainted()) return;
  if (!weights.fits(guide->vertexCount()))
    throw WireMeshError(ErrorKind::Usage, "optimize: the painted weights do not belong to the guide");
  const int nf = guide->faceCount();
  faceWeights_.resize(nf);
  for (int f = 0; f < nf; ++f) {
    const auto t = guide->faceVertices(f);
    faceWeights_[f] = {weights.at(t[0]), weights.at(t[1]), weights.at(t[2])};
  }
}

double GuideProjection::weightAt(int face, const Vec3& b) const {
  if (faceWeights_.empty() || face < 0) return 1.0;
  const auto& w = faceWeights_[face];
  return b[0] * w[0] + b[1] * w[1] + b[2] * w[2];
}

GuideFoot GuideProjection::project(const Vec3& x, int hintFace) const {
  GuideFoot foot;
  foot.query = x;
  if (!bvh_) {
    foot.point = x;
    return foot;
  }
  return footOf(x, bvh_->closestPointNear(x, hintFace));
}

GuideFoot GuideProjection::footOf(const Vec3& x, const SurfacePoint& sp) const {
  GuideFoot foot;
  foot.query = x;
  if (!sp.valid()) {
    foot.point = x;
    return foot;
  }
  foot.point = sp.point;
  foot.face = sp.face;
  foot.barycentric = sp.barycentric;
  foot.distance = sp.distance;
  foot.weight = weightAt(sp.face, sp.barycentric);
  return foot;
}

GuideFoot GuideProjection::projectCached(const Vec3& x, const GuideFoot& previous, FootCandidates& cache,
                                         double reach) const {
  const int hintFace = previous.face;
  if (!bvh_ || !isFinite(x) || !(reach > 0)) return project(x, hintFace);
  const Vec3 anchor = Vec3(cache.anchor[0], cache.anchor[1], cache.anchor[2]);
  if (cache.reach >= 0 && (x - anchor).norm() <= cache.reach) {
    if (cache.count < 0) return project(x, hintFace);
    // The hint first: a tie keeps it, as the search does.
    std::array<int, FootCandidates::kCapacity> order = cache.faces;
    for (int k = 1; k < cache.count; ++k)
      if (order[k] == hintFace) std::swap(order[0], order[k]);
    return footOf(x, bvh_->closestPointAmong(x, order.data(), cache.count));
  }
  const GuideFoot foot = project(x, hintFace);
  // A list pays for its gathering only if the vertex stays near: one that
  // moved more than a quarter of the reach since its last query (a start
  // far from a net, crumpling into one) goes on with searches.
  cache.reach = -1;
  if (foot.face < 0 || !((x - previous.query).norm() <= 0.25 * reach)) return foot;
  // Gathered at the float anchor a, with d(a) ≤ d(x) + |a − x|; the reach
  // stored a little short and the radius a little long, so that rounding
  // never leaves a face out.
  const std::array<float, 3> a = {static_cast<float>(x[0]), static_cast<float>(x[1]), static_cast<float>(x[2])};
  const Vec3 at(a[0], a[1], a[2]);
  cache.anchor = a;
  // Where the guide's faces are small beside ℓ (a latitude-longitude
  // sphere's pole, under the standard problem's grid) more than kCapacity
  // of them lie within the reach, and every query there was a search: 94%
  // of the coarsest level's on the 15k sphere. A list valid for a shorter
  // move is gathered instead (a quarter of the reach, then a sixteenth):
  // the vertex then gathers again sooner, still far less often than it
  // would search.
  double listReach = reach;
  for (int attempt = 0; attempt < 3; ++attempt, listReach *= 0.25) {
    const double radius = (foot.distance + (at - x).norm() + 2 * listReach) * (1 + 1e-9) + 1e-300;
    cache.count = bvh_->facesWithin(at, radius, cache.faces.data(), FootCandidates::kCapacity);
    if (cache.count >= 0) break;
  }
  if (cache.count < 0) listReach = reach;  // searches until the vertex moves on
  float stored = static_cast<float>(listReach);
  while (static_cast<double>(stored) > listReach) stored = std::nextafter(stored, 0.0f);
  cache.reach = stored;
  if (cache.count == 0) cache.reach = -1;  // cannot happen with an exact foot; never trust an empty list
  return foot;
}

Eigen::Matrix3d GuideProjection::displacementJacobian(const GuideFoot& foot) const {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  if (!bvh_ || foot.face < 0 || foot.face >= bvh_->faceCount()) return I;
  const auto c = bvh_->triangle(foot.face);
  const Vec3& b = foot.barycentric;
  const int zeros = (b[0] == 0) + (b[1] == 0) + (b[2] == 0);
  if (zeros >= 2) return I;  // a corner: P is constant nearby
  if (zeros == 1) {          // an edge: P slides along it
    const int k = b[0] == 0 ? 0 : b[1] == 0 ? 1 : 2;
    const Vec3 t = (c[(k + 2) % 3] - c[(k + 1) % 3]).normalized();
    return I - t * t.transpose();
  }
  // The interior: P slides in the face's plane.
  Vec3 n = (c[1] - c[0]).cross(c[2] - c[0]);
  if (n.norm() == 0) return I;
  n.normalize();
  return n * n.transpose();
}

bool GuideProjection::valid() const { return bvh_ != nullptr; }

bool GuideProjection::hasPaintedWeights() const { return !faceWeights_.empty(); }

}  // namespace wm
