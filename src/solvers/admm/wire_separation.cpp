#include "solvers/admm/wire_separation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "core/error.h"
#include "spatial/box_pairs.h"
#include "spatial/guide_bvh.h"
#include "spatial/self_intersections.h"

namespace wm {
namespace {

// Closest points of segments [a, b] and [c, d]: p = a + s(b − a), q = c +
// t(d − c) (Ericson, Real-Time Collision Detection §5.1.9).
void closestOnSegments(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double* s, double* t) {
  const Vec3 d1 = b - a, d2 = d - c, r = a - c;
  const double A = d1.squaredNorm(), E = d2.squaredNorm(), F = d2.dot(r);
  if (A <= 1e-300 && E <= 1e-300) {
    *s = *t = 0;
    return;
  }
  if (A <= 1e-300) {
    *s = 0;
    *t = std::clamp(F / E, 0.0, 1.0);
    return;
  }
  const double C = d1.dot(r);
  if (E <= 1e-300) {
    *t = 0;
    *s = std::clamp(-C / A, 0.0, 1.0);
    return;
  }
  const double B = d1.dot(d2), denom = A * E - B * B;
  double sc = denom > 1e-14 * A * E ? std::clamp((B * F - C * E) / denom, 0.0, 1.0) : 0.0;
  double tc = (B * sc + F) / E;
  if (tc < 0) {
    tc = 0;
    sc = std::clamp(-C / A, 0.0, 1.0);
  } else if (tc > 1) {
    tc = 1;
    sc = std::clamp((B - C) / A, 0.0, 1.0);
  }
  *s = sc;
  *t = tc;
}

// The plane of triangle (a, b, c) at q: unit normal n, height h = n·(q − a)
// and whether q's foot on the plane lies inside the triangle (barycentrics β).
struct TrianglePlane {
  Vec3 n;
  double h = 0;
  double beta[3] = {0, 0, 0};
  bool valid = false, over = false;
};
TrianglePlane trianglePlane(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  TrianglePlane tp;
  const Vec3 e1 = b - a, e2 = c - a, n = e1.cross(e2);
  const double n2 = n.squaredNorm();
  if (!(n2 > 1e-24 * e1.squaredNorm() * e2.squaredNorm()) || n2 <= 1e-300) return tp;
  const Vec3 w = q - a;
  // Barycentrics of the foot: w = β_b e1 + β_c e2 + h n̂, so β_b = (w × e2)·n / |n|².
  const double bb = w.cross(e2).dot(n) / n2;
  const double bc = e1.cross(w).dot(n) / n2;
  tp.valid = true;
  tp.n = n / std::sqrt(n2);
  tp.h = tp.n.dot(w);
  tp.beta[1] = bb;
  tp.beta[2] = bc;
  tp.beta[0] = 1 - bb - bc;
  tp.over = tp.beta[0] >= 0 && bb >= 0 && bc >= 0;
  return tp;
}

// Edge–edge: the two segments' common normal n (unit, from the directions'
// cross product), the gap g = n·(p − q) between the closest points and
// whether both closest points are interior (else a vertex–triangle contact
// is the one that applies).
struct EdgePair {
  Vec3 n;
  double s = 0, t = 0, g = 0, distance = 0;
  bool valid = false, interior = false;
};
EdgePair edgePair(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  EdgePair ep;
  closestOnSegments(a, b, c, d, &ep.s, &ep.t);
  const Vec3 p = a + ep.s * (b - a), q = c + ep.t * (d - c);
  ep.distance = (p - q).norm();
  const Vec3 n = (b - a).cross(d - c);
  const double n2 = n.squaredNorm();
  // Nearly parallel wires have no stable common normal; the vertex–triangle
  // contacts of their cells hold them apart.
  if (!(n2 > 1e-6 * (b - a).squaredNorm() * (d - c).squaredNorm())) return ep;
  ep.valid = true;
  ep.n = n / std::sqrt(n2);
  ep.g = ep.n.dot(p - q);
  ep.interior = ep.s > 0 && ep.s < 1 && ep.t > 0 && ep.t < 1;
  return ep;
}

constexpr std::uint64_t kEdgeEdgeBit = std::uint64_t(1) << 63;
// The largest correction of one contact in one sweep, × δ.
constexpr double kMaxPush = 3;

}  // namespace

WireSeparation::WireSeparation(const ChebyshevNet& net, std::vector<char> movable, double clearance, const std::vector<Vec3>& start,
                               int threads, const std::vector<std::pair<int, int>>* startCrossings)
    : net_(net), movable_(std::move(movable)), delta_(clearance), radius_(3 * clearance), threads_(std::max(1, threads)) {
  if (!(clearance > 0) || !std::isfinite(clearance))
    throw WireMeshError(ErrorKind::Usage, "optimize: the wire clearance must be a positive length");
  if (static_cast<int>(start.size()) != net.vertexCount() || static_cast<int>(movable_.size()) != net.vertexCount())
    throw WireMeshError(ErrorKind::Usage, "optimize: one start position and one movable flag per net vertex are needed");
  std::map<std::pair<int, int>, int> edgeIndex;
  for (int c = 0; c < net.cellCount(); ++c) {
    const NetCell& cell = net.cell(c);
    if (!cell.live) continue;
    std::array<int, 4> e{};
    for (int k = 0; k < 4; ++k) {
      const std::pair<int, int> key = std::minmax(cell.v[k], cell.v[(k + 1) % 4]);
      const auto [it, added] = edgeIndex.emplace(key, static_cast<int>(edges_.size()));
      if (added) edges_.push_back({key.first, key.second});
      e[k] = it->second;
    }
    cells_.push_back(cell.v);
    cellEdges_.push_back(e);
  }
  overlapped_.assign(net.vertexCount(), 0);
  // The start's crossings have no side either: a vertex forced through a
  // sheet must be free to come back out.
  startCrossings_ = startCrossings ? *startCrossings : findSelfIntersections(net, start);
  for (const auto& [c1, c2] : startCrossings_)
    for (int c : {c1, c2})
      for (int v : net.cell(c).v) overlapped_[v] = 1;
  marking_ = true;
  rebuild(start, start);  // the start's contacts: those closer than δ are marked
  marking_ = false;
  vt_.clear();
  ee_.clear();
  exempt_ = overlapped_;
}

bool WireSeparation::overlappedAtStart(int netCell) const {
  for (int v : net_.cell(netCell).v)
    if (overlapped_[v]) return true;
  return false;
}

int WireSeparation::newCrossings(const std::vector<std::pair<int, int>>& pairs) const {
  return static_cast<int>(newCrossingPairs(pairs).size());
}

std::vector<std::pair<int, int>> WireSeparation::newCrossingPairs(const std::vector<std::pair<int, int>>& pairs) const {
  std::vector<std::pair<int, int>> fresh;
  for (const auto& pr : pairs)
    if (!std::binary_search(startCrossings_.begin(), startCrossings_.end(), pr) &&
        !(overlappedAtStart(pr.first) && overlappedAtStart(pr.second)))
      fresh.push_back(pr);
  return fresh;
}

signed char WireSeparation::updatedSide(signed char side, double signedGap, double gap) const {
  const signed char sign = signedGap > 0 ? 1 : (signedGap < 0 ? -1 : 0);
  if (side == 0) return gap >= delta_ ? sign : 0;  // apart by δ once: its side is known
  return std::abs(signedGap) >= 0.5 * delta_ ? sign : side;  // clearly on one side: it may have gone round an edge
}

bool WireSeparation::withinStartOverlap(int a0, int a1, int a2, int b0, int b1, int b2, int b3) const {
  const bool a = exempt_[a0] || exempt_[a1] || (a2 >= 0 && exempt_[a2]);
  const bool b = exempt_[b0] || exempt_[b1] || (b2 >= 0 && exempt_[b2]) || (b3 >= 0 && exempt_[b3]);
  return a && b;
}

void WireSeparation::rebuild(const std::vector<Vec3>& x, const std::vector<Vec3>& previous) {
  ++rebuilds_;
  const int nc = static_cast<int>(cells_.size());
  std::vector<BoundingBox> boxes(nc);
  std::vector<double> extents(nc);
  for (int k = 0; k < nc; ++k) {
    for (int v : cells_[k]) {
      boxes[k].extend(x[v]);
      boxes[k].extend(previous[v]);
    }
    boxes[k].min.array() -= 0.5 * radius_;
    boxes[k].max.array() += 0.5 * radius_;
    extents[k] = (boxes[k].max - boxes[k].min).maxCoeff();
  }
  // The sides of the contacts still in the list carry over.
  std::unordered_map<std::uint64_t, signed char> carried;
  for (const auto& c : vt_) carried.emplace(c.key, c.side);
  for (const auto& c : ee_) carried.emplace(c.key, c.side);
  vt_.clear();
  ee_.clear();
  reference_ = x;
  if (nc < 2) return;
  std::nth_element(extents.begin(), extents.begin() + nc / 2, extents.end());
  forEachOverlappingBoxPair(boxes, extents[nc / 2], [&](int c1, int c2) {
    if (cellsShareCorner(cells_[c1], cells_[c2])) return;
    for (int pass = 0; pass < 2; ++pass) {
      const int from = pass == 0 ? c1 : c2, to = pass == 0 ? c2 : c1;
      const auto& t = cells_[to];
      for (int v : cells_[from]) {
        vt_.push_back({v, t[0], t[1], t[2], (static_cast<std::uint64_t>(v) << 32) | static_cast<std::uint64_t>(2 * to), 0});
        vt_.push_back({v, t[0], t[2], t[3], (static_cast<std::uint64_t>(v) << 32) | static_cast<std::uint64_t>(2 * to + 1), 0});
      }
    }
    for (int e : cellEdges_[c1])
      for (int f : cellEdges_[c2]) {
        const auto [lo, hi] = std::minmax(e, f);
        ee_.push_back({edges_[lo][0], edges_[lo][1], edges_[hi][0], edges_[hi][1],
                       kEdgeEdgeBit | (static_cast<std::uint64_t>(lo) << 31) | static_cast<std::uint64_t>(hi), 0});
      }
  });
  // A vertex lies in up to four cells and an edge in two: one contact each.
  auto byKey = [](const auto& p, const auto& q) { return p.key < q.key; };
  auto sameKey = [](const auto& p, const auto& q) { return p.key == q.key; };
  std::sort(vt_.begin(), vt_.end(), byKey);
  vt_.erase(std::unique(vt_.begin(), vt_.end(), sameKey), vt_.end());
  std::sort(ee_.begin(), ee_.end(), byKey);
  ee_.erase(std::unique(ee_.begin(), ee_.end(), sameKey), ee_.end());

  // Narrow phase: a contact stays in the list if it is within r now or at
  // the previous iterate, or changed sides in between; a contact left out is
  // more than r apart now and so more than δ apart until the next list. A
  // new one takes its side from the previous iterate, where the skin kept it
  // δ apart (at the start, one closer than δ is part of an overlap the start had).
  auto sideFor = [&](std::uint64_t key, double signedGap, double gap, bool exempt) -> signed char {
    if (exempt) return 0;
    if (const auto it = carried.find(key); it != carried.end()) return updatedSide(it->second, signedGap, gap);
    if (initial_ && gap < delta_) return 0;  // no side yet: enforced once δ apart
    return signedGap > 0 ? 1 : (signedGap < 0 ? -1 : 0);
  };
  // The tests run in parallel; the sides (which mark the start's overlaps)
  // are given in order after.
  std::vector<double> vtSigned(vt_.size()), vtGap(vt_.size());
  std::vector<char> keep(vt_.size());
  // A vertex whose path from `previous` to x stays farther than r from the
  // box of the triangle's path is farther than r from the triangle: most
  // candidates end at that test.
  auto apart = [&](const VertexTriangle& c) {
    Vec3 lo = x[c.a].cwiseMin(previous[c.a]), hi = x[c.a].cwiseMax(previous[c.a]);
    for (int v : {c.b, c.c}) lo = lo.cwiseMin(x[v]).cwiseMin(previous[v]), hi = hi.cwiseMax(x[v]).cwiseMax(previous[v]);
    const Vec3 qlo = x[c.v].cwiseMin(previous[c.v]), qhi = x[c.v].cwiseMax(previous[c.v]);
    return (qhi.array() < lo.array() - radius_).any() || (qlo.array() > hi.array() + radius_).any();
  };
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (size_t k = 0; k < vt_.size(); ++k) {
    const VertexTriangle& c = vt_[k];
    if (apart(c)) {
      keep[k] = 0;
      continue;
    }
    Vec3 bary;
    const double now = (x[c.v] - closestPointOnTriangle(x[c.v], x[c.a], x[c.b], x[c.c], &bary)).norm();
    const double before = (previous[c.v] - closestPointOnTriangle(previous[c.v], previous[c.a], previous[c.b], previous[c.c], &bary)).norm();
    const TrianglePlane tNow = trianglePlane(x[c.v], x[c.a], x[c.b], x[c.c]);
    const TrianglePlane tBefore = trianglePlane(previous[c.v], previous[c.a], previous[c.b], previous[c.c]);
    const bool flipped = tNow.valid && tBefore.valid && (tNow.h > 0) != (tBefore.h > 0);
    keep[k] = std::min(now, before) < radius_ || flipped;
    vtSigned[k] = tBefore.h;
    vtGap[k] = before;
  }
  size_t kept = 0;
  for (size_t k = 0; k < vt_.size(); ++k) {
    if (!keep[k]) continue;
    VertexTriangle c = vt_[k];
    c.side = sideFor(c.key, vtSigned[k], vtGap[k], !marking_ && withinStartOverlap(c.v, c.v, -1, c.a, c.b, c.c, -1));
    if (marking_ && c.side == 0)
      for (int v : {c.v, c.a, c.b, c.c}) overlapped_[v] = 1;
    vt_[kept++] = c;
  }
  vt_.resize(kept);
  std::vector<double> eeSigned(ee_.size()), eeGap(ee_.size());
  keep.assign(ee_.size(), 0);
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (size_t k = 0; k < ee_.size(); ++k) {
    const EdgeEdge& c = ee_[k];
    Vec3 lo1 = x[c.a].cwiseMin(previous[c.a]).cwiseMin(x[c.b]).cwiseMin(previous[c.b]);
    Vec3 hi1 = x[c.a].cwiseMax(previous[c.a]).cwiseMax(x[c.b]).cwiseMax(previous[c.b]);
    Vec3 lo2 = x[c.c].cwiseMin(previous[c.c]).cwiseMin(x[c.d]).cwiseMin(previous[c.d]);
    Vec3 hi2 = x[c.c].cwiseMax(previous[c.c]).cwiseMax(x[c.d]).cwiseMax(previous[c.d]);
    if ((hi1.array() < lo2.array() - radius_).any() || (lo1.array() > hi2.array() + radius_).any()) {
      keep[k] = 0;
      continue;
    }
    const EdgePair now = edgePair(x[c.a], x[c.b], x[c.c], x[c.d]);
    const EdgePair before = edgePair(previous[c.a], previous[c.b], previous[c.c], previous[c.d]);
    const bool flipped = now.valid && before.valid && (now.g > 0) != (before.g > 0);
    keep[k] = std::min(now.distance, before.distance) < radius_ || flipped;
    eeSigned[k] = before.g;
    eeGap[k] = before.distance;
  }
  kept = 0;
  for (size_t k = 0; k < ee_.size(); ++k) {
    if (!keep[k]) continue;
    EdgeEdge c = ee_[k];
    c.side = sideFor(c.key, eeSigned[k], eeGap[k], !marking_ && withinStartOverlap(c.a, c.b, -1, c.c, c.d, -1, -1));
    if (marking_ && c.side == 0)
      for (int v : {c.a, c.b, c.c, c.d}) overlapped_[v] = 1;
    ee_[kept++] = c;
  }
  ee_.resize(kept);
}

std::vector<ConstraintRow> WireSeparation::contactRows(const std::vector<Vec3>& x, double reach) const {
  if (static_cast<int>(x.size()) != net_.vertexCount())
    throw WireMeshError(ErrorKind::Usage, "wire contacts: one position per net vertex is needed");
  std::vector<ConstraintRow> rows;
  const int nc = static_cast<int>(cells_.size());
  if (nc < 2 || !(reach > 0)) return rows;
  std::vector<BoundingBox> boxes(nc);
  std::vector<double> extents(nc);
  for (int k = 0; k < nc; ++k) {
    for (int v : cells_[k]) boxes[k].extend(x[v]);
    boxes[k].min.array() -= 0.5 * reach;
    boxes[k].max.array() += 0.5 * reach;
    extents[k] = (boxes[k].max - boxes[k].min).maxCoeff();
  }
  std::nth_element(extents.begin(), extents.begin() + nc / 2, extents.end());
  const double tiny = 1e-12 * delta_;
  // A vertex lies in up to four cells and an edge in two: each contact once.
  std::vector<std::uint64_t> seen;
  auto addRow = [&](std::uint64_t key, int count, const int* v, const double* coef, const Vec3& u, double d) {
    seen.push_back(key);
    ConstraintRow r;
    r.count = count;
    r.value = delta_ - d;
    for (int i = 0; i < count; ++i) {
      r.vertex[i] = v[i];
      r.grad[i] = -coef[i] * u;  // h = δ − d
    }
    rows.push_back(r);
  };
  forEachOverlappingBoxPair(boxes, extents[nc / 2], [&](int c1, int c2) {
    if (cellsShareCorner(cells_[c1], cells_[c2])) return;
    for (int pass = 0; pass < 2; ++pass) {
      const int from = pass == 0 ? c1 : c2, to = pass == 0 ? c2 : c1;
      const auto& t = cells_[to];
      for (int v : cells_[from])
        for (int half = 0; half < 2; ++half) {
          const int tri[3] = {t[0], t[1 + half], t[2 + half]};
          if (withinStartOverlap(v, v, -1, tri[0], tri[1], tri[2], -1)) continue;
          Vec3 bary;
          const Vec3 foot = closestPointOnTriangle(x[v], x[tri[0]], x[tri[1]], x[tri[2]], &bary);
          const double d = (x[v] - foot).norm();
          if (d > reach || d <= tiny) continue;
          const int vs[4] = {v, tri[0], tri[1], tri[2]};
          const double coef[4] = {1, -bary[0], -bary[1], -bary[2]};
          addRow((static_cast<std::uint64_t>(v) << 32) | static_cast<std::uint64_t>(2 * to + half), 4, vs, coef,
                 (x[v] - foot) / d, d);
        }
    }
    for (int e : cellEdges_[c1])
      for (int f : cellEdges_[c2]) {
        const auto [lo, hi] = std::minmax(e, f);
        const int vs[4] = {edges_[lo][0], edges_[lo][1], edges_[hi][0], edges_[hi][1]};
        if (withinStartOverlap(vs[0], vs[1], -1, vs[2], vs[3], -1, -1)) continue;
        double s = 0, t = 0;
        closestOnSegments(x[vs[0]], x[vs[1]], x[vs[2]], x[vs[3]], &s, &t);
        if (!(s > 0 && s < 1 && t > 0 && t < 1)) continue;  // an end: a vertex–triangle contact
        const Vec3 p = x[vs[0]] + s * (x[vs[1]] - x[vs[0]]), q = x[vs[2]] + t * (x[vs[3]] - x[vs[2]]);
        const double d = (p - q).norm();
        if (d > reach || d <= tiny) continue;
        const double coef[4] = {1 - s, s, -(1 - t), -t};
        addRow(kEdgeEdgeBit | (static_cast<std::uint64_t>(lo) << 31) | static_cast<std::uint64_t>(hi), 4, vs, coef,
               (p - q) / d, d);
      }
  });
  // Keep the first row of each key.
  std::vector<int> order(rows.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return seen[a] < seen[b]; });
  std::vector<ConstraintRow> unique;
  unique.reserve(rows.size());
  for (size_t k = 0; k < order.size(); ++k)
    if (k == 0 || seen[order[k]] != seen[order[k - 1]]) unique.push_back(rows[order[k]]);
  return unique;
}

