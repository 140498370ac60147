#pragma once
// The flattened net (§4, Fig. 10 column 1) as a cutting pattern at true
// scale: the wire mesh before it is sheared onto the guide is a square grid
// of pitch ℓ, so cell (i, j) is the square [iℓ, (i+1)ℓ] × [jℓ, (j+1)ℓ] of the
// sheet. Drawn: the sheet's outline and size, the live cells' grid, cut cells
// dashed, and the wires (edges of live cells) — in millimetres when the
// design's unit is mm.

#include <QString>

#include "model/chebyshev_net.h"

namespace wm::ui {

struct FlattenedNetInfo {
  double sheetWidth = 0, sheetHeight = 0;  // model units (mm)
  double margin = 10;                      // around the sheet, for the caption
  int wires = 0, liveCells = 0, cutCells = 0;
};

// Writes `path` as SVG or PDF (by its extension) at true scale (1 model unit
// = 1 mm). Throws WireMeshError: Usage for another extension or an empty net,
// Io when the file cannot be written.
FlattenedNetInfo writeFlattenedNet(const ChebyshevNet& net, const QString& path, const QString& caption = {});

}  // namespace wm::ui
