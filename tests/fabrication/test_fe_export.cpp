// The FE hand-off, read back by VTK's own XML readers and by an Abaqus
// deck parser: element counts, wire directions, shear and the distance from
// the guide equal what the net says. The oracle is a planar rhombic net of
// rhombus angle 60° — an exact Chebyshev net whose every element has wires
// along (1, 0, 0) and (cos 60°, sin 60°, 0) and a shear of exactly 30° —
// lying 0.25 above a flat guide painted W = 3.

#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>

#include "core/guide_surface.h"
#include "fabrication/fe_export.h"
#include "spatial/guide_bvh.h"
#include "test_support.h"

using namespace wm;

namespace {

constexpr double kAlpha = kPi / 3;

GuideSurface flatGuide() {
  TriangleSoup s;
  s.vertices = {Vec3(-5, -5, 0), Vec3(20, -5, 0), Vec3(20, 20, 0), Vec3(-5, 20, 0)};
  s.faces = {{0, 1, 2}, {0, 2, 3}};
  return GuideSurface::fromSoup(s, "flat");
}

ChebyshevNet liftedRhombicNet() {
  ChebyshevNet net = makePlanarRhombicNet(5, 4, 1.0, kAlpha);
  for (int v = 0; v < net.vertexCount(); ++v) net.setPosition(v, net.position(v) + Vec3(0, 0, 0.25));
  net.setCellLive(0, false);  // one cut cell: it is not an element, its lone corner not a node
  return net;
}

}  // namespace

