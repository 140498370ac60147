// The 3D net written for CAD and ParaView: the live vertices and every wire
// once, positions exact, the same counts in OBJ, PLY and VTK, a cut cell's
// lone vertices left out, and a bad extension refused by name.

#include "io/net_export.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTextStream>

#include "core/error.h"
#include "test_support.h"

using namespace wm;

namespace {

QStringList linesOf(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
}

int countStarting(const QStringList& lines, const QString& prefix) {
  int n = 0;
  for (const QString& l : lines) n += l.startsWith(prefix);
  return n;
}

}  // namespace

class TestNetExport : public QObject {
  Q_OBJECT
 private slots:
  void objHasEveryLiveVertexAndWireOnceAtExactPositions() {
    const ChebyshevNet net = makePlanarRhombicNet(3, 2, 2.5, kPi / 2 - 0.3);  // 4 × 3 vertices
    QTemporaryDir dir;
    const std::string path = dir.filePath("net.obj").toStdString();
    const NetExportInfo info = writeNetFile(net, path);
    QCOMPARE(info.vertices, 12);
    QCOMPARE(info.wires, 3 * 3 + 4 * 2);
    const QStringList lines = linesOf(QString::fromStdString(path));
    QCOMPARE(countStarting(lines, "v "), 12);
    QCOMPARE(countStarting(lines, "l "), 17);
    // Every wire is ℓ long in the file's own numbers.
    std::vector<Vec3> v;
    for (const QString& l : lines)
      if (l.startsWith("v ")) {
        const QStringList p = l.split(' ');
        v.emplace_back(p[1].toDouble(), p[2].toDouble(), p[3].toDouble());
      }
    for (const QString& l : lines)
      if (l.startsWith("l ")) {
        const QStringList p = l.split(' ');
        QVERIFY(std::abs((v[p[1].toInt() - 1] - v[p[2].toInt() - 1]).norm() - 2.5) < 1e-14);
      }
  }

  void plyAndVtkStateTheSameCountsAndCarryTheShear() {
    ChebyshevNet net = makePlanarRhombicNet(3, 3, 1.0, kPi / 2 - 0.2);
    // Cut the corner cell (2, 2): its far corner vertex belongs to no live cell.
    for (int c = 0; c < net.cellCount(); ++c)
      if (net.cell(c).i == 2 && net.cell(c).j == 2) net.setCellLive(c, false);
    QTemporaryDir dir;
    const NetExportInfo ply = writeNetFile(net, dir.filePath("net.ply").toStdString());
    const NetExportInfo vtk = writeNetFile(net, dir.filePath("net.VTK").toStdString());
    QCOMPARE(ply.vertices, 15);
    QCOMPARE(ply.wires, 24 - 2);
    QCOMPARE(vtk.vertices, ply.vertices);
    QCOMPARE(vtk.wires, ply.wires);
    const QStringList p = linesOf(dir.filePath("net.ply"));
    QVERIFY(p.contains("element vertex 15") && p.contains("element edge 22") && p.contains("property double shear_deg"));
    const QStringList k = linesOf(dir.filePath("net.VTK"));
    QVERIFY(k.contains("POINTS 15 double") && k.contains("LINES 22 66") && k.contains("SCALARS shear_deg double 1"));
    // The shear column: every vertex of these rhombi has |γ| = 0.2 rad.
    const int header = static_cast<int>(p.indexOf("end_header"));
    for (int r = header + 1; r <= header + 15; ++r) QVERIFY(std::abs(p[r].split(' ')[3].toDouble() - 0.2 * 180 / kPi) < 1e-9);
  }

  void anotherExtensionOrAnEmptyNetIsRefusedByName() {
    const ChebyshevNet net = makePlanarRhombicNet(2, 2, 1.0, kPi / 2);
    QTemporaryDir dir;
    WM_EXPECT_ERROR(writeNetFile(net, dir.filePath("net.stl").toStdString()), ErrorKind::Usage, "net.stl", ".obj, .ply or .vtk");
    ChebyshevNet cut = net;
    for (int c = 0; c < cut.cellCount(); ++c) cut.setCellLive(c, false);
    WM_EXPECT_ERROR(writeNetFile(cut, dir.filePath("net.obj").toStdString()), ErrorKind::Usage, "no live cells");
    WM_EXPECT_ERROR(writeNetFile(net, "/nonexistent-folder/net.obj"), ErrorKind::Io, "net.obj");
  }
};

QTEST_APPLESS_MAIN(TestNetExport)
#include "test_net_export.moc"
