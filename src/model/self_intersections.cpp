#include "model/self_intersections.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace wm {
namespace {

struct Tri {
  Vec3 a, b, c;
  int cell;
};

// Whether segment [p, q] crosses triangle t (Möller–Trumbore with bounds).
bool segmentHitsTriangle(const Vec3& p, const Vec3& q, const Tri& t) {
  const Vec3 d = q - p, e1 = t.b - t.a, e2 = t.c - t.a;
  const Vec3 h = d.cross(e2);
  const double det = e1.dot(h);
  // A segment (nearly) parallel to the triangle's plane does not pierce it;
  // the test is relative, because for the nearly coplanar cells of a smooth
  // net an absolute one let rounding noise through as crossings between
  // cells far apart (26 of the 763 "crossings" of the bull's Cauchy net).
  if (!(std::abs(det) > 1e-10 * d.norm() * e1.norm() * e2.norm())) return false;
  const double inv = 1.0 / det;
  const Vec3 s = p - t.a;
  const double u = s.dot(h) * inv;
  if (u < 0 || u > 1) return false;
  const Vec3 qv = s.cross(e1);
  const double v = d.dot(qv) * inv;
  if (v < 0 || u + v > 1) return false;
  const double w = e2.dot(qv) * inv;
  return w >= 0 && w <= 1;
}

bool trianglesCross(const Tri& x, const Tri& y) {
  const Vec3* xs[3] = {&x.a, &x.b, &x.c};
  const Vec3* ys[3] = {&y.a, &y.b, &y.c};
  for (int k = 0; k < 3; ++k) {
    if (segmentHitsTriangle(*xs[k], *xs[(k + 1) % 3], y)) return true;
    if (segmentHitsTriangle(*ys[k], *ys[(k + 1) % 3], x)) return true;
  }
  return false;
}

}  // namespace

std::vector<std::pair<int, int>> findSelfIntersections(const ChebyshevNet& net) {
  std::vector<Vec3> positions(net.vertexCount());
  for (int v = 0; v < net.vertexCount(); ++v) positions[v] = net.position(v);
  return findSelfIntersections(net, positions);
}

int newSelfIntersections(const std::vector<std::pair<int, int>>& before, const std::vector<std::pair<int, int>>& pairs) {
  int count = 0;
  for (const auto& pr : pairs) count += !std::binary_search(before.begin(), before.end(), pr);
  return count;
}

std::vector<std::pair<int, int>> findSelfIntersections(const ChebyshevNet& net, const std::vector<Vec3>& positions) {
  std::vector<Tri> tris;
  for (int c = 0; c < net.cellCount(); ++c) {
    const NetCell& cell = net.cell(c);
    if (!cell.live) continue;
    const Vec3 &p0 = positions[cell.v[0]], &p1 = positions[cell.v[1]], &p2 = positions[cell.v[2]], &p3 = positions[cell.v[3]];
    tris.push_back({p0, p1, p2, c});
    tris.push_back({p0, p2, p3, c});
  }
  if (tris.empty()) return {};
  // Uniform grid with cells of about one edge length; each triangle is
  // entered in every grid cell its box touches, the entries sorted by cell
  // (a sort of ~10 entries per triangle is several times faster at 230k
  // cells than a hash map of vectors), and a pair is tested only in the grid
  // cell that holds the low corner of the two boxes' overlap, so once.
  const double h = std::max(net.edgeLength(), 1e-12);
  auto coord = [h](double value) { return static_cast<long long>(std::floor(value / h)); };
  struct Entry {
    unsigned long long key;
    int tri;
  };
  auto keyOf = [](long long i, long long j, long long k) {
    return (static_cast<unsigned long long>(i & 0x1fffff) << 42) | (static_cast<unsigned long long>(j & 0x1fffff) << 21) |
           static_cast<unsigned long long>(k & 0x1fffff);
  };
  std::vector<BoundingBox> boxes(tris.size());
  std::vector<Entry> entries;
  entries.reserve(tris.size() * 4);
  for (int t = 0; t < static_cast<int>(tris.size()); ++t) {
    BoundingBox& b = boxes[t];
    b.extend(tris[t].a);
    b.extend(tris[t].b);
    b.extend(tris[t].c);
    for (long long i = coord(b.min.x()); i <= coord(b.max.x()); ++i)
      for (long long j = coord(b.min.y()); j <= coord(b.max.y()); ++j)
        for (long long k = coord(b.min.z()); k <= coord(b.max.z()); ++k) entries.push_back({keyOf(i, j, k), t});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& p, const Entry& q) { return p.key < q.key || (p.key == q.key && p.tri < q.tri); });
  auto shareVertex = [&](int c1, int c2) {
    for (int a : net.cell(c1).v)
      for (int b : net.cell(c2).v)
        if (a == b) return true;
    return false;
  };
  std::vector<std::pair<int, int>> found;
  for (size_t begin = 0; begin < entries.size();) {
    size_t end = begin + 1;
    while (end < entries.size() && entries[end].key == entries[begin].key) ++end;
    for (size_t x = begin; x < end; ++x)
      for (size_t y = x + 1; y < end; ++y) {
        const int i1 = entries[x].tri, i2 = entries[y].tri;
        const Tri &t1 = tris[i1], &t2 = tris[i2];
        if (t1.cell == t2.cell) continue;
        const BoundingBox &b1 = boxes[i1], &b2 = boxes[i2];
        if ((b1.min.array() > b2.max.array()).any() || (b2.min.array() > b1.max.array()).any()) continue;
        const Vec3 low = b1.min.cwiseMax(b2.min);
        if (keyOf(coord(low.x()), coord(low.y()), coord(low.z())) != entries[begin].key) continue;
        if (shareVertex(t1.cell, t2.cell)) continue;
        if (trianglesCross(t1, t2)) found.push_back(std::minmax(t1.cell, t2.cell));
      }
    begin = end;
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

Vec3 crossingLocation(const ChebyshevNet& net, const std::pair<int, int>& pair) {
  Vec3 sum = Vec3::Zero();
  for (int c : {pair.first, pair.second})
    for (int v : net.cell(c).v) sum += net.position(v);
  return sum / 8.0;
}

std::vector<int> selfIntersectingCells(const std::vector<std::pair<int, int>>& pairs) {
  std::set<int> cells;
  for (const auto& [a, b] : pairs) {
    cells.insert(a);
    cells.insert(b);
  }
  return {cells.begin(), cells.end()};
}

}  // namespace wm
