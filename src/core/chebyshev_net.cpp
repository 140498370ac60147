#include "core/chebyshev_net.h"

#include <algorithm>
#include <climits>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/param_index.h"

namespace wm {
namespace {

// The four edges of a cell as (corner, corner, direction).
constexpr std::array<std::array<int, 3>, 4> kCellEdges = {{
    {0, 1, static_cast<int>(WireDirection::AlongI)},
    {3, 2, static_cast<int>(WireDirection::AlongI)},
    {0, 3, static_cast<int>(WireDirection::AlongJ)},
    {1, 2, static_cast<int>(WireDirection::AlongJ)},
}};

// Live-cell count per undirected edge, with the edge's first-seen direction.
struct EdgeUse {
  WireDirection direction;
  int liveCells;
};

std::vector<std::pair<std::uint64_t, EdgeUse>> collectEdges(const std::vector<NetCell>& cells) {
  std::unordered_map<std::uint64_t, size_t> index;
  std::vector<std::pair<std::uint64_t, EdgeUse>> edges;
  index.reserve(cells.size() * 2);
  for (const NetCell& c : cells) {
    for (const auto& e : kCellEdges) {
      const std::uint64_t k = undirectedPairKey(c.v[e[0]], c.v[e[1]]);
      auto [it, inserted] = index.emplace(k, edges.size());
      if (inserted) edges.push_back({k, EdgeUse{static_cast<WireDirection>(e[2]), 0}});
      if (c.live) ++edges[it->second].second.liveCells;
    }
  }
  return edges;
}

WireEdge toWire(std::uint64_t k, WireDirection d) {
  return WireEdge{static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu), d};
}

}  // namespace

ChebyshevNet::ChebyshevNet(double edgeLength, NetTopology topology, Period period)
    : edgeLength_(edgeLength), topology_(topology), period_(period) {
  if (!(edgeLength > 0) || !std::isfinite(edgeLength))
    throw WireMeshError(ErrorKind::Usage, "edge length ℓ must be a positive finite number, got " +
                                              std::to_string(edgeLength));
  if (topology == NetTopology::Cylinder && (period[0] < 0 || period[1] < 0 || period[0] + period[1] == 0))
    throw WireMeshError(ErrorKind::Usage, "a cylindrical net needs a non-zero, non-negative period vector");
  if (topology == NetTopology::Disk) period_ = {0, 0};
}

std::array<int, 2> ChebyshevNet::canonicalParams(int i, int j) const {
  if (topology_ != NetTopology::Cylinder) return {i, j};
  // Shift by whole periods so the leading non-zero period component lands in [0, p).
  const int lead = period_[0] > 0 ? 0 : 1;
  const int p = period_[lead];
  const int c = lead == 0 ? i : j;
  const int m = (c >= 0 ? c / p : -((-c + p - 1) / p));
  return {i - m * period_[0], j - m * period_[1]};
}

void ChebyshevNet::setEdgeLength(double ell) {
  if (!(ell > 0) || !std::isfinite(ell))
    throw WireMeshError(ErrorKind::Usage, "edge length ℓ must be a positive finite number");
  edgeLength_ = ell;
}

int ChebyshevNet::addVertex(const Vec3& position, int i, int j) {
  vertices_.push_back(NetVertex{position, i, j});
  return vertexCount() - 1;
}

int ChebyshevNet::addCell(const std::array<int, 4>& corners, int i, int j, bool live) {
  for (int k = 0; k < 4; ++k) {
    if (corners[k] < 0 || corners[k] >= vertexCount())
      throw WireMeshError(ErrorKind::Validation, "cell corner " + std::to_string(corners[k]) +
                                                     " is not a vertex of the net");
    for (int m = 0; m < k; ++m)
      if (corners[k] == corners[m])
        throw WireMeshError(ErrorKind::Validation, "a cell needs four distinct corner vertices");
  }
  cells_.push_back(NetCell{corners, i, j, live});
  return cellCount() - 1;
}

void ChebyshevNet::setCellLive(int cell, bool live) { cells_.at(cell).live = live; }

int ChebyshevNet::liveCellCount() const {
  return static_cast<int>(std::count_if(cells_.begin(), cells_.end(), [](const NetCell& c) { return c.live; }));
}

std::vector<WireEdge> ChebyshevNet::wireEdges() const {
  std::vector<WireEdge> out;
  for (const auto& [k, use] : collectEdges(cells_))
    if (use.liveCells >= 1) out.push_back(toWire(k, use.direction));
  return out;
}

