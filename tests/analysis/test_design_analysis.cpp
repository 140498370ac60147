// The whole analysis of a design, as the CLI's `analyze`, the report and the
// Analysis dock read it. Here: its optimality line — the KKT residual of the
// problem "optimize" would solve with the design's settings. A straight net
// on its plane is an optimum and one lifted off it is all force; a fresh
// Phase I net is far from its optimum and optimizing brings it near; the
// places it names are the net's.

#include <cmath>

#include "analysis/design_analysis.h"
#include "design_fixtures.h"
#include "solvers/backend/optimize_net.h"
#include "test_support.h"

using namespace wm;

namespace {

DocumentState planarDesign(double lift) {
  DocumentState s;
  TriangleSoup plane;
  plane.vertices = {Vec3(-100, -100, 0), Vec3(100, -100, 0), Vec3(100, 100, 0), Vec3(-100, 100, 0)};
  plane.faces = {{0, 1, 2}, {0, 2, 3}};
  s.guide = std::make_shared<GuideSurface>(GuideSurface::fromSoup(plane, "plane"));
  ChebyshevNet net = makePlanarRhombicNet(8, 8, 5, kPi / 2 - 0.3);
  for (int v = 0; v < net.vertexCount(); ++v) net.setPosition(v, net.position(v) + Vec3(0, 0, lift));
  s.nets.push_back(NetLayer{"net 1", net, true});
  return s;
}

}  // namespace

class TestDesignAnalysis : public QObject {
  Q_OBJECT
 private slots:
  // On its plane a straight planar net has no force to balance; lifted off
  // it, closeness pulls every vertex down and no wire lies across: all of
  // it is unbalanced, and the places marked are the net's vertices.
  void aStraightNetOnItsPlaneIsAnOptimumAndOneLiftedOffItIsNot() {
    const AnalysisResult on = analyzeDesign(planarDesign(0), 0, std::nullopt);
    QVERIFY2(on.stationarity, on.stationarityError.c_str());
    QCOMPARE(on.stationarity->relative(), 0.0);
    const DocumentState lifted = planarDesign(0.7);
    const AnalysisResult off = analyzeDesign(lifted, 0, std::nullopt);
    QVERIFY(off.stationarity);
    QVERIFY2(std::abs(off.stationarity->relative() - 1) < 1e-10, qPrintable(QString::number(off.stationarity->relative(), 'g', 15)));
    QVERIFY(!off.stationarity->mostUnbalanced.empty());
    QCOMPARE(off.unbalancedLocations.size(), off.stationarity->mostUnbalanced.size());
    for (size_t k = 0; k < off.unbalancedLocations.size(); ++k)
      QCOMPARE(off.unbalancedLocations[k], lifted.nets[0].net.position(off.stationarity->mostUnbalanced[k]));
  }

  // A Phase I net interpolates the guide but is not the optimum of §4.2.4's
  // objective; after "optimize" the residual is at least ten times lower.
  void optimizingBringsAPhaseOneNetNearAnOptimum() {
    DocumentState s = test::capCauchyDesign();
    const AnalysisResult before = analyzeDesign(s, 0, std::nullopt);
    QVERIFY2(before.stationarity, before.stationarityError.c_str());
    OptimizeRequest req = optimizeRequestFrom(s.settings, 0);
    req.solver.maxIterations = 300;
    const OptimizeOutcome out = runOptimization(s, req);
    s.nets[0].net = out.net;
    const AnalysisResult after = analyzeDesign(s, 0, std::nullopt);
    QVERIFY(after.stationarity);
    QVERIFY2(after.stationarity->relative() < 0.1 * before.stationarity->relative(),
             qPrintable(QString("%1 after, %2 before").arg(after.stationarity->relative()).arg(before.stationarity->relative())));
  }

  // Without a net there is nothing to measure, and no error either.
  void withoutANetThereIsNoOptimalityLine() {
    DocumentState s = planarDesign(0);
    s.nets.clear();
    const AnalysisResult r = analyzeDesign(s, -1, std::nullopt);
    QVERIFY(!r.stationarity);
    QVERIFY(r.stationarityError.empty());
  }
};

QTEST_GUILESS_MAIN(TestDesignAnalysis)
#include "test_design_analysis.moc"
