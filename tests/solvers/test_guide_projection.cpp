// GuideProjection: the closeness term's P(x), W(P(x)) and ∂D/∂x (§4.2.4),
// against brute force, finite differences and the painted weights.

#include <QRandomGenerator>

#include "core/guide_surface.h"
#include "design/example_guides.h"
#include "solvers/problem/guide_projection.h"
#include "spatial/guide_bvh.h"
#include "brute_force.h"
#include "test_support.h"

using namespace wm;

namespace {
Vec3 nearSurface(QRandomGenerator& rng, const GuideSurface& g, double spread) {
  const int v = static_cast<int>(rng.bounded(g.vertexCount()));
  return g.position(v) + spread * Vec3(rng.generateDouble() - 0.5, rng.generateDouble() - 0.5, rng.generateDouble() - 0.5);
}
}  // namespace

class TestGuideProjection : public QObject {
  Q_OBJECT
 private slots:
  // P(x) is the exact closest point: its distance is brute force's, and the
  // foot lies on the face it names.
  void theFootIsTheExactClosestPoint() {
    const GuideSurface g = makeExampleGuide("saddle", 12);
    const GuideBvh bvh(g);
    const GuideProjection P(&bvh, &g);
    QRandomGenerator rng(5);
    int hint = -1;
    for (int k = 0; k < 400; ++k) {
      const Vec3 x = nearSurface(rng, g, 20);
      const GuideFoot foot = P.project(x, hint);
      hint = foot.face;  // a hint from another point: the answer must not depend on it
      QVERIFY(std::abs(foot.distance - test::bruteClosest(g, x).distance) < 1e-9);
      QVERIFY(std::abs((x - foot.point).norm() - foot.distance) < 1e-9);
      QCOMPARE(foot.weight, 1.0);
    }
  }

  // The optimizer's cached feet are the exact feet: vertices that wander
  // over the guide in steps of a fraction of the reach, now and then a jump
  // past it, on guides whose faces are larger and smaller than the reach,
  // get brute force's distance at every step, and most steps are answered
  // from the candidate faces without a search. Where more faces than a list
  // holds lie within the reach (faces far smaller than ℓ, a sphere's pole),
  // a list for a shorter move is gathered, so slow vertices are still
  // answered from it.
  void theCachedFootIsTheExactFootAlongAWalk_data() {
    QTest::addColumn<QString>("example");
    QTest::addColumn<int>("resolution");
    QTest::addColumn<double>("reach");
    QTest::addColumn<double>("step");  // × the reach
    QTest::newRow("saddle, faces larger than the reach") << "saddle" << 8 << 0.05 << 0.2;
    QTest::newRow("sphere, faces about the reach") << "sphere" << 16 << 0.1 << 0.2;
    QTest::newRow("cap, faces smaller than the reach") << "cap" << 30 << 0.3 << 0.2;
    QTest::newRow("cap, more faces within the reach than a list holds, slow vertices") << "cap" << 30 << 10.0 << 0.005;
  }
  void theCachedFootIsTheExactFootAlongAWalk() {
    QFETCH(QString, example);
    QFETCH(int, resolution);
    QFETCH(double, reach);
    QFETCH(double, step);
    const GuideSurface g = makeExampleGuide(example.toStdString(), resolution);
    const GuideBvh bvh(g);
    const GuideProjection P(&bvh, &g);
    const double diag = g.boundingBox().diagonal();
    QRandomGenerator rng(11);
    int answered = 0, cached = 0;
    for (int walker = 0; walker < 40; ++walker) {
      Vec3 x = nearSurface(rng, g, 0.2);
      FootCandidates cache;
      GuideFoot foot;
      for (int k = 0; k < 60; ++k) {
        const double size = (k % 17 == 16 ? 2.5 : step * rng.generateDouble()) * reach;
        // Near the guide, as a net's vertices are: from the last foot, off by a
        // little, then the step.
        auto direction = [&] {
          return Vec3(rng.generateDouble() - 0.5, rng.generateDouble() - 0.5, rng.generateDouble() - 0.5).normalized();
        };
        if (foot.face >= 0) x = foot.point + 0.25 * step * reach * direction();
        x += size * direction();
        const auto anchor = cache.anchor;
        const bool listed = cache.reach >= 0 && cache.count > 0;
        foot = P.projectCached(x, foot, cache, reach);
        if (listed && cache.anchor == anchor) ++cached;
        ++answered;
        const SurfacePoint b = test::bruteClosest(g, x);
        QVERIFY2(std::abs(foot.distance - b.distance) <= 1e-12 * diag,
                 qPrintable(QString("walker %1 step %2: %3 against %4").arg(walker).arg(k).arg(foot.distance).arg(b.distance)));
        QVERIFY(std::abs((x - foot.point).norm() - foot.distance) <= 1e-12 * diag);
        QVERIFY(foot.isFootOf(x));
      }
    }
    qInfo("%d of %d feet from the cache", cached, answered);
    QVERIFY2(cached > answered / 2, qPrintable(QString("%1 of %2 from the cache").arg(cached).arg(answered)));
  }