std::vector<WireEdge> ChebyshevNet::boundaryEdges() const {
  std::vector<WireEdge> out;
  for (const auto& [k, use] : collectEdges(cells_))
    if (use.liveCells == 1) out.push_back(toWire(k, use.direction));
  return out;
}

std::vector<int> ChebyshevNet::boundaryVertices() const {
  std::vector<char> mark(vertices_.size(), 0);
  for (const WireEdge& e : boundaryEdges()) mark[e.a] = mark[e.b] = 1;
  std::vector<int> out;
  for (int v = 0; v < vertexCount(); ++v)
    if (mark[v]) out.push_back(v);
  return out;
}

std::vector<std::vector<int>> ChebyshevNet::vertexNeighbours() const {
  std::vector<std::vector<int>> nb(vertices_.size());
  for (const WireEdge& e : wireEdges()) {
    nb[e.a].push_back(e.b);
    nb[e.b].push_back(e.a);
  }
  for (auto& n : nb) std::sort(n.begin(), n.end());
  return nb;
}

std::vector<char> ChebyshevNet::liveVertexMask() const {
  std::vector<char> mask(vertices_.size(), 0);
  for (const NetCell& c : cells_)
    if (c.live)
      for (int v : c.v) mask[v] = 1;
  return mask;
}

int ChebyshevNet::liveVertexCount() const {
  const std::vector<char> mask = liveVertexMask();
  return static_cast<int>(std::count(mask.begin(), mask.end(), 1));
}

std::array<double, 4> ChebyshevNet::cornerShear(int c) const {
  const auto& v = cells_[c].v;
  const Vec3 p0 = position(v[0]), p1 = position(v[1]), p2 = position(v[2]), p3 = position(v[3]);
  // +i and +j edge vectors at each corner.
  const Vec3 i01 = p1 - p0, i32 = p2 - p3, j03 = p3 - p0, j12 = p2 - p1;
  return {kPi / 2 - angleBetween(i01, j03), kPi / 2 - angleBetween(i01, j12), kPi / 2 - angleBetween(i32, j12),
          kPi / 2 - angleBetween(i32, j03)};
}

double ChebyshevNet::edgeLengthError(const WireEdge& e) const {
  return ((position(e.a) - position(e.b)).norm() - edgeLength_) / edgeLength_;
}

bool ChebyshevNet::operator==(const ChebyshevNet& o) const {
  return edgeLength_ == o.edgeLength_ && topology_ == o.topology_ && period_ == o.period_ &&
         vertices_ == o.vertices_ && cells_ == o.cells_;
}

ChebyshevNet makePlanarRhombicNet(int ni, int nj, double ell, double alpha) {
  if (ni <= 0 || nj <= 0) throw WireMeshError(ErrorKind::Usage, "a rhombic net needs at least one cell each way");
  if (!(alpha > 0 && alpha < kPi))
    throw WireMeshError(ErrorKind::Usage, "the rhombus angle must lie strictly between 0 and π");
  ChebyshevNet net(ell);
  const Vec3 ei(ell, 0, 0), ej(ell * std::cos(alpha), ell * std::sin(alpha), 0);
  std::vector<int> id((ni + 1) * (nj + 1));
  for (int j = 0; j <= nj; ++j)
    for (int i = 0; i <= ni; ++i) id[j * (ni + 1) + i] = net.addVertex(i * ei + j * ej, i, j);
  auto at = [&](int i, int j) { return id[j * (ni + 1) + i]; };
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) net.addCell({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}, i, j);
  return net;
}

std::vector<double> meanAbsShearPerVertex(const ChebyshevNet& net) {
  std::vector<double> sum(net.vertexCount(), 0.0);
  std::vector<int> count(net.vertexCount(), 0);
  for (int c = 0; c < net.cellCount(); ++c) {
    if (!net.cell(c).live) continue;
    const auto g = net.cornerShear(c);
    for (int k = 0; k < 4; ++k) {
      sum[net.cell(c).v[k]] += std::abs(g[k]);
      ++count[net.cell(c).v[k]];
    }
  }
  for (int v = 0; v < net.vertexCount(); ++v) sum[v] = count[v] ? sum[v] / count[v] : 0.0;
  return sum;
}

