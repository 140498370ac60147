#include "solvers/problem/net_coarsening.h"

#include <unordered_map>

#include "core/param_index.h"

namespace wm {
namespace {

// Whether a − p is even, for negative coordinates too.
bool sameParity(int a, int p) { return ((a - p) & 1) == 0; }

}  // namespace

std::optional<CoarseNet> coarsenNet(const ChebyshevNet& fine, int minCells) {
  if (fine.topology() != NetTopology::Disk) return std::nullopt;
  // (i, j) → live cell and → vertex; a coordinate held twice is an overlap,
  // where "every other vertex" has no meaning.
  std::unordered_map<std::uint64_t, int> cellAt, vertexAt;
  cellAt.reserve(fine.cells().size());
  vertexAt.reserve(fine.vertices().size());
  static constexpr std::array<std::array<int, 2>, 4> kOffset{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  for (int c = 0; c < fine.cellCount(); ++c) {
    const NetCell& cell = fine.cell(c);
    if (!cell.live) continue;
    if (!cellAt.emplace(pairKey(cell.i, cell.j), c).second) return std::nullopt;
    for (int k = 0; k < 4; ++k) {
      const auto [it, added] = vertexAt.emplace(pairKey(cell.i + kOffset[k][0], cell.j + kOffset[k][1]), cell.v[k]);
      if (!added && it->second != cell.v[k]) return std::nullopt;
    }
  }
  auto liveCell = [&](int i, int j) { return cellAt.count(pairKey(i, j)) > 0; };
  auto blockAt = [&](int i, int j) { return liveCell(i, j) && liveCell(i + 1, j) && liveCell(i, j + 1) && liveCell(i + 1, j + 1); };

  // The parity with the most 2 × 2 blocks.
  std::array<int, 2> parity{0, 0};
  int most = -1;
  for (int pi = 0; pi < 2; ++pi)
    for (int pj = 0; pj < 2; ++pj) {
      int blocks = 0;
      for (const auto& [key, c] : cellAt) {
        const NetCell& cell = fine.cell(c);
        if (sameParity(cell.i, pi) && sameParity(cell.j, pj) && blockAt(cell.i, cell.j)) ++blocks;
      }
      if (blocks > most) most = blocks, parity = {pi, pj};
    }
  if (most < minCells) return std::nullopt;

  CoarseNet out{ChebyshevNet(2 * fine.edgeLength()), {}, parity, {}, {}, {}, {}, {}};
  // The wires of the live cells, as steps: v0–v1 and v3–v2 along i, v0–v3
  // and v1–v2 along j (chebyshev_net.h's corner order).
  out.wireSteps.assign(fine.vertices().size(), {-1, -1, -1, -1});
  for (const auto& [key, c] : cellAt) {
    const auto& v = fine.cell(c).v;
    for (const auto& [a, b] : {std::pair{v[0], v[1]}, std::pair{v[3], v[2]}}) out.wireSteps[a][0] = b, out.wireSteps[b][1] = a;
    for (const auto& [a, b] : {std::pair{v[0], v[3]}, std::pair{v[1], v[2]}}) out.wireSteps[a][2] = b, out.wireSteps[b][3] = a;
  }
  std::vector<int> coarseOf(fine.vertices().size(), -1);
  auto coarseVertex = [&](int i, int j) {
    const int f = vertexAt.at(pairKey(i, j));
    if (coarseOf[f] < 0) {
      coarseOf[f] = out.net.addVertex(fine.position(f), (i - parity[0]) / 2, (j - parity[1]) / 2);
      out.fineOf.push_back(f);
    }
    return coarseOf[f];
  };
  // Cells in the fine net's order, so the coarse net does not depend on the
  // hash map's.
  for (int c = 0; c < fine.cellCount(); ++c) {
    const NetCell& cell = fine.cell(c);
    if (!cell.live || !sameParity(cell.i, parity[0]) || !sameParity(cell.j, parity[1]) || !blockAt(cell.i, cell.j))
      continue;
    const int i = cell.i, j = cell.j;
    const std::array<int, 4> corners{coarseVertex(i, j), coarseVertex(i + 2, j), coarseVertex(i + 2, j + 2),
                                     coarseVertex(i, j + 2)};
    out.net.addCell(corners, (i - parity[0]) / 2, (j - parity[1]) / 2);
  }

  // The interpolation of each fine vertex, the tensor product of one
  // stencil per direction. Along a wire, a fine vertex at a coarse one is
  // that vertex; one between two is their midpoint by the four-point rule
  // (−1, 9, 9, −1)/16 (Dyn, Levin and Gregory), which reproduces cubics: the
  // plain midpoint would put the whole turning of the wire into the coarse
  // vertices and double the fairness term of the start it gives. Near the
  // edge of the blocks the midpoint is the two-point one; a vertex whose
  // coarse vertices are not all there is left to the fill, which continues
  // the moved wires (weights renormalized over the coarse vertices present
  // would move it as its neighbour moves and keep the start's edges).
  auto coarseAt = [&](int i, int j) {
    const auto it = vertexAt.find(pairKey(i, j));
    return it == vertexAt.end() ? -1 : coarseOf[it->second];
  };
  struct Tap {
    int offset;
    double weight;
  };
  static const std::vector<Tap> kAt{{0, 1.0}}, kTwoPoint{{0, 0.5}, {2, 0.5}},
      kFourPoint{{-2, -1.0 / 16}, {0, 9.0 / 16}, {2, 9.0 / 16}, {4, -1.0 / 16}};
  std::vector<std::vector<std::pair<int, double>>> rows(fine.vertices().size()), linearRows(fine.vertices().size());
  for (const auto& [key, f] : vertexAt) {
    const int i = static_cast<int>(key >> 32), j = static_cast<int>(static_cast<std::uint32_t>(key));
    const int a = sameParity(i, parity[0]) ? 0 : 1, b = sameParity(j, parity[1]) ? 0 : 1;
    const int i0 = i - a, j0 = j - b;
    // All taps of the tensor product present, or nothing.
    auto tryStencils = [&](const std::vector<Tap>& si, const std::vector<Tap>& sj, std::vector<std::pair<int, double>>& row) {
      std::vector<std::pair<int, double>> taps;
      for (const Tap& ti : si)
        for (const Tap& tj : sj) {
          const int c = coarseAt(i0 + ti.offset, j0 + tj.offset);
          if (c < 0) return false;
          taps.emplace_back(c, ti.weight * tj.weight);
        }
      row = std::move(taps);
      return true;
    };
    const std::vector<Tap>& ci = a ? kFourPoint : kAt;
    const std::vector<Tap>& cj = b ? kFourPoint : kAt;
    const std::vector<Tap>& li = a ? kTwoPoint : kAt;
    const std::vector<Tap>& lj = b ? kTwoPoint : kAt;
    if (!tryStencils(li, lj, linearRows[f])) continue;
    if (!tryStencils(ci, cj, rows[f]) && !tryStencils(ci, lj, rows[f]) && !tryStencils(li, cj, rows[f])) rows[f] = linearRows[f];
  }
  auto flatten = [](const std::vector<std::vector<std::pair<int, double>>>& in, std::vector<int>& offsets,
                    std::vector<std::pair<int, double>>& taps) {
    offsets.assign(in.size() + 1, 0);
    for (size_t f = 0; f < in.size(); ++f) offsets[f + 1] = offsets[f] + static_cast<int>(in[f].size());
    taps.reserve(offsets.back());
    for (const auto& r : in)
      for (const auto& t : r) taps.push_back(t);
  };
  flatten(rows, out.offsets, out.taps);
  flatten(linearRows, out.linearOffsets, out.linearTaps);
  return out;
}

std::vector<Vec3> prolongPositions(const CoarseNet& coarse, const std::vector<Vec3>& fineStart,
                                   const std::vector<Vec3>& coarseResult, const std::vector<char>& keep,
                                   std::vector<char>* filled) {
  const size_t n = fineStart.size();
  std::vector<Vec3> x = fineStart;
  std::vector<char> known(n, 0);
  for (size_t f = 0; f < n; ++f) {
    if (!keep.empty() && keep[f]) {
      known[f] = 1;
      continue;
    }
    if (coarse.offsets[f] == coarse.offsets[f + 1]) continue;
    Vec3 smooth = Vec3::Zero(), linear = Vec3::Zero();
    for (int k = coarse.offsets[f]; k < coarse.offsets[f + 1]; ++k)
      smooth += coarse.taps[k].second * coarseResult[coarse.taps[k].first];
    for (int k = coarse.linearOffsets[f]; k < coarse.linearOffsets[f + 1]; ++k)
      linear += coarse.linearTaps[k].second * coarseResult[coarse.linearTaps[k].first];
    // The four-point rule assumes a smooth wire: its correction to the
    // midpoint is the coarse chord's sagitta, ℓ_c/16 where the wire turns
    // 30° per coarse edge. Where the coarse net zig-zags (a wire longer
    // than the room pinned ends leave it) the rule overshoots (a test start
    // came back 282% off); the midpoint halves each coarse edge exactly.
    x[f] = (smooth - linear).norm() <= coarse.net.edgeLength() / 8 ? smooth : linear;
    known[f] = 1;
  }
  // The rest (strips the blocks do not cover) continue the wires they sit
  // on: x_f = 2x_g − x_h for known g, h one and two steps along a wire, so
  // the strip gets edges of the moved net's length rather than keeping the
  // start's (where the start is no net, those are far from ℓ); a vertex with
  // no such wire moves as its known neighbours did. One ring at a time, each
  // the unknown wire neighbours of the one before.
  const auto& steps = coarse.wireSteps;
  std::vector<int> ring, next;
  std::vector<char> queued(n, 0);
  auto enqueueNeighbours = [&](int f, std::vector<int>& into) {
    for (int g : steps[f])
      if (g >= 0 && !known[g] && !queued[g]) queued[g] = 1, into.push_back(g);
  };
  for (size_t f = 0; f < n; ++f)
    if (known[f]) enqueueNeighbours(static_cast<int>(f), ring);
  std::vector<Vec3> ringX;
  while (!ring.empty()) {
    ringX.assign(ring.size(), Vec3::Zero());
    for (size_t r = 0; r < ring.size(); ++r) {
      const int f = ring[r];
      Vec3 sum = Vec3::Zero();
      int count = 0;
      for (int d = 0; d < 4; ++d) {
        const int g = steps[f][d], h = g >= 0 ? steps[g][d] : -1;
        if (g < 0 || h < 0 || !known[g] || !known[h]) continue;
        sum += 2 * x[g] - x[h];
        ++count;
      }
      if (count == 0)
        for (int g : steps[f])
          if (g >= 0 && known[g]) sum += fineStart[f] + (x[g] - fineStart[g]), ++count;
      ringX[r] = sum / count;
    }
    for (size_t r = 0; r < ring.size(); ++r) x[ring[r]] = ringX[r], known[ring[r]] = 2;
    next.clear();
    for (int f : ring) enqueueNeighbours(f, next);
    ring.swap(next);
  }
  if (filled) {
    filled->assign(n, 0);
    for (size_t f = 0; f < n; ++f) (*filled)[f] = known[f] == 2;
  }
  return x;
}

}  // namespace wm
