// Built-in examples: every one is a valid guide of the stated topology and size.

#include "core/guide_mesh.h"
#include "design/example_guides.h"
#include "test_support.h"

using namespace wm;

class TestExampleGuides : public QObject {
  Q_OBJECT
 private slots:
  void everyExampleIsValid_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("boundaryLoops");
    QTest::addColumn<int>("euler");
    QTest::newRow("sphere") << "sphere" << 0 << 2;
    QTest::newRow("cap") << "cap" << 1 << 1;
    QTest::newRow("saddle") << "saddle" << 1 << 1;
    QTest::newRow("torus") << "torus" << 0 << 0;
    QTest::newRow("vase") << "vase" << 2 << 0;
    QTest::newRow("facade") << "facade" << 1 << 1;
  }
  void everyExampleIsValid() {
    QFETCH(QString, name);
    QFETCH(int, boundaryLoops);
    QFETCH(int, euler);
    std::vector<std::string> warnings;
    const GuideSurface g = makeExampleGuide(name.toStdString());
    QVERIFY(g.faceCount() > 500);
    QCOMPARE(g.boundaryLoopCount(), boundaryLoops);
    const auto& m = g.mesh();
    QCOMPARE(int(m.n_vertices()) - int(m.n_edges()) + int(m.n_faces()), euler);
    QCOMPARE(g.sourceName(), "example:" + name.toStdString());
    QVERIFY(isExampleGuide(name.toStdString()));
  }

  void sphereVerticesLieOnTheSphere() {
    const GuideSurface g = makeExampleGuide("sphere");
    for (int v = 0; v < g.vertexCount(); ++v)
      QVERIFY(std::abs(g.position(v).norm() - kExampleSphereRadius) < 1e-9);
    // Faces point outward.
    for (int f = 0; f < g.faceCount(); ++f) {
      const auto t = g.faceVertices(f);
      QVERIFY(g.faceNormal(f).dot(g.position(t[0]) + g.position(t[1]) + g.position(t[2])) > 0);
    }
  }

  void resolutionScalesTheMesh() {
    QVERIFY(makeExampleGuide("saddle", 10).faceCount() < makeExampleGuide("saddle", 20).faceCount());
  }

  void unknownNamesListTheKnownOnes() {
    WM_EXPECT_ERROR(makeExampleGuide("teapot"), ErrorKind::Usage, "teapot", "sphere", "facade");
  }
};

QTEST_GUILESS_MAIN(TestExampleGuides)
#include "test_example_guides.moc"
