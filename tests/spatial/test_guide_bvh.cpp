// Spatial queries against brute force: the BVH's closest point and ray hits,
// the triangle hash's completeness, the distance field's projection.

#include <QRandomGenerator>

#include <algorithm>
#include <atomic>
#include <set>
#include <thread>

#include "core/guide_surface.h"
#include "design/example_guides.h"
#include "io/mesh_io.h"
#include "spatial/distance_field.h"
#include "spatial/guide_bvh.h"
#include "spatial/guide_queries.h"
#include "spatial/triangle_hash.h"
#include "brute_force.h"
#include "test_support.h"

using namespace wm;
using wm::test::bruteClosest;

namespace {
Vec3 randomPoint(QRandomGenerator& rng, const BoundingBox& box, double pad) {
  const Vec3 s = box.size();
  return box.min - pad * s + Vec3(rng.generateDouble(), rng.generateDouble(), rng.generateDouble()).cwiseProduct((1 + 2 * pad) * s);
}
}  // namespace

class TestGuideBvh : public QObject {
  Q_OBJECT
 private slots:
  void closestPointOnTriangleMatchesDenseSampling() {
    QRandomGenerator rng(3);
    const Vec3 a(0, 0, 0), b(2, 0.3, 0.1), c(0.4, 1.7, -0.2);
    for (int k = 0; k < 200; ++k) {
      const Vec3 q(rng.generateDouble() * 4 - 1, rng.generateDouble() * 4 - 1, rng.generateDouble() * 2 - 1);
      Vec3 bary;
      const Vec3 p = closestPointOnTriangle(q, a, b, c, &bary);
      QVERIFY((bary[0] * a + bary[1] * b + bary[2] * c - p).norm() < 1e-12);
      QVERIFY(bary.minCoeff() >= -1e-12);
      double best = 1e9;
      for (int i = 0; i <= 60; ++i)
        for (int j = 0; i + j <= 60; ++j) best = std::min(best, (a + (b - a) * (i / 60.0) + (c - a) * (j / 60.0) - q).norm());
      QVERIFY((p - q).norm() <= best + 1e-12);
    }
  }

  void bvhClosestPointEqualsBruteForce_data() {
    QTest::addColumn<QString>("example");
    for (const char* e : {"sphere", "saddle", "torus", "facade"}) QTest::newRow(e) << e;
  }
  void bvhClosestPointEqualsBruteForce() {
    QFETCH(QString, example);
    const GuideSurface g = makeExampleGuide(example.toStdString(), 10);
    const GuideBvh bvh(g);
    QRandomGenerator rng(11);
    for (int k = 0; k < 300; ++k) {
      const Vec3 q = randomPoint(rng, g.boundingBox(), 0.3);
      const SurfacePoint a = bvh.closestPoint(q), b = bruteClosest(g, q);
      QVERIFY(a.valid());
      QVERIFY2(std::abs(a.distance - b.distance) < 1e-12 * g.boundingBox().diagonal(), qPrintable(QString::number(a.distance - b.distance)));
      const auto t = g.faceVertices(a.face);
      const Vec3 rebuilt = a.barycentric[0] * g.position(t[0]) + a.barycentric[1] * g.position(t[1]) + a.barycentric[2] * g.position(t[2]);
      QVERIFY((rebuilt - a.point).norm() < 1e-9);
    }
  }

