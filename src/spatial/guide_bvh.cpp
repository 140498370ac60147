#include "spatial/guide_bvh.h"

#include <algorithm>
#include <exception>
#include <memory>
#include <numeric>

#include "core/guide_surface.h"

namespace wm {
namespace {

constexpr int kLeafSize = 8;

double boxDistanceSquared(const Vec3& q, const Vec3& lo, const Vec3& hi) {
  const Vec3 d = (lo - q).cwiseMax(q - hi).cwiseMax(0.0);
  return d.squaredNorm();
}

// Slab test; returns entry t or +inf.
double rayBox(const Vec3& o, const Vec3& invDir, const Vec3& lo, const Vec3& hi, double tMax) {
  double t0 = 0, t1 = tMax;
  for (int k = 0; k < 3; ++k) {
    double a = (lo[k] - o[k]) * invDir[k], b = (hi[k] - o[k]) * invDir[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

}  // namespace

// Region-based closest point (Ericson, Real-Time Collision Detection §5.1.5):
// classify q against the triangle's vertex, edge and face regions.
Vec3 closestPointOnTriangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, Vec3* bary) {
  const Vec3 ab = b - a, ac = c - a, ap = q - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) {
    *bary = Vec3(1, 0, 0);
    return a;
  }
  const Vec3 bp = q - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) {
    *bary = Vec3(0, 1, 0);
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    *bary = Vec3(1 - v, v, 0);
    return a + v * ab;
  }
  const Vec3 cp = q - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) {
    *bary = Vec3(0, 0, 1);
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    *bary = Vec3(1 - w, 0, w);
    return a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    *bary = Vec3(0, 1 - w, w);
    return b + w * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  *bary = Vec3(1 - v - w, v, w);
  return a + v * ab + w * ac;
}

// The build reorders the triangles in place: each node takes one pass for
// its box, one for the bins of all three axes and one for a stable partition
// (the right side through a scratch buffer), with no allocation per node.
// A triangle's box and centroid are made from its corners when needed:
// stored, they were 16 MB of fresh memory at 100k faces, and on the virtual
// machines of docs/performance.md a fresh page costs ~8 µs. The splits and
// the leaf order are those of the earlier build, which copied each node's
// triangles and centroids (the same tree, checked on every shipped guide):
// 48 ms instead of 64 for a 99k-face sphere (bench_spatial), most of it
// fresh pages.
namespace {
inline Vec3 centroidOf(const Vec3& a, const Vec3& b, const Vec3& c) { return (a + b + c) / 3.0; }
}  // namespace

GuideBvh::GuideBvh(const GuideSurface& guide) {
  const int n = guide.faceCount();
  tris_.resize(n);
  for (int f = 0; f < n; ++f) {
    const auto t = guide.faceVertices(f);
    tris_[f] = Tri{guide.position(t[0]), guide.position(t[1]), guide.position(t[2]), f};
  }
  nodes_.reserve(std::max(1, 2 * n / kLeafSize + 1));
  nodes_.push_back({});
  // Default-initialized, so that only the pages a partition writes are
  // touched (std::vector would zero all of them). Indexed like tris_, so
  // that subtrees over disjoint ranges may use it at once.
  const std::unique_ptr<Tri[]> scratch(new Tri[std::max(1, n)]);
  const int mid = n > 0 ? splitNode(0, 0, n, scratch.get(), 0, nodes_) : -1;
  if (mid >= 0) {
    // The root's two subtrees on two threads from kParallelBuildFaces on:
    // the right one into its own nodes, appended afterwards in the order the
    // serial build gives them (the same tree, the same layout).
    const int left = appendChildren(0, nodes_);
    std::vector<Node> right(1);
    const bool parallel = n >= kParallelBuildFaces;
    // An exception may not leave an OpenMP region (std::terminate): a guide
    // too large for memory must end in bad_alloc for the caller, not a crash.
    std::exception_ptr failed[2];
#pragma omp parallel sections num_threads(2) if (parallel)
    {
#pragma omp section
      try {
        build(left, 0, mid, scratch.get(), 1, nodes_);
      } catch (...) {
        failed[0] = std::current_exception();
      }
#pragma omp section
      try {
        build(0, mid, n, scratch.get(), 1, right);
      } catch (...) {
        failed[1] = std::current_exception();
      }
    }
    for (const std::exception_ptr& e : failed)
      if (e) std::rethrow_exception(e);
    const int offset = static_cast<int>(nodes_.size()) - 1;  // right[i], i ≥ 1, goes to offset + i
    for (Node& node : right)
      if (node.count == 0) node.first += offset;
    nodes_[left + 1] = right[0];
    nodes_.insert(nodes_.end(), right.begin() + 1, right.end());
  }
  slotOfFace_.assign(n, -1);
  for (int k = 0; k < n; ++k) slotOfFace_[tris_[k].face] = k;
}

int GuideBvh::appendChildren(int self, std::vector<Node>& nodes) {
  const int left = static_cast<int>(nodes.size());
  nodes.push_back({});
  nodes.push_back({});
  nodes[self].first = left;
  nodes[self].count = 0;
  return left;
}

void GuideBvh::build(int self, int begin, int end, Tri* scratch, int depth, std::vector<Node>& nodes) {
  const int mid = splitNode(self, begin, end, scratch, depth, nodes);
  if (mid < 0) return;
  const int left = appendChildren(self, nodes);
  build(left, begin, mid, scratch, depth + 1, nodes);
  build(left + 1, mid, end, scratch, depth + 1, nodes);
}

int GuideBvh::splitNode(int self, int begin, int end, Tri* scratch, int depth, std::vector<Node>& nodes) {
  BoundingBox box, cbox;
  for (int k = begin; k < end; ++k) {
    const Tri& t = tris_[k];
    box.min = box.min.cwiseMin(t.a).cwiseMin(t.b).cwiseMin(t.c);
    box.max = box.max.cwiseMax(t.a).cwiseMax(t.b).cwiseMax(t.c);
    cbox.extend(centroidOf(t.a, t.b, t.c));
  }
  nodes[self].lo = box.min;
  nodes[self].hi = box.max;
  if (end - begin <= kLeafSize || depth > 60) {
    nodes[self].first = begin;
    nodes[self].count = end - begin;
    return -1;
  }
  // Binned surface-area heuristic: of 16 candidate planes per axis, split
  // where (area × count) summed over both sides is least. It keeps boxes
  // tight around thin or uneven triangles (the poles of a UV sphere), which
  // is what closest-point pruning lives on. Falls back to the median.
  constexpr int kBins = 16;
  auto area = [](const BoundingBox& bb) {
    if (bb.empty()) return 0.0;
    const Vec3 e = bb.size();
    return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
  };
  const Vec3 ext = cbox.size();
  BoundingBox binBox[3][kBins];
  int binCount[3][kBins] = {};
  for (int k = begin; k < end; ++k) {
    const Tri& t = tris_[k];
    const Vec3 lo = t.a.cwiseMin(t.b).cwiseMin(t.c), hi = t.a.cwiseMax(t.b).cwiseMax(t.c), c = centroidOf(t.a, t.b, t.c);
    for (int axis = 0; axis < 3; ++axis) {
      if (!(ext[axis] > 0)) continue;
      const int bi = std::min(kBins - 1, static_cast<int>(kBins * (c[axis] - cbox.min[axis]) / ext[axis]));
      ++binCount[axis][bi];
      binBox[axis][bi].min = binBox[axis][bi].min.cwiseMin(lo);
      binBox[axis][bi].max = binBox[axis][bi].max.cwiseMax(hi);
    }
  }
  int bestAxis = -1, bestBin = -1;
  double bestCost = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (!(ext[axis] > 0)) continue;
    double rightArea[kBins];
    int rightCount[kBins];
    BoundingBox acc;
    int cnt = 0;
    for (int bi = kBins - 1; bi > 0; --bi) {
      if (!binBox[axis][bi].empty()) {
        acc.extend(binBox[axis][bi].min);
        acc.extend(binBox[axis][bi].max);
      }
      cnt += binCount[axis][bi];
      rightArea[bi] = area(acc);
      rightCount[bi] = cnt;
    }
    acc = BoundingBox();
    cnt = 0;
    for (int bi = 0; bi < kBins - 1; ++bi) {
      if (!binBox[axis][bi].empty()) {
        acc.extend(binBox[axis][bi].min);
        acc.extend(binBox[axis][bi].max);
      }
      cnt += binCount[axis][bi];
      if (cnt == 0 || rightCount[bi + 1] == 0) continue;
      const double cost = area(acc) * cnt + rightArea[bi + 1] * rightCount[bi + 1];
      if (cost < bestCost) {
        bestCost = cost;
        bestAxis = axis;
        bestBin = bi;
      }
    }
  }
  int mid;
  if (bestAxis >= 0) {
    // Stable partition into [begin, mid) left of the plane and [mid, end):
    // the left ones move down in place, the right ones wait in `scratch`.
    const double split = cbox.min[bestAxis] + ext[bestAxis] * (bestBin + 1) / kBins;
    int l = begin, r = begin;
    for (int k = begin; k < end; ++k) {
      const Tri& t = tris_[k];
      if (centroidOf(t.a, t.b, t.c)[bestAxis] < split) tris_[l++] = t;
      else scratch[r++] = t;
    }
    std::copy(scratch + begin, scratch + r, tris_.begin() + l);
    mid = l;
  } else {
    mid = begin;
  }
  if (mid == begin || mid == end) {
    int axis = 0;
    if (ext[1] > ext[axis]) axis = 1;
    if (ext[2] > ext[axis]) axis = 2;
    mid = (begin + end) / 2;
    std::vector<int> idx(end - begin);
    std::iota(idx.begin(), idx.end(), begin);
    std::vector<double> key(end - begin);
    for (int k = begin; k < end; ++k) key[k - begin] = centroidOf(tris_[k].a, tris_[k].b, tris_[k].c)[axis];
    std::nth_element(idx.begin(), idx.begin() + (mid - begin), idx.end(),
                     [&](int x, int y) { return key[x - begin] < key[y - begin]; });
    for (int k = 0; k < end - begin; ++k) scratch[begin + k] = tris_[idx[k]];
    std::copy(scratch + begin, scratch + end, tris_.begin() + begin);
  }
  return mid;
}

