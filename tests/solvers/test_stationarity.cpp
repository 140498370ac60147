// First-order optimality of a result (§4.2.4's KKT conditions): the force
// −∇f on the free vertices that the wires' tensions and the corners held at
// γmax cannot balance. It agrees with a dense least-squares solve; a force no
// wire can take is all unbalanced; pinned vertices carry reactions, not
// residual; a corner's reaction only pushes inward, a wire contact's only
// apart; and the Newton stage's converged net is a KKT point where ADMM's
// first-order stop is not.

#include <cmath>

#include "solver_fixtures.h"
#include "solvers/admm/wire_separation.h"
#include "solvers/backend/newton_refinement.h"
#include "solvers/backend/optimize_net.h"
#include "solvers/backend/stationarity.h"
#include "test_support.h"

using namespace wm;
using namespace wm::test;

namespace {

// A pinned 6 × 6 sheet on z = 0 and a free 2 × 2 sheet over it at height
// `over`, on a plane guide at z = `guideZ`; the contacts the clearance δ =
// 0.1 makes between them (the sheets 0.5 apart at the start), within 1.05δ.
struct TwoSheets {
  Fixture f;
  std::vector<int> lower, upper;
  std::vector<Vec3> x;
  std::vector<ConstraintRow> contacts;
};
TwoSheets twoSheets(double over, double guideZ) {
  TwoSheets t;
  TriangleSoup plane;
  plane.vertices = {Vec3(-20, -20, guideZ), Vec3(20, -20, guideZ), Vec3(20, 20, guideZ), Vec3(-20, 20, guideZ)};
  plane.faces = {{0, 1, 2}, {0, 2, 3}};
  attachGuide(t.f, GuideSurface::fromSoup(plane, "plane"));
  t.f.net = makePlanarRhombicNet(6, 6, 1.0, kPi / 2);
  for (int v = 0; v < t.f.net.vertexCount(); ++v) t.lower.push_back(v);
  t.upper = addSquareSheet(t.f.net, 2, 1.0, 2.3, 2.4, 0.5);
  const std::vector<Vec3> start = positions(t.f.net);
  t.x = start;
  for (int v : t.upper) t.x[v].z() = over;
  const WireSeparation separation(t.f.net, std::vector<char>(t.f.net.vertexCount(), 1), 0.1, start);
  t.contacts = separation.contactRows(t.x, 0.105);
  return t;
}

}  // namespace

