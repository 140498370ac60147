#include "analysis/hazzidakis.h"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

#include "analysis/curvature_budget.h"
#include "core/error.h"
#include "core/param_index.h"
#include "spatial/guide_bvh.h"

namespace wm {
namespace {

// Interior angle at corner k of cell c: between the edges to its neighbours
// k − 1 and k + 1 in the corner order.
double cornerAngle(const ChebyshevNet& net, const NetCell& cell, int k) {
  const Vec3 p = net.position(cell.v[k]);
  return angleBetween(net.position(cell.v[(k + 1) % 4]) - p, net.position(cell.v[(k + 3) % 4]) - p);
}

// The live cells of a rectangle by parameter coordinates; throws when one is
// missing or cut.
std::map<std::pair<int, int>, int> rectangleCells(const ChebyshevNet& net, const ParamRect& r) {
  if (r.width() < 1 || r.height() < 1)
    throw WireMeshError(ErrorKind::Usage, "hazzidakis: the rectangle [" + std::to_string(r.i0) + ", " + std::to_string(r.i1) +
                                              ") × [" + std::to_string(r.j0) + ", " + std::to_string(r.j1) + ") has no cells");
  std::map<std::pair<int, int>, int> cells;
  for (int c = 0; c < net.cellCount(); ++c) {
    const NetCell& cell = net.cell(c);
    if (cell.i >= r.i0 && cell.i < r.i1 && cell.j >= r.j0 && cell.j < r.j1 && cell.live) cells[{cell.i, cell.j}] = c;
  }
  for (int i = r.i0; i < r.i1; ++i)
    for (int j = r.j0; j < r.j1; ++j)
      if (!cells.count({i, j}))
        throw WireMeshError(ErrorKind::Usage, "hazzidakis: cell (" + std::to_string(i) + ", " + std::to_string(j) +
                                                  ") of the rectangle is missing or cut; choose a rectangle of live cells");
  return cells;
}

// Σ interior K_v and the identity's pieces, from the cells of a rectangle.
struct IdentityParts {
  double netCurvature = 0, hazzidakis = 0, skew = 0, maxGap = 0;
  std::array<double, 4> corners{};
};

IdentityParts identityParts(const ChebyshevNet& net, const ParamRect& r, const std::map<std::pair<int, int>, int>& cells) {
  IdentityParts out;
  auto at = [&](int i, int j) -> const NetCell& { return net.cell(cells.at({i, j})); };
  auto deficit = [&](const NetCell& c) {
    double s = 0;
    for (int k = 0; k < 4; ++k) s += cornerAngle(net, c, k);
    return 2 * kPi - s;
  };
  for (const auto& [ij, c] : cells) {
    const NetCell& cell = net.cell(c);
    const double t0 = cornerAngle(net, cell, 0), t1 = cornerAngle(net, cell, 1), t2 = cornerAngle(net, cell, 2),
                 t3 = cornerAngle(net, cell, 3);
    out.maxGap = std::max({out.maxGap, std::abs(t0 - t2), std::abs(t1 - t3)});
  }
  // Interior vertices (i, j), i0 < i < i1, j0 < j < j1: the cells around.
  for (int i = r.i0 + 1; i < r.i1; ++i)
    for (int j = r.j0 + 1; j < r.j1; ++j) {
      const NetCell &sw = at(i - 1, j - 1), &se = at(i, j - 1), &ne = at(i, j), &nw = at(i - 1, j);
      out.netCurvature += 2 * kPi - cornerAngle(net, sw, 2) - cornerAngle(net, se, 3) - cornerAngle(net, ne, 0) -
                          cornerAngle(net, nw, 1);
      out.skew += 0.5 * (deficit(se) + deficit(nw));
    }
  const NetCell &cSW = at(r.i0, r.j0), &cSE = at(r.i1 - 1, r.j0), &cNE = at(r.i1 - 1, r.j1 - 1), &cNW = at(r.i0, r.j1 - 1);
  out.skew -= 0.5 * (deficit(cSE) + deficit(cNW));
  out.corners = {cornerAngle(net, cSW, 0), cornerAngle(net, cSE, 1), cornerAngle(net, cNE, 2), cornerAngle(net, cNW, 3)};
  out.hazzidakis = 2 * kPi - (out.corners[0] + out.corners[1] + out.corners[2] + out.corners[3]);
  return out;
}

std::string degrees(double rad) { return degreesText(rad, 4); }

}  // namespace

std::optional<ParamRect> liveCellBounds(const ChebyshevNet& net) {
  std::optional<ParamRect> r;
  for (const NetCell& c : net.cells()) {
    if (!c.live) continue;
    if (!r) r = ParamRect{c.i, c.j, c.i + 1, c.j + 1};
    r->i0 = std::min(r->i0, c.i), r->j0 = std::min(r->j0, c.j);
    r->i1 = std::max(r->i1, c.i + 1), r->j1 = std::max(r->j1, c.j + 1);
  }
  return r;
}

std::vector<int> nearestCells(const ChebyshevNet& net, const GuideSurface& guide) {
  const double ell = net.edgeLength();
  // Live cells hashed by centroid on a grid of 2ℓ.
  const double h = 2 * ell;
  // Clamped before the cast (a far or NaN point must not overflow it).
  auto cell = [h](double x) { return static_cast<long long>(std::clamp(std::floor(x / h), -1e15, 1e15)); };
  auto key = [&](const Vec3& p) {
    return std::array<long long, 3>{cell(std::isnan(p.x()) ? 0 : p.x()), cell(std::isnan(p.y()) ? 0 : p.y()),
                                    cell(std::isnan(p.z()) ? 0 : p.z())};
  };
  struct KeyHash {
    size_t operator()(const std::array<long long, 3>& k) const {
      // Unsigned: the products wrap instead of overflowing.
      return static_cast<size_t>(static_cast<unsigned long long>(k[0]) * 73856093ULL ^
                                 static_cast<unsigned long long>(k[1]) * 19349663ULL ^
                                 static_cast<unsigned long long>(k[2]) * 83492791ULL);
    }
  };
  std::unordered_map<std::array<long long, 3>, std::vector<int>, KeyHash> grid;
  for (int c = 0; c < net.cellCount(); ++c) {
    if (!net.cell(c).live) continue;
    Vec3 centre = Vec3::Zero();
    for (int v : net.cell(c).v) centre += 0.25 * net.position(v);
    grid[key(centre)].push_back(c);
  }
  std::vector<int> nearest(guide.vertexCount(), -1);
#pragma omp parallel for schedule(dynamic, 256)
  for (int g = 0; g < guide.vertexCount(); ++g) {
    const Vec3 q = guide.position(g);
    const auto k = key(q);
    double best = ell;
    int bestCell = -1;
    Vec3 bestOffset = Vec3::Zero(), bestNormal = Vec3::Zero();
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid.end()) continue;
          for (int c : it->second) {
            const auto& v = net.cell(c).v;
            for (const auto& tri : {std::array<int, 3>{v[0], v[1], v[2]}, std::array<int, 3>{v[0], v[2], v[3]}}) {
              Vec3 bary;
              const Vec3 a = net.position(tri[0]), b = net.position(tri[1]), cc = net.position(tri[2]);
              const Vec3 offset = q - closestPointOnTriangle(q, a, b, cc, &bary);
              if (offset.norm() < best) {
                best = offset.norm(), bestCell = c, bestOffset = offset;
                bestNormal = (b - a).cross(cc - a).normalized();
              }
            }
          }
        }
    // A vertex beyond the net's edge is nearest to a boundary edge, with an
    // offset along the surface; one under the net is offset along the normal.
    if (bestCell >= 0 && (bestOffset - bestOffset.dot(bestNormal) * bestNormal).norm() > 0.1 * ell) bestCell = -1;
    nearest[g] = bestCell;
  }
  return nearest;
}

