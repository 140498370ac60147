#include "fabrication/pattern_dxf.h"

#include <dl_dxf.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <unistd.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/format.h"
#include "design/net_edits.h"
#include "fabrication/flat_pattern.h"

namespace wm {

int dxfInsUnits(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::Millimetre: return 4;
    case LengthUnit::Centimetre: return 5;
    case LengthUnit::Metre: return 6;
    case LengthUnit::Inch: return 1;
  }
  return 0;
}

namespace {

struct Layer {
  const char* name;
  int colour;  // AutoCAD colour index
};
constexpr Layer kLayers[] = {{"SHEET", 7},    {"LIVE_CELLS", 3}, {"WIRES", 5},         {"CUT_CELLS", 8},
                              {"OVERLAPS", 1}, {"LABELS", 7},     {"CLOSING_SEAM", 30}};

DL_Attributes on(const char* layer) { return DL_Attributes(layer, 256, 0, "BYLAYER", 1.0); }  // colour and line type by layer

void closedPolyline(DL_Dxf& dxf, DL_WriterA& dw, const char* layer, const std::vector<std::array<double, 2>>& points) {
  dxf.writePolyline(dw, DL_PolylineData(static_cast<int>(points.size()), 0, 0, 1), on(layer));
  for (const auto& p : points) dxf.writeVertex(dw, DL_VertexData(p[0], p[1], 0.0, 0.0));
  dxf.writePolylineEnd(dw);
}

// A file name for dxflib's writer (it opens a path itself) that nobody else
// uses; the bytes are then moved into place atomically.
std::string scratchPath() {
  std::string t = (std::filesystem::temp_directory_path() / "wiremesh-dxf-XXXXXX").string();
  const int fd = ::mkstemp(t.data());
  if (fd < 0) throw WireMeshError(ErrorKind::Io, "cannot create a temporary file for the DXF writer in " + t);
  ::close(fd);
  return t;
}

}  // namespace