SurfacePoint GuideBvh::closestPoint(const Vec3& q, double maxDistance) const {
  SurfacePoint best;
  if (tris_.empty()) return best;
  double bestSq = maxDistance * maxDistance;
  int stack[128];
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const Node& node = nodes_[stack[--sp]];
    if (boxDistanceSquared(q, node.lo, node.hi) >= bestSq) continue;
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        Vec3 bary;
        const Vec3 p = closestPointOnTriangle(q, tris_[k].a, tris_[k].b, tris_[k].c, &bary);
        const double d = (p - q).squaredNorm();
        if (d < bestSq) {
          bestSq = d;
          best.point = p;
          best.face = tris_[k].face;
          best.barycentric = bary;
        }
      }
      continue;
    }
    // Visit the nearer child first (push it last).
    const int l = node.first, r = node.first + 1;
    const double dl = boxDistanceSquared(q, nodes_[l].lo, nodes_[l].hi);
    const double dr = boxDistanceSquared(q, nodes_[r].lo, nodes_[r].hi);
    if (dl < dr) {
      if (dr < bestSq) stack[sp++] = r;
      if (dl < bestSq) stack[sp++] = l;
    } else {
      if (dl < bestSq) stack[sp++] = l;
      if (dr < bestSq) stack[sp++] = r;
    }
  }
  if (best.valid()) best.distance = std::sqrt(bestSq);
  return best;
}