SeparationReport WireSeparation::enforce(std::vector<Vec3>& x, const std::vector<Vec3>& previous) {
  SeparationReport report;
  double moved = 0;
  for (size_t v = 0; v < x.size(); ++v)
    if (movable_[v]) moved = std::max(moved, (x[v] - reference_[v]).squaredNorm());
  if (!active_) {
    // The first call: the list starts here, without a previous one to carry
    // sides from. Crossings `previous` has that the start did not (made
    // before the caller switched the contacts on) are free to come apart.
    active_ = true;
    // The list's start is where the constructor read the crossings (the
    // solver's first call, with contacts on from the first iteration): none
    // of them is new.
    const bool atStart = previous == reference_;
    for (const auto& [c1, c2] : atStart ? std::vector<std::pair<int, int>>{} : findSelfIntersections(net_, previous))
      if (!std::binary_search(startCrossings_.begin(), startCrossings_.end(), std::make_pair(c1, c2)))
        for (int c : {c1, c2})
          for (int v : net_.cell(c).v) exempt_[v] = 1;
    initial_ = true;
    rebuild(x, previous);
    initial_ = false;
    report.rebuilt = true;
  } else if (std::sqrt(moved) > 0.5 * (radius_ - delta_)) {
    rebuild(x, previous);
    report.rebuilt = true;
  }

  // The sides, read at the previous iterate (a new list read them already).
  // Contacts not enforced yet are looked at every 8th call: overlapping
  // sheets (a closed guide's Cauchy net) make them the most, and they only
  // need to be found once they have come δ apart.
  const bool lookAtIgnored = ++calls_ % 8 == 0;
  if (!report.rebuilt) {
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (size_t k = 0; k < vt_.size(); ++k) {
      VertexTriangle& c = vt_[k];
      if (c.side == 0 && (!lookAtIgnored || withinStartOverlap(c.v, c.v, -1, c.a, c.b, c.c, -1))) continue;
      const TrianglePlane tp = trianglePlane(previous[c.v], previous[c.a], previous[c.b], previous[c.c]);
      if (!tp.valid) continue;
      double gap = std::abs(tp.h);
      if (c.side == 0 || !tp.over) {
        Vec3 bary;
        gap = (previous[c.v] - closestPointOnTriangle(previous[c.v], previous[c.a], previous[c.b], previous[c.c], &bary)).norm();
      }
      c.side = updatedSide(c.side, tp.h, gap);
    }
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (size_t k = 0; k < ee_.size(); ++k) {
      EdgeEdge& c = ee_[k];
      if (c.side == 0 && (!lookAtIgnored || withinStartOverlap(c.a, c.b, -1, c.c, c.d, -1, -1))) continue;
      const EdgePair ep = edgePair(previous[c.a], previous[c.b], previous[c.c], previous[c.d]);
      if (ep.valid) c.side = updatedSide(c.side, ep.g, ep.distance);
    }
  }
  std::vector<int> vtActive, eeActive;
  for (int k = 0; k < static_cast<int>(vt_.size()); ++k)
    if (vt_[k].side != 0) vtActive.push_back(k);
  for (int k = 0; k < static_cast<int>(ee_.size()); ++k)
    if (ee_[k].side != 0) eeActive.push_back(k);
  report.contacts = static_cast<int>(vtActive.size() + eeActive.size());

  // Gauss–Seidel over the contacts: each correction moves the vertices along
  // the contact's normal by the least amount (inverse mass 1 or 0) that makes
  // its gap δ, but by at most δ a sweep: a contact far on the wrong side (the
  // first iterations from a start far from a Chebyshev net fold it for a
  // moment) is walked back over iterations, not thrown — one push of 2.8ℓ
  // made the 230k standard problem diverge.
  std::vector<char> pushed(vtActive.size() + eeActive.size(), 0);
  for (int sweep = 0; sweep < 4; ++sweep) {
    bool any = false;
    for (size_t k = 0; k < vtActive.size(); ++k) {
      const VertexTriangle& c = vt_[vtActive[k]];
      const double s = c.side;
      const TrianglePlane tp = trianglePlane(x[c.v], x[c.a], x[c.b], x[c.c]);
      if (!tp.valid || !tp.over || s * tp.h >= delta_) continue;
      const int tv[3] = {c.a, c.b, c.c};
      const double wv = movable_[c.v];
      double wsum = wv;
      for (int i = 0; i < 3; ++i) wsum += movable_[tv[i]] * tp.beta[i] * tp.beta[i];
      if (wsum <= 0) continue;
      const double step = std::min(delta_ - s * tp.h, kMaxPush * delta_) / wsum;
      x[c.v] += (wv * step * s) * tp.n;
      for (int i = 0; i < 3; ++i) x[tv[i]] -= (movable_[tv[i]] * tp.beta[i] * step * s) * tp.n;
      report.maxPush = std::max(report.maxPush, step);
      pushed[k] = 1;
      any = true;
    }
    for (size_t k = 0; k < eeActive.size(); ++k) {
      const EdgeEdge& c = ee_[eeActive[k]];
      const double s = c.side;
      const EdgePair ep = edgePair(x[c.a], x[c.b], x[c.c], x[c.d]);
      if (!ep.valid || !ep.interior || s * ep.g >= delta_) continue;
      const int v[4] = {c.a, c.b, c.c, c.d};
      const double coef[4] = {1 - ep.s, ep.s, -(1 - ep.t), -ep.t};
      double wsum = 0;
      for (int i = 0; i < 4; ++i) wsum += movable_[v[i]] * coef[i] * coef[i];
      if (wsum <= 0) continue;
      const double step = std::min(delta_ - s * ep.g, kMaxPush * delta_) / wsum;
      for (int i = 0; i < 4; ++i) x[v[i]] += (movable_[v[i]] * coef[i] * step * s) * ep.n;
      report.maxPush = std::max(report.maxPush, step);
      pushed[vtActive.size() + k] = 1;
      any = true;
    }
    if (!any) break;
  }
  for (char p : pushed) report.pushed += p;
  return report;
}

}  // namespace wm
