// The curvature budget: the guide's totals over the whole guide and under the
// net obey Gauss–Bonnet where they should, the net's own K is zero for a
// planar net, and the budgets are 2π and 4γmax.

#include "analysis/curvature_budget.h"
#include "design/curve_tools.h"
#include "design/example_guides.h"
#include "design/integration.h"
#include "spatial/guide_queries.h"
#include "test_support.h"

using namespace wm;

class TestCurvatureBudget : public QObject {
  Q_OBJECT
 private slots:
  void budgetsAreTwoPiAndFourGammaMax() {
    const GuideSurface sphere = makeExampleGuide("sphere", 32);
    const CurvatureBudget b = curvatureBudget(sphere, nullptr, kPi / 4);
    QCOMPARE(b.hazzidakisBudget, 2 * kPi);
    QVERIFY(std::abs(b.shearBudget - kPi) < 1e-15);
    QVERIFY(std::abs(b.guide.total - 4 * kPi) < 1e-9);  // Gauss–Bonnet, genus 0
    QVERIFY(std::abs(b.fractionOfHazzidakis - 2.0) < 1e-9);
    QVERIFY(std::abs(b.fractionOfShearBudget - 4.0) < 1e-9);
    QVERIFY(!b.covered && !b.net);
  }

  void aPlanarNetHoldsNoCurvature() {
    const ChebyshevNet net = makePlanarRhombicNet(6, 5, 1.0, kPi / 2 - 0.3);
    const NetCurvature k = netCurvature(net);
    QCOMPARE(k.interiorVertices, 5 * 4);
    QVERIFY(std::abs(k.total) < 1e-12);
    QVERIFY(std::abs(k.cellDeficit) < 1e-12);
  }

  // Under an integrated sphere net: the covered guide curvature is the
  // covered area / R² (to the polyhedral error), less than the whole 4π.
  void underANetOnTheSphereTheCurvatureIsTheCoveredShare() {
    const GuideSurface g = makeExampleGuide("sphere", 96);
    const GuideQueries q(g);
    const double R = kExampleSphereRadius;
    IntegrationOptions o;
    o.edgeLength = 10;
    o.respectShearLimit = false;
    o.maxExtent = 8;
    const ChebyshevNet net = integrateCauchy(q, planeSectionNear(g, Vec3::Zero(), Vec3(0, 1, 0), Vec3(0, 0, R)),
                                             planeSectionNear(g, Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 0, R)), o)
                                 .net;
    const CurvatureBudget b = curvatureBudget(g, &net, kPi / 4);
    QVERIFY(b.covered && b.net);
    QVERIFY(b.covered->total > 0 && b.covered->total < 4 * kPi);
    QCOMPARE(b.covered->negative, 0.0);
    double area = 0;
    for (const NetCell& c : net.cells()) {
      const Vec3 p0 = net.position(c.v[0]), p1 = net.position(c.v[1]), p2 = net.position(c.v[2]), p3 = net.position(c.v[3]);
      area += 0.5 * ((p1 - p0).cross(p2 - p0).norm() + (p2 - p0).cross(p3 - p0).norm());
    }
    // Guide vertices up to 0.1 ℓ past the net's edge still count.
    QVERIFY2(std::abs(b.covered->total - area / (R * R)) < 0.1 * area / (R * R),
             qPrintable(QString("%1 vs %2").arg(b.covered->total).arg(area / (R * R))));
    QVERIFY(std::abs(b.fractionOfShearBudget - b.covered->total / kPi) < 1e-12);
  }

  void aRegionMaskCountsItsVertices() {
    const GuideSurface g = makeExampleGuide("sphere", 32);
    // The cap z > R/2, half-angle 60°: 2π(1 − cos 60°) = π, to the mesh's resolution.
    std::vector<char> cap(g.vertexCount(), 0);
    for (int v = 0; v < g.vertexCount(); ++v) cap[v] = g.position(v).z() > 0.5 * kExampleSphereRadius;
    const CurvatureBudget b = curvatureBudget(g, nullptr, kPi / 4, cap);
    QVERIFY(b.region);
    QVERIFY2(std::abs(b.region->total - kPi) < 0.1 * kPi, qPrintable(QString::number(b.region->total)));
  }
};

QTEST_APPLESS_MAIN(TestCurvatureBudget)
#include "test_curvature_budget.moc"
