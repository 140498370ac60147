#include "solvers/problem/guide_projection.h"

#include <algorithm>

#include "core/guide_surface.h"

namespace wm {

GuideProjection::GuideProjection(const GuideBvh* bvh, const GuideSurface* guide) : bvh_(bvh) {
  if (!guide) return;
  // A snapshot: the brush may paint the guide while this run reads it.
  const auto snapshot = guide->weightsSnapshot();
  const std::vector<double>& w = *snapshot;
  if (std::all_of(w.begin(), w.end(), [](double x) { return x == 1.0; })) return;
  const int nf = guide->faceCount();
  faceWeights_.resize(nf);
  for (int f = 0; f < nf; ++f) {
    const auto t = guide->faceVertices(f);
    faceWeights_[f] = {w[t[0]], w[t[1]], w[t[2]]};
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
