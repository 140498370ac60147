#include "design/net_selection.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "core/param_index.h"
#include "design/net_edits.h"

namespace wm {

NetSelection NetSelection::rectangle(int i0, int j0, int i1, int j1) {
  NetSelection s;
  for (int i = std::min(i0, i1); i < std::max(i0, i1); ++i)
    for (int j = std::min(j0, j1); j < std::max(j0, j1); ++j) s.cells.insert({i, j});
  return s;
}

void NetSelection::toggle(const std::array<int, 2>& cell) {
  if (!cells.erase(cell)) cells.insert(cell);
}

void NetSelection::toggleId(int cell) {
  if (!cellIds.erase(cell)) cellIds.insert(cell);
}

NetSelection NetSelection::restrictedTo(const ChebyshevNet& net) const {
  NetSelection s = *this;
  s.cellIds.erase(s.cellIds.lower_bound(net.cellCount()), s.cellIds.end());
  return s;
}

bool NetSelection::contains(const ChebyshevNet& net, int c) const {
  return cellIds.count(c) > 0 || cells.count(net.canonicalParams(net.cell(c).i, net.cell(c).j)) > 0;
}

NetSelection NetSelection::grown(const ChebyshevNet& net, int rings) const {
  std::vector<std::vector<int>> cellsAt(net.vertexCount());
  for (int c = 0; c < net.cellCount(); ++c)
    if (net.cell(c).live)
      for (int v : net.cell(c).v) cellsAt[v].push_back(c);
  NetSelection out = *this;
  std::vector<int> front;
  for (int c = 0; c < net.cellCount(); ++c)
    if (net.cell(c).live && contains(net, c)) front.push_back(c);
  std::set<int> seen(front.begin(), front.end());
  for (int r = 0; r < rings && !front.empty(); ++r) {
    std::vector<int> next;
    for (int c : front)
      for (int v : net.cell(c).v)
        for (int d : cellsAt[v])
          if (seen.insert(d).second) {
            out.cellIds.insert(d);
            next.push_back(d);
          }
    front.swap(next);
  }
  return out;
}

std::optional<std::array<int, 4>> NetSelection::bounds() const {
  if (cells.empty()) return std::nullopt;
  std::array<int, 4> b{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), std::numeric_limits<int>::min(),
                       std::numeric_limits<int>::min()};
  for (const auto& c : cells) {
    b[0] = std::min(b[0], c[0]);
    b[1] = std::min(b[1], c[1]);
    b[2] = std::max(b[2], c[0] + 1);
    b[3] = std::max(b[3], c[1] + 1);
  }
  return b;
}

NetSelection overlapSide(const ChebyshevNet& net, bool newer) {
  NetSelection s;
  for (const auto& g : overlapGroups(net))  // each in index order: oldest first
    for (size_t k = 0; k < g.size(); ++k)
      if (k != (newer ? 0 : g.size() - 1)) s.cellIds.insert(g[k]);
  return s;
}

namespace {

// The ray parameter t > 0 of the hit with triangle abc, or +∞.
double rayTriangle(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto hit = intersectLineTriangle(o, d, a, b, c);
  return hit && hit->t > 0 ? hit->t : std::numeric_limits<double>::infinity();
}

// Closest approach of the ray o + t·d (t ≥ 0) and the segment a b: the
// distance and the ray parameter there.
std::pair<double, double> raySegment(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b) {
  const Vec3 u = d, v = b - a, w = o - a;
  const double A = u.dot(u), B = u.dot(v), C = v.dot(v), D = u.dot(w), E = v.dot(w);
  const double den = A * C - B * B;
  double t = 0, s = 0;
  if (den > 1e-14 * A * C) {
    t = std::max(0.0, (B * E - C * D) / den);
    s = std::clamp((A * E - B * D) / den, 0.0, 1.0);
  } else {
    s = 0;
  }
  // Re-solve each parameter against the other's clamped value.
  t = std::max(0.0, (v.dot(u) * s - D) / A);
  if (C > 0) s = std::clamp((u.dot(v) * t + E) / C, 0.0, 1.0);
  t = std::max(0.0, (v.dot(u) * s - D) / A);
  return {((o + t * u) - (a + s * v)).norm(), t};
}

}  // namespace

std::optional<int> pickCell(const ChebyshevNet& net, const Vec3& origin, const Vec3& direction) {
  double best = std::numeric_limits<double>::infinity();
  std::optional<int> hit;
  for (int c = 0; c < net.cellCount(); ++c) {
    if (!net.cell(c).live) continue;
    const auto& v = net.cell(c).v;
    const Vec3 p0 = net.position(v[0]), p1 = net.position(v[1]), p2 = net.position(v[2]), p3 = net.position(v[3]);
    const double t = std::min(rayTriangle(origin, direction, p0, p1, p2), rayTriangle(origin, direction, p0, p2, p3));
    if (t < best) {
      best = t;
      hit = c;
    }
  }
  return hit;
}

std::optional<ParamEdge> pickBoundaryEdge(const ChebyshevNet& net, const Vec3& origin, const Vec3& direction, double tolerance) {
  // A side of a live cell is on the boundary when the slot across it holds
  // no live cell (hashed: ChebyshevNet::boundaryEdges' edge map took 80 ms a
  // click on 230k cells).
  SlotSet live;
  live.reserve(net.cellCount());
  for (const NetCell& c : net.cells())
    if (c.live) live.insert(net.canonicalParams(c.i, c.j));
  // Side k of a cell runs from corner k to corner k + 1; the slot across it,
  // and the side as a ParamEdge from its lower-coordinate end.
  static constexpr int kAcross[4][2] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  std::optional<ParamEdge> best;
  double bestDistance = tolerance, bestT = std::numeric_limits<double>::infinity();
  for (const NetCell& c : net.cells()) {
    if (!c.live) continue;
    for (int k = 0; k < 4; ++k) {
      if (live.count(net.canonicalParams(c.i + kAcross[k][0], c.j + kAcross[k][1]))) continue;
      const auto [d, t] = raySegment(origin, direction, net.position(c.v[k]), net.position(c.v[(k + 1) % 4]));
      if (d < bestDistance - 1e-12 * tolerance || (d <= bestDistance + 1e-12 * tolerance && t < bestT)) {
        bestDistance = d;
        bestT = t;
        switch (k) {
          case 0: best = ParamEdge{WireDirection::AlongI, c.i, c.j}; break;
          case 1: best = ParamEdge{WireDirection::AlongJ, c.i + 1, c.j}; break;
          case 2: best = ParamEdge{WireDirection::AlongI, c.i, c.j + 1}; break;
          default: best = ParamEdge{WireDirection::AlongJ, c.i, c.j}; break;
        }
      }
    }
  }
  return best;
}

}  // namespace wm