HazzidakisCheck checkHazzidakis(const ChebyshevNet& net, const ParamRect& rect, double shearLimit, const GuideSurface* guide,
                                const VertexCurvature* guideCurvature, const std::vector<int>* nearestGiven,
                                const GuideBvh* bvhGiven) {
  const auto cells = rectangleCells(net, rect);
  const IdentityParts parts = identityParts(net, rect, cells);
  HazzidakisCheck h;
  h.rect = rect;
  h.cornerAngles = parts.corners;
  h.hazzidakis = parts.hazzidakis;
  h.netCurvature = parts.netCurvature;
  h.skewTerm = parts.skew;
  h.identityResidual = parts.netCurvature - (parts.hazzidakis + parts.skew);
  h.maxOppositeAngleGap = parts.maxGap;
  h.shearLimit = shearLimit;
  for (const auto& [ij, c] : cells)
    for (double gamma : net.cornerShear(c)) h.blockMaxShear = std::max(h.blockMaxShear, std::abs(gamma));
  {
    auto weight = [](int k, int k0, int k1) { return k1 - k0 == 1 ? 0.0 : (k == k0 || k == k1 - 1 ? 0.5 : 1.0); };
    ChebyshevNet block = net;  // the selected block alone, for its covered ∫K
    for (int c = 0; c < block.cellCount(); ++c) block.setCellLive(c, false);
    for (const auto& [ij, c] : cells) {
      const NetCell& cell = net.cell(c);
      const Vec3 p0 = net.position(cell.v[0]), p1 = net.position(cell.v[1]), p2 = net.position(cell.v[2]),
                 p3 = net.position(cell.v[3]);
      const double a = 0.5 * ((p1 - p0).cross(p2 - p0).norm() + (p2 - p0).cross(p3 - p0).norm());
      h.blockArea += a;
      h.dualArea += weight(cell.i, rect.i0, rect.i1) * weight(cell.j, rect.j0, rect.j1) * a;
      block.setCellLive(c, true);
    }
    std::optional<GuideBvh> ownBvh;
    if (guide && !bvhGiven) ownBvh.emplace(*guide);
    const GuideBvh* bvh = bvhGiven ? bvhGiven : ownBvh ? &*ownBvh : nullptr;
    h.blockNetCurvature = netCurvature(block, guide ? guideNormalField(*guide, *bvh) : SurfaceNormal{}).covered;
  }
  if (guide) {
    std::optional<VertexCurvature> ownCurvature;
    if (!guideCurvature) ownCurvature = vertexCurvature(*guide);
    const VertexCurvature& k = guideCurvature ? *guideCurvature : *ownCurvature;
    std::vector<int> ownNearest;
    if (!nearestGiven) ownNearest = nearestCells(net, *guide);
    const std::vector<int>& nearest = nearestGiven ? *nearestGiven : ownNearest;
    // The dual rectangle runs between the corner cells' centres: along each
    // direction the first and last cells count half (a one-cell-wide side, nothing).
    auto weight = [](int k, int k0, int k1) { return k1 - k0 == 1 ? 0.0 : (k == k0 || k == k1 - 1 ? 0.5 : 1.0); };
    double dual = 0, cellsSum = 0;
    for (int g = 0; g < guide->vertexCount(); ++g) {
      if (nearest[g] < 0 || k.onBoundary[g]) continue;
      const NetCell& c = net.cell(nearest[g]);
      if (c.i < rect.i0 || c.i >= rect.i1 || c.j < rect.j0 || c.j >= rect.j1) continue;
      ++h.guideVertices;
      cellsSum += k.angleDefect[g];
      dual += weight(c.i, rect.i0, rect.i1) * weight(c.j, rect.j0, rect.j1) * k.angleDefect[g];
    }
    h.guideCurvatureDual = dual;
    h.guideCurvatureCells = cellsSum;
    h.guideResidual = dual - h.hazzidakis;
  }
  // Without a guide the block's own value has only 3D boundary angles, first
  // order in ℓ and poor on coarse nets (docs/analysis.md); Eq. 2's dual
  // rectangle is then the better-measured region, and the verdict says so.
  h.curvatureUsed = h.guideCurvatureCells ? *h.guideCurvatureCells : h.hazzidakis;
  const double K = std::abs(h.curvatureUsed);
  h.realizable = K < 2 * kPi;
  h.realizableWithinShearLimit = K <= 4 * shearLimit;
  std::ostringstream v;
  if (h.guideCurvatureCells)
    v << "over the selected " << rect.width() << " × " << rect.height() << " cells, |∫K| = " << degrees(K)
      << " (the guide's under them): ";
  else
    v << "over the dual rectangle of the selected " << rect.width() << " × " << rect.height() << " cells, |∫K| = " << degrees(K)
      << " (2π − Σα; no guide to measure the block itself): ";
  if (!h.realizable)
    v << "no net whose boundary runs along these parameter lines can cover it (Hazzidakis: |∫K| < 360° is needed)";
  else if (!h.realizableWithinShearLimit)
    v << "a net with these parameter-line boundaries can exist, but not within the shear limit (it needs corner angles "
         "beyond γmax: |∫K| ≤ 4γmax = "
      << degrees(4 * shearLimit) << ")";
  else
    v << "a net with these parameter-line boundaries can exist within the shear limit (|∫K| ≤ 4γmax = " << degrees(4 * shearLimit)
      << ", " << static_cast<int>(std::round(100 * K / (4 * shearLimit))) << "% of that budget)";
  // The net itself may meet γmax over a block the verdict calls over it:
  // the corner angles bound only the dual rectangle (the discrete identity),
  // and the half-cell strip between it and the block holds the difference.
  constexpr double kShearToleranceDeg = 0.1;  // the optimizer's default shear tolerance
  h.contradictedByTheNet = !h.realizableWithinShearLimit && h.guideCurvatureCells &&
                           h.blockMaxShear <= shearLimit + kShearToleranceDeg * kPi / 180;
  if (h.contradictedByTheNet) {
    v << "; yet this net covers the block with every corner within γmax (max |γ| " << degrees(h.blockMaxShear)
      << "), and over the dual rectangle its corner angles measure, 2π − Σα = " << degrees(std::abs(h.hazzidakis));
    if (h.guideCurvatureDual) v << " (the guide's " << degrees(std::abs(*h.guideCurvatureDual)) << ")";
    v << ": the block is at the budget to within the half-cell strip between the two regions, which shrinks with ℓ";
  }
  h.verdict = v.str();
  return h;
}

