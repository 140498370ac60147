#pragma once
// TriangleHash: a uniform grid of the guide's triangles (the paper's "spatial
// hashing for accurate and fast surface intersection tests", §4.1), used to
// find the triangles a circle of integration can cross (§3.3, Fig. 4).

#include <algorithm>
#include <array>
#include <vector>

#include "core/geometry.h"

namespace wm {

class GuideSurface;

class TriangleHash {
 public:
  // cellSize ≤ 0 picks about two mean edge lengths.
  explicit TriangleHash(const GuideSurface& guide, double cellSize = 0);

  // Calls f(face) once for every triangle whose box overlaps [lo, hi].
  template <class F>
  void forEachTriangleIn(const Vec3& lo, const Vec3& hi, F&& f) const;

  double cellSize() const { return h_; }

 private:
  std::array<int, 3> cellOf(const Vec3& p) const;
  Vec3 origin_;
  double h_ = 1;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<int> start_;   // CSR: cell c holds faces_[start_[c] .. start_[c+1])
  std::vector<int> faces_;
  // Per face: the lowest grid cell of its box. A face lies in every cell of
  // its box, so a query reports it only from the lowest cell that both boxes
  // share: each face once, with no per-query state, so any number of threads
  // may query one hash (the Phase I worker, the brush and the UI thread do).
  std::vector<std::array<int, 3>> faceLow_;
};

template <class F>
void TriangleHash::forEachTriangleIn(const Vec3& lo, const Vec3& hi, F&& f) const {
  const auto a = cellOf(lo), b = cellOf(hi);
  for (int k = a[2]; k <= b[2]; ++k)
    for (int j = a[1]; j <= b[1]; ++j)
      for (int i = a[0]; i <= b[0]; ++i) {
        const int c = (k * ny_ + j) * nx_ + i;
        for (int s = start_[c]; s < start_[c + 1]; ++s) {
          const int face = faces_[s];
          const auto& low = faceLow_[face];
          // Only from the first cell of the two boxes' overlap (the loops run
          // k, j, i upward, so that is the componentwise maximum of the lows).
          if (i != std::max(low[0], a[0]) || j != std::max(low[1], a[1]) || k != std::max(low[2], a[2])) continue;
          f(face);
        }
      }
}

}  // namespace wm
