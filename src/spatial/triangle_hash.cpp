#include "spatial/triangle_hash.h"

#include <algorithm>
#include <cmath>

#include "core/guide_surface.h"

namespace wm {

TriangleHash::TriangleHash(const GuideSurface& guide, double cellSize) {
  const int nf = guide.faceCount();
  if (cellSize <= 0) {
    double sum = 0;
    int count = 0;
    for (int f = 0; f < nf; ++f) {
      const auto t = guide.faceVertices(f);
      sum += (guide.position(t[0]) - guide.position(t[1])).norm();
      ++count;
    }
    cellSize = count ? 2.0 * sum / count : 1.0;
  }
  const BoundingBox& box = guide.boundingBox();
  h_ = std::max(cellSize, 1e-9 * std::max(box.diagonal(), 1.0));
  // Keep the grid to at most ~8M cells.
  while ((box.size() / h_).array().ceil().prod() > 8e6) h_ *= 1.5;
  origin_ = box.min;
  nx_ = std::max(1, static_cast<int>(std::ceil(box.size().x() / h_)) + 1);
  ny_ = std::max(1, static_cast<int>(std::ceil(box.size().y() / h_)) + 1);
  nz_ = std::max(1, static_cast<int>(std::ceil(box.size().z() / h_)) + 1);
  const size_t cells = static_cast<size_t>(nx_) * ny_ * nz_;
  std::vector<int> count(cells + 1, 0);
  faceLow_.resize(nf);
  auto forCells = [&](int f, auto&& g) {
    const auto t = guide.faceVertices(f);
    BoundingBox tb;
    for (int c : t) tb.extend(guide.position(c));
    const auto a = cellOf(tb.min), b = cellOf(tb.max);
    faceLow_[f] = a;
    for (int k = a[2]; k <= b[2]; ++k)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int i = a[0]; i <= b[0]; ++i) g((k * ny_ + j) * nx_ + i);
  };
  for (int f = 0; f < nf; ++f) forCells(f, [&](int c) { ++count[c + 1]; });
  for (size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  start_ = count;
  faces_.assign(start_.back(), 0);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int f = 0; f < nf; ++f) forCells(f, [&](int c) { faces_[fill[c]++] = f; });
}

std::array<int, 3> TriangleHash::cellOf(const Vec3& p) const {
  const Vec3 g = (p - origin_) / h_;
  // Clamped as a double first: a point far off (or NaN) must not overflow the cast.
  auto clampi = [](double v, int n) {
    if (!(v > 0)) return 0;
    return v >= n - 1 ? n - 1 : static_cast<int>(std::floor(v));
  };
  return {clampi(g.x(), nx_), clampi(g.y(), ny_), clampi(g.z(), nz_)};
}

}  // namespace wm
