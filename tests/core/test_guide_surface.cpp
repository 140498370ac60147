// GuideSurface validation: what is an error, what is repaired with a warning.

#include "core/guide_surface.h"
#include "design/example_guides.h"
#include "test_support.h"

using namespace wm;

namespace {
TriangleSoup square() {
  TriangleSoup s;
  s.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  s.faces = {{0, 1, 2}, {0, 2, 3}};
  return s;
}
}  // namespace

class TestGuideSurface : public QObject {
  Q_OBJECT
 private slots:
  void validMeshHasBoundingBoxNormalsAndUnit() {
    const GuideSurface g = GuideSurface::fromSoup(square(), "square");
    QCOMPARE(g.vertexCount(), 4);
    QCOMPARE(g.faceCount(), 2);
    QVERIFY(g.boundingBox().min == Vec3(0, 0, 0));
    QVERIFY(g.boundingBox().max == Vec3(1, 1, 0));
    QCOMPARE(g.boundingBox().diagonal(), std::sqrt(2.0));
    QVERIFY((g.faceNormal(0) - Vec3(0, 0, 1)).norm() < 1e-12);
    QVERIFY((g.vertexNormal(2) - Vec3(0, 0, 1)).norm() < 1e-12);
    QCOMPARE(g.unit(), std::string("mm"));
    QCOMPARE(g.boundaryLoopCount(), 1);
  }

  void emptyMeshesAreErrors() {
    WM_EXPECT_ERROR(GuideSurface::fromSoup({}, "empty.obj"), ErrorKind::Validation, "empty.obj", "no vertices");
    TriangleSoup s = square();
    s.faces.clear();
    WM_EXPECT_ERROR(GuideSurface::fromSoup(s, "nofaces.obj"), ErrorKind::Validation, "no faces");
  }

  void degenerateAndDuplicateFacesAreRemovedWithWarnings() {
    TriangleSoup s = square();
    s.faces.push_back({0, 0, 1});  // repeated corner
    s.vertices.push_back(Vec3(2, 0, 0));
    s.faces.push_back({0, 1, 4});  // collinear: zero area
    s.faces.push_back({2, 0, 1});  // duplicate of face 0 (rotated)
    std::vector<std::string> warnings;
    const GuideSurface g = GuideSurface::fromSoup(s, "messy.obj", &warnings);
    QCOMPARE(g.faceCount(), 2);
    QCOMPARE(g.vertexCount(), 4);  // vertex 4 is then unused and removed
    QCOMPARE(warnings.size(), size_t(3));
    QVERIFY(warnings[0].find("2 degenerate faces") != std::string::npos);
    QVERIFY(warnings[1].find("1 duplicate face") != std::string::npos);
    QVERIFY(warnings[2].find("1 unreferenced vertex") != std::string::npos);
    for (const auto& w : warnings) QVERIFY(w.rfind("messy.obj", 0) == 0);
  }

  void nonManifoldEdgeIsAnError() {
    TriangleSoup s = square();
    s.vertices.push_back(Vec3(0.5, 0.5, 1));
    s.faces.push_back({0, 2, 4});  // third face on edge 0–2
    WM_EXPECT_ERROR(GuideSurface::fromSoup(s, "fin.obj"), ErrorKind::Validation, "fin.obj", "non-manifold edge");
  }

  void inconsistentOrientationIsAnError() {
    TriangleSoup s = square();
    s.faces[1] = {0, 3, 2};  // flipped neighbour
    WM_EXPECT_ERROR(GuideSurface::fromSoup(s, "flip.obj"), ErrorKind::Validation, "flip.obj", "orient");
  }

  void bowtieVertexGivesAWarning() {
    // Two triangles that touch only at vertex 0.
    TriangleSoup s;
    s.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(-1, 0, 0), Vec3(-1, -1, 0)};
    s.faces = {{0, 1, 2}, {0, 3, 4}};
    std::vector<std::string> warnings;
    try {
      const GuideSurface g = GuideSurface::fromSoup(s, "bowtie.obj", &warnings);
      QCOMPARE(g.faceCount(), 2);
      QCOMPARE(warnings.size(), size_t(1));
      QVERIFY(warnings[0].find("bowtie") != std::string::npos);
    } catch (const WireMeshError& e) {
      QFAIL(e.what());
    }
  }

  void indexOutOfRangeIsAnError() {
    TriangleSoup s = square();
    s.faces.push_back({0, 1, 17});
    WM_EXPECT_ERROR(GuideSurface::fromSoup(s, "idx.obj"), ErrorKind::Validation, "idx.obj", "vertex 17");
  }

  void closedAndOpenExamplesCountBoundaryLoops() {
    QCOMPARE(makeExampleGuide("sphere", 8).boundaryLoopCount(), 0);
    QCOMPARE(makeExampleGuide("torus", 8).boundaryLoopCount(), 0);
    QCOMPARE(makeExampleGuide("cap", 8).boundaryLoopCount(), 1);
    QCOMPARE(makeExampleGuide("vase", 8).boundaryLoopCount(), 2);
  }

  // Pieces are faces joined through shared vertices: one for each example
  // surface whatever its genus or boundary, two for two squares apart
  // (χ = 2 with two boundary loops: ../shared/meshes/horizons.off is such
  // a pair), and two squares touching at one vertex are one piece.
  void piecesAreCountedThroughSharedVertices() {
    for (const char* name : {"sphere", "torus", "cap", "vase"}) QCOMPARE(makeExampleGuide(name, 8).componentCount(), 1);
    TriangleSoup two = square();
    for (const Vec3& v : square().vertices) two.vertices.push_back(v + Vec3(3, 0, 0));
    two.faces.push_back({4, 5, 6});
    two.faces.push_back({4, 6, 7});
    const GuideSurface apart = GuideSurface::fromSoup(two, "two squares");
    QCOMPARE(apart.componentCount(), 2);
    QCOMPARE(apart.boundaryLoopCount(), 2);
    TriangleSoup touching = square();
    for (const Vec3& v : square().vertices) touching.vertices.push_back(v + Vec3(1, 1, 0));
    touching.faces.push_back({2, 5, 6});  // the first square's corner (1, 1) is the second's (0, 0)
    touching.faces.push_back({2, 6, 7});
    QCOMPARE(GuideSurface::fromSoup(touching, "touching squares").componentCount(), 1);
  }
};

QTEST_GUILESS_MAIN(TestGuideSurface)
#include "test_guide_surface.moc"
