#include "design/net_edits.h"

#include <algorithm>
#include <limits>
#include <map>
#include <sstream>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <cstdint>

#include "core/error.h"
#include "core/param_index.h"
#include "design/curve_tools.h"

namespace wm {

int cutCells(ChebyshevNet& net, const std::vector<std::array<int, 2>>& cells) {
  std::set<std::array<int, 2>> wanted;
  for (const auto& ij : cells) wanted.insert(net.canonicalParams(ij[0], ij[1]));
  int cut = 0;
  for (int c = 0; c < net.cellCount(); ++c) {
    const NetCell& cell = net.cell(c);
    if (cell.live && wanted.count(net.canonicalParams(cell.i, cell.j))) {
      net.setCellLive(c, false);
      ++cut;
    }
  }
  return cut;
}

int cutCellsById(ChebyshevNet& net, const std::vector<int>& cells) {
  for (int c : cells)
    if (c < 0 || c >= net.cellCount())
      throw WireMeshError(ErrorKind::Usage, "cut: the net has no cell " + std::to_string(c) + " (it has " + std::to_string(net.cellCount()) + ")");
  int cut = 0;
  for (int c : std::set<int>(cells.begin(), cells.end()))
    if (net.cell(c).live) {
      net.setCellLive(c, false);
      ++cut;
    }
  return cut;
}

std::vector<std::vector<int>> overlapGroups(const ChebyshevNet& net) {
  // Sorted (slot, cell) pairs; runs of one slot longer than one overlap.
  // (A std::map of vectors took 137 ms on 230k cells; this runs after every edit.)
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(net.cellCount());
  for (int c = 0; c < net.cellCount(); ++c)
    if (net.cell(c).live) keyed.emplace_back(paramKey(net.canonicalParams(net.cell(c).i, net.cell(c).j)), c);
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::vector<int>> groups;
  for (size_t a = 0; a < keyed.size();) {
    size_t b = a + 1;
    while (b < keyed.size() && keyed[b].first == keyed[a].first) ++b;
    if (b - a > 1) {
      groups.emplace_back();
      for (size_t k = a; k < b; ++k) groups.back().push_back(keyed[k].second);
    }
    a = b;
  }
  return groups;
}

std::vector<int> overlappingCells(const ChebyshevNet& net) {
  std::vector<int> out;
  for (const auto& g : overlapGroups(net)) out.insert(out.end(), g.begin(), g.end());
  std::sort(out.begin(), out.end());
  return out;
}

ChebyshevNet subdivideNet(const ChebyshevNet& net) {
  if (4LL * net.cellCount() > kMaxNetCells)
    throw WireMeshError(ErrorKind::Usage, "subdivide: " + std::to_string(net.cellCount()) + " cells would become " +
                                              std::to_string(4LL * net.cellCount()) + ", more than the " +
                                              std::to_string(kMaxNetCells) + " a net may have");
  const ChebyshevNet::Period p = net.period();
  ChebyshevNet out(net.edgeLength() / 2, net.topology(), {2 * p[0], 2 * p[1]});
  // Even vertices first, at doubled coordinates, in the same order, so vertex
  // v of the input is vertex v of the output.
  for (const NetVertex& v : net.vertices()) out.addVertex(v.position, 2 * v.i, 2 * v.j);
  std::map<std::pair<int, int>, int> midpoint;  // (a, b), a < b → new vertex
  auto mid = [&](int a, int b) {
    const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
    if (auto it = midpoint.find(key); it != midpoint.end()) return it->second;
    const NetVertex &va = net.vertex(a), &vb = net.vertex(b);
    const int id = out.addVertex(0.5 * (va.position + vb.position), va.i + vb.i, va.j + vb.j);
    midpoint.emplace(key, id);
    return id;
  };
  for (const NetCell& c : net.cells()) {
    const auto& v = c.v;  // v0 (i,j), v1 (i+1,j), v2 (i+1,j+1), v3 (i,j+1)
    const int m01 = mid(v[0], v[1]), m12 = mid(v[1], v[2]), m23 = mid(v[3], v[2]), m03 = mid(v[0], v[3]);
    Vec3 centre = Vec3::Zero();
    for (int k : v) centre += 0.25 * net.position(k);
    const int ctr = out.addVertex(centre, 2 * c.i + 1, 2 * c.j + 1);
    const int I = 2 * c.i, J = 2 * c.j;
    out.addCell({v[0], m01, ctr, m03}, I, J, c.live);
    out.addCell({m01, v[1], m12, ctr}, I + 1, J, c.live);
    out.addCell({ctr, m12, v[2], m23}, I + 1, J + 1, c.live);
    out.addCell({m03, ctr, m23, v[3]}, I, J + 1, c.live);
  }
  return out;
}

namespace {

// Vertices of live cells by canonical parameter coordinates.
VertexIndex liveVertexAt(const ChebyshevNet& net) {
  VertexIndex at;
  at.reserve(net.vertexCount());
  const std::vector<char> live = net.liveVertexMask();
  for (int v = 0; v < net.vertexCount(); ++v)
    if (live[v]) at[net.canonicalParams(net.vertex(v).i, net.vertex(v).j)] = v;
  return at;
}

// p rotated by π about the line through a and b.
Vec3 rotateAboutEdge(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 u = (b - a).normalized();
  const Vec3 foot = a + (p - a).dot(u) * u;
  return 2 * foot - p;
}

// The largest |γ| over the four corners of a cell with corner positions in cell order.
double worstShear(const std::array<Vec3, 4>& pos) {
  double worst = 0;
  for (int k = 0; k < 4; ++k) {
    const Vec3 e1 = pos[(k + 1) % 4] - pos[k], e2 = pos[(k + 3) % 4] - pos[k];
    worst = std::max(worst, std::abs(kPi / 2 - angleBetween(e1, e2)));
  }
  return worst;
}

SlotSet liveCellSlots(const ChebyshevNet& net) {
  SlotSet live;
  live.reserve(net.cellCount());
  for (const NetCell& c : net.cells())
    if (c.live) live.insert(net.canonicalParams(c.i, c.j));
  return live;
}

std::string slotText(const std::array<int, 2>& s) {
  return "(" + std::to_string(s[0]) + ", " + std::to_string(s[1]) + ")";
}

}  // namespace

std::vector<std::array<int, 2>> boundarySlots(const ChebyshevNet& net) {
  const SlotSet live = liveCellSlots(net);
  std::set<std::array<int, 2>> targets;
  for (const auto& ij : live)
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const auto s = net.canonicalParams(ij[0] + di, ij[1] + dj);
        if (!live.count(s)) targets.insert(s);
      }
  return {targets.begin(), targets.end()};
}

