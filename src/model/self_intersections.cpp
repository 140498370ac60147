#include "model/self_intersections.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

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
  if (std::abs(det) < 1e-300) return false;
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
  // Uniform grid with cells of about one edge length.
  const double h = std::max(net.edgeLength(), 1e-12);
  auto key = [](long long i, long long j, long long k) {
    return (static_cast<unsigned long long>(i & 0x1fffff) << 42) | (static_cast<unsigned long long>(j & 0x1fffff) << 21) |
           static_cast<unsigned long long>(k & 0x1fffff);
  };
  std::unordered_map<unsigned long long, std::vector<int>> grid;
  auto cellsOf = [&](const Tri& t, auto&& f) {
    BoundingBox b;
    b.extend(t.a);
    b.extend(t.b);
    b.extend(t.c);
    for (long long i = static_cast<long long>(std::floor(b.min.x() / h)); i <= static_cast<long long>(std::floor(b.max.x() / h)); ++i)
      for (long long j = static_cast<long long>(std::floor(b.min.y() / h)); j <= static_cast<long long>(std::floor(b.max.y() / h)); ++j)
        for (long long k = static_cast<long long>(std::floor(b.min.z() / h)); k <= static_cast<long long>(std::floor(b.max.z() / h)); ++k)
          f(key(i, j, k));
  };
  for (int t = 0; t < static_cast<int>(tris.size()); ++t) cellsOf(tris[t], [&](unsigned long long k) { grid[k].push_back(t); });
  std::set<std::pair<int, int>> found;
  auto shareVertex = [&](int c1, int c2) {
    for (int a : net.cell(c1).v)
      for (int b : net.cell(c2).v)
        if (a == b) return true;
    return false;
  };
  for (const auto& [k, list] : grid) {
    for (size_t x = 0; x < list.size(); ++x)
      for (size_t y = x + 1; y < list.size(); ++y) {
        const Tri &t1 = tris[list[x]], &t2 = tris[list[y]];
        if (t1.cell == t2.cell) continue;
        const std::pair<int, int> pr = std::minmax(t1.cell, t2.cell);
        if (found.count(pr) || shareVertex(t1.cell, t2.cell)) continue;
        if (trianglesCross(t1, t2)) found.insert(pr);
      }
  }
  return {found.begin(), found.end()};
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
