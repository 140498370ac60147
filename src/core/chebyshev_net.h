#pragma once
// ChebyshevNet: the wire mesh as a discrete Chebyshev net (§3.2).
//
// A quad net whose cells are (generally non-planar) rhombi with edges of one
// length ℓ. Vertices carry integer parameter coordinates (i, j); cells carry
// the coordinates of their first corner and a live/deleted flag (§4.2.2).
// (i, j) is an attribute, not an identity: two cells may carry the same
// coordinates while the user works (parametric overlap, §4.2.3).
//
// Cell corner order (parameter domain, counter-clockwise):
//   v[3] = (i, j+1) ---- v[2] = (i+1, j+1)
//     |                     |
//   v[0] = (i, j)   ---- v[1] = (i+1, j)
// Edges v0–v1 and v3–v2 run along i ("warp"), v0–v3 and v1–v2 along j ("weft").
//
// Storage is flat arrays of our own rather than an OpenMesh PolyMesh: a net
// must hold overlapping cells, deleted cells that still own vertices, and grow
// in any direction during design without the half-edge structure refusing a
// configuration; solvers read the flat arrays directly (docs/architecture.md).

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace wm {

// No tool makes a net of more cells than this: a mistyped ℓ or one
// subdivision too many is refused instead of filling the machine.
inline constexpr long long kMaxNetCells = 4000000;

enum class NetTopology {
  Disk,      // open parameter domain
  Cylinder,  // the parameter domain is glued along period(): (i, j) ~ (i, j) + period (§3.3, Fig. 7)
};

enum class WireDirection : std::uint8_t { AlongI = 0, AlongJ = 1 };

struct NetVertex {
  Vec3 position = Vec3::Zero();
  int i = 0, j = 0;
  bool operator==(const NetVertex& o) const { return position == o.position && i == o.i && j == o.j; }
};

// The parameter offsets of corner k from its cell's (i, j), in the corner
// order above.
inline constexpr int kCornerDi[4] = {0, 1, 1, 0}, kCornerDj[4] = {0, 0, 1, 1};

struct NetCell {
  std::array<int, 4> v{};  // corner vertex indices, order as above
  int i = 0, j = 0;        // parameter coordinates of corner v[0]
  bool live = true;        // false once cut (§4.2.2)
  bool operator==(const NetCell& o) const { return v == o.v && i == o.i && j == o.j && live == o.live; }
};

// One wire segment between two net vertices (a < b).
struct WireEdge {
  int a = 0, b = 0;
  WireDirection direction = WireDirection::AlongI;
  bool operator==(const WireEdge& o) const { return a == o.a && b == o.b && direction == o.direction; }
};

class ChebyshevNet {
 public:
  // ℓ > 0 in model units. A cylinder needs a non-zero period vector: (n, 0)
  // for n cells around along i, or (n, n) for a zig-zag net from a closed
  // diagonal loop of n rhombi (the loop runs along the parameter diagonal).
  using Period = std::array<int, 2>;
  explicit ChebyshevNet(double edgeLength = 1.0, NetTopology topology = NetTopology::Disk, Period period = {0, 0});

  double edgeLength() const { return edgeLength_; }  // ℓ
  void setEdgeLength(double ell);
  NetTopology topology() const { return topology_; }
  const Period& period() const { return period_; }
  // Parameter coordinates reduced modulo the period, so that two cells that
  // meet after going around a cylinder compare equal (identity for a disk).
  std::array<int, 2> canonicalParams(int i, int j) const;

  int addVertex(const Vec3& position, int i, int j);
  // Corner vertices in the order documented above; they must exist and differ.
  int addCell(const std::array<int, 4>& corners, int i, int j, bool live = true);
  void setCellLive(int cell, bool live);
  void setPosition(int vertex, const Vec3& p) { vertices_[vertex].position = p; }

  int vertexCount() const { return static_cast<int>(vertices_.size()); }
  int cellCount() const { return static_cast<int>(cells_.size()); }
  int liveCellCount() const;
  const std::vector<NetVertex>& vertices() const { return vertices_; }
  const std::vector<NetCell>& cells() const { return cells_; }
  const NetVertex& vertex(int v) const { return vertices_[v]; }
  const NetCell& cell(int c) const { return cells_[c]; }
  Vec3 position(int v) const { return vertices_[v].position; }

  // The four corner vertex indices of a cell.
  std::array<int, 4> cellCorners(int c) const { return cells_[c].v; }

  // Wires: every cell edge that bounds at least one live cell, once (§4.2.2:
  // a wire stays while it bounds a live cell).
  std::vector<WireEdge> wireEdges() const;
  // Boundary: wire edges that bound exactly one live cell.
  std::vector<WireEdge> boundaryEdges() const;
  std::vector<int> boundaryVertices() const;
  // Vertices joined to v by a wire edge.
  std::vector<std::vector<int>> vertexNeighbours() const;
  // Whether v is a corner of at least one live cell.
  std::vector<char> liveVertexMask() const;
  // How many are: the net's vertices as its wires and the optimizer see them.
  int liveVertexCount() const;

  // Signed shear γ at each corner k of cell c (radians): γ_k = π/2 − ∠(e_i, e_j)
  // where e_i, e_j are the cell's +i and +j edge vectors at that corner. So
  // |γ_k| is the deviation of the interior angle from 90°, and the sign matches
  // the smooth definition sin γ = r_u · r_v (§3.1): γ > 0 when the +i and +j
  // wires close in on each other.
  std::array<double, 4> cornerShear(int c) const;
  // Relative edge-length error (|x_a − x_b| − ℓ) / ℓ.
  double edgeLengthError(const WireEdge& e) const;

  bool operator==(const ChebyshevNet& o) const;
  bool operator!=(const ChebyshevNet& o) const { return !(*this == o); }

 private:
  double edgeLength_;
  NetTopology topology_;
  Period period_;
  std::vector<NetVertex> vertices_;
  std::vector<NetCell> cells_;
};

// Per vertex, the mean |γ| over its corners in live cells (radians; 0 for a
// vertex of no live cell) — the shear colouring and the shear histogram.
std::vector<double> meanAbsShearPerVertex(const ChebyshevNet& net);

// Whether two cells (by their corners) share a vertex: neighbours, which the
// crossing test and the wire contacts leave to the shear limit.
inline bool cellsShareCorner(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  for (int u : a)
    for (int v : b)
      if (u == v) return true;
  return false;
}

// The live cells as a surface: what a cut made of the net. A disk net is a
// part of the plane, so each piece is a disk with holes (χ = 1 − h, 1 + h
// rims). A cylinder net's piece either wraps round the cylinder, an annulus
// with holes (χ = −h, 2 + h rims), or does not, a disk cut from it — which
// χ and the rims cannot tell apart (an annulus is a disk with a hole), so
// the wrapping is found by walking the piece's cells: it wraps when a cell
// is reached again a period away from where it was first.
struct NetShape {
  int pieces = 0;               // connected by wires (cells meeting at a vertex count as one)
  int wrappingPieces = 0;       // of a cylinder's pieces, those that go round it (0 for a disk)
  int boundaryLoops = 0;        // connected runs of boundary edges
  int eulerCharacteristic = 0;  // χ = V − E + F over live vertices, wire edges, live cells
  int holes() const { return std::max(0, pieces - wrappingPieces - eulerCharacteristic); }
};
NetShape netShape(const ChebyshevNet& net);

// "disk", "disk with 1 hole", "cylinder with 1 hole", "cylinder cut open (a disk)",
// "disk in 2 pieces …", "cylinder in 2 pieces (1 round it) …":
// the net's kind as a user reads it (info, the layer list).
std::string netShapeText(const ChebyshevNet& net);

// "32320 vertices", or "32320 vertices (and 518 outside any live cell)": the
// vertices of live cells, which the wires, the optimizer and the exports use,
// and the rest the net still stores (a Cauchy curve's samples beyond where its
// quadrants stopped, the corners of cut cells) when there are any (info, the
// layer list, the Properties dock).
std::string netVertexCountText(int liveVertices, int vertices);
std::string netVertexCountText(const ChebyshevNet& net);

// An exact planar rhombic lattice with ni × nj cells, edge ℓ and corner angle
// α between the i and j wires (so every cell has shear π/2 − α), in the plane
// z = 0 with vertex (0, 0) at the origin and the i wires along +x. The simplest
// exact discrete Chebyshev net; tests and examples use it as an oracle.
ChebyshevNet makePlanarRhombicNet(int ni, int nj, double ell, double alpha);

}  // namespace wm
