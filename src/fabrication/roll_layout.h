#pragma once
// Wire mesh comes on rolls of a fixed width. Does the flattened net (a square
// grid of pitch ℓ, fabrication/flat_pattern.h) fit across the roll, and if
// not, which sheets cut along wires do, where are their seams, and how much
// roll do they use?
//
// The wires lie either straight (parallel to the roll's edges) or on the
// bias (at ±45°, common for drape). A sheet's footprint on the roll is the
// box of its cells in that frame: straight, Δi·ℓ across and Δj·ℓ along (or
// turned 90°); on the bias, (range of j − i)·ℓ/√2 across and (range of
// i + j)·ℓ/√2 along. A net too wide is cut along wire lines into strips
// (straight) or square blocks (bias) no wider than the roll, each split into
// its connected pieces; the cut lines' offset and direction are chosen for
// the shortest roll. Sheets are laid on the roll in shelves (first fit by
// decreasing length, each turned to its shorter length when it fits across).

#include <array>
#include <string>
#include <vector>

#include "core/chebyshev_net.h"

namespace wm {

enum class WireOrientation { Straight, Bias };

struct RollSpec {
  double width = 0;  // across the roll, in the design's unit
  WireOrientation wires = WireOrientation::Straight;
  double gap = 0;    // kept between sheets on the roll (a saw kerf, handling), ≥ 0
  // Also cut a net that fits whole when sheets use less roll (seams for
  // material: a cross-shaped net wastes most of its bounding box).
  bool splitToSave = false;
};

struct RollSheet {
  std::vector<std::array<int, 2>> cells;  // the live cells (i, j) it holds
  std::array<int, 4> box{};               // iMin, jMin, iMax, jMax of its cells (exclusive max)
  double across = 0, along = 0;           // footprint as laid (after `turned`)
  double x = 0, y = 0;                    // its footprint's corner on the roll: x across, y along from the roll's start
  bool turned = false;                    // laid turned by 90°
};

// Where two sheets meet: the shared run of a wire line, to be joined.
struct RollSeam {
  int sheetA = 0, sheetB = 0;  // sheetA < sheetB (a closing seam: sheetA's side, sheetB's one `closesTo` on; either order, or one sheet)
  int direction = 0;           // 0: along i (the line j = `line`), 1: along j (the line i = `line`)
  int line = 0, from = 0, to = 0;  // the run [from, to) along the line, in cells
  double length = 0;           // (to − from)·ℓ
  // A cylinder's closing seam (§3.3, Fig. 7): the flattened net is the
  // cylinder cut open, and this run of sheetA's side is the same wire as the
  // run of sheetB's side one period (i, j) on; {0, 0}: an ordinary seam.
  std::array<int, 2> closesTo{0, 0};
  bool closing() const { return closesTo[0] != 0 || closesTo[1] != 0; }
};

struct RollLayout {
  RollSpec roll;
  bool fitsWhole = false;      // the net fits across the roll as it is (one sheet, unless splitToSave found a shorter layout)
  std::vector<RollSheet> sheets;
  std::vector<RollSeam> seams;
  double lengthUsed = 0;       // of the roll
  double materialArea = 0;     // roll width × length used
  double netArea = 0;          // live cells × ℓ²
  double waste = 0;            // materialArea − netArea
  double wasteFraction() const { return materialArea > 0 ? waste / materialArea : 0; }
  double seamLength() const;
};

// The seams list every run where sheets meet, and for a cylinder every run
// where the flattened net closes on itself (sheet to sheet, or a sheet to
// itself when the net fits whole).
// Throws WireMeshError(Usage) for a net without live cells, a width that is
// not a positive number or narrower than one cell (ℓ straight, √2·ℓ on the
// bias), or a negative gap.
RollLayout planRollLayout(const ChebyshevNet& net, const RollSpec& roll);

const char* wireOrientationName(WireOrientation w);  // "straight", "bias"

}  // namespace wm
