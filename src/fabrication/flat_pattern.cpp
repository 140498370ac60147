#include "fabrication/flat_pattern.h"

#include <algorithm>
#include <climits>
#include <map>
#include <set>

namespace wm {

SheetExtent sheetExtent(const ChebyshevNet& net) {
  SheetExtent e{INT_MAX, INT_MAX, INT_MIN, INT_MIN};
  for (const NetCell& c : net.cells()) {
    e.iMin = std::min(e.iMin, c.i), e.jMin = std::min(e.jMin, c.j);
    e.iMax = std::max(e.iMax, c.i + 1), e.jMax = std::max(e.jMax, c.j + 1);
  }
  if (net.cellCount() == 0) e = SheetExtent{};
  return e;
}

namespace {

// Each side of a live square once: (i, j, 0) runs along i from (i, j),
// (i, j, 1) along j.
std::set<std::array<int, 3>> liveSides(const ChebyshevNet& net) {
  std::set<std::array<int, 3>> sides;
  for (const NetCell& c : net.cells()) {
    if (!c.live) continue;
    sides.insert({c.i, c.j, 0});
    sides.insert({c.i, c.j + 1, 0});
    sides.insert({c.i, c.j, 1});
    sides.insert({c.i + 1, c.j, 1});
  }
  return sides;
}

}  // namespace

std::vector<std::pair<std::array<int, 2>, std::array<int, 2>>> patternWires(const ChebyshevNet& net) {
  const auto sides = liveSides(net);
  std::vector<std::pair<std::array<int, 2>, std::array<int, 2>>> out;
  out.reserve(sides.size());
  for (const auto& s : sides)
    out.push_back({{s[0], s[1]}, s[2] == 0 ? std::array<int, 2>{s[0] + 1, s[1]} : std::array<int, 2>{s[0], s[1] + 1}});
  return out;
}

std::vector<WireRun> wireRuns(const ChebyshevNet& net) {
  // Sorted by (line, position along it): runs are consecutive sides.
  std::vector<std::array<int, 3>> along[2];  // {line, position, _}
  for (const auto& s : liveSides(net)) along[s[2]].push_back(s[2] == 0 ? std::array<int, 3>{s[1], s[0], 0} : std::array<int, 3>{s[0], s[1], 1});
  std::vector<WireRun> runs;
  for (int d = 0; d < 2; ++d) {
    auto& v = along[d];
    std::sort(v.begin(), v.end());
    for (size_t k = 0; k < v.size();) {
      size_t e = k + 1;
      while (e < v.size() && v[e][0] == v[k][0] && v[e][1] == v[e - 1][1] + 1) ++e;
      WireRun r;
      r.direction = d;
      const int line = v[k][0], a = v[k][1], b = v[e - 1][1] + 1;
      r.from = d == 0 ? std::array<int, 2>{a, line} : std::array<int, 2>{line, a};
      r.to = d == 0 ? std::array<int, 2>{b, line} : std::array<int, 2>{line, b};
      runs.push_back(r);
      k = e;
    }
  }
  return runs;
}

std::vector<ClosingSide> closingSides(const ChebyshevNet& net) {
  std::vector<ClosingSide> out;
  if (net.topology() != NetTopology::Cylinder) return out;
  std::set<std::array<int, 2>> live;
  for (const NetCell& c : net.cells())
    if (c.live) live.insert({c.i, c.j});
  const auto P = net.period();
  for (const auto& c : live)
    for (int d = 0; d < 2; ++d) {
      const std::array<int, 2> n = d == 0 ? std::array<int, 2>{c[0] + 1, c[1]} : std::array<int, 2>{c[0], c[1] + 1};
      if (live.count(n)) continue;
      for (int m : {1, -1})
        if (live.count({n[0] + m * P[0], n[1] + m * P[1]})) {
          // The side between c and n: on the line i = c_i + 1 along j, or j = c_j + 1 along i.
          out.push_back({d == 0 ? std::array<int, 2>{c[0] + 1, c[1]} : std::array<int, 2>{c[0], c[1] + 1}, 1 - d,
                         {m * P[0], m * P[1]}});
          break;
        }
    }
  return out;
}

long long twiceSignedArea(const std::vector<std::array<int, 2>>& loop) {
  long long a = 0;
  for (size_t k = 0; k < loop.size(); ++k) {
    const auto& p = loop[k];
    const auto& q = loop[(k + 1) % loop.size()];
    a += static_cast<long long>(p[0]) * q[1] - static_cast<long long>(q[0]) * p[1];
  }
  return a;
}

std::vector<std::vector<std::array<int, 2>>> liveOutline(const ChebyshevNet& net) {
  std::set<std::array<int, 2>> live;
  for (const NetCell& c : net.cells())
    if (c.live) live.insert({c.i, c.j});
  // Directed boundary sides, counter-clockwise round each live square, kept
  // where the square across is not live: the region's boundary with the
  // region on the left.
  std::multimap<std::array<int, 2>, std::array<int, 2>> next;
  for (const auto& c : live) {
    const int i = c[0], j = c[1];
    if (!live.count({i, j - 1})) next.insert({{i, j}, {i + 1, j}});
    if (!live.count({i + 1, j})) next.insert({{i + 1, j}, {i + 1, j + 1}});
    if (!live.count({i, j + 1})) next.insert({{i + 1, j + 1}, {i, j + 1}});
    if (!live.count({i - 1, j})) next.insert({{i, j + 1}, {i, j}});
  }
  std::vector<std::vector<std::array<int, 2>>> loops;
  while (!next.empty()) {
    std::vector<std::array<int, 2>> loop;
    auto it = next.begin();
    const std::array<int, 2> start = it->first;
    std::array<int, 2> at = start, prev = start;
    do {
      // At a corner where two squares touch diagonally two sides leave the
      // point; take the one turning left of the way in, so each loop keeps
      // its own square and none crosses itself.
      auto [lo, hi] = next.equal_range(at);
      auto pick = lo;
      if (std::distance(lo, hi) > 1) {
        const int dx = at[0] - prev[0], dy = at[1] - prev[1];
        for (auto c = lo; c != hi; ++c) {
          const int ex = c->second[0] - at[0], ey = c->second[1] - at[1];
          if (dx * ey - dy * ex > 0) pick = c;  // a left turn
        }
      }
      loop.push_back(at);
      prev = at;
      at = pick->second;
      next.erase(pick);
    } while (at != start && next.count(at));
    // Drop the points where the outline goes straight on.
    std::vector<std::array<int, 2>> corners;
    for (size_t k = 0; k < loop.size(); ++k) {
      const auto& p = loop[(k + loop.size() - 1) % loop.size()];
      const auto& q = loop[k];
      const auto& r = loop[(k + 1) % loop.size()];
      if ((q[0] - p[0]) * (r[1] - q[1]) - (q[1] - p[1]) * (r[0] - q[0]) != 0) corners.push_back(q);
    }
    loops.push_back(std::move(corners));
  }
  return loops;
}

}  // namespace wm