ReflectionResult reflectCells(ChebyshevNet& net, const std::vector<std::array<int, 2>>& targets, const ReflectionOptions& o) {
  ReflectionResult result;
  auto at = liveVertexAt(net);
  SlotSet liveCells = liveCellSlots(net);
  const double limit = o.variant == ReflectionVariant::Strict ? o.shearLimit : o.shearLimit * (1 + o.relaxFraction);
  auto refuse = [&](const std::array<int, 2>& s, const std::string& why) {
    result.refused.push_back(slotText(s) + ": " + why);
    result.refusedCells.push_back(s);
  };
  // 0: made; 1: refused; 2: not next to the net yet (retried after the others).
  auto fill = [&](const std::array<int, 2>& slot, bool last) -> int {
    const int i = slot[0], j = slot[1];
    if (liveCells.count(net.canonicalParams(i, j))) {
      refuse(slot, "already a cell");
      return 1;
    }
    // Corners in cell order: (i, j), (i+1, j), (i+1, j+1), (i, j+1).
    const std::array<std::array<int, 2>, 4> corner = {{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
    std::array<int, 4> id{-1, -1, -1, -1};
    std::array<Vec3, 4> pos;
    int known = 0;
    for (int k = 0; k < 4; ++k)
      if (auto it = at.find(net.canonicalParams(corner[k][0], corner[k][1])); it != at.end()) {
        id[k] = it->second;
        pos[k] = net.position(it->second);
        ++known;
      }
    if (known == 3) {
      const int m = static_cast<int>(std::find(id.begin(), id.end(), -1) - id.begin());
      pos[m] = pos[(m + 1) % 4] + pos[(m + 3) % 4] - pos[(m + 2) % 4];  // p1 + p2 − p
    } else if (known == 2 && ((id[0] >= 0) == (id[2] < 0))) {
      // Two adjacent corners a, b: the edge. The cell across it, by the slot
      // the edge borders on the other side.
      int ka = -1;
      for (int k = 0; k < 4; ++k)
        if (id[k] >= 0 && id[(k + 1) % 4] >= 0) ka = k;
      const int kb = (ka + 1) % 4;
      // Offset from the slot to its neighbour across edge ka–kb.
      static constexpr int kStep[4][2] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};  // edge k → direction out of the slot
      const int ni = i + kStep[ka][0], nj = j + kStep[ka][1];
      const auto c0 = net.canonicalParams(ni, nj), c1 = net.canonicalParams(ni + 1, nj), c2 = net.canonicalParams(ni + 1, nj + 1),
                 c3 = net.canonicalParams(ni, nj + 1);
      std::map<std::array<int, 2>, Vec3> across;
      for (const auto& cc : {c0, c1, c2, c3})
        if (auto it = at.find(cc); it != at.end()) across[cc] = net.position(it->second);
      if (across.size() != 4 || !liveCells.count(net.canonicalParams(ni, nj))) {
        refuse(slot, "no live cell across the edge to reflect");
        return 1;
      }
      // The far corner of the neighbour next to a (resp. b): one step further out.
      auto farOf = [&](int k) {
        const auto& ck = corner[k];
        return across.at(net.canonicalParams(ck[0] + kStep[ka][0], ck[1] + kStep[ka][1]));
      };
      const int kc = (kb + 1) % 4, kd = (ka + 3) % 4;  // the missing corners next to b and to a
      pos[kc] = rotateAboutEdge(farOf(kb), pos[ka], pos[kb]);
      pos[kd] = rotateAboutEdge(farOf(ka), pos[ka], pos[kb]);
    } else if (known == 4) {
      // A hole whose four corners are all there (a cut interior cell): the
      // cell is made again when they still form a rhombus of side ℓ (below).
    } else {
      if (known < 2 && !last) return 2;
      refuse(slot, "not next to the net");
      return 1;
    }
    // Every side ℓ. Corners that exist need not be ℓ apart: two earlier
    // extensions may have placed neighbouring vertices independently (two
    // reflections across different edges, or a reflection beside a
    // translated strip), and completing across them would stretch a wire.
    for (int k = 0; k < 4; ++k)
      if (std::abs((pos[(k + 1) % 4] - pos[k]).norm() - net.edgeLength()) > o.sideTolerance * net.edgeLength()) {
        std::ostringstream m;
        m << (known == 4 ? "its four corners exist but no longer form a rhombus of side ℓ"
                         : "its existing corners are not ℓ apart (a side would be ")
          << (known == 4 ? "" : std::to_string((pos[(k + 1) % 4] - pos[k]).norm() / net.edgeLength()) + " ℓ)");
        refuse(slot, m.str());
        return 1;
      }
    // The shear limit, on the cell as it would be.
    const double worst = worstShear(pos);
    if (worst > limit + 1e-12) {
      refuse(slot, "shear " + degreesText(worst) + " beyond the limit " + degreesText(limit));
      return 1;
    }
    for (int k = 0; k < 4; ++k)
      if (id[k] < 0) {
        id[k] = net.addVertex(pos[k], corner[k][0], corner[k][1]);
        at[net.canonicalParams(corner[k][0], corner[k][1])] = id[k];
      }
    net.addCell(id, i, j);
    liveCells.insert(net.canonicalParams(i, j));
    ++result.made;
    return 0;
  };
  // A slot touching the net only at a corner waits until its neighbours are
  // filled (then it is a corner inclusion); passes repeat while they help.
  std::vector<std::array<int, 2>> pending = targets;
  for (bool progress = true; !pending.empty() && progress;) {
    progress = false;
    std::vector<std::array<int, 2>> later;
    for (const auto& s : pending) {
      const int status = fill(s, false);
      if (status == 0) progress = true;
      if (status == 2) later.push_back(s);
    }
    pending.swap(later);
  }
  for (const auto& s : pending) fill(s, true);
  return result;
}

// --- §4.2.1 translational surface tool ------------------------------------

std::string BoundaryRun::describe() const {
  const char* fixedName = direction == WireDirection::AlongI ? "j" : "i";
  const char* runName = direction == WireDirection::AlongI ? "i" : "j";
  return std::string(outward > 0 ? "+" : "−") + fixedName + " side at " + fixedName + " = " + std::to_string(line) + ", " +
         runName + " " + std::to_string(from) + "…" + std::to_string(to) + " (" + std::to_string(edgeCount()) + " edges)";
}

namespace {

// The side without a live cell of the edge at running coordinate s on the
// run's line: +1 or −1, or 0 when the edge is not on the boundary.
int edgeOutward(const ChebyshevNet& net, const SlotSet& live, WireDirection d, int line, int s) {
  BoundaryRun r;
  r.direction = d;
  const auto a = r.params(s, line), b = r.params(s, line - 1);  // the cells on the +t and the −t side
  const bool la = live.count(net.canonicalParams(a[0], a[1])) > 0, lb = live.count(net.canonicalParams(b[0], b[1])) > 0;
  return la == lb ? 0 : (lb ? 1 : -1);
}

// How many edges a run may have at most: once around a cylinder whose period
// runs along it, else the live cells (a run cannot be longer).
int runCap(const ChebyshevNet& net, WireDirection d, const SlotSet& live) {
  const auto& p = net.period();
  if (net.topology() == NetTopology::Cylinder) {
    if (d == WireDirection::AlongI && p[1] == 0 && p[0] != 0) return std::abs(p[0]);
    if (d == WireDirection::AlongJ && p[0] == 0 && p[1] != 0) return std::abs(p[1]);
  }
  return static_cast<int>(live.size());
}

std::optional<BoundaryRun> runThrough(const ChebyshevNet& net, const SlotSet& live, WireDirection d,
                                      int line, int s) {
  const int out = edgeOutward(net, live, d, line, s);
  if (out == 0) return std::nullopt;
  BoundaryRun r;
  r.direction = d;
  r.line = line;
  r.outward = out;
  r.from = s;
  r.to = s + 1;
  const int cap = runCap(net, d, live);
  while (r.edgeCount() < cap && edgeOutward(net, live, d, line, r.from - 1) == out) --r.from;
  while (r.edgeCount() < cap && edgeOutward(net, live, d, line, r.to) == out) ++r.to;
  return r;
}

}  // namespace

std::optional<BoundaryRun> boundaryRunAt(const ChebyshevNet& net, WireDirection direction, int i, int j) {
  const auto live = liveCellSlots(net);
  return direction == WireDirection::AlongI ? runThrough(net, live, direction, j, i) : runThrough(net, live, direction, i, j);
}

std::vector<BoundaryRun> boundaryRuns(const ChebyshevNet& net) {
  const auto live = liveCellSlots(net);
  std::vector<BoundaryRun> runs;
  // Edges already in a run: (direction, canonical start of the edge, outward).
  std::set<std::array<int, 4>> seen;
  auto key = [&](const BoundaryRun& r, int s) {
    const auto p = r.params(s, r.line);
    const auto c = net.canonicalParams(p[0], p[1]);
    return std::array<int, 4>{static_cast<int>(r.direction), c[0], c[1], r.outward};
  };
  for (const auto& slot : live)
    for (WireDirection d : {WireDirection::AlongI, WireDirection::AlongJ}) {
      // The slot's two edges along d: on its −t side (line t) and its +t side
      // (line t + 1); only where the slot across is empty is it boundary.
      const int s = d == WireDirection::AlongI ? slot[0] : slot[1], t = d == WireDirection::AlongI ? slot[1] : slot[0];
      for (int line : {t, t + 1}) {
        BoundaryRun probe;
        probe.direction = d;
        const auto across = probe.params(s, line == t ? t - 1 : t + 1);
        if (live.count(net.canonicalParams(across[0], across[1]))) continue;
        const auto r = runThrough(net, live, d, line, s);
        if (!r || seen.count(key(*r, s))) continue;
        for (int e = r->from; e < r->to; ++e) seen.insert(key(*r, e));
        runs.push_back(*r);
      }
    }
  std::stable_sort(runs.begin(), runs.end(), [](const BoundaryRun& a, const BoundaryRun& b) { return a.edgeCount() > b.edgeCount(); });
  return runs;
}

TranslationResult extendByTranslation(ChebyshevNet& net, const BoundaryRun& run, const GuideCurve& profile,
                                      const TranslationOptions& o) {
  TranslationResult result;
  auto liveCells = liveCellSlots(net);
  if (run.edgeCount() < 1 || (run.outward != 1 && run.outward != -1))
    throw WireMeshError(ErrorKind::Usage, "translate: the boundary run " + run.describe() + " is empty");
  for (int s = run.from; s < run.to; ++s)
    if (edgeOutward(net, liveCells, run.direction, run.line, s) != run.outward)
      throw WireMeshError(ErrorKind::Usage, "translate: " + run.describe() + " is not on the net's boundary at " +
                                                slotText(run.params(s, run.line)));
  if (profile.points.size() < 2) throw WireMeshError(ErrorKind::Usage, "translate: the profile curve needs two points");
  if (o.maxRows < 0) throw WireMeshError(ErrorKind::Usage, "translate: the number of rows cannot be negative");
  auto at = liveVertexAt(net);
  auto vertexAt = [&](const std::array<int, 2>& p) {
    const auto it = at.find(net.canonicalParams(p[0], p[1]));
    return it == at.end() ? -1 : it->second;
  };
  // The run's vertices x_s, and the direction out of the net (from the inner
  // neighbours), which picks the way along the profile.
  std::vector<Vec3> x;
  Vec3 away = Vec3::Zero();
  for (int s = run.from; s <= run.to; ++s) {
    const int v = vertexAt(run.params(s, run.line));
    x.push_back(net.position(v));
    if (const int inner = vertexAt(run.params(s, run.line - run.outward)); inner >= 0) away += x.back() - net.position(inner);
  }
  // §3.3: the two translation curves meet at one point: the profile's point
  // nearest the run.
  PolylinePosition start;
  result.profileGap = std::numeric_limits<double>::infinity();
  for (const Vec3& xs : x) {
    const PolylinePosition p = closestPosition(profile, xs);
    const double d = (pointAt(profile, p) - xs).norm();
    if (d < result.profileGap) {
      result.profileGap = d;
      start = p;
    }
  }
  const double ell = net.edgeLength();
  const int maxSamples = o.maxRows > 0 ? o.maxRows + 1 : 100000;
  // A closed profile (every plane section of a closed guide) would lead the
  // rows round the loop and back onto the net's own boundary: the samples
  // end where less than ℓ of the loop is left to the start.
  auto withinALap = [&](bool forward) {
    std::vector<double> along;
    std::vector<Vec3> samples = sampleByChords(profile, start, forward, {ell}, maxSamples, nullptr, &along);
    if (profile.closed) {
      const auto past = std::find_if(along.begin(), along.end(), [&](double a) { return a > profile.length() - ell; });
      samples.resize(static_cast<size_t>(past - along.begin()));
    }
    return samples;
  };
  const auto fwd = withinALap(true);
  const auto bwd = withinALap(false);
  auto outwardness = [&](const std::vector<Vec3>& p) {
    return p.size() < 2 ? -std::numeric_limits<double>::infinity() : (p[1] - p[0]).dot(away);
  };
  const std::vector<Vec3>& p = outwardness(fwd) >= outwardness(bwd) ? fwd : bwd;
  if (p.size() < 2)
    throw WireMeshError(ErrorKind::Usage, "translate: the profile curve is shorter than one edge (ℓ = " + std::to_string(ell) +
                                              ") from its point nearest the boundary");
  result.profileSamples = static_cast<int>(p.size()) - 1;
  const double limit =
      o.limits.variant == ReflectionVariant::Strict ? o.limits.shearLimit : o.limits.shearLimit * (1 + o.limits.relaxFraction);
  for (int s = run.from; s < run.to; ++s) {
    for (int k = 1; k <= result.profileSamples; ++k) {
      // The slot k rows out, and its corners with their translated positions.
      const auto slot = run.params(s, run.outward > 0 ? run.line + k - 1 : run.line - k);
      const std::array<std::array<int, 2>, 4> corner = {
          {{slot[0], slot[1]}, {slot[0] + 1, slot[1]}, {slot[0] + 1, slot[1] + 1}, {slot[0], slot[1] + 1}}};
      std::array<Vec3, 4> pos;
      std::array<int, 4> id;
      std::string why;
      for (int c = 0; c < 4 && why.empty(); ++c) {
        const int cs = run.direction == WireDirection::AlongI ? corner[c][0] : corner[c][1];
        const int ct = run.direction == WireDirection::AlongI ? corner[c][1] : corner[c][0];
        const int row = (ct - run.line) * run.outward;  // k − 1 or k
        pos[c] = x[cs - run.from] + (p[row] - p[0]);
        id[c] = vertexAt(corner[c]);
        if (id[c] >= 0 && (net.position(id[c]) - pos[c]).norm() > o.limits.sideTolerance * ell) {
          std::ostringstream m;
          m << "meets the net at " << slotText(corner[c]) << ", " << (net.position(id[c]) - pos[c]).norm()
            << " from where the translation puts it";
          why = m.str();
        }
      }
      if (why.empty() && liveCells.count(net.canonicalParams(slot[0], slot[1]))) why = "already a cell";
      double worst = 0;
      if (why.empty() && (worst = worstShear(pos)) > limit + 1e-12)
        why = "shear " + degreesText(worst) + " beyond the limit " + degreesText(limit);
      if (!why.empty()) {
        result.refused.push_back(slotText(slot) + ": " + why);
        result.refusedCells.push_back(slot);
        break;  // the column stops here
      }
      for (int c = 0; c < 4; ++c)
        if (id[c] < 0) {
          id[c] = net.addVertex(pos[c], corner[c][0], corner[c][1]);
          at[net.canonicalParams(corner[c][0], corner[c][1])] = id[c];
        }
      net.addCell(id, slot[0], slot[1]);
      liveCells.insert(net.canonicalParams(slot[0], slot[1]));
      ++result.made;
      result.rows = std::max(result.rows, k);
    }
  }
  return result;
}

}  // namespace wm