  // Guides deep enough that every level of the binned build is exercised:
  // CGAL's fandisk (13k faces, creases, slivers), and a sphere and a torus
  // large enough that the root's two subtrees are built on two threads.
  void bvhClosestPointEqualsBruteForceOnALargeGuide_data() {
    QTest::addColumn<QString>("guide");
    for (const char* m : {"fandisk", "sphere", "torus"}) QTest::newRow(m) << m;
  }
  void bvhClosestPointEqualsBruteForceOnALargeGuide() {
    QFETCH(QString, guide);
    const GuideSurface g = guide == "fandisk" ? readGuideFile(WM_TEST_DATA_DIR "/meshes/cgal/fandisk.off")
                                              : makeExampleGuide(guide.toStdString(), 80);
    if (guide != "fandisk") QVERIFY(g.faceCount() >= GuideBvh::kParallelBuildFaces);
    const GuideBvh bvh(g);
    QCOMPARE(bvh.faceCount(), g.faceCount());
    QRandomGenerator rng(12);
    for (int k = 0; k < 200; ++k) {
      const Vec3 q = randomPoint(rng, g.boundingBox(), 0.1);
      const SurfacePoint a = bvh.closestPoint(q), b = bruteClosest(g, q);
      QVERIFY(a.valid());
      QVERIFY(std::abs(a.distance - b.distance) < 1e-12 * g.boundingBox().diagonal());
    }
    // Every face is in the tree once: each face's own centroid finds a face
    // at distance 0, and the BVH hands back that face's corners.
    for (int f = 0; f < g.faceCount(); f += 7) {
      const auto t = g.faceVertices(f);
      const std::array<Vec3, 3> held = bvh.triangle(f);
      for (int c = 0; c < 3; ++c) QCOMPARE(held[c], g.position(t[c]));
      QVERIFY(bvh.closestPoint((held[0] + held[1] + held[2]) / 3).distance < 1e-12);
    }
  }

  // Triangles whose centroids coincide give the surface-area heuristic no
  // plane to split at: the build falls back to the median and still holds
  // every triangle (here 200 turned copies of one triangle, apart in
  // topology).
  void bvhHoldsTrianglesWhoseCentroidsCoincide() {
    TriangleSoup soup;
    for (int k = 0; k < 200; ++k) {
      const double a = 0.0314 * k;
      const Eigen::Matrix3d turn = Eigen::AngleAxisd(a, Vec3(0.3, 1, 0.2).normalized()).toRotationMatrix();
      const int base = static_cast<int>(soup.vertices.size());
      for (const Vec3& p : {Vec3(1, 0, 0), Vec3(-0.5, 0.8, 0), Vec3(-0.5, -0.8, 0)}) soup.vertices.push_back(turn * p);
      soup.faces.push_back({base, base + 1, base + 2});
    }
    const GuideSurface g = GuideSurface::fromSoup(soup, "turned copies");
    QCOMPARE(g.faceCount(), 200);
    const GuideBvh bvh(g);
    QRandomGenerator rng(13);
    for (int k = 0; k < 200; ++k) {
      const Vec3 q = randomPoint(rng, g.boundingBox(), 0.5);
      QVERIFY(std::abs(bvh.closestPoint(q).distance - bruteClosest(g, q).distance) < 1e-12);
    }
    for (int f = 0; f < g.faceCount(); ++f) QCOMPARE(bvh.triangle(f)[0], g.position(g.faceVertices(f)[0]));
  }

  // The warm-started query (the optimizer's P(x), §4.2.4) answers exactly
  // what brute force does, whatever its hint: the right face, a neighbour, a
  // face across the guide, none, or one out of range.
  void warmStartedClosestPointEqualsBruteForceForAnyHint_data() {
    QTest::addColumn<QString>("example");
    for (const char* e : {"sphere", "saddle", "torus", "facade"}) QTest::newRow(e) << e;
  }
  void warmStartedClosestPointEqualsBruteForceForAnyHint() {
    QFETCH(QString, example);
    const GuideSurface g = makeExampleGuide(example.toStdString(), 10);
    const GuideBvh bvh(g);
    QRandomGenerator rng(12);
    for (int k = 0; k < 300; ++k) {
      const Vec3 q = randomPoint(rng, g.boundingBox(), 0.3);
      const SurfacePoint b = bruteClosest(g, q);
      for (int hint : {b.face, static_cast<int>(rng.bounded(g.faceCount())), -1, g.faceCount() + 7}) {
        const SurfacePoint a = bvh.closestPointNear(q, hint);
        QVERIFY(a.valid());
        QVERIFY2(std::abs(a.distance - b.distance) <= 1e-12 * g.boundingBox().diagonal(),
                 qPrintable(QString("hint %1: %2 vs %3").arg(hint).arg(a.distance).arg(b.distance)));
        QVERIFY((a.point - q).norm() - a.distance < 1e-12 * g.boundingBox().diagonal());
      }
    }
  }