namespace {

// Union–find over net vertices, for the pieces and the boundary loops.
struct VertexSets {
  std::vector<int> parent;
  explicit VertexSets(int n) : parent(n) {
    for (int v = 0; v < n; ++v) parent[v] = v;
  }
  int find(int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

int setsAmong(VertexSets& sets, const std::vector<char>& member) {
  int count = 0;
  for (int v = 0; v < static_cast<int>(member.size()); ++v) count += member[v] && sets.find(v) == v;
  return count;
}

// The pieces of a cylinder's live cells that go round it. Each cell gets an
// offset in periods, so that its corners lie at (i, j) + offset · period in
// the unrolled plane; walking from cell to cell over shared vertices carries
// the offset across the cut. A piece wraps when a walk reaches a cell it has
// placed already at another offset.
int wrappingPieces(const ChebyshevNet& net) {
  const int lead = net.period()[0] != 0 ? 0 : 1;
  const int period = net.period()[lead];
  if (period == 0) return 0;
  std::vector<std::vector<std::pair<int, int>>> at(net.vertexCount());  // (cell, corner)
  for (int c = 0; c < net.cellCount(); ++c)
    if (net.cell(c).live)
      for (int k = 0; k < 4; ++k) at[net.cell(c).v[k]].push_back({c, k});
  auto param = [&](int c, int k) {
    const NetCell& cell = net.cell(c);
    return lead == 0 ? cell.i + kCornerDi[k] : cell.j + kCornerDj[k];
  };
  const int unplaced = INT_MIN;
  std::vector<int> offset(net.cellCount(), unplaced);
  std::vector<int> queue;
  int wrapping = 0;
  for (int seed = 0; seed < net.cellCount(); ++seed) {
    if (!net.cell(seed).live || offset[seed] != unplaced) continue;
    bool wraps = false;
    offset[seed] = 0;
    queue.assign(1, seed);
    while (!queue.empty()) {
      const int c = queue.back();
      queue.pop_back();
      for (int k = 0; k < 4; ++k)
        for (const auto& [d, m] : at[net.cell(c).v[k]]) {
          // The shared vertex is corner k of c and corner m of d: their
          // parameters differ by a whole number of periods.
          const int o = offset[c] + (param(c, k) - param(d, m)) / period;
          if (offset[d] == unplaced) {
            offset[d] = o;
            queue.push_back(d);
          } else if (offset[d] != o) {
            wraps = true;
          }
        }
    }
    wrapping += wraps;
  }
  return wrapping;
}

}  // namespace

NetShape netShape(const ChebyshevNet& net) {
  NetShape shape;
  const int nv = net.vertexCount();
  const std::vector<char> live = net.liveVertexMask();
  // One pass over the cells' edges: a wire bounds a live cell, a boundary
  // edge exactly one (wireEdges and boundaryEdges would hash them twice).
  VertexSets pieces(nv), loops(nv);
  std::vector<char> onRim(nv, 0);
  int wires = 0;
  for (const auto& [k, use] : collectEdges(net.cells())) {
    if (use.liveCells < 1) continue;
    const WireEdge e = toWire(k, use.direction);
    ++wires;
    pieces.join(e.a, e.b);
    if (use.liveCells == 1) {
      loops.join(e.a, e.b);
      onRim[e.a] = onRim[e.b] = 1;
    }
  }
  shape.pieces = setsAmong(pieces, live);
  shape.boundaryLoops = setsAmong(loops, onRim);
  int liveVertices = 0;
  for (char c : live) liveVertices += c;
  shape.eulerCharacteristic = liveVertices - wires + net.liveCellCount();
  if (net.topology() == NetTopology::Cylinder) shape.wrappingPieces = wrappingPieces(net);
  return shape;
}

std::string netShapeText(const ChebyshevNet& net) {
  const NetShape s = netShape(net);
  const bool disk = net.topology() == NetTopology::Disk;
  const int holes = s.holes();
  const std::string holeText = std::to_string(holes) + (holes == 1 ? " hole" : " holes");
  if (!disk && s.pieces == 1 && s.wrappingPieces == 0)  // what a broken closing or a cut across the band leaves
    return "cylinder cut open (a disk" + (holes > 0 ? " with " + holeText : std::string()) + ")";
  std::string text = disk ? "disk" : "cylinder";
  if (s.pieces > 1) {
    text += " in " + std::to_string(s.pieces) + " pieces";
    if (!disk) text += " (" + std::to_string(s.wrappingPieces) + " round it)";
  }
  if (holes > 0) text += (s.pieces > 1 ? ", " : " with ") + holeText;
  return text;
}

std::string netVertexCountText(int liveVertices, int vertices) {
  std::string text = std::to_string(liveVertices) + " vertices";
  if (vertices > liveVertices) text += " (and " + std::to_string(vertices - liveVertices) + " outside any live cell)";
  return text;
}

std::string netVertexCountText(const ChebyshevNet& net) { return netVertexCountText(net.liveVertexCount(), net.vertexCount()); }

}  // namespace wm