ParameterDomainCorners parameterDomainCorners(const ChebyshevNet& net) {
  std::unordered_map<std::uint64_t, int> c;  // c(v) by the lattice vertex's paramKey
  long long live = 0;
  // Corner k's sign in γ_uv's telescoping sum: + at corners 0 and 2, − at 1 and 3.
  static const int sign[4] = {+1, -1, +1, -1};
  for (const NetCell& cell : net.cells()) {
    if (!cell.live) continue;
    ++live;
    for (int k = 0; k < 4; ++k) c[paramKey(net.canonicalParams(cell.i + kCornerDi[k], cell.j + kCornerDj[k]))] += sign[k];
  }
  ParameterDomainCorners out;
  for (const auto& [v, n] : c) out.corners += std::abs(n);
  if (net.topology() == NetTopology::Disk && live > 0) {
    const ParamRect b = *liveCellBounds(net);
    if (live == static_cast<long long>(b.width()) * b.height()) {
      try {
        rectangleCells(net, b);  // every slot live: with the count, each exactly once
        out.rectangle = true;
      } catch (const WireMeshError&) {
      }
    }
  }
  return out;
}

std::optional<ParamRect> defaultCheckRectangle(const ChebyshevNet& net) {
  const auto bounds = liveCellBounds(net);
  if (!bounds) return std::nullopt;
  long long live = 0;
  const NetCell* seed = nullptr;
  auto distance = [](const NetCell& c) { return std::abs(static_cast<long long>(c.i)) + std::abs(static_cast<long long>(c.j)); };
  for (const NetCell& c : net.cells()) {
    if (!c.live) continue;
    ++live;
    if (!seed || distance(c) < distance(*seed)) seed = &c;
  }
  // Overlapping cells count twice, so a full count alone does not prove every
  // slot is live: the check itself decides.
  if (live >= static_cast<long long>(bounds->width()) * bounds->height()) {
    try {
      rectangleCells(net, *bounds);
      return bounds;
    } catch (const WireMeshError&) {
    }
  }
  // No budget: only liveness stops the growth.
  return largestRealizableRectangle(net, seed->i, seed->j, std::numeric_limits<double>::infinity());
}

