#include "model/distance_field.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "model/error.h"
#include "model/guide_bvh.h"
#include "model/guide_surface.h"

namespace wm {

GuideDistanceField::GuideDistanceField(const GuideSurface& guide, const GuideBvh& bvh,
                                       const DistanceFieldOptions& opt, const ProgressCallback& progress) {
  if (opt.resolution < 8 || opt.resolution > 512)
    throw WireMeshError(ErrorKind::Usage, "distance field: resolution must lie in 8…512, got " +
                                              std::to_string(opt.resolution));
  if (!(opt.padding >= 0 && opt.padding <= 2))
    throw WireMeshError(ErrorKind::Usage, "distance field: padding must lie in 0…2");
  const BoundingBox& box = guide.boundingBox();
  Vec3 size = box.size();
  const double longest = std::max(size.maxCoeff(), 1e-12);
  size = size.cwiseMax(1e-3 * longest);  // a flat guide still gets a few cells across
  const Vec3 lo = box.min - opt.padding * size.cwiseMax(0.05 * longest);
  const Vec3 hi = box.max + opt.padding * size.cwiseMax(0.05 * longest);
  h_ = (hi - lo).maxCoeff() / opt.resolution;
  origin_ = lo;
  nx_ = static_cast<int>(std::ceil((hi.x() - lo.x()) / h_)) + 1;
  ny_ = static_cast<int>(std::ceil((hi.y() - lo.y()) / h_)) + 1;
  nz_ = static_cast<int>(std::ceil((hi.z() - lo.z()) / h_)) + 1;
  disp_.assign(static_cast<size_t>(nx_) * ny_ * nz_ * 3, 0.0f);

  // One grid row (x varies) per task. The previous node's distance plus the
  // step h bounds the current node's distance (triangle inequality), which
  // prunes the BVH search to a thin shell.
  const int rows = ny_ * nz_;
  std::atomic<int> done{0};
  std::atomic<bool> cancelled{false};
#pragma omp parallel for schedule(dynamic, 16)
  for (int row = 0; row < rows; ++row) {
    if (cancelled.load(std::memory_order_relaxed)) continue;
    const int j = row % ny_, k = row / ny_;
    double bound = std::numeric_limits<double>::infinity();
    for (int i = 0; i < nx_; ++i) {
      const Vec3 x = origin_ + h_ * Vec3(i, j, k);
      SurfacePoint sp = bvh.closestPoint(x, bound * (1 + 1e-9) + 1e-12 * h_);
      if (!sp.valid()) sp = bvh.closestPoint(x);
      const Vec3 d = x - sp.point;
      float* out = &disp_[3 * (static_cast<size_t>(row) * nx_ + i)];
      out[0] = static_cast<float>(d.x());
      out[1] = static_cast<float>(d.y());
      out[2] = static_cast<float>(d.z());
      bound = sp.distance + h_;
    }
    const int n = ++done;
    if (progress && (n % 256 == 0) && !progress(static_cast<double>(n) / rows)) cancelled = true;
  }
  if (cancelled) throw WireMeshError(ErrorKind::Cancelled, "distance field: cancelled");
  if (progress) progress(1.0);
}

Vec3 GuideDistanceField::displacement(const Vec3& xq) const {
  // Clamp to the grid; outside, P(x) = P(clamped x), so D grows by the offset.
  const Vec3 maxCorner = origin_ + h_ * Vec3(nx_ - 1, ny_ - 1, nz_ - 1);
  const Vec3 x = xq.cwiseMax(origin_).cwiseMin(maxCorner);
  const Vec3 g = (x - origin_) / h_;
  const int i = std::min(static_cast<int>(g.x()), nx_ - 2);
  const int j = std::min(static_cast<int>(g.y()), ny_ - 2);
  const int k = std::min(static_cast<int>(g.z()), nz_ - 2);
  const double fx = g.x() - i, fy = g.y() - j, fz = g.z() - k;
  Vec3 d = Vec3::Zero();
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double w = (di ? fx : 1 - fx) * (dj ? fy : 1 - fy) * (dk ? fz : 1 - fz);
    const float* v = &disp_[3 * ((static_cast<size_t>(k + dk) * ny_ + (j + dj)) * nx_ + (i + di))];
    d += w * Vec3(v[0], v[1], v[2]);
  }
  return d + (xq - x);
}

Vec3 GuideDistanceField::project(const Vec3& x) const { return x - displacement(x); }
double GuideDistanceField::distance(const Vec3& x) const { return displacement(x).norm(); }
Vec3 GuideDistanceField::gradient(const Vec3& x) const {
  const Vec3 d = displacement(x);
  const double n = d.norm();
  return n > 0 ? Vec3(d / n) : Vec3::Zero();
}

}  // namespace wm
