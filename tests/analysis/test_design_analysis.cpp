// The whole analysis of a design, as the CLI's `analyze`, the report and the
// Analysis dock read it. Here: its optimality line — the KKT residual of the
// problem "optimize" would solve with the design's settings. A straight net
// on its plane is an optimum and one lifted off it is all force; a fresh
// Phase I net is far from its optimum and optimizing brings it near; the
// places it names are the net's.

#include <cmath>

#include "analysis/analysis_json.h"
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

  // The Analysis dock keeps the net-wide parts: a new rectangle alone
  // reuses them and its check is the one a fresh analysis makes; any edit
  // of the net (one vertex moved), of the settings or of the weights
  // measures again.
  void aNewRectangleReusesTheNetsPartsAndAnEditDoesNot() {
    DocumentState s = test::capCauchyDesign();
    NetAnalysisCache cache;
    const ParamRect whole = *defaultCheckRectangle(s.nets[0].net);
    const ParamRect part{whole.i0, whole.j0, whole.i0 + whole.width() / 2, whole.j0 + whole.height() / 2};
    const AnalysisResult first = analyzeDesign(s, 0, whole, {}, &cache);
    QCOMPARE(cache.reused, 0);
    const AnalysisResult moved = analyzeDesign(s, 0, part, {}, &cache);
    QCOMPARE(cache.reused, 1);
    const AnalysisResult fresh = analyzeDesign(s, 0, part);
    QVERIFY(moved.hazzidakis && fresh.hazzidakis);
    QCOMPARE(moved.hazzidakis->rect.i1, part.i1);
    QCOMPARE(moved.hazzidakis->identityResidual, fresh.hazzidakis->identityResidual);
    QCOMPARE(moved.hazzidakis->guideCurvatureCells, fresh.hazzidakis->guideCurvatureCells);
    QCOMPARE(moved.stationarity->relative(), fresh.stationarity->relative());
    QCOMPARE(moved.selfIntersections->pairs, fresh.selfIntersections->pairs);
    QCOMPARE(moved.budget.covered->total, fresh.budget.covered->total);
    QCOMPARE(moved.distributions->shear.total, fresh.distributions->shear.total);

    // One vertex moved by a thousandth of ℓ: measured again.
    const int v = s.nets[0].net.vertexCount() / 2;
    s.nets[0].net.setPosition(v, s.nets[0].net.position(v) + Vec3(0, 0, 1e-3 * s.nets[0].net.edgeLength()));
    const AnalysisResult edited = analyzeDesign(s, 0, part, {}, &cache);
    QCOMPARE(cache.reused, 1);
    QVERIFY(edited.stationarity->relative() != moved.stationarity->relative());
    QCOMPARE(analyzeDesign(s, 0, whole, {}, &cache).stationarity->relative(), edited.stationarity->relative());
    QCOMPARE(cache.reused, 2);
    s.settings.shearLimit *= 0.9;
    analyzeDesign(s, 0, whole, {}, &cache);
    QCOMPARE(cache.reused, 2);
    s.weights = GuideWeights(std::vector<double>(s.guide->vertexCount(), 2.0), s.guide->vertexCount());
    analyzeDesign(s, 0, whole, {}, &cache);
    QCOMPARE(cache.reused, 2);
    // The same net with an optimizer's record (the vertices its crossing
    // guard held): its residual reads them, so it is measured again.
    analyzeDesign(s, 0, whole, {}, &cache);
    QCOMPARE(cache.reused, 3);
    s.nets[0].guardHeld = {v};
    const AnalysisResult recorded = analyzeDesign(s, 0, whole, {}, &cache);
    QCOMPARE(cache.reused, 3);
    QCOMPARE(recorded.stationarity->guardHeld, 1);
    const QJsonObject st = analysisJson(recorded, {})["stationarity"].toObject();
    QCOMPARE(st["guardHeldVertices"].toInt(), 1);
    QCOMPARE(st["unbalancedWithGuardHeldPinned"].toDouble(), recorded.stationarity->guardPinnedRelative);
    QVERIFY(analysisJson(edited, {})["stationarity"].toObject()["unbalancedWithGuardHeldPinned"].isNull());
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
