#pragma once
// The flattened net as geometry on the sheet (§4, Fig. 10 column 1): before
// it is sheared onto the guide, a wire mesh is a square grid of pitch ℓ, so
// cell (i, j) is the square [iℓ, (i+1)ℓ] × [jℓ, (j+1)ℓ]. What a cutting
// table, a roll layout and the drawn pattern all need: the sheet's extent,
// the live squares, the wires as maximal straight runs, the outline of the
// live region (the cut path) and the cut and overlapping cells.

#include <array>
#include <utility>
#include <vector>

#include "core/chebyshev_net.h"

namespace wm {

struct SheetExtent {
  int iMin = 0, jMin = 0, iMax = 0, jMax = 0;  // cells span [iMin, iMax) × [jMin, jMax)
  int width() const { return iMax - iMin; }
  int height() const { return jMax - jMin; }
};

// A straight wire on the sheet: from grid point `from` to `to` along i
// (direction 0) or j (direction 1), `to` past `from`.
struct WireRun {
  std::array<int, 2> from{}, to{};
  int direction = 0;
  int length() const { return to[direction] - from[direction]; }  // in ℓ
};

// The cells' extent (all cells, cut ones too: the sheet that is bought).
SheetExtent sheetExtent(const ChebyshevNet& net);

// The wires the pattern draws, in sheet coordinates (i, j): every side of a
// live cell's square once, each one ℓ long. From the cells' own (i, j), not
// the vertices': a cylinder's seam vertices carry one copy's coordinates.
std::vector<std::pair<std::array<int, 2>, std::array<int, 2>>> patternWires(const ChebyshevNet& net);

// The same wires merged into maximal straight runs (a wire of the mesh is
// one piece across the live region, broken only where the region is).
std::vector<WireRun> wireRuns(const ChebyshevNet& net);

// The outline of the live region — the path to cut along — as closed loops
// of grid points, outer loops counter-clockwise and holes clockwise (y up),
// so their signed areas add up to the live area (cells sharing an (i, j) in
// a parametric overlap count once). Collinear points are dropped.
std::vector<std::vector<std::array<int, 2>>> liveOutline(const ChebyshevNet& net);

// A cylinder's flattened net is the cylinder cut open (§3.3, Fig. 7): each
// cell lies at its own (i, j), so where a live cell's +i or +j neighbour is
// stored a period away, the pattern closes on itself. One entry per such
// side, on the cell's side (from `from`, one ℓ along `direction`); the same
// wire lies `partner` away, on the neighbour's side. Empty for a disk.
struct ClosingSide {
  std::array<int, 2> from{};
  int direction = 0;  // 0: along i, 1: along j
  std::array<int, 2> partner{};
};
std::vector<ClosingSide> closingSides(const ChebyshevNet& net);

// Twice the signed area of a grid loop, in ℓ² (shoelace).
long long twiceSignedArea(const std::vector<std::array<int, 2>>& loop);

}  // namespace wm