class TestFeExport : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  GuideSurface guide_ = flatGuide();
  GuideBvh bvh_{guide_};
  GuideWeights weights_{std::vector<double>(4, 3.0), 4};

  FeExportInfo write(const QString& name) {
    return writeFeFile(liftedRhombicNet(), &guide_, &bvh_, weights_, LengthUnit::Millimetre, dir_.filePath(name).toStdString());
  }

 private slots:
  void fieldsFollowTheTheory() {
    const NetFields f = computeNetFields(liftedRhombicNet(), &guide_, &bvh_, weights_);
    QCOMPARE(f.cells.size(), size_t(19));
    QCOMPARE(f.vertices.size(), size_t(30 - 1));  // the cut corner's lone vertex is not a node
    for (size_t e = 0; e < f.cells.size(); ++e) {
      QVERIFY((f.wireU[e] - Vec3(1, 0, 0)).norm() < 1e-12);
      QVERIFY((f.wireV[e] - Vec3(std::cos(kAlpha), std::sin(kAlpha), 0)).norm() < 1e-12);
      QVERIFY(std::abs(f.elementShearDeg[e] - 30) < 1e-9);
      QVERIFY(std::abs(f.elementDeviation[e] - 0.25) < 1e-12);
    }
    for (size_t k = 0; k < f.vertices.size(); ++k) {
      QVERIFY(std::abs(f.nodeDeviation[k] - 0.25) < 1e-12);
      QVERIFY(std::abs(f.nodeWeight[k] - 3) < 1e-12);
      QVERIFY(f.nodeEdgeError[k] < 1e-12);  // exact edges
      QVERIFY(std::abs(f.nodeShearDeg[k] - 30) < 1e-9);
    }
  }

  void vtkReadsTheShellMesh() {
    const FeExportInfo info = write("net.vtu");
    QCOMPARE(info.elements, 19);
    auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    reader->SetFileName(dir_.filePath("net.vtu").toUtf8().constData());
    reader->Update();
    vtkUnstructuredGrid* g = reader->GetOutput();
    QCOMPARE(g->GetNumberOfCells(), vtkIdType(19));
    QCOMPARE(g->GetNumberOfPoints(), vtkIdType(29));
    QCOMPARE(g->GetCellType(0), 9);  // VTK_QUAD
    vtkDataArray* u = g->GetCellData()->GetArray("wire_u");
    vtkDataArray* v = g->GetCellData()->GetArray("wire_v");
    vtkDataArray* shear = g->GetCellData()->GetArray("shear_deg");
    QVERIFY(u && v && shear);
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
      QVERIFY(std::abs(u->GetComponent(c, 0) - 1) < 1e-12);
      QVERIFY(std::abs(v->GetComponent(c, 1) - std::sin(kAlpha)) < 1e-12);
      QVERIFY(std::abs(shear->GetTuple1(c) - 30) < 1e-9);
    }
    for (const char* a : {"shear_deg", "deviation", "edge_error", "W"}) QVERIFY2(g->GetPointData()->GetArray(a), a);
    QVERIFY(std::abs(g->GetPointData()->GetArray("W")->GetTuple1(3) - 3) < 1e-12);
  }

  void theVtpCarriesTheNetAndTheGuideBesideIt() {
    const FeExportInfo info = write("fields.vtp");
    QCOMPARE(info.files.size(), size_t(2));
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(dir_.filePath("fields.vtp").toUtf8().constData());
    reader->Update();
    QCOMPARE(reader->GetOutput()->GetNumberOfPolys(), vtkIdType(19));
    QVERIFY(std::abs(reader->GetOutput()->GetPointData()->GetArray("deviation")->GetTuple1(0) - 0.25) < 1e-12);
    auto guide = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    guide->SetFileName(dir_.filePath("fields-guide.vtp").toUtf8().constData());
    guide->Update();
    QCOMPARE(guide->GetOutput()->GetNumberOfPolys(), vtkIdType(2));
    QCOMPARE(guide->GetOutput()->GetPointData()->GetArray("W")->GetTuple1(2), 3.0);
  }

  // The deck as Abaqus reads it: the keyword blocks, one node line per node,
  // one S4 line per element, one distribution line per element with the
  // element's two wire directions.
  void theAbaqusDeckHasNodesElementsAndWireOrientations() {
    write("net.inp");
    QFile f(dir_.filePath("net.inp"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QString block;
    int nodes = 0, elements = 0, directions = 0, wires = 0;
    for (const QString& raw : QString::fromUtf8(f.readAll()).split('\n')) {
      const QString line = raw.trimmed();
      if (line.isEmpty()) continue;
      if (line.startsWith("** WIRE ")) {
        const QStringList v = line.mid(8).split(',');
        if (v.size() == 9) {
          ++wires;
          QVERIFY(std::abs(v[7].toDouble() - 30) < 1e-6);
        }
        continue;
      }
      if (line.startsWith("**")) continue;
      if (line.startsWith('*')) {
        block = line.section(',', 0, 0).toUpper();
        if (block == "*ELEMENT") QVERIFY(line.contains("TYPE=S4") && line.contains("ELSET=NET"));
        continue;
      }
      const QStringList v = line.split(',');
      if (block == "*NODE") {
        QCOMPARE(v.size(), 4);
        QVERIFY(std::abs(v[3].toDouble() - 0.25) < 1e-9);
        ++nodes;
      } else if (block == "*ELEMENT") {
        QCOMPARE(v.size(), 5);
        for (int k = 1; k < 5; ++k) QVERIFY(v[k].toInt() >= 1 && v[k].toInt() <= 29);
        ++elements;
      } else if (block == "*DISTRIBUTION" && !v[0].trimmed().isEmpty()) {
        QCOMPARE(v.size(), 7);
        QVERIFY(std::abs(v[1].toDouble() - 1) < 1e-9);                     // local 1: the i-wires
        QVERIFY(std::abs(v[4].toDouble() - std::cos(kAlpha)) < 1e-9);      // the 1–2 plane through the j-wires
        ++directions;
      }
    }
    QCOMPARE(nodes, 29);
    QCOMPARE(elements, 19);
    QCOMPARE(directions, 19);
    QCOMPARE(wires, 19);
  }

  void badRequestsAreRefused() {
    WM_EXPECT_ERROR(write("net.stl"), ErrorKind::Usage, "net.stl", ".vtu, .vtp or .inp");
    WM_EXPECT_ERROR(writeFeFile(ChebyshevNet(1.0), nullptr, nullptr, {}, LengthUnit::Millimetre, dir_.filePath("e.vtu").toStdString()),
                    ErrorKind::Usage, "no live cells");
    // Without a guide the fields are still written: no deviation, W = 1.
    const NetFields f = computeNetFields(liftedRhombicNet(), nullptr, nullptr, {});
    QVERIFY(!f.hasGuide);
    QCOMPARE(f.nodeWeight[0], 1.0);
  }
};

QTEST_GUILESS_MAIN(TestFeExport)
#include "test_fe_export.moc"
