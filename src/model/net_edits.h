#pragma once
// Phase II edits of a net (§4.2.2, §4.2.3, §4.2.5), as pure functions from a
// net to a net; the document applies them through one ReplaceNetCommand each,
// so undo restores the identical net.

#include <array>
#include <vector>

#include "model/chebyshev_net.h"
#include "model/document.h"

namespace wm {

// §4.2.2 cutting: the cells at the given parameter coordinates are marked
// deleted. Wires follow from the live cells (ChebyshevNet::wireEdges): a
// wire stays while it bounds a live cell, so cutting a boundary cell removes
// one, two or three wire edges, an interior cell none, and a wire between two
// deleted cells goes. Cut edges are never stitched. Returns the number of
// cells cut (cells already deleted, or absent, do not count).
int cutCells(ChebyshevNet& net, const std::vector<std::array<int, 2>>& cells);

// §4.2.3 parametric overlap: live cells whose (canonical) parameter
// coordinates are shared with another live cell. Allowed while the user
// works; the user resolves them by cutting either side.
std::vector<int> overlappingCells(const ChebyshevNet& net);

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

// Document operations (one undo step each). Throw WireMeshError(Usage) for a
// net that does not exist.
int cutCellsInDocument(Document& doc, int net, const std::vector<std::array<int, 2>>& cells);
void subdivideInDocument(Document& doc, int net);

}  // namespace wm