std::optional<ParamRect> largestRealizableRectangle(const ChebyshevNet& net, int i, int j, double shearLimit) {
  const auto bounds = liveCellBounds(net);
  if (!bounds) return std::nullopt;
  // A summed-area table of the live cells over the live cells' bounds, so
  // each candidate costs O(1) instead of a pass over the net (last cell wins
  // on overlaps); the candidate's 2π − Σα reads its four corner cells.
  const int I0 = bounds->i0, J0 = bounds->j0, W = bounds->width(), H = bounds->height();
  std::vector<int> cellAt(static_cast<size_t>(W) * H, -1);
  for (int c = 0; c < net.cellCount(); ++c)
    if (net.cell(c).live) cellAt[static_cast<size_t>(net.cell(c).j - J0) * W + (net.cell(c).i - I0)] = c;
  auto cellOf = [&](int ci, int cj) { return cellAt[static_cast<size_t>(cj - J0) * W + (ci - I0)]; };
  std::vector<double> liveSum(static_cast<size_t>(W + 1) * (H + 1), 0);
  auto at = [&](std::vector<double>& s, int a, int b) -> double& { return s[static_cast<size_t>(b) * (W + 1) + a]; };
  for (int b = 0; b < H; ++b)
    for (int a = 0; a < W; ++a)
      at(liveSum, a + 1, b + 1) = (cellOf(I0 + a, J0 + b) >= 0) + at(liveSum, a, b + 1) + at(liveSum, a + 1, b) - at(liveSum, a, b);
  auto box = [&](std::vector<double>& s, int a0, int b0, int a1, int b1) {  // Σ over [a0, a1) × [b0, b1)
    return at(s, a1, b1) - at(s, a0, b1) - at(s, a1, b0) + at(s, a0, b0);
  };
  auto fits = [&](const ParamRect& r) {
    if (r.i0 < I0 || r.j0 < J0 || r.i1 > I0 + W || r.j1 > J0 + H || r.width() < 1 || r.height() < 1) return false;
    const int a0 = r.i0 - I0, b0 = r.j0 - J0, a1 = r.i1 - I0, b1 = r.j1 - J0;
    if (box(liveSum, a0, b0, a1, b1) != static_cast<double>(r.width()) * r.height()) return false;
    const double K = 2 * kPi - cornerAngle(net, net.cell(cellOf(r.i0, r.j0)), 0) -
                     cornerAngle(net, net.cell(cellOf(r.i1 - 1, r.j0)), 1) -
                     cornerAngle(net, net.cell(cellOf(r.i1 - 1, r.j1 - 1)), 2) -
                     cornerAngle(net, net.cell(cellOf(r.i0, r.j1 - 1)), 3);
    return std::abs(K) <= 4 * shearLimit;
  };
  ParamRect r{i, j, i + 1, j + 1};
  if (!fits(r)) return std::nullopt;
  // Grow one side at a time while the rectangle stays live and within budget:
  // of the sides that can grow, the one giving the larger area, ties going to
  // the squarer rectangle (so the scan does not run off along one wire).
  for (;;) {
    const ParamRect options[4] = {{r.i0 - 1, r.j0, r.i1, r.j1}, {r.i0, r.j0 - 1, r.i1, r.j1}, {r.i0, r.j0, r.i1 + 1, r.j1},
                                  {r.i0, r.j0, r.i1, r.j1 + 1}};
    const ParamRect* best = nullptr;
    auto better = [](const ParamRect& a, const ParamRect& b) {
      const int areaA = a.width() * a.height(), areaB = b.width() * b.height();
      if (areaA != areaB) return areaA > areaB;
      return std::abs(a.width() - a.height()) < std::abs(b.width() - b.height());
    };
    for (const ParamRect& o : options)
      if ((!best || better(o, *best)) && fits(o)) best = &o;
    if (!best) break;
    r = *best;
  }
  return r;
}

}  // namespace wm
