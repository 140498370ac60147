// Mesh IO: every supported format round-trips, and every kind of broken file
// is rejected with an error that names the file and the problem.

#include "core/guide_surface.h"
#include "design/example_guides.h"
#include "io/mesh_io.h"
#include "test_support.h"

using namespace wm;

class TestMeshIo : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  std::string path(const std::string& name) { return dir_.filePath(QString::fromStdString(name)).toStdString(); }

 private slots:
  void roundTripKeepsTopologyAndFloatPrecision_data() {
    QTest::addColumn<QString>("ext");
    QTest::newRow("obj") << ".obj";
    QTest::newRow("off") << ".off";
    QTest::newRow("ply") << ".ply";
  }
  // OpenMesh's readers parse coordinates in single precision: a mesh file keeps
  // geometry to float accuracy (the project file is the exact store). Once read,
  // writing and reading again is exact: our writers print 17 significant digits.
  void roundTripKeepsTopologyAndFloatPrecision() {
    QFETCH(QString, ext);
    const GuideSurface g = makeExampleGuide("facade", 10);
    const std::string p = path("rt" + ext.toStdString());
    writeGuideFile(g, p);
    const GuideSurface back = readGuideFile(p);
    QCOMPARE(back.vertexCount(), g.vertexCount());
    QCOMPARE(back.faceCount(), g.faceCount());
    const double tol = 1e-7 * g.boundingBox().diagonal();
    for (int v = 0; v < g.vertexCount(); ++v) QVERIFY((back.position(v) - g.position(v)).norm() < tol);
    for (int f = 0; f < g.faceCount(); ++f) QVERIFY(back.faceVertices(f) == g.faceVertices(f));

    const std::string p2 = path("rt2" + ext.toStdString());
    writeGuideFile(back, p2);
    const GuideSurface again = readGuideFile(p2);
    for (int v = 0; v < g.vertexCount(); ++v) QVERIFY(again.position(v) == back.position(v));
  }

  void stlRoundTripKeepsSinglePrecisionAndTopology() {
    const GuideSurface g = makeExampleGuide("cap", 8);
    const std::string p = path("rt.stl");
    writeGuideFile(g, p);
    const GuideSurface back = readGuideFile(p);
    // STL stores triangles only; the reader merges equal corners back into vertices.
    QCOMPARE(back.faceCount(), g.faceCount());
    QCOMPARE(back.vertexCount(), g.vertexCount());
    QCOMPARE(back.boundaryLoopCount(), 1);
    const double tol = 1e-6 * g.boundingBox().diagonal();
    QVERIFY((back.boundingBox().min - g.boundingBox().min).norm() < tol);
    QVERIFY((back.boundingBox().max - g.boundingBox().max).norm() < tol);
  }

  void polygonsAreFanTriangulated() {
    const auto p = test::writeText(dir_, "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    const TriangleSoup soup = readTriangleSoup(p);
    QCOMPARE(soup.faces.size(), size_t(2));
    QVERIFY((soup.faces[0] == std::array<int, 3>{0, 1, 2}));
    QVERIFY((soup.faces[1] == std::array<int, 3>{0, 2, 3}));
  }

  void missingFileNamesTheFile() {
    WM_EXPECT_ERROR(readTriangleSoup(path("nope.obj")), ErrorKind::Io, "nope.obj", "no such file");
  }
  void directoryIsRejected() {
    WM_EXPECT_ERROR(readTriangleSoup(dir_.path().toStdString()), ErrorKind::Io, "directory");
  }
  void unsupportedExtension() {
    const auto p = test::writeText(dir_, "mesh.xyz", "1 2 3\n");
    WM_EXPECT_ERROR(readTriangleSoup(p), ErrorKind::Usage, "mesh.xyz", "unsupported");
  }
  void emptyFile_data() {
    QTest::addColumn<QString>("name");
    for (const char* n : {"e.obj", "e.off", "e.ply", "e.stl"}) QTest::newRow(n) << n;
  }
  void emptyFile() {
    QFETCH(QString, name);
    const auto p = test::writeText(dir_, name.toStdString(), "");
    WM_EXPECT_ERROR(readTriangleSoup(p), ErrorKind::Parse, name.toStdString(), "empty");
  }

  // Garbage, truncation and wrong counts for each format: a clear error, never a crash.
  void brokenFilesAreRejected_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("content");
    QTest::newRow("obj garbage") << "g1.obj" << QByteArray("\x01\x02\xff garbage \n\x00\x13", 16);
    QTest::newRow("obj index past end") << "g2.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    QTest::newRow("off garbage") << "g3.off" << QByteArray("this is not an OFF file\n1 2 3\n");
    QTest::newRow("off truncated") << "g4.off" << QByteArray("OFF\n4 2 0\n0 0 0\n1 0 0\n");
    QTest::newRow("off wrong counts") << "g5.off" << QByteArray("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
    QTest::newRow("ply garbage") << "g6.ply" << QByteArray("ply\nformat banana 9\nend_header\n");
    QTest::newRow("ply huge count") << "g7.ply"
                                    << QByteArray("ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty "
                                                  "float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n");
    QTest::newRow("ply truncated") << "g8.ply"
                                   << QByteArray("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty "
                                                 "float y\nproperty float z\nelement face 1\nproperty list uchar int "
                                                 "vertex_indices\nend_header\n0 0 0\n1 0 0\n");
    QTest::newRow("stl truncated binary") << "g9.stl" << QByteArray(84 + 20, '\x07');
    QTest::newRow("stl garbage ascii") << "g10.stl" << QByteArray("solid x\n facet banana\nendsolid\n");
  }
  void brokenFilesAreRejected() {
    QFETCH(QString, name);
    QFETCH(QByteArray, content);
    const auto p = test::writeText(dir_, name.toStdString(), content.toStdString());
    try {
      const GuideSurface g = readGuideFile(p);
      QFAIL(qPrintable("accepted a broken file: " + name));
    } catch (const WireMeshError& e) {
      const std::string msg = e.what();
      QVERIFY2(msg.find(name.toStdString()) != std::string::npos, msg.c_str());
      QVERIFY2(e.kind() == ErrorKind::Parse || e.kind() == ErrorKind::Validation, msg.c_str());
    }
  }

  // The counts in an OFF or PLY header are checked against the data, so a file
  // cut short never yields vertices read from a failed stream.
  void truncatedFilesAreCaughtBeforeReading() {
    const auto off = test::writeText(dir_, "cut.off", "OFF\n3 1 0\n0 0 0\n");
    WM_EXPECT_ERROR(readTriangleSoup(off), ErrorKind::Parse, "cut.off", "truncated");
    const auto ply = test::writeText(dir_, "cut.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                     "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                     "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n");
    WM_EXPECT_ERROR(readTriangleSoup(ply), ErrorKind::Parse, "cut.ply", "truncated");
    std::string bin = test::writeNanPly(dir_, "whole.ply");
    std::ifstream in(bin, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto cutBin = test::writeText(dir_, "cutbin.ply", bytes.substr(0, bytes.size() - 6));
    WM_EXPECT_ERROR(readTriangleSoup(cutBin), ErrorKind::Parse, "cutbin.ply", "truncated");
    // A complete file still passes.
    const auto ok = test::writeText(dir_, "ok.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    QCOMPARE(readTriangleSoup(ok).faces.size(), size_t(1));
  }

  void nanCoordinatesAreRejected() {
    const auto p = test::writeNanPly(dir_, "nan.ply");
    WM_EXPECT_ERROR(readGuideFile(p), ErrorKind::Validation, "nan.ply", "NaN");
    // Text readers do not parse "nan" as a number; that is still an error naming the file.
    const auto q = test::writeText(dir_, "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    try {
      readGuideFile(q);
      QFAIL("accepted a NaN vertex");
    } catch (const WireMeshError& e) {
      QVERIFY(std::string(e.what()).find("nan.obj") != std::string::npos);
    }
  }

  void failedWriteLeavesOldFileIntact() {
    const GuideSurface g = makeExampleGuide("saddle", 4);
    const std::string p = path("keep.obj");
    writeGuideFile(g, p);
    std::ifstream in(p);
    const std::string before((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    TriangleSoup bad = g.toSoup();
    bad.faces.push_back({0, 1, 999999});
    WM_EXPECT_ERROR(writeTriangleSoup(p, bad), ErrorKind::Validation, "keep.obj");
    std::ifstream in2(p);
    const std::string after((std::istreambuf_iterator<char>(in2)), std::istreambuf_iterator<char>());
    QCOMPARE(after, before);
    WM_EXPECT_ERROR(writeGuideFile(g, path("no/such/dir/x.obj")), ErrorKind::Io, "x.obj");
  }
};

QTEST_GUILESS_MAIN(TestMeshIo)
#include "test_mesh_io.moc"