PatternDxfInfo writePatternDxf(const ChebyshevNet& net, LengthUnit unit, const std::string& path, const std::string& caption) {
  PatternDxfInfo info;
  info.liveCells = net.liveCellCount();
  if (info.liveCells == 0) throw WireMeshError(ErrorKind::Usage, path + ": the net has no live cells to flatten");
  info.cutCells = net.cellCount() - info.liveCells;
  const SheetExtent e = sheetExtent(net);
  const double ell = net.edgeLength();
  info.sheetWidth = e.width() * ell;
  info.sheetHeight = e.height() * ell;
  auto xy = [&](int i, int j) { return std::array<double, 2>{(i - e.iMin) * ell, (j - e.jMin) * ell}; };

  const std::string scratch = scratchPath();
  struct Remove {
    std::string p;
    ~Remove() { std::remove(p.c_str()); }
  } remove{scratch};
  {
    DL_Dxf dxf;
    std::unique_ptr<DL_WriterA> dw(dxf.out(scratch.c_str(), DL_Codes::AC1015));
    if (!dw) throw WireMeshError(ErrorKind::Io, path + ": the DXF writer cannot open its temporary file");
    // Header: the unit, metric or not, and the drawing's extent.
    dxf.writeHeader(*dw);
    dw->dxfString(9, "$INSUNITS");
    dw->dxfInt(70, dxfInsUnits(unit));
    dw->dxfString(9, "$MEASUREMENT");
    dw->dxfInt(70, unit == LengthUnit::Inch ? 0 : 1);
    dw->dxfString(9, "$EXTMIN");
    dw->dxfReal(10, 0.0), dw->dxfReal(20, 0.0), dw->dxfReal(30, 0.0);
    dw->dxfString(9, "$EXTMAX");
    dw->dxfReal(10, info.sheetWidth), dw->dxfReal(20, info.sheetHeight), dw->dxfReal(30, 0.0);
    dw->sectionEnd();
    // Tables: line types, the layers, a text style, the rest as dxflib's
    // writing guide orders them (AutoCAD refuses a 2000 file without them).
    dw->sectionTables();
    dxf.writeVPort(*dw);
    dw->tableLinetypes(3);
    dxf.writeLinetype(*dw, DL_LinetypeData("BYBLOCK", "", 0, 0, 0.0));
    dxf.writeLinetype(*dw, DL_LinetypeData("BYLAYER", "", 0, 0, 0.0));
    dxf.writeLinetype(*dw, DL_LinetypeData("CONTINUOUS", "Solid line", 0, 0, 0.0));
    dw->tableEnd();
    dw->tableLayers(static_cast<int>(std::size(kLayers)) + 1);
    dxf.writeLayer(*dw, DL_LayerData("0", 0), DL_Attributes("", 7, 0, "CONTINUOUS", 1.0));
    for (const Layer& l : kLayers) dxf.writeLayer(*dw, DL_LayerData(l.name, 0), DL_Attributes("", l.colour, 0, "CONTINUOUS", 1.0));
    dw->tableEnd();
    dw->tableStyle(1);
    dxf.writeStyle(*dw, DL_StyleData("Standard", 0, 0.0, 1.0, 0.0, 0, 2.5, "txt", ""));
    dw->tableEnd();
    dxf.writeView(*dw);
    dxf.writeUcs(*dw);
    dw->tableAppid(1);
    dxf.writeAppid(*dw, "ACAD");
    dw->tableEnd();
    dxf.writeDimStyle(*dw, 1, 1, 1, 1, 1);
    dxf.writeBlockRecord(*dw);
    dw->tableEnd();
    dw->sectionEnd();
    dw->sectionBlocks();
    for (const char* b : {"*Model_Space", "*Paper_Space", "*Paper_Space0"}) {
      dxf.writeBlock(*dw, DL_BlockData(b, 0, 0.0, 0.0, 0.0));
      dxf.writeEndBlock(*dw, b);
    }
    dw->sectionEnd();

    dw->sectionEntities();
    closedPolyline(dxf, *dw, "SHEET", {xy(e.iMin, e.jMin), xy(e.iMax, e.jMin), xy(e.iMax, e.jMax), xy(e.iMin, e.jMax)});
    const auto outline = liveOutline(net);
    info.outlineLoops = static_cast<int>(outline.size());
    for (const auto& loop : outline) {
      std::vector<std::array<double, 2>> pts;
      for (const auto& p : loop) pts.push_back(xy(p[0], p[1]));
      closedPolyline(dxf, *dw, "LIVE_CELLS", pts);
    }
    const auto runs = wireRuns(net);
    info.wireRuns = static_cast<int>(runs.size());
    for (const WireRun& r : runs) {
      const auto a = xy(r.from[0], r.from[1]), b = xy(r.to[0], r.to[1]);
      dxf.writeLine(*dw, DL_LineData(a[0], a[1], 0.0, b[0], b[1], 0.0), on("WIRES"));
    }
    for (const NetCell& c : net.cells())
      if (!c.live) closedPolyline(dxf, *dw, "CUT_CELLS", {xy(c.i, c.j), xy(c.i + 1, c.j), xy(c.i + 1, c.j + 1), xy(c.i, c.j + 1)});
    const auto overlapping = overlappingCells(net);
    info.overlappingCells = static_cast<int>(overlapping.size());
    for (int k : overlapping) {
      const NetCell& c = net.cell(k);
      const auto a = xy(c.i, c.j), b = xy(c.i + 1, c.j + 1), d = xy(c.i + 1, c.j), f = xy(c.i, c.j + 1);
      dxf.writeLine(*dw, DL_LineData(a[0], a[1], 0.0, b[0], b[1], 0.0), on("OVERLAPS"));
      dxf.writeLine(*dw, DL_LineData(d[0], d[1], 0.0, f[0], f[1], 0.0), on("OVERLAPS"));
    }
    // A cylinder cut open (flat_pattern.h): both edges of each side where the
    // pattern closes on itself, to be joined wire to wire when it is wrapped.
    const auto closing = closingSides(net);
    info.closingSides = static_cast<int>(closing.size());
    for (const ClosingSide& c : closing)
      for (const std::array<int, 2>& at : {c.from, std::array<int, 2>{c.from[0] + c.partner[0], c.from[1] + c.partner[1]}}) {
        const auto a = xy(at[0], at[1]), b = c.direction == 0 ? xy(at[0] + 1, at[1]) : xy(at[0], at[1] + 1);
        dxf.writeLine(*dw, DL_LineData(a[0], a[1], 0.0, b[0], b[1], 0.0), on("CLOSING_SEAM"));
      }
    // The caption above the sheet, a text height of 2% of the sheet.
    std::ostringstream text;
    const char* u = unitSymbol(unit);
    text << "sheet " << numberText(info.sheetWidth) << " x " << numberText(info.sheetHeight) << " " << u << ", l = "
         << numberText(ell) << " " << u << ", " << info.liveCells << " live cells" << (caption.empty() ? "" : " - " + caption);
    const double h = 0.02 * std::max(info.sheetWidth, info.sheetHeight);
    dxf.writeText(*dw, DL_TextData(0.0, info.sheetHeight + h, 0.0, 0.0, 0.0, 0.0, h, 1.0, 0, 0, 0, text.str(), "Standard", 0.0),
                  on("LABELS"));
    dw->sectionEnd();
    dxf.writeObjects(*dw);
    dxf.writeObjectsEnd(*dw);
    dw->dxfEOF();
    dw->close();
  }
  std::ifstream in(scratch, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in && !in.eof()) throw WireMeshError(ErrorKind::Io, path + ": the DXF writer's output could not be read back");
  writeFileAtomically(path, bytes.str());
  return info;
}

}  // namespace wm
