#pragma once
// Phase II edits of a net (§4.2.2, §4.2.3, §4.2.5), as pure functions from a
// net to a net; operations/net_operations.h applies them through one
// ReplaceNetCommand each,
// so undo restores the identical net.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/chebyshev_net.h"
#include "core/guide_curve.h"

namespace wm {

// §4.2.2 cutting: the cells at the given parameter coordinates are marked
// deleted. Wires follow from the live cells (ChebyshevNet::wireEdges): a
// wire stays while it bounds a live cell, so cutting a boundary cell removes
// one, two or three wire edges, an interior cell none, and a wire between two
// deleted cells goes. Cut edges are never stitched. Returns the number of
// cells cut (cells already deleted, or absent, do not count).
int cutCells(ChebyshevNet& net, const std::vector<std::array<int, 2>>& cells);
// The same for particular cells by index (one side of an overlap, §4.2.3).
// Throws WireMeshError(Usage) for an index the net does not have.
int cutCellsById(ChebyshevNet& net, const std::vector<int>& cells);

// §4.2.3 parametric overlap: live cells whose (canonical) parameter
// coordinates are shared with another live cell. Allowed while the user
// works; the user resolves them by cutting either side.
std::vector<int> overlappingCells(const ChebyshevNet& net);
// The same as groups: the live cells of each shared slot, in index order.
std::vector<std::vector<int>> overlapGroups(const ChebyshevNet& net);

// §4.2.5 subdivision: every cell is quadrisected. Even vertices keep their
// positions at doubled parameter coordinates; odd vertices are added at edge
// midpoints and cell centroids; ℓ halves (and a cylinder's period doubles).
// Sub-edges along the original edges are exactly ℓ/2; the edges from a
// centroid to an edge midpoint are half the mean of the two edges opposite
// that pair, so they fall short of ℓ/2 on a skew rhombus by
// ℓ/2·(1 − cos(φ/2)), φ the angle between those opposite edges (exactly ℓ/2
// when planar). The children of deleted cells are deleted: no wires are
// inserted into them.
ChebyshevNet subdivideNet(const ChebyshevNet& net);

// §4.2.1 reflection: extend the net by one cell at each given empty cell
// slot (i, j) next to it. Where three of the slot's corners exist (a corner
// inclusion) the fourth is the planar-rhombus completion p1 + p2 − p; where
// two adjacent ones do (a boundary edge) the two new vertices are the
// neighbouring cell's far corners rotated by π about that edge, so the new
// cell mirrors it. Slots are filled in the order given and new vertices are
// shared by parameter coordinates, so adjacent extensions stay compatible:
// the second of two neighbours finds three corners and completes its rhombus.
// A hole whose four corners all exist (a cut interior cell) is closed again
// when they still form a rhombus of side ℓ. On an exact net every new cell
// has edges of exactly ℓ and equal opposite angles; a slot whose existing
// corners are not ℓ apart (within sideTolerance) is refused.
enum class ReflectionVariant {
  Strict,   // a cell whose |γ| would exceed γmax is not made
  Relaxed,  // … may exceed γmax by at most `relaxFraction` of it
};
struct ReflectionOptions {
  ReflectionVariant variant = ReflectionVariant::Strict;
  double shearLimit = kPi / 4;  // γmax
  double relaxFraction = 0.1;   // relaxed: up to (1 + this)·γmax
  // Existing corners a new cell joins must be ℓ apart within this fraction of
  // ℓ (an optimized net's edges are only nearly ℓ); farther apart, they were
  // placed independently and joining them would stretch a wire: refused.
  double sideTolerance = 0.02;
};
struct ReflectionResult {
  int made = 0;
  // Slots left unfilled and why: "(i, j): shear 52.1° beyond the limit 45°",
  // "(i, j): not next to the net", "(i, j): already a cell".
  std::vector<std::string> refused;
  std::vector<std::array<int, 2>> refusedCells;
};
ReflectionResult reflectCells(ChebyshevNet& net, const std::vector<std::array<int, 2>>& targets, const ReflectionOptions& options);
// The empty targets sharing an edge or a corner with a live cell: the ring the
// reflection tool extends into when the user asks for the whole boundary.
std::vector<std::array<int, 2>> boundarySlots(const ChebyshevNet& net);

// §4.2.1 translational surface tool. A boundary run is a straight stretch of
// the net's boundary: the wire edges along one parameter direction on one
// parameter line, from vertex `from` to vertex `to`, that each bound exactly
// one live cell, on the same side. New material grows on the other side,
// `outward`.
struct BoundaryRun {
  WireDirection direction = WireDirection::AlongI;  // the run's wires
  int line = 0;           // the fixed coordinate: j of an AlongI run, i of an AlongJ run
  int from = 0, to = 0;   // the running coordinate of its first and last vertex (from < to)
  int outward = 1;        // ±1 in the fixed coordinate: the side without cells
  int edgeCount() const { return to - from; }
  // Parameter coordinates of the point at running coordinate s and fixed t.
  std::array<int, 2> params(int s, int t) const {
    return direction == WireDirection::AlongI ? std::array<int, 2>{s, t} : std::array<int, 2>{t, s};
  }
  bool operator==(const BoundaryRun& o) const {
    return direction == o.direction && line == o.line && from == o.from && to == o.to && outward == o.outward;
  }
  // "+j side at j = 12, i 0…30 (30 edges)"
  std::string describe() const;
};
// The maximal run through the boundary edge from vertex (i, j) one step along
// `direction`; nothing when that edge is not on the boundary (or bounds live
// cells on both sides or none).
std::optional<BoundaryRun> boundaryRunAt(const ChebyshevNet& net, WireDirection direction, int i, int j);
// Every maximal run of the net, longest first.
std::vector<BoundaryRun> boundaryRuns(const ChebyshevNet& net);

// Extends the net from `run` along a profile curve (drawn on the guide) by
// translation-surface integration (§3.3) with the run as the other
// translation curve: the profile is sampled from its point nearest the run by
// chords of exactly ℓ, p0, p1, …, walking away from the net, and the vertex k
// rows out from run vertex s is x_s + (p_k − p_0). Every new cell is a planar
// rhombus of the run edge and a profile chord (edges ℓ when the run's are),
// and it does not seek the guide. A column stops at the first cell that
// breaks the variant's shear limit, would lie on a live cell, or would meet
// existing vertices farther than sideTolerance·ℓ from where the translation
// puts them (nearer ones are shared).
struct TranslationOptions {
  ReflectionOptions limits;  // strict / relaxed and γmax, as for reflection
  int maxRows = 0;           // rows to add at most; 0: as far as the profile goes
};
struct TranslationResult {
  int made = 0;
  int rows = 0;              // the longest column made
  int profileSamples = 0;    // profile chords available from the start point
  double profileGap = 0;     // distance from the run to the profile's start point
  std::vector<std::string> refused;  // one line per stopped column: "(i, j): …"
  std::vector<std::array<int, 2>> refusedCells;
};
TranslationResult extendByTranslation(ChebyshevNet& net, const BoundaryRun& run, const GuideCurve& profile,
                                      const TranslationOptions& options);

}  // namespace wm
