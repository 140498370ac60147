// The DXF pattern at true scale, read back by two readers that are not ours:
// dxflib's own parser and, as a CAD program would, ezdxf (Debian's
// python3-ezdxf). Sizes, layers and the unit must be what the net says.

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <dl_creationadapter.h>
#include <dl_dxf.h>

#include <cmath>
#include <map>

#include "fabrication/flat_pattern.h"
#include "fabrication/pattern_dxf.h"
#include "test_support.h"

using namespace wm;

namespace {

// What dxflib's reader sees: header integers, lines and polylines per layer.
struct Reader : DL_CreationAdapter {
  std::map<std::string, int> ints;
  std::map<std::string, double> lineLength;  // per layer
  std::map<std::string, std::vector<std::vector<std::array<double, 2>>>> polylines;
  std::vector<std::string> layers, texts;
  void setVariableInt(const std::string& key, int value, int) override { ints[key] = value; }
  void addLayer(const DL_LayerData& d) override { layers.push_back(d.name); }
  void addLine(const DL_LineData& d) override {
    lineLength[attributes.getLayer()] += std::hypot(d.x2 - d.x1, d.y2 - d.y1);
  }
  void addPolyline(const DL_PolylineData&) override { polylines[attributes.getLayer()].emplace_back(); }
  void addVertex(const DL_VertexData& d) override { polylines[attributes.getLayer()].back().push_back({d.x, d.y}); }
  void addText(const DL_TextData& d) override { texts.push_back(d.text); }
};

double shoelace(const std::vector<std::array<double, 2>>& p) {
  double a = 0;
  for (size_t k = 0; k < p.size(); ++k) a += p[k][0] * p[(k + 1) % p.size()][1] - p[(k + 1) % p.size()][0] * p[k][1];
  return a / 2;
}

// A 7 × 4 net of ℓ = 0.05 m with a hole and a cut corner.
ChebyshevNet partInMetres() {
  ChebyshevNet net = makePlanarRhombicNet(7, 4, 0.05, kPi / 2);
  for (int c = 0; c < net.cellCount(); ++c)
    if ((net.cell(c).i == 3 && net.cell(c).j == 1) || (net.cell(c).i == 6 && net.cell(c).j == 3)) net.setCellLive(c, false);
  return net;
}

}  // namespace

