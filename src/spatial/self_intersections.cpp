#include "spatial/self_intersections.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "spatial/box_pairs.h"

namespace wm {
namespace {

struct Tri {
  Vec3 a, b, c;
  int cell;
};

// Whether segment [p, q] crosses triangle t. The parallel cutoff is
// relative: for the nearly coplanar cells of a smooth net an absolute one let
// rounding noise through as crossings between cells far apart (26 of the 763
// "crossings" of the bull's Cauchy net).
bool segmentHitsTriangle(const Vec3& p, const Vec3& q, const Tri& t) {
  const auto hit = intersectLineTriangle(p, q - p, t.a, t.b, t.c, 1e-10);
  return hit && hit->t >= 0 && hit->t <= 1;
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
  return static_cast<int>(newSelfIntersectionPairs(before, pairs).size());
}

std::vector<std::pair<int, int>> newSelfIntersectionPairs(const std::vector<std::pair<int, int>>& before,
                                                          const std::vector<std::pair<int, int>>& pairs) {
  std::vector<std::pair<int, int>> fresh;
  for (const auto& pr : pairs)
    if (!std::binary_search(before.begin(), before.end(), pr)) fresh.push_back(pr);
  return fresh;
}

std::vector<std::pair<int, int>> findSelfIntersections(const ChebyshevNet& net, const std::vector<Vec3>& positions) {
  // Each live cell as its two triangles (p0 p1 p2, p0 p2 p3) and one box.
  std::vector<int> cells;
  cells.reserve(static_cast<size_t>(net.cellCount()));
  for (int c = 0; c < net.cellCount(); ++c)
    if (net.cell(c).live) cells.push_back(c);
  if (cells.empty()) return {};
  std::vector<std::array<Tri, 2>> tris(cells.size());
  std::vector<BoundingBox> boxes(cells.size());
  for (size_t k = 0; k < cells.size(); ++k) {
    const NetCell& cell = net.cell(cells[k]);
    const Vec3 &p0 = positions[cell.v[0]], &p1 = positions[cell.v[1]], &p2 = positions[cell.v[2]], &p3 = positions[cell.v[3]];
    tris[k] = {Tri{p0, p1, p2, cells[k]}, Tri{p0, p2, p3, cells[k]}};
    for (const Vec3* p : {&p0, &p1, &p2, &p3}) boxes[k].extend(*p);
  }
  // The broad phase (spatial/box_pairs.h) with grid cells of about one edge
  // length, over cells (one box each, half the entries of one per triangle).
  std::vector<std::pair<int, int>> found;
  forEachOverlappingBoxPair(boxes, net.edgeLength(), [&](int k1, int k2) {
    const int c1 = cells[k1], c2 = cells[k2];
    if (cellsShareCorner(net.cell(c1).v, net.cell(c2).v)) return;
    for (const Tri& t1 : tris[k1])
      for (const Tri& t2 : tris[k2])
        if (trianglesCross(t1, t2)) {
          found.push_back(std::minmax(c1, c2));
          return;
        }
  });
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
