#pragma once
// Pairs of overlapping axis-aligned boxes, each pair once: the broad phase
// that the self-intersection test (spatial/self_intersections.h) and the
// optimizer's wire contacts (solvers/admm/wire_separation.h) share.
//
// A uniform grid: each box is entered in every grid cell it touches, the
// entries are sorted by cell (at 230k net cells several times faster than a
// hash map of vectors), and a pair is reported only from the grid cell that
// holds the low corner of the two boxes' overlap. A box that would cover
// more than kMaxSpan cells on an axis, or lies beyond the grid's reach (a
// diverging iterate, a vertex far off in a damaged file), is compared with
// every box directly instead of being
// entered in all of them; when more than 1% of the boxes are that large, the
// grid is coarsened to the 99th percentile of their extents first.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geometry.h"

namespace wm {

inline bool boxesOverlap(const BoundingBox& a, const BoundingBox& b) {
  return !((a.min.array() > b.max.array()).any() || (b.min.array() > a.max.array()).any());
}

// Calls visit(a, b), a < b, once for every pair of overlapping boxes; boxes
// that are empty or not finite overlap nothing. `cellSize` is the grid's
// spacing: about a typical box's extent.
template <class Visit>
void forEachOverlappingBoxPair(const std::vector<BoundingBox>& boxes, double cellSize, Visit&& visit) {
  constexpr double kMaxSpan = 4;
  const int n = static_cast<int>(boxes.size());
  auto usable = [&](int b) { return !boxes[b].empty() && isFinite(boxes[b].min) && isFinite(boxes[b].max); };
  double h = std::max(cellSize, 1e-300);
  std::vector<char> large(n, 0);
  auto markLarge = [&] {
    int count = 0;
    for (int b = 0; b < n; ++b) {
      // Far off too: a grid coordinate must fit in a long long.
      const double far = std::max(boxes[b].min.cwiseAbs().maxCoeff(), boxes[b].max.cwiseAbs().maxCoeff()) / h;
      large[b] = usable(b) && ((boxes[b].max - boxes[b].min).maxCoeff() / h > kMaxSpan || far > 1e15);
      count += large[b];
    }
    return count;
  };
  if (markLarge() > n / 100 + 1) {
    std::vector<double> extents;
    for (int b = 0; b < n; ++b)
      if (usable(b)) extents.push_back((boxes[b].max - boxes[b].min).maxCoeff());
    const size_t k = extents.size() * 99 / 100;
    std::nth_element(extents.begin(), extents.begin() + static_cast<std::ptrdiff_t>(k), extents.end());
    h = std::max(h, extents[k] / kMaxSpan);
    markLarge();
  }

  struct Entry {
    std::uint64_t key;
    int box;
    long long i, j, k;
  };
  auto coord = [h](double value) { return static_cast<long long>(std::floor(value / h)); };
  auto keyOf = [](long long i, long long j, long long k) {
    return (static_cast<std::uint64_t>(i & 0x1fffff) << 42) | (static_cast<std::uint64_t>(j & 0x1fffff) << 21) |
           static_cast<std::uint64_t>(k & 0x1fffff);
  };
  std::vector<Entry> entries;
  entries.reserve(static_cast<size_t>(n) * 4);
  for (int b = 0; b < n; ++b) {
    if (!usable(b) || large[b]) continue;
    const BoundingBox& box = boxes[b];
    for (long long i = coord(box.min.x()); i <= coord(box.max.x()); ++i)
      for (long long j = coord(box.min.y()); j <= coord(box.max.y()); ++j)
        for (long long k = coord(box.min.z()); k <= coord(box.max.z()); ++k) entries.push_back({keyOf(i, j, k), b, i, j, k});
  }
  std::sort(entries.begin(), entries.end(),
            [](const Entry& p, const Entry& q) { return p.key < q.key || (p.key == q.key && p.box < q.box); });
  for (size_t begin = 0; begin < entries.size();) {
    size_t end = begin + 1;
    while (end < entries.size() && entries[end].key == entries[begin].key) ++end;
    for (size_t p = begin; p < end; ++p)
      for (size_t q = p + 1; q < end; ++q) {
        const int a = entries[p].box, b = entries[q].box;
        if (!boxesOverlap(boxes[a], boxes[b])) continue;
        // Once: in the grid cell of the overlap's low corner (cells that a
        // 21-bit wrap gives the same key share a run, not a corner).
        const Vec3 low = boxes[a].min.cwiseMax(boxes[b].min);
        if (coord(low.x()) != entries[p].i || coord(low.y()) != entries[p].j || coord(low.z()) != entries[p].k) continue;
        visit(a, b);
      }
    begin = end;
  }
  for (int l = 0; l < n; ++l) {
    if (!large[l]) continue;
    for (int b = 0; b < n; ++b) {
      if (b == l || !usable(b) || (large[b] && b < l) || !boxesOverlap(boxes[l], boxes[b])) continue;
      visit(std::min(l, b), std::max(l, b));
    }
  }
}

}  // namespace wm
