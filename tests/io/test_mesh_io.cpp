// Mesh IO: every supported format round-trips, and every kind of broken file
// is rejected with an error that names the file and the problem.

#include <QElapsedTimer>

#include <cstring>

#include <sys/resource.h>
#include <sys/stat.h>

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
  void roundTripIsExact_data() {
    QTest::addColumn<QString>("ext");
    QTest::newRow("obj") << ".obj";
    QTest::newRow("off") << ".off";
    QTest::newRow("ply") << ".ply";
  }
  // The text formats carry doubles both ways: our writers print 17
  // significant digits and our parsers read them in double precision, so a
  // guide written and read again is the same guide, bit for bit.
  void roundTripIsExact() {
    QFETCH(QString, ext);
    const GuideSurface g = makeExampleGuide("facade", 10);
    const std::string p = path("rt" + ext.toStdString());
    writeGuideFile(g, p);
    const GuideSurface back = readGuideFile(p);
    QCOMPARE(back.vertexCount(), g.vertexCount());
    QCOMPARE(back.faceCount(), g.faceCount());
    for (int v = 0; v < g.vertexCount(); ++v) QVERIFY(back.position(v) == g.position(v));
    for (int f = 0; f < g.faceCount(); ++f) QVERIFY(back.faceVertices(f) == g.faceVertices(f));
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

  // Hostile files (issue 14, items 5–10 and 14): each a few bytes, each refused
  // with the file, the place and the problem named, quickly and without
  // allocating what the header claims.
  void hostileFilesAreRefusedBoundedAndNamed_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<int>("kind");
    QTest::addColumn<QString>("says");
    const int parse = static_cast<int>(ErrorKind::Parse), invalid = static_cast<int>(ErrorKind::Validation);
    QTest::newRow("5: PLY property before any element")
        << "p5.ply" << QByteArray("ply\nformat ascii 1.0\nproperty float x\nend_header\n") << parse << "line 3: a property before any element";
    QTest::newRow("6: OBJ face '/1'") << "p6.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf /1\n") << parse
                                     << "line 4: face corner '/1' is not a vertex index";
    QTest::newRow("8: OFF valence 10^9") << "p8.off" << QByteArray("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n")
                                        << parse << "line 6: face 0 announces 1000000000 corners, its line has 3 values";
    QTest::newRow("8: OFF valence -3") << "p8b.off" << QByteArray("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n") << parse
                                      << "line 6: face 0 starts with '-3', not a corner count";
    QTest::newRow("8: OFF counts beyond the file") << "p8c.off" << QByteArray("OFF\n2000000000 2000000000 0\n0 0 0\n")
                                                  << parse << "truncated: the header announces 2000000000 vertices";
    QTest::newRow("9: PLY without end_header") << "p9.ply" << QByteArray("ply\nformat ascii 1.0\n") << parse
                                              << "the header never ends";
    QTest::newRow("10: ASCII PLY coordinate 'x'")
        << "p10.ply"
        << QByteArray("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\nx 0 0\n0 1 0\n3 0 1 2\n")
        << parse << "line 11: vertex 1 (x): 'x' is not a number";
    QTest::newRow("14: OFF NaN coordinate") << "nan.off" << QByteArray("OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 inf\n3 0 1 2\n")
                                           << invalid << "line 4: 'nan' is not a finite coordinate";
    QTest::newRow("14: OFF word as coordinate") << "letters.off" << QByteArray("OFF\n3 1 0\n0 0 0\nzero 0 0\n0 1 0\n3 0 1 2\n")
                                               << parse << "line 4: 'zero' is not a number";
    QByteArray stl(84, '\0');
    const quint32 million = 1000000;
    std::memcpy(stl.data() + 80, &million, 4);
    stl.append(QByteArray(50 * 3, '\0'));
    QTest::newRow("14: binary STL announcing 10^6 triangles")
        << "short.stl" << stl << parse << "truncated: the header announces 1000000 triangles (50000084 bytes), the file has 234";
    QTest::newRow("14: PLY unknown type") << "p14.ply"
                                         << QByteArray("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n")
                                         << parse << "line 4: unknown property type 'quad'";
    QTest::newRow("PLY element with rows and no properties")
        << "p15.ply" << QByteArray("ply\nformat binary_little_endian 1.0\nelement junk 9000000000000000000\nend_header\n") << parse
        << "has rows but no properties";
    QTest::newRow("PLY list longer than the data")
        << "p16.ply"
        << QByteArray("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 1\nproperty list uint int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n")
        << parse << "announces a list of 4000000000 items";
    QTest::newRow("OBJ index past the end") << "p17.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n") << parse
                                           << "line 4: a face refers to vertex 9, the file has 3 vertices";
    // Found by fuzz_mesh: a binary PLY whose float vertex index is 2.8e20 (or
    // NaN) was named in the message through a cast to long long, which is
    // undefined beyond its range (UBSan stopped there).
    const QByteArray floatIndexHeader("ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                      "property float z\nelement face 1\nproperty list uchar float vertex_indices\nend_header\n");
    const QByteArray threeVertices(36, '\0');
    QTest::newRow("PLY float index 2.8e20")
        << "p19.ply" << floatIndexHeader + threeVertices + QByteArray::fromHex("03" "00000000" "3f800000" "6172dc7d") << parse
        << "refers to vertex 2.8e+20, the file has 3 vertices";
    QTest::newRow("PLY float index NaN")
        << "p20.ply" << floatIndexHeader + threeVertices + QByteArray::fromHex("03" "00000000" "3f800000" "7fc00000") << parse
        << "refers to vertex nan, the file has 3 vertices";
    QTest::newRow("binary data in an OBJ") << "p18.obj" << QByteArray("v 0 0 0\n\x01\x00\x02\n", 11) << parse
                                          << "line 2: binary data (a NUL byte) in a text file";
  }
  void hostileFilesAreRefusedBoundedAndNamed() {
    QFETCH(QString, name);
    QFETCH(QByteArray, content);
    QFETCH(int, kind);
    QFETCH(QString, says);
    const auto p = test::writeText(dir_, name.toStdString(), content.toStdString());
    rusage before{};
    getrusage(RUSAGE_SELF, &before);
    QElapsedTimer clock;
    clock.start();
    WM_EXPECT_ERROR(readGuideFile(p), static_cast<ErrorKind>(kind), name.toStdString(), says.toStdString());
    // A hang guard and an allocation guard, not a performance target.
    QVERIFY2(clock.elapsed() < 1000, qPrintable(QString::number(clock.elapsed()) + " ms"));
    rusage after{};
    getrusage(RUSAGE_SELF, &after);
    QVERIFY2(after.ru_maxrss - before.ru_maxrss < 100 * 1024, qPrintable(QString::number(after.ru_maxrss - before.ru_maxrss) + " KB"));
  }

  // A FIFO or a device would be read forever: only regular files are meshes.
  void onlyRegularFilesAreRead() {
    const std::string fifo = path("pipe.off");
    QCOMPARE(mkfifo(fifo.c_str(), 0600), 0);
    WM_EXPECT_ERROR(readTriangleSoup(fifo), ErrorKind::Io, "pipe.off", "not a regular file");
  }

  // The progress callback sees the read advance, and a false answer stops it.
  void readingReportsProgressAndCanBeCancelled() {
    const GuideSurface g = makeExampleGuide("sphere", 80);
    const std::string p = path("sphere.off");
    writeGuideFile(g, p);
    std::vector<double> seen;
    const TriangleSoup soup = readTriangleSoup(p, nullptr, [&](double f) -> bool {
      seen.push_back(f);
      return true;
    });
    QCOMPARE(static_cast<int>(soup.faces.size()), g.faceCount());
    QVERIFY(seen.size() >= 2);
    QVERIFY(std::is_sorted(seen.begin(), seen.end()) && seen.front() >= 0 && seen.back() <= 1);
    WM_EXPECT_ERROR(readTriangleSoup(p, nullptr, [](double) { return false; }), ErrorKind::Cancelled, "sphere.off", "cancelled");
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