  // The faces within a radius are exactly those brute force finds there
  // (faces on the sphere's rim, within rounding, may go either way), and a
  // ball holding more than the capacity says so instead of a partial list.
  void facesWithinARadiusAreExactlyTheFacesThere() {
    const GuideSurface g = makeExampleGuide("saddle", 12);
    const GuideBvh bvh(g);
    QRandomGenerator rng(21);
    const double diag = g.boundingBox().diagonal();
    int overflowed = 0, listed = 0;
    for (int k = 0; k < 300; ++k) {
      const Vec3 q = randomPoint(rng, g.boundingBox(), 0.1);
      const double radius = bruteClosest(g, q).distance + diag * 0.05 * rng.generateDouble();
      std::set<int> inside, rim;
      for (int f = 0; f < g.faceCount(); ++f) {
        const auto t = g.faceVertices(f);
        Vec3 b;
        const double d = (closestPointOnTriangle(q, g.position(t[0]), g.position(t[1]), g.position(t[2]), &b) - q).norm();
        if (std::abs(d - radius) <= 1e-12 * diag) rim.insert(f);
        else if (d < radius) inside.insert(f);
      }
      int out[16];
      const int n = bvh.facesWithin(q, radius, out, 16);
      if (inside.size() + rim.size() <= 16) QVERIFY(n >= 0);
      if (inside.size() > 16) {
        QCOMPARE(n, -1);
        ++overflowed;
        continue;
      }
      if (n < 0) continue;  // the rim decided it
      ++listed;
      std::set<int> got(out, out + n);
      QCOMPARE(got.size(), static_cast<size_t>(n));  // no face twice
      for (int f : inside) QVERIFY2(got.count(f), qPrintable(QString("face %1 missing at sample %2").arg(f).arg(k)));
      for (int f : got) QVERIFY2(inside.count(f) || rim.count(f), qPrintable(QString("face %1 is outside").arg(f)));
    }
    QVERIFY(overflowed > 10);
    QVERIFY(listed > 100);
  }

  void raysHitTheSphereWhereGeometrySays() {
    const GuideSurface g = makeExampleGuide("sphere", 24);
    const GuideBvh bvh(g);
    // From the centre every ray hits the sphere at about R (inside the polyhedron: ≤ R).
    QRandomGenerator rng(5);
    for (int k = 0; k < 100; ++k) {
      const Vec3 d = Vec3(rng.generateDouble() - 0.5, rng.generateDouble() - 0.5, rng.generateDouble() - 0.5).normalized();
      const SurfacePoint hit = bvh.raycast(Vec3::Zero(), d);
      QVERIFY(hit.valid());
      QVERIFY(hit.distance <= kExampleSphereRadius + 1e-9);
      QVERIFY(hit.distance > 0.99 * kExampleSphereRadius);
    }
    QVERIFY(!bvh.raycast(Vec3(0, 0, 200), Vec3(0, 0, 1)).valid());  // pointing away
    const SurfacePoint top = bvh.raycast(Vec3(0, 0, 200), Vec3(0, 0, -1));
    QVERIFY(top.valid());
    QVERIFY(std::abs(top.point.z() - kExampleSphereRadius) < 1e-9);  // the pole is a vertex
  }

  void hashFindsEveryTriangleItsBoxTouches() {
    const GuideSurface g = makeExampleGuide("facade", 12);
    const TriangleHash hash(g);
    QRandomGenerator rng(8);
    for (int k = 0; k < 50; ++k) {
      const Vec3 c = randomPoint(rng, g.boundingBox(), 0.0);
      const Vec3 r = Vec3::Constant(20 * rng.generateDouble());
      std::set<int> got;
      hash.forEachTriangleIn(c - r, c + r, [&](int f) { QVERIFY(got.insert(f).second); });
      for (int f = 0; f < g.faceCount(); ++f) {
        BoundingBox tb;
        for (int v : g.faceVertices(f)) tb.extend(g.position(v));
        const bool overlaps = (tb.min.array() <= (c + r).array()).all() && (tb.max.array() >= (c - r).array()).all();
        if (overlaps) QVERIFY(got.count(f));
      }
    }
  }