class TestPatternDxf : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  // A cylinder of 8 square cells round and 3 high, flattened cut open: its
  // closing seam is 3 wires, drawn on both edges of the pattern that meet.
  void aCylindersClosingSeamHasItsOwnLayer() {
    const int n = 8, rows = 3;
    const ChebyshevNet tube = test::squareCylinder(n, rows, 0.05);
    const std::string path = dir_.filePath("tube.dxf").toStdString();
    QCOMPARE(writePatternDxf(tube, LengthUnit::Metre, path).closingSides, rows);
    Reader r;
    DL_Dxf dxf;
    QVERIFY(dxf.in(path, &r));
    QVERIFY(std::abs(r.lineLength["CLOSING_SEAM"] - 2 * rows * 0.05) < 1e-12);
  }

  void dxflibReadsBackTheSizesInTheUnit() {
    const ChebyshevNet net = partInMetres();
    const std::string path = dir_.filePath("part.dxf").toStdString();
    const PatternDxfInfo info = writePatternDxf(net, LengthUnit::Metre, path, "part");
    QCOMPARE(info.sheetWidth, 7 * 0.05);
    Reader r;
    DL_Dxf dxf;
    QVERIFY(dxf.in(path, &r));
    QCOMPARE(r.ints["$INSUNITS"], 6);  // metres
    for (const char* l : {"SHEET", "LIVE_CELLS", "WIRES", "CUT_CELLS", "OVERLAPS", "LABELS", "CLOSING_SEAM"})
      QVERIFY2(std::find(r.layers.begin(), r.layers.end(), l) != r.layers.end(), l);
    QCOMPARE(info.closingSides, 0);  // a disk
    QCOMPARE(r.lineLength["CLOSING_SEAM"], 0.0);
    // The sheet: 0.35 × 0.2 m at the origin.
    QCOMPARE(r.polylines["SHEET"].size(), size_t(1));
    double xmax = 0, ymax = 0;
    for (const auto& p : r.polylines["SHEET"][0]) xmax = std::max(xmax, p[0]), ymax = std::max(ymax, p[1]);
    QVERIFY(std::abs(xmax - 0.35) < 1e-12 && std::abs(ymax - 0.2) < 1e-12);
    // The cut path encloses the live area; the wires are ℓ per unit side.
    double area = 0;
    for (const auto& loop : r.polylines["LIVE_CELLS"]) area += shoelace(loop);
    QVERIFY(std::abs(area - net.liveCellCount() * 0.05 * 0.05) < 1e-12);
    QVERIFY(std::abs(r.lineLength["WIRES"] - patternWires(net).size() * 0.05) < 1e-10);
    QCOMPARE(r.polylines["CUT_CELLS"].size(), size_t(2));
    QCOMPARE(r.texts.size(), size_t(1));
    QVERIFY(r.texts[0].find("0.35 x 0.2 m") != std::string::npos);
  }

  // ezdxf is what the issue names as the independent reader: a CAD
  // program's view of the same file.
  void ezdxfReadsTheSameDrawing() {
    const ChebyshevNet net = partInMetres();
    const QString path = dir_.filePath("ez.dxf");
    writePatternDxf(net, LengthUnit::Inch, path.toStdString());
    const char* script = R"(
import sys, ezdxf, math
doc = ezdxf.readfile(sys.argv[1])
msp = doc.modelspace()
def loops(layer):
    out = []
    for e in msp.query('LWPOLYLINE POLYLINE[layer=="%s"]' % layer):
        pts = [(p[0], p[1]) for p in (e.get_points('xy') if e.dxftype() == 'LWPOLYLINE' else [(v.dxf.location.x, v.dxf.location.y) for v in e.vertices])]
        out.append(pts)
    return out
def area(p):
    return sum(p[k][0] * p[(k + 1) % len(p)][1] - p[(k + 1) % len(p)][0] * p[k][1] for k in range(len(p))) / 2
sheet = loops('SHEET')[0]
wires = sum(math.hypot(e.dxf.end.x - e.dxf.start.x, e.dxf.end.y - e.dxf.start.y) for e in msp.query('LINE[layer=="WIRES"]'))
print(doc.header['$INSUNITS'], max(p[0] for p in sheet), max(p[1] for p in sheet),
      sum(area(l) for l in loops('LIVE_CELLS')), wires, len(loops('CUT_CELLS')), ' '.join(sorted(l.dxf.name for l in doc.layers)))
)";
    QProcess p;
    p.start("/usr/bin/python3", {"-c", script, path});  // Debian's, which sees python3-ezdxf
    QVERIFY(p.waitForFinished(60000));
    QVERIFY2(p.exitCode() == 0, qPrintable("python3-ezdxf (scripts/install-deps.sh installs it): " + p.readAllStandardError()));
    const QStringList f = QString::fromUtf8(p.readAllStandardOutput()).trimmed().split(' ');
    QVERIFY2(f.size() >= 7, qPrintable(f.join(' ')));
    QCOMPARE(f[0].toInt(), 1);  // inches
    QVERIFY(std::abs(f[1].toDouble() - 0.35) < 1e-12);
    QVERIFY(std::abs(f[2].toDouble() - 0.2) < 1e-12);
    QVERIFY(std::abs(f[3].toDouble() - net.liveCellCount() * 0.0025) < 1e-12);
    QVERIFY(std::abs(f[4].toDouble() - patternWires(net).size() * 0.05) < 1e-10);
    QCOMPARE(f[5].toInt(), 2);
    for (const char* l : {"SHEET", "LIVE_CELLS", "WIRES", "CUT_CELLS", "OVERLAPS", "LABELS"}) QVERIFY2(f.contains(l), l);
  }

  void badRequestsAreRefusedNamingTheFile() {
    ChebyshevNet empty(1.0);
    WM_EXPECT_ERROR(writePatternDxf(empty, LengthUnit::Millimetre, dir_.filePath("e.dxf").toStdString()), ErrorKind::Usage,
                    "e.dxf", "no live cells");
    WM_EXPECT_ERROR(writePatternDxf(partInMetres(), LengthUnit::Millimetre, "/nonexistent-dir/p.dxf"), ErrorKind::Io,
                    "/nonexistent-dir/p.dxf");
  }
};

QTEST_GUILESS_MAIN(TestPatternDxf)
#include "test_pattern_dxf.moc"
