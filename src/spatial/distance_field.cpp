#include "spatial/distance_field.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/guide_surface.h"
#include "spatial/guide_bvh.h"

namespace wm {

GuideDistanceField::GuideDistanceField(const GuideSurface& guide, const DistanceFieldOptions& opt,
                                       const ProgressCallback& progress) {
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

  // Closest-point transform in two stages (exact near the surface, propagated
  // elsewhere):
  //  1. Narrow band: every triangle writes its exact distance into the nodes
  //     of its bounding box grown by `band` cells, keeping the nearest.
  //  2. Propagation: sweeps along ±x, ±y, ±z hand each node its neighbours'
  //     nearest triangles as candidates (the closest-point transform of
  //     Mauch / Bridson's level-set construction). Lines are independent, so
  //     each sweep runs in parallel.
  // Exact queries at every node would cost a full BVH search per node, which
  // degenerates far from the surface (inside a sphere every triangle is about
  // equally far).
  const size_t nodes = static_cast<size_t>(nx_) * ny_ * nz_;
  std::vector<int> tri(nodes, -1);
  std::vector<float> dist(nodes, std::numeric_limits<float>::infinity());
  const int band = 2;
  const int nf = guide.faceCount();
  std::vector<std::array<Vec3, 3>> corners(nf);
  for (int f = 0; f < nf; ++f) {
    const auto t = guide.faceVertices(f);
    corners[f] = {guide.position(t[0]), guide.position(t[1]), guide.position(t[2])};
  }
  auto nodeIndex = [&](int i, int j, int k) { return (static_cast<size_t>(k) * ny_ + j) * nx_ + i; };
  auto distanceTo = [&](const Vec3& x, int f) {
    Vec3 b;
    return (closestPointOnTriangle(x, corners[f][0], corners[f][1], corners[f][2], &b) - x).norm();
  };
  auto checkCancel = [&](double fraction) {
    if (progress && !progress(fraction)) throw WireMeshError(ErrorKind::Cancelled, "distance field: cancelled");
  };
  // Stage 1, in z-slabs so that threads never write the same node: each
  // thread owns a range of k and visits the triangles overlapping it.
  {
    std::vector<std::vector<int>> bucket(nz_);
    std::vector<std::array<int, 6>> range(nf);
    for (int f = 0; f < nf; ++f) {
      BoundingBox tb;
      for (const Vec3& c : corners[f]) tb.extend(c);
      auto lo = ((tb.min - origin_) / h_).array().floor().cast<int>() - band;
      auto hi = ((tb.max - origin_) / h_).array().ceil().cast<int>() + band;
      range[f] = {std::max(lo[0], 0), std::min(hi[0], nx_ - 1), std::max(lo[1], 0),
                  std::min(hi[1], ny_ - 1), std::max(lo[2], 0), std::min(hi[2], nz_ - 1)};
      for (int k = range[f][4]; k <= range[f][5]; ++k) bucket[k].push_back(f);
    }
#pragma omp parallel for schedule(dynamic, 1)
    for (int k = 0; k < nz_; ++k) {
      for (int f : bucket[k]) {
        const auto& r = range[f];
        for (int j = r[2]; j <= r[3]; ++j)
          for (int i = r[0]; i <= r[1]; ++i) {
            const size_t n = nodeIndex(i, j, k);
            const float d = static_cast<float>(distanceTo(origin_ + h_ * Vec3(i, j, k), f));
            if (d < dist[n]) {
              dist[n] = d;
              tri[n] = f;
            }
          }
      }
    }
  }
  checkCancel(0.3);
  // Stage 2: sweeps. Two rounds of the six directions.
  auto relax = [&](size_t n, size_t from, const Vec3& x) {
    const int f = tri[from];
    if (f < 0 || f == tri[n]) return;
    const float d = static_cast<float>(distanceTo(x, f));
    if (d < dist[n]) {
      dist[n] = d;
      tri[n] = f;
    }
  };
  for (int round = 0; round < 2; ++round) {
    for (int axis = 0; axis < 3; ++axis) {
      const int len = axis == 0 ? nx_ : axis == 1 ? ny_ : nz_;
      const int na = axis == 0 ? ny_ : nx_, nb = axis == 2 ? ny_ : nz_;
      for (int dir : {+1, -1}) {
#pragma omp parallel for schedule(static)
        for (int line = 0; line < na * nb; ++line) {
          const int a = line % na, b = line / na;
          for (int s = 1; s < len; ++s) {
            const int c = dir > 0 ? s : len - 1 - s, p = c - dir;
            int i, j, k, pi, pj, pk;
            if (axis == 0) { i = c; j = a; k = b; pi = p; pj = a; pk = b; }
            else if (axis == 1) { i = a; j = c; k = b; pi = a; pj = p; pk = b; }
            else { i = a; j = b; k = c; pi = a; pj = b; pk = p; }
            relax(nodeIndex(i, j, k), nodeIndex(pi, pj, pk), origin_ + h_ * Vec3(i, j, k));
          }
        }
        checkCancel(0.3 + 0.7 * (round * 6 + axis * 2 + (dir < 0)) / 12.0);
      }
    }
  }
  // Displacements D = x − P(x) from each node's nearest triangle.
#pragma omp parallel for schedule(static)
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const size_t n = nodeIndex(i, j, k);
        const Vec3 x = origin_ + h_ * Vec3(i, j, k);
        Vec3 b;
        const int f = tri[n] >= 0 ? tri[n] : 0;
        const Vec3 d = x - closestPointOnTriangle(x, corners[f][0], corners[f][1], corners[f][2], &b);
        float* out = &disp_[3 * n];
        out[0] = static_cast<float>(d.x());
        out[1] = static_cast<float>(d.y());
        out[2] = static_cast<float>(d.z());
      }
  if (progress) progress(1.0);
}