  // One hash serves the Phase I worker, the brush and the UI thread at once
  // (the guide cache hands out one GuideQueries): concurrent queries give what
  // the same queries give one after another.
  void hashAnswersManyThreadsAtOnce() {
    const GuideSurface g = makeExampleGuide("facade", 12);
    const TriangleHash hash(g);
    QRandomGenerator rng(9);
    std::vector<std::pair<Vec3, Vec3>> boxes;
    for (int k = 0; k < 400; ++k) {
      const Vec3 c = randomPoint(rng, g.boundingBox(), 0.0);
      const Vec3 r = Vec3::Constant(15 * rng.generateDouble());
      boxes.emplace_back(c - r, c + r);
    }
    auto answer = [&](const std::pair<Vec3, Vec3>& b) {
      std::vector<int> faces;
      hash.forEachTriangleIn(b.first, b.second, [&](int f) { faces.push_back(f); });
      std::sort(faces.begin(), faces.end());
      return faces;
    };
    std::vector<std::vector<int>> expected;
    for (const auto& b : boxes) expected.push_back(answer(b));
    std::atomic<int> wrong{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&, t] {
        for (int round = 0; round < 5; ++round)
          for (size_t k = 0; k < boxes.size(); ++k) {
            const size_t q = (k * 7 + t * 13 + round) % boxes.size();
            if (answer(boxes[q]) != expected[q]) ++wrong;
          }
      });
    for (auto& th : threads) th.join();
    QCOMPARE(wrong.load(), 0);
  }

  // The queries' hash is built when first asked for: threads that ask at
  // once get the one hash, complete.
  void queriesBuildTheirHashOnceWhenThreadsAskAtOnce() {
    const GuideSurface g = makeExampleGuide("facade", 12);
    const GuideQueries q(g);
    const TriangleHash reference(g);
    std::vector<const TriangleHash*> seen(6, nullptr);
    std::vector<int> counts(6, 0);
    std::vector<std::thread> threads;
    const Vec3 lo = g.boundingBox().min, hi = g.boundingBox().max;
    for (int t = 0; t < 6; ++t)
      threads.emplace_back([&, t] {
        seen[t] = &q.hash();
        seen[t]->forEachTriangleIn(lo, hi, [&](int) { ++counts[t]; });
      });
    for (auto& th : threads) th.join();
    int all = 0;
    reference.forEachTriangleIn(lo, hi, [&](int) { ++all; });
    QCOMPARE(all, g.faceCount());
    for (int t = 0; t < 6; ++t) {
      QCOMPARE(seen[t], seen[0]);
      QCOMPARE(counts[t], all);
    }
  }

  void boundaryIsDetectedFromBarycentrics() {
    const GuideSurface g = makeExampleGuide("saddle", 6);
    const GuideQueries q(g);
    // A point far outside the saddle's square projects onto its boundary.
    QVERIFY(q.onBoundary(q.closestPoint(Vec3(500, 0, 0))));
    QVERIFY(!q.onBoundary(q.closestPoint(Vec3(1, 2, 50))));
  }

  // P(x) from the grid agrees with the exact closest point within half a cell.
  void distanceFieldProjectsWithinHalfACell_data() {
    QTest::addColumn<QString>("example");
    for (const char* e : {"sphere", "facade", "vase"}) QTest::newRow(e) << e;
  }
  void distanceFieldProjectsWithinHalfACell() {
    QFETCH(QString, example);
    const GuideSurface g = makeExampleGuide(example.toStdString(), 16);
    const GuideBvh bvh(g);
    const GuideDistanceField field(g, {48, 0.2});
    QRandomGenerator rng(21);
    double worst = 0;
    for (int k = 0; k < 500; ++k) {
      // Near-surface points matter for the closeness term: perturb surface points.
      const Vec3 onSurface = bvh.closestPoint(randomPoint(rng, g.boundingBox(), 0.0)).point;
      const Vec3 x = onSurface + (2 * field.cellSize()) * Vec3(rng.generateDouble() - 0.5, rng.generateDouble() - 0.5, rng.generateDouble() - 0.5);
      const Vec3 exact = bvh.closestPoint(x).point;
      worst = std::max(worst, (field.project(x) - exact).norm());
      QVERIFY(std::abs(field.distance(x) - (x - exact).norm()) < 0.5 * field.cellSize());
    }
    QVERIFY2(worst < 0.5 * field.cellSize(), qPrintable(QString("worst %1, cell %2").arg(worst).arg(field.cellSize())));
  }

  void distanceFieldIsExactOnAPlane() {
    TriangleSoup s;
    s.vertices = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 10, 0), Vec3(0, 10, 0)};
    s.faces = {{0, 1, 2}, {0, 2, 3}};
    const GuideSurface g = GuideSurface::fromSoup(s, "plane");
    const GuideBvh bvh(g);
    const GuideDistanceField field(g, {32, 0.2});
    for (const Vec3& x : {Vec3(3.3, 4.1, 0.37), Vec3(7.7, 2.2, -0.61), Vec3(5, 5, 0)}) {
      QVERIFY((field.project(x) - Vec3(x.x(), x.y(), 0)).norm() < 1e-5);
      QVERIFY(std::abs(field.distance(x) - std::abs(x.z())) < 1e-5);
    }
    QVERIFY((field.gradient(Vec3(3, 3, 0.5)) - Vec3(0, 0, 1)).norm() < 1e-5);
    QVERIFY((field.gradient(Vec3(3, 3, -0.5)) - Vec3(0, 0, -1)).norm() < 1e-5);
    QVERIFY(!isFinite(field.project(Vec3(std::nan(""), 0, 0))));  // no out-of-grid read
  }

  // The analytic Jacobian of D against central differences, inside the grid
  // (away from cell faces, where the trilinear interpolant is smooth) and
  // outside it (where D grows like the identity). On a plane D = (0, 0, z),
  // so ∂D/∂x = e_z e_zᵀ.
  void distanceFieldJacobianMatchesFiniteDifferences() {
    const GuideSurface g = makeExampleGuide("cap", 12);
    const GuideDistanceField field(g, {48, 0.2});
    const double h = 1e-4 * field.cellSize();
    const Vec3 lo = field.origin();
    const auto n = field.nodeCounts();
    const Vec3 hi = lo + field.cellSize() * Vec3(n[0] - 1, n[1] - 1, n[2] - 1);
    for (const Vec3& x : {Vec3(lo + 0.37 * (hi - lo)), Vec3(lo + Vec3(0.61, 0.23, 0.52).cwiseProduct(hi - lo)),
                          Vec3(hi + Vec3(1.3, 0.2, 0.7) * field.cellSize())}) {
      Eigen::Matrix3d J;
      const Vec3 d = field.displacement(x, &J);
      QVERIFY((d - field.displacement(x)).norm() < 1e-12);
      for (int a = 0; a < 3; ++a) {
        const Vec3 e = Vec3::Unit(a) * h;
        const Vec3 fd = (field.displacement(x + e) - field.displacement(x - e)) / (2 * h);
        QVERIFY2((J.col(a) - fd).norm() < 1e-6, qPrintable(QString("column %1: %2").arg(a).arg((J.col(a) - fd).norm())));
      }
    }
    TriangleSoup s;
    s.vertices = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 10, 0), Vec3(0, 10, 0)};
    s.faces = {{0, 1, 2}, {0, 2, 3}};
    const GuideDistanceField plane(GuideSurface::fromSoup(s, "plane"), {32, 0.2});
    Eigen::Matrix3d J;
    plane.displacement(Vec3(3.3, 4.1, 0.37), &J);
    Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
    expected(2, 2) = 1;
    QVERIFY2((J - expected).norm() < 1e-5, qPrintable(QString::number((J - expected).norm())));
  }

  void distanceFieldRejectsImpossibleResolutionsAndCancels() {
    const GuideSurface g = makeExampleGuide("cap", 6);
    const GuideBvh bvh(g);
    WM_EXPECT_ERROR(GuideDistanceField(g, {4, 0.2}), ErrorKind::Usage, "resolution");
    WM_EXPECT_ERROR(GuideDistanceField(g, {1024, 0.2}), ErrorKind::Usage, "resolution");
    WM_EXPECT_ERROR(GuideDistanceField(g, {64, 0.2}, [](double) { return false; }), ErrorKind::Cancelled, "cancelled");
  }
};

QTEST_GUILESS_MAIN(TestGuideBvh)
#include "test_guide_bvh.moc"