class TestStationarity : public QObject {
  Q_OBJECT
 private slots:
  // The cap net shaken: every edge is a row, no corner is near γmax = 80°,
  // and the least-squares multipliers leave the same residual as dense QR.
  void itIsTheLeastSquaresResidualOfTheWireForces() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, 80 * kPi / 180, {}});
    const std::vector<Vec3> x = perturbed(f.net, 0.05 * f.net.edgeLength(), 7);
    const Stationarity s = measureStationarity(p, x, 0.1);
    QCOMPARE(s.heldCorners + s.releasedCorners, 0);
    const double dense = denseKktResidual(p, x, 0.1);
    QVERIFY2(dense > 1e-3, qPrintable(QString::number(dense)));  // a shaken net is not stationary
    QVERIFY2(std::abs(s.relative() - dense) < 1e-8 * dense, qPrintable(QString("%1 against %2").arg(s.relative()).arg(dense)));
    QVERIFY(s.objectiveForce > 0 && s.maxTension > 0);
  }

  // A planar net lifted off its plane guide: closeness pulls every vertex
  // straight down, every wire lies in a horizontal plane, so no tension has
  // a vertical component — all of the force is unbalanced.
  void aForceNoWireCanTakeIsAllUnbalanced() {
    Fixture f = pinnedPlaneFixture(6, 5, kPi / 2 - 0.3);
    std::vector<Vec3> x = positions(f.net);
    for (Vec3& v : x) v.z() += 0.7;
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    const Stationarity s = measureStationarity(p, x);
    QVERIFY(s.objectiveForce > 0);
    QVERIFY2(std::abs(s.relative() - 1) < 1e-10, qPrintable(QString::number(s.relative(), 'g', 15)));
    // On the plane the straight planar net is optimal: no force at all.
    const Stationarity onPlane = measureStationarity(p, positions(f.net));
    QVERIFY(onPlane.objectiveForce < 1e-12);
    QCOMPARE(onPlane.relative(), 0.0);
  }

  // Forces on pinned vertices are the pins' reactions: a net pinned all
  // round has no variable and nothing to balance; pinning the shaken cap's
  // Cauchy wires changes which forces count, and the result still agrees
  // with the dense solve over the free vertices.
  void pinnedVerticesCarryReactionsNotResidual() {
    const Fixture f = capFixture();
    std::vector<int> all(f.net.vertexCount());
    for (int v = 0; v < f.net.vertexCount(); ++v) all[v] = v;
    const std::vector<Vec3> x = perturbed(f.net, 0.05 * f.net.edgeLength(), 8);
    const Stationarity none = measureStationarity(problemFor(f, {0.5, 1.0, 80 * kPi / 180, all}), x);
    QCOMPARE(none.objectiveForce, 0.0);
    QCOMPARE(none.relative(), 0.0);
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, 80 * kPi / 180, cauchyPins(f.net)});
    const double dense = denseKktResidual(p, x, 0.1);
    QVERIFY(std::abs(measureStationarity(p, x, 0.1).relative() - dense) < 1e-8 * dense);
  }

  // A corner held at γmax pushes the net back inside only. Where the
  // least-squares reaction comes out negative (it would pull the corner
  // outward) the corner is released, so the residual is never below the
  // unsigned dense solve's and equals it when nothing is released.
  void aCornerReactionOnlyPushesInward() {
    const Fixture f = capFixture();
    bool sawHeld = false, sawReleased = false;
    for (int seed = 1; seed <= 6; ++seed) {
      // γmax just inside the shaken net's largest shears, so a band of 2°
      // holds a few corners.
      const std::vector<Vec3> x = perturbed(f.net, 0.1 * f.net.edgeLength(), seed);
      const WireMeshProblem p = problemFor(f, {0.5, 1.0, 0.2, {}});
      const Stationarity s = measureStationarity(p, x, 2.0);
      const double dense = denseKktResidual(p, x, 2.0);
      QVERIFY2(s.relative() >= dense * (1 - 1e-4), qPrintable(QString("%1 below %2").arg(s.relative()).arg(dense)));
      if (s.releasedCorners == 0)
        QVERIFY2(std::abs(s.relative() - dense) < 1e-4 * dense, qPrintable(QString("%1 against %2").arg(s.relative()).arg(dense)));
      sawHeld = sawHeld || s.heldCorners > 0;
      sawReleased = sawReleased || s.releasedCorners > 0;
    }
    QVERIFY(sawHeld);
    QVERIFY(sawReleased);
  }

  // ADMM stops where its steps stop mattering, the Newton stage where the
  // KKT conditions hold: the refined net's unbalanced force is a small
  // fraction of ADMM's.
  // Closeness pulls a free sheet down onto a pinned one held 1.01δ above
  // it: its flat wires take no vertical force, so without the clearance all
  // of the force is unbalanced; the contacts' reactions push the sheets
  // apart and balance all of it. Pulled upward instead (the guide above),
  // a contact would have to hold the sheets together: every one is
  // released and the force stays unbalanced.
  void aWireContactsReactionOnlyPushesApart() {
    const TwoSheets down = twoSheets(0.101, 0);
    QVERIFY(!down.contacts.empty());
    const WireMeshProblem p = problemFor(down.f, {0, 1.0, kPi / 4, down.lower});
    const Stationarity without = measureStationarity(p, down.x, 0.1);
    QVERIFY2(std::abs(without.relative() - 1) < 1e-10, qPrintable(QString::number(without.relative(), 'g', 15)));
    const Stationarity with = measureStationarity(p, down.x, 0.1, nullptr, &down.contacts);
    QVERIFY2(with.relative() < 1e-8, qPrintable(QString::number(with.relative(), 'g', 15)));
    QVERIFY(with.heldContacts > 0);
    QCOMPARE(with.releasedContacts, 0);
    QVERIFY(QString::fromStdString(stationarityText(with)).contains("wire contacts at the clearance"));

    const TwoSheets up = twoSheets(0.101, 3);
    const WireMeshProblem q = problemFor(up.f, {0, 1.0, kPi / 4, up.lower});
    const Stationarity pulled = measureStationarity(q, up.x, 0.1, nullptr, &up.contacts);
    QCOMPARE(pulled.heldContacts, 0);
    QCOMPARE(pulled.releasedContacts, static_cast<int>(up.contacts.size()));
    QVERIFY2(std::abs(pulled.relative() - 1) < 1e-10, qPrintable(QString::number(pulled.relative(), 'g', 15)));
  }

  // A result is measured against the problem its backend solved: ADMM holds
  // wires δ apart (its "clearance"), so its contacts are rows; with the
  // clearance off they are not, and the same positions read unbalanced.
  void aResultIsMeasuredWithTheClearanceItsBackendHolds() {
    const TwoSheets t = twoSheets(0.101, 0);
    PreparedProblem prepared;
    prepared.problem = problemFor(t.f, {0, 1.0, kPi / 4, t.lower});
    prepared.start = positions(t.f.net);
    const auto admm = SolverRegistry::global().get("admm");
    SolverOptions o;
    const Stationarity held = resultStationarity(*admm, prepared, t.x, o);
    QVERIFY2(held.measured && held.relative() < 1e-8, qPrintable(QString::number(held.relative())));
    QVERIFY(held.heldContacts > 0);
    o.backendOptions["clearance"] = 0;
    const Stationarity off = resultStationarity(*admm, prepared, t.x, o);
    QCOMPARE(off.heldContacts, 0);
    QVERIFY(std::abs(off.relative() - 1) < 1e-10);
  }

  // Where the Newton stage held vertices against a crossing, the guard is a
  // constraint with no row: the residual is measured again with them
  // pinned. Closeness alone (w_fair = 0) pulls one lifted vertex of a planar
  // net back: its force is the only one, so with it held nothing is left.
  void theCrossingGuardsHeldVerticesAreMeasuredAsPinned() {
    Fixture f = pinnedPlaneFixture(10, 5, kPi / 2 - 0.3);
    PreparedProblem prepared;
    prepared.problem = problemFor(f, {0, 1.0, kPi / 4, {}});
    prepared.start = positions(f.net);
    std::vector<Vec3> x = prepared.start;
    const int lifted = 5 * 11 + 5;
    x[lifted].z() += 0.2;
    const auto admm = SolverRegistry::global().get("admm");
    const SolverOptions o;
    const Stationarity plain = resultStationarity(*admm, prepared, x, o);
    QVERIFY2(plain.relative() > 0.1, qPrintable(QString::number(plain.relative())));
    QCOMPARE(plain.guardHeld, 0);
    QVERIFY(!QString::fromStdString(stationarityText(plain)).contains("crossing guard"));
    const Stationarity guarded = resultStationarity(*admm, prepared, x, o, {lifted, lifted, -3});
    QCOMPARE(guarded.relative(), plain.relative());  // the run's own residual is unchanged
    QCOMPARE(guarded.guardHeld, 1);                  // counted once; no such vertex is ignored
    QVERIFY2(guarded.guardPinnedRelative < 1e-12, qPrintable(QString::number(guarded.guardPinnedRelative)));
    QVERIFY(QString::fromStdString(stationarityText(guarded))
                .contains("with the 1 vertex where the crossing guard refused a step taken as pinned"));
    // Held elsewhere, the force is still there.
    const Stationarity elsewhere = resultStationarity(*admm, prepared, x, o, {2 * 11 + 2});
    QVERIFY2(elsewhere.guardPinnedRelative > 0.1, qPrintable(QString::number(elsewhere.guardPinnedRelative)));
  }

  // Where the force is left says where to look: a shaken cap leaves it all
  // over the net, one vertex moved off a stationary planar net leaves it
  // there (and the text says so).
  void itSaysWhereTheForceIsLeft() {
    Fixture f = pinnedPlaneFixture(10, 5, kPi / 2 - 0.3);
    std::vector<Vec3> x = positions(f.net);
    const int moved = 5 * 11 + 5;  // (5, 5), inside
    x[moved].z() += 0.2;
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    const Stationarity s = measureStationarity(p, x, 0.1);
    QVERIFY(s.relative() > 1e-3);
    QCOMPARE(s.worstVertex, moved);
    QCOMPARE(s.worstI, f.net.vertices()[moved].i);
    QCOMPARE(s.worstJ, f.net.vertices()[moved].j);
    QVERIFY2(s.topPercentShare > 0.5, qPrintable(QString::number(s.topPercentShare)));
    QVERIFY(QString::fromStdString(stationarityText(s))
                .contains(QString("largest at net vertex (%1, %2)").arg(s.worstI).arg(s.worstJ)));
    const Fixture cap = capFixture();
    const Stationarity spread = measureStationarity(problemFor(cap, {0.5, 1.0, 80 * kPi / 180, {}}),
                                                    perturbed(cap.net, 0.05 * cap.net.edgeLength(), 7), 0.1);
    QVERIFY2(spread.topPercentShare < 0.2, qPrintable(QString::number(spread.topPercentShare)));
  }

  void theNewtonStagesNetIsStationaryAndAdmmsIsNot() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    const AdmmResult admm = admmToConvergence(p, perturbed(f.net, 0.05 * f.net.edgeLength(), 3));
    std::vector<Vec3> x = admm.positions;
    RefinementSettings rs;
    rs.maxSteps = 100;
    rs.objectiveTolerance = 0;
    rs.windowTolerance = 0;
    const RefinementReport r = refineToStationaryPoint(p, x, SolverOptions{}, rs);
    QVERIFY2(r.accepted, r.rejected.c_str());
    const double before = measureStationarity(p, admm.positions).relative(), after = measureStationarity(p, x).relative();
    QVERIFY2(after < 1e-4 && after < 0.01 * before, qPrintable(QString("%1 → %2").arg(before).arg(after)));
  }

  void positionsOfAnotherNetAreRefused() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f);
    std::vector<Vec3> x = positions(f.net);
    x.pop_back();
    WM_EXPECT_ERROR(measureStationarity(p, x), ErrorKind::Usage, "positions for a net of");
  }

  // A position that is not finite is a Numerical error, not a number; the
  // callers that only report the residual get an unmeasured one instead and
  // their run goes on (runOptimization, compare, the Newton stage's window).
  void aPositionThatIsNotFiniteIsNotMeasured() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f);
    std::vector<Vec3> x = positions(f.net);
    QVERIFY(measureStationarity(p, x).measured);
    x[3].y() = std::nan("");
    WM_EXPECT_ERROR(measureStationarity(p, x), ErrorKind::Numerical, "vertex 3 is not finite");
    const Stationarity s = stationarityOrNot(p, x, 0.1);
    QVERIFY(!s.measured);
    QCOMPARE(QString::fromStdString(stationarityText(s)), QString("not measured"));
    QCOMPARE(QString::fromStdString(stationarityPercent(s)), QString("n/a"));
    x.pop_back();  // a usage error is not swallowed
    WM_EXPECT_ERROR(stationarityOrNot(p, x, 0.1), ErrorKind::Usage, "positions for a net of");
  }

  void theTextSaysWhatIsLeft() {
    Stationarity s;
    s.objectiveForce = 2;
    s.unbalancedForce = 0.01;
    s.heldCorners = 1;
    s.measured = true;
    QCOMPARE(QString::fromStdString(stationarityPercent(s)), QString("0.5"));
    QCOMPARE(QString::fromStdString(stationarityText(s)),
             QString("unbalanced force 0.5% of the objective's (KKT residual; 1 corner held at γmax)"));
  }
};

QTEST_GUILESS_MAIN(TestStationarity)
#include "test_stationarity.moc"
