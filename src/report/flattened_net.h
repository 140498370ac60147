#pragma once
// The flattened net (§4, Fig. 10 column 1) as a cutting pattern at true
// scale: the wire mesh before it is sheared onto the guide is a square grid
// of pitch ℓ, so cell (i, j) is the square [iℓ, (i+1)ℓ] × [jℓ, (j+1)ℓ] of the
// sheet. Drawn: the sheet's outline and size, the live cells' grid, cut cells
// dashed, and the wires (edges of live cells) — at true scale in the
// design's unit (a design in metres exports a sheet 1000× the millimetres). Cells in a parametric overlap (§4.2.3) are crossed in
// red and counted in the caption: such a design cannot be cut from one sheet
// until one side is cut away. Optionally each live cell is shaded by its
// mean |γ| (blue none → yellow at γmax, red beyond), as in the workbench's
// parameter-domain view, for reports.

#include <QColor>
#include <array>
#include <utility>
#include <vector>
#include <QImage>
#include <QSize>
#include <QString>

#include "core/chebyshev_net.h"
#include "core/length_unit.h"
#include "fabrication/roll_layout.h"

namespace wm::ui {

struct FlattenedNetInfo {
  double sheetWidth = 0, sheetHeight = 0;  // in `unit`
  double margin = 10;                      // around the sheet, for the caption (in `unit`; 10 mm in files)
  LengthUnit unit = LengthUnit::Millimetre;
  int wires = 0, liveCells = 0, cutCells = 0;
  int overlappingCells = 0;  // live cells sharing their (i, j) with another
  int closingSides = 0;      // a cylinder's: the sides where the pattern closes on itself (fabrication/flat_pattern.h)
};

struct FlattenedNetOptions {
  QString caption;          // appended to the size line (the net's name)
  double shadeShear = 0;    // > 0: shade live cells by mean |γ| against this γmax (radians)
  LengthUnit unit = LengthUnit::Millimetre;  // what the net's lengths are in (the guide's unit)
};

// Writes `path` as SVG or PDF (by its extension) at true scale: one unit of
// `options.unit` is that many millimetres on the page. Throws WireMeshError: Usage for another extension or an empty net,
// Io when the file cannot be written.
FlattenedNetInfo writeFlattenedNet(const ChebyshevNet& net, const QString& path, const FlattenedNetOptions& options = {});

// The same pattern drawn into an image of `size` (a thumbnail for reports),
// the margin in proportion to the sheet.
QImage renderFlattenedNet(const ChebyshevNet& net, QSize size, const FlattenedNetOptions& options = {});

// A roll layout (fabrication/roll_layout.h) drawn at true scale as SVG or
// PDF: the flattened net with each cell in its sheet's colour and the seams
// in red, and below it the roll with the sheets laid as planned, numbered,
// and a caption with the roll used and the waste.
void writeRollLayout(const ChebyshevNet& net, const RollLayout& layout, LengthUnit unit, const QString& path, const QString& caption = {});

// The colour of a cell with mean |γ| `shear` against γmax: the shared scale
// of the parameter-domain view and the shaded pattern.
QColor shearColour(double shear, double shearLimit);

}  // namespace wm::ui