SurfacePoint GuideBvh::closestPointNear(const Vec3& q, int hintFace) const {
  if (hintFace < 0 || hintFace >= static_cast<int>(slotOfFace_.size()) || !isFinite(q)) return closestPoint(q);
  const Tri& t = tris_[slotOfFace_[hintFace]];
  SurfacePoint hint;
  hint.point = closestPointOnTriangle(q, t.a, t.b, t.c, &hint.barycentric);
  hint.face = t.face;
  hint.distance = (hint.point - q).norm();
  // Strictly nearer faces only: a tie keeps the hint, so a foot on an edge
  // shared by two faces does not flip between them from one call to the next.
  const SurfacePoint nearer = closestPoint(q, hint.distance);
  return nearer.valid() && nearer.distance < hint.distance ? nearer : hint;
}

int GuideBvh::facesWithin(const Vec3& q, double radius, int* out, int capacity) const {
  if (tris_.empty() || !(radius >= 0)) return 0;
  const double r2 = radius * radius;
  int found = 0;
  int stack[128];
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const Node& node = nodes_[stack[--sp]];
    if (boxDistanceSquared(q, node.lo, node.hi) > r2) continue;
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        Vec3 bary;
        const Vec3 p = closestPointOnTriangle(q, tris_[k].a, tris_[k].b, tris_[k].c, &bary);
        if ((p - q).squaredNorm() > r2) continue;
        if (found == capacity) return -1;
        out[found++] = tris_[k].face;
      }
      continue;
    }
    stack[sp++] = node.first;
    stack[sp++] = node.first + 1;
  }
  return found;
}

SurfacePoint GuideBvh::closestPointAmong(const Vec3& q, const int* faces, int count) const {
  SurfacePoint best;
  double bestSq = std::numeric_limits<double>::infinity();
  for (int k = 0; k < count; ++k) {
    const Tri& t = tris_[slotOfFace_[faces[k]]];
    Vec3 bary;
    const Vec3 p = closestPointOnTriangle(q, t.a, t.b, t.c, &bary);
    const double d = (p - q).squaredNorm();
    if (d < bestSq) {
      bestSq = d;
      best.point = p;
      best.face = t.face;
      best.barycentric = bary;
    }
  }
  if (best.valid()) best.distance = std::sqrt(bestSq);
  return best;
}

SurfacePoint GuideBvh::raycast(const Vec3& o, const Vec3& dir, double tMax) const {
  SurfacePoint best;
  if (tris_.empty() || dir.squaredNorm() == 0) return best;
  const Vec3 inv(1.0 / dir.x(), 1.0 / dir.y(), 1.0 / dir.z());
  double bestT = tMax;
  int stack[128];
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const Node& node = nodes_[stack[--sp]];
    if (rayBox(o, inv, node.lo, node.hi, bestT) > bestT) continue;
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const auto hit = intersectLineTriangle(o, dir, tris_[k].a, tris_[k].b, tris_[k].c);
        if (!hit) continue;
        const double t = hit->t, u = hit->u, v = hit->v;
        if (t > 0 && t < bestT) {
          bestT = t;
          best.face = tris_[k].face;
          best.barycentric = Vec3(1 - u - v, u, v);
          best.point = o + t * dir;
        }
      }
      continue;
    }
    stack[sp++] = node.first;
    stack[sp++] = node.first + 1;
  }
  if (best.valid()) best.distance = bestT;
  return best;
}

}  // namespace wm