// One implementation for D(x) alone (the solvers' hot path) and for D(x)
// with ∂D/∂x; `if constexpr` keeps the Jacobian's work out of the former.
template <bool kWithJacobian>
Vec3 GuideDistanceField::sample(const Vec3& xq, Eigen::Matrix3d* jacobian) const {
  if (!isFinite(xq)) {
    if constexpr (kWithJacobian) jacobian->setConstant(std::numeric_limits<double>::quiet_NaN());
    return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  // Clamp to the grid; outside, P(x) = P(clamped x), so D grows by the offset.
  const Vec3 maxCorner = origin_ + h_ * Vec3(nx_ - 1, ny_ - 1, nz_ - 1);
  const Vec3 x = xq.cwiseMax(origin_).cwiseMin(maxCorner);
  const Vec3 g = (x - origin_) / h_;
  const int i = std::min(static_cast<int>(g.x()), nx_ - 2);
  const int j = std::min(static_cast<int>(g.y()), ny_ - 2);
  const int k = std::min(static_cast<int>(g.z()), nz_ - 2);
  const double f[3] = {g.x() - i, g.y() - j, g.z() - k};
  Vec3 d = Vec3::Zero();
  if constexpr (kWithJacobian) jacobian->setZero();
  for (int c = 0; c < 8; ++c) {
    const int b[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
    const double w[3] = {b[0] ? f[0] : 1 - f[0], b[1] ? f[1] : 1 - f[1], b[2] ? f[2] : 1 - f[2]};
    const float* v = &disp_[3 * ((static_cast<size_t>(k + b[2]) * ny_ + (j + b[1])) * nx_ + (i + b[0]))];
    const Vec3 node(v[0], v[1], v[2]);
    d += w[0] * w[1] * w[2] * node;
    if constexpr (kWithJacobian) {
      // The derivatives of the three 1D weights are ±1 in grid units.
      const double dw[3] = {b[0] ? 1.0 : -1.0, b[1] ? 1.0 : -1.0, b[2] ? 1.0 : -1.0};
      const Vec3 grad(dw[0] * w[1] * w[2], w[0] * dw[1] * w[2], w[0] * w[1] * dw[2]);
      *jacobian += node * (grad / h_).transpose();
    }
  }
  // Outside the grid, D(x) = D(clamped x) + (x − clamped x): the clamped
  // directions' columns are those of the identity.
  if constexpr (kWithJacobian)
    for (int a = 0; a < 3; ++a)
      if (xq[a] != x[a]) {
        jacobian->col(a).setZero();
        (*jacobian)(a, a) = 1;
      }
  return d + (xq - x);
}

Vec3 GuideDistanceField::displacement(const Vec3& xq) const { return sample<false>(xq, nullptr); }

Vec3 GuideDistanceField::displacement(const Vec3& xq, Eigen::Matrix3d* jacobian) const {
  return jacobian ? sample<true>(xq, jacobian) : sample<false>(xq, nullptr);
}

Vec3 GuideDistanceField::project(const Vec3& x) const { return x - displacement(x); }
double GuideDistanceField::distance(const Vec3& x) const { return displacement(x).norm(); }
Vec3 GuideDistanceField::gradient(const Vec3& x) const {
  const Vec3 d = displacement(x);
  const double n = d.norm();
  return n > 0 ? Vec3(d / n) : Vec3::Zero();
}

}  // namespace wm
