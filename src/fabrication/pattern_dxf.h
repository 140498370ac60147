#pragma once
// The flattened net as a DXF drawing for a cutting table or CAD, through
// dxflib (Debian's libdxflib): true scale in the design's unit ($INSUNITS
// says which), y up, the sheet's lower-left corner at the origin, and one
// layer per kind of line so the operator can switch them:
//
//   SHEET       the sheet's outline (the rectangle bought from the roll)
//   LIVE_CELLS  the outline of the live region: the path to cut along
//   WIRES       every wire as one line per straight run
//   CUT_CELLS   the cells cut away (§4.2.2), each a closed square
//   OVERLAPS    cells in a parametric overlap (§4.2.3), crossed
//   LABELS      the caption: sheet size, ℓ, counts
//
// Written atomically (core/atomic_file.h).

#include <string>

#include "core/chebyshev_net.h"
#include "core/length_unit.h"

namespace wm {

struct PatternDxfInfo {
  double sheetWidth = 0, sheetHeight = 0;  // in the unit
  int liveCells = 0, cutCells = 0, overlappingCells = 0;
  int wireRuns = 0, outlineLoops = 0;
  int closingSides = 0;  // a cylinder's, on layer CLOSING_SEAM (both edges of each)
};

// The DXF $INSUNITS code of a unit (mm 4, cm 5, m 6, in 1).
int dxfInsUnits(LengthUnit unit);

// Throws WireMeshError: Usage for a net without live cells, Io when the file
// cannot be written (naming it).
PatternDxfInfo writePatternDxf(const ChebyshevNet& net, LengthUnit unit, const std::string& path,
                               const std::string& caption = {});

}  // namespace wm
