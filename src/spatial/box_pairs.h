#pragma once
// Pairs of overlapping axis-aligned boxes, each pair once: the broad phase
// that the self-intersection test (spatial/self_intersections.h) and the
// optimizer's wire contacts (solvers/admm/wire_separation.h) share.
//
// A uniform grid: each box is entered in every grid cell it touches, the
// entries are radix-sorted by cell (at 230k net cells several times faster
// than a hash map of vectors), and a pair is reported only from the grid cell that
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

  // Grid coordinates relative to the low corner of the boxes entered, packed
  // into a key with as many bits per axis as the scene needs (at most 21:
  // beyond that the coordinate wraps, and cells 2²¹ apart share a key).
  auto coord = [h](double value) { return static_cast<long long>(std::floor(value / h)); };
  long long lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool anyEntered = false;
  size_t entryCount = 0;
  for (int b = 0; b < n; ++b) {
    if (!usable(b) || large[b]) continue;
    size_t cells = 1;
    for (int a = 0; a < 3; ++a) {
      const long long c0 = coord(boxes[b].min[a]), c1 = coord(boxes[b].max[a]);
      lo[a] = anyEntered ? std::min(lo[a], c0) : c0;
      hi[a] = anyEntered ? std::max(hi[a], c1) : c1;
      cells *= static_cast<size_t>(c1 - c0 + 1);
    }
    anyEntered = true;
    entryCount += cells;
  }
  int bits[3];
  for (int a = 0; a < 3; ++a) {
    bits[a] = 1;
    while (bits[a] < 21 && (hi[a] - lo[a]) >> bits[a]) ++bits[a];
  }
  const std::uint64_t mask[3] = {(std::uint64_t(1) << bits[0]) - 1, (std::uint64_t(1) << bits[1]) - 1,
                                 (std::uint64_t(1) << bits[2]) - 1};
  auto keyOf = [&](long long i, long long j, long long k) {
    return ((static_cast<std::uint64_t>(i - lo[0]) & mask[0]) << (bits[1] + bits[2])) |
           ((static_cast<std::uint64_t>(j - lo[1]) & mask[1]) << bits[2]) | (static_cast<std::uint64_t>(k - lo[2]) & mask[2]);
  };
  // Entries in box order, then a stable radix sort by key: each run of one
  // key lists its boxes in increasing order. (A comparison sort of 40-byte
  // entries, grown as they came, was most of a 15k net's self-intersection
  // test: 50 ms, a third of it page faults.)
  struct Entry {
    std::uint64_t key;
    int box;
  };
  std::vector<Entry> entries(entryCount), scratch(entryCount);
  {
    size_t e = 0;
    for (int b = 0; b < n; ++b) {
      if (!usable(b) || large[b]) continue;
      const BoundingBox& box = boxes[b];
      for (long long i = coord(box.min.x()); i <= coord(box.max.x()); ++i)
        for (long long j = coord(box.min.y()); j <= coord(box.max.y()); ++j)
          for (long long k = coord(box.min.z()); k <= coord(box.max.z()); ++k) entries[e++] = {keyOf(i, j, k), b};
    }
  }
  const int keyBits = bits[0] + bits[1] + bits[2];
  for (int shift = 0; shift < keyBits; shift += 8) {
    size_t count[257] = {};
    for (const Entry& en : entries) ++count[((en.key >> shift) & 0xff) + 1];
    for (int d = 0; d < 256; ++d) count[d + 1] += count[d];
    for (const Entry& en : entries) scratch[count[(en.key >> shift) & 0xff]++] = en;
    entries.swap(scratch);
  }
  scratch = {};
  for (size_t begin = 0; begin < entries.size();) {
    size_t end = begin + 1;
    while (end < entries.size() && entries[end].key == entries[begin].key) ++end;
    for (size_t p = begin; p < end; ++p)
      for (size_t q = p + 1; q < end; ++q) {
        const int a = entries[p].box, b = entries[q].box;
        if (!boxesOverlap(boxes[a], boxes[b])) continue;
        // Once: in the run of the grid cell that holds the overlap's low
        // corner. A box spans at most kMaxSpan + 1 cells an axis, so it has
        // one entry per key even where keys wrap, and only that run passes.
        const Vec3 low = boxes[a].min.cwiseMax(boxes[b].min);
        if (keyOf(coord(low.x()), coord(low.y()), coord(low.z())) != entries[p].key) continue;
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
