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
