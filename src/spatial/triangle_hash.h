#pragma once
// TriangleHash: a uniform grid of the guide's triangles (the paper's "spatial
// hashing for accurate and fast surface intersection tests", §4.1), used to
// find the triangles a circle of integration can cross (§3.3, Fig. 4).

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
  mutable std::vector<unsigned> stamp_;  // per face: last query id (dedup)
  mutable unsigned query_ = 0;
};

template <class F>
void TriangleHash::forEachTriangleIn(const Vec3& lo, const Vec3& hi, F&& f) const {
  const auto a = cellOf(lo), b = cellOf(hi);
  ++query_;
  if (query_ == 0) {  // wrapped: clear the stamps
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    query_ = 1;
  }
  for (int k = a[2]; k <= b[2]; ++k)
    for (int j = a[1]; j <= b[1]; ++j)
      for (int i = a[0]; i <= b[0]; ++i) {
        const int c = (k * ny_ + j) * nx_ + i;
        for (int s = start_[c]; s < start_[c + 1]; ++s) {
          const int face = faces_[s];
          if (stamp_[face] == query_) continue;
          stamp_[face] = query_;
          f(face);
        }
      }
}

}  // namespace wm
