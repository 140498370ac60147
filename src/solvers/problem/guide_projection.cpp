#include "solvers/problem/guide_projection.h"

#include <algorithm>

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
  const SurfacePoint sp = bvh_->closestPointNear(x, hintFace);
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