  // The bound's worst case: between two sheets (a thin part, a folded
  // guide), a vertex at d from the lower one moves the full reach r towards
  // the upper one at d + 2r − ε. Only a list gathered out to d(a) + 2r holds
  // the upper sheet, which is then nearer (d + r − ε against d + r).
  void theCachedFootFindsTheOtherSheetAtTheBoundsEdge() {
    const double d = 0.01, r = 0.1, eps = 1e-4, gap = d + (d + 2 * r - eps);
    TriangleSoup soup;
    soup.vertices = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {-1, -1, gap}, {1, -1, gap}, {1, 1, gap}, {-1, 1, gap}};
    soup.faces = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}, {4, 7, 6}};
    const GuideSurface g = GuideSurface::fromSoup(soup, "two sheets");
    const GuideBvh bvh(g);
    const GuideProjection P(&bvh, &g);
    FootCandidates cache;
    const Vec3 a(0.3, 0.2, d);
    GuideFoot first = P.projectCached(a, GuideFoot{}, cache, r);
    QCOMPARE(cache.reach, -1.0f);  // no earlier query: a vertex not yet known to move slowly gets no list
    first = P.projectCached(a, first, cache, r);
    QVERIFY(std::abs(first.distance - d) < 1e-12);
    QVERIFY(cache.count > 0);
    const Vec3 x = a + Vec3(0, 0, (1 - 1e-6) * r);  // just within the reach: answered from the list
    const auto anchor = cache.anchor;
    const GuideFoot moved = P.projectCached(x, first, cache, r);
    QVERIFY(cache.anchor == anchor);
    QVERIFY2(std::abs(moved.distance - test::bruteClosest(g, x).distance) < 1e-12,
             qPrintable(QString("%1 against %2").arg(moved.distance).arg(test::bruteClosest(g, x).distance)));
    QVERIFY(moved.point.z() > gap / 2);  // the upper sheet's foot
  }

  // ∂D/∂x, D = x − P(x), matches central differences wherever the foot stays
  // in the same face region (interior, edge or corner) over the stencil.
  void theJacobianMatchesFiniteDifferences() {
    const GuideSurface g = makeExampleGuide("cap", 10);
    const GuideBvh bvh(g);
    const GuideProjection P(&bvh, &g);
    QRandomGenerator rng(7);
    auto pattern = [](const GuideFoot& f) {
      return f.face * 8 + (f.barycentric[0] == 0) + 2 * (f.barycentric[1] == 0) + 4 * (f.barycentric[2] == 0);
    };
    int checked = 0;
    for (int k = 0; k < 400; ++k) {
      const Vec3 x = nearSurface(rng, g, 6);
      const GuideFoot foot = P.project(x);
      const Eigen::Matrix3d J = P.displacementJacobian(foot);
      const double h = 1e-5;
      bool same = true;
      Eigen::Matrix3d fd;
      for (int c = 0; c < 3 && same; ++c) {
        const GuideFoot a = P.project(x + h * Vec3::Unit(c)), b = P.project(x - h * Vec3::Unit(c));
        same = pattern(a) == pattern(foot) && pattern(b) == pattern(foot);
        fd.col(c) = ((x + h * Vec3::Unit(c) - a.point) - (x - h * Vec3::Unit(c) - b.point)) / (2 * h);
      }
      if (!same) continue;
      ++checked;
      QVERIFY2((fd - J).norm() < 1e-6, qPrintable(QString("at %1: |FD − J| = %2").arg(k).arg((fd - J).norm())));
    }
    QVERIFY2(checked > 200, qPrintable(QString::number(checked)));
  }

  // W(P(x)) is the painted weight interpolated across the foot's face, copied
  // when the projection is made: painting afterwards does not change it.
  void theWeightIsInterpolatedAtTheFootAndCopied() {
    const GuideSurface g = makeExampleGuide("cap", 8);
    std::vector<double> w(g.vertexCount());
    for (int v = 0; v < g.vertexCount(); ++v) w[v] = 1 + 0.01 * g.position(v).x();
    GuideWeights weights(w, g.vertexCount());
    const GuideBvh bvh(g);
    const GuideProjection P(&bvh, &g, weights);
    QVERIFY(P.hasPaintedWeights());
    QRandomGenerator rng(9);
    for (int k = 0; k < 100; ++k) {
      const GuideFoot foot = P.project(nearSurface(rng, g, 4));
      QVERIFY(std::abs(foot.weight - (1 + 0.01 * foot.point.x())) < 1e-9);  // W is linear in x, so exact
    }
    const Vec3 x = g.position(0) + Vec3(0, 0, 1);
    const double before = P.project(x).weight;
    weights = GuideWeights(std::vector<double>(g.vertexCount(), 5.0), g.vertexCount());
    QCOMPARE(P.project(x).weight, before);
    // Weights painted for another guide are refused, not read past their end.
    WM_EXPECT_ERROR(GuideProjection(&bvh, &g, GuideWeights({2.0, 2.0}, 2)), ErrorKind::Usage, "do not belong");
  }
};

QTEST_GUILESS_MAIN(TestGuideProjection)
#include "test_guide_projection.moc"
