#pragma once
// What the Phase II tools act on (§4.2.1, §4.2.2): a set of cell slots of one
// net (live, deleted or empty, by parameter coordinates) and at most one
// boundary edge, with the picking that builds it in the 3D view. The 2D
// parameter-domain view selects by rectangle; both views share one
// NetSelection, so they stay in sync.

#include <array>
#include <optional>
#include <set>
#include <vector>

#include "core/chebyshev_net.h"

namespace wm {

// A wire edge by parameter coordinates: from (i, j) one step along `direction`.
struct ParamEdge {
  WireDirection direction = WireDirection::AlongI;
  int i = 0, j = 0;
  bool operator==(const ParamEdge& o) const { return direction == o.direction && i == o.i && j == o.j; }
  std::array<int, 2> end() const { return direction == WireDirection::AlongI ? std::array<int, 2>{i + 1, j} : std::array<int, 2>{i, j + 1}; }
};

struct NetSelection {
  std::set<std::array<int, 2>> cells;  // (i, j) of cell slots, canonical (ChebyshevNet::canonicalParams)
  // Particular cells by index: what a pick in 3D selects. Where two cells
  // share their (i, j) (a parametric overlap, §4.2.3) the user resolves it
  // "by cutting from the new material, or from the older overlapping
  // region": by (i, j) a cut would take both.
  std::set<int> cellIds;
  std::optional<ParamEdge> edge;       // a boundary edge (the translational surface tool's start)

  bool empty() const { return cells.empty() && cellIds.empty() && !edge; }
  bool operator==(const NetSelection& o) const { return cells == o.cells && cellIds == o.cellIds && edge == o.edge; }
  // The slots [i0, i1) × [j0, j1).
  static NetSelection rectangle(int i0, int j0, int i1, int j1);
  // Adds the slot (the cell), or removes it when it is selected already.
  void toggle(const std::array<int, 2>& cell);
  void toggleId(int cell);
  // The selection after an edit of its net: cell indices the net no longer
  // has are dropped.
  NetSelection restrictedTo(const ChebyshevNet& net) const;
  std::vector<std::array<int, 2>> cellList() const { return {cells.begin(), cells.end()}; }
  // The smallest rectangle [i0, i1) × [j0, j1) holding every selected slot; nothing when none is.
  std::optional<std::array<int, 4>> bounds() const;
  // Whether cell c of `net` is selected, by index or by its (canonical) slot.
  bool contains(const ChebyshevNet& net, int c) const;
  // A region from a pick: the live cells sharing a corner with a selected
  // live cell join the selection (by index, so an overlap's other side does
  // not), `rings` times. Wires connect across corners, so a region grows
  // along the net, never across a gap between sheets.
  NetSelection grown(const ChebyshevNet& net, int rings = 1) const;
};

// §4.2.3 "choosing whether to correct them by cutting from the new material,
// or from the older overlapping region": of every group of live cells that
// share a slot, all but the oldest (newer = true) or all but the newest
// (newer = false). Cells are appended as tools make them, so a larger index
// is newer material. Cutting the result leaves one cell per slot.
NetSelection overlapSide(const ChebyshevNet& net, bool newer);

// §4.2.2 "the designer selects wire mesh cells": the live cell a ray
// origin + t·direction (t > 0) meets first, each cell taken as the two
// triangles v0 v1 v2 and v0 v2 v3; nothing when it meets none.
std::optional<int> pickCell(const ChebyshevNet& net, const Vec3& origin, const Vec3& direction);

// The boundary edge nearest the ray (closest approach between the ray and the
// segment), when nearer than `tolerance`; of equally near edges, the one
// nearest the ray's origin.
std::optional<ParamEdge> pickBoundaryEdge(const ChebyshevNet& net, const Vec3& origin, const Vec3& direction, double tolerance);

}  // namespace wm
