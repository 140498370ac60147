// The optimizer from the coarse levels up: a start far from a net (a grid
// lifted onto the sphere) is solved on every-other-vertex levels first, and
// the fine run from their result reaches the optimum of the run from the
// start itself in far fewer iterations, with the wire contacts the grid
// could not have; an exact net comes back as it was,
// pins stay, a net start is left alone, and a cancelled or failed climb
// returns the design's start.

#include "solver_fixtures.h"
#include "standard_problem.h"
#include "solvers/admm/coarse_to_fine.h"
#include "document/document.h"
#include "solvers/backend/optimize_net.h"
#include "solvers/backend/solver_backend.h"
#include "test_support.h"

using namespace wm;
using namespace wm::test;

namespace {

// The standard problem's start (bench/standard_problem.h), small: an n × n
// grid over [−0.69, 0.69]² lifted onto the unit sphere (edge errors up to
// 150%), ℓ its mean edge.
Fixture liftedGrid(int n) {
  Fixture f;
  attachGuide(f, bench::unitSphereGuide());
  f.net = bench::sphereGridNet(n);
  return f;
}

// The standard problem's objective: closeness 1, w_fair = 0.1.
WireMeshProblem fairProblem(const Fixture& f) {
  WireMeshProblemSettings ps;
  ps.fairnessWeight = 0.1;
  return problemFor(f, ps);
}

AdmmSettings settings() {
  AdmmSettings s;
  s.maxIterations = 20000;
  s.threads = 1;
  return s;
}

CoarseToFineSettings small() {
  CoarseToFineSettings cs;
  cs.minLevelVariables = 400;
  return cs;
}

}  // namespace

class TestCoarseToFine : public QObject {
  Q_OBJECT

 private slots:
  void aLiftedGridReachesItsOwnOptimumInFarFewerFineIterations() {
    // 45 × 45 = 2025 vertices, levels of 529 and 144.
    const Fixture f = liftedGrid(45);
    const WireMeshProblem p = fairProblem(f);
    const std::vector<Vec3> start = positions(f.net);
    AdmmSettings s = settings();
    AdmmSolver cold(p, s);
    const AdmmResult fromStart = cold.solve(start);
    QVERIFY(fromStart.converged);

    CoarseToFineReport rep;
    const std::vector<Vec3> warm = coarseToFineStart(p, start, s, small(), {}, &rep);
    QVERIFY2(rep.used, rep.skipped.c_str());
    QCOMPARE(static_cast<int>(rep.levels.size()), 2);
    QCOMPARE(rep.levels[0].vertices, 144);  // coarsest first
    QCOMPARE(rep.levels[1].vertices, 529);
    // The carried start is nearly a net already (the grid was 150% off).
    const SolverMetrics mw = measure(p, warm);
    QVERIFY2(mw.maxEdgeError < 0.01, qPrintable(QString::number(mw.maxEdgeError)));
    QVERIFY(mw.maxShearViolationDeg < 1);

    s.warmStart = true;
    AdmmSolver fine(p, s);
    const AdmmResult fromLevels = fine.solve(warm, {}, &start);
    const SolverMetrics& a = fromStart.history.back();
    const SolverMetrics& b = fromLevels.history.back();
    QVERIFY(b.maxEdgeError <= s.edgeTolerance && b.maxShearViolationDeg <= s.shearToleranceDeg);
    QVERIFY2(b.objective() <= 1.01 * a.objective(),
             qPrintable(QString("%1 against %2").arg(b.objective()).arg(a.objective())));
    QVERIFY2(2 * fromLevels.iterations < fromStart.iterations,
             qPrintable(QString("%1 against %2 iterations").arg(fromLevels.iterations).arg(fromStart.iterations)));
    QCOMPARE(fromLevels.newCrossings, 0);
    // The grid is no net, so its own run has no wire contacts; the run from
    // the levels' net has them, on that net's sides.
    QVERIFY(fromLevels.contactsFromWarmStart);
    QVERIFY(!fromStart.contactsFromWarmStart);
  }

  // The coarsest level gives a start, not a result: it stops on a looser
  // dual rule than the run's, sooner, and the start it gives is still a net.
  void theCoarsestLevelStopsOnALooserRule() {
    const Fixture f = liftedGrid(45);
    const WireMeshProblem p = fairProblem(f);
    const std::vector<Vec3> start = positions(f.net);
    const AdmmSettings s = settings();
    CoarseToFineSettings strict = small(), loose = small();
    strict.coarsestDualTolerance = s.dualTolerance;
    CoarseToFineReport a, b;
    coarseToFineStart(p, start, s, strict, {}, &a);
    const std::vector<Vec3> warm = coarseToFineStart(p, start, s, loose, {}, &b);
    QVERIFY(a.used && b.used);
    QVERIFY2(b.levels[0].iterations < a.levels[0].iterations,
             qPrintable(QString("%1 against %2 iterations").arg(b.levels[0].iterations).arg(a.levels[0].iterations)));
    QVERIFY(measure(p, warm).maxEdgeError < 0.01);
  }

  void anExactNetOnItsPlaneComesBackAsItWas() {
    // w_fair = 0 and a planar rhombic net on its plane: every level is an
    // exact net at the optimum (objective 0), so the climb returns the start.
    Fixture f = pinnedPlaneFixture(24, 5, kPi / 2 - 0.3);
    WireMeshProblemSettings ps;
    ps.fairnessWeight = 0;
    const WireMeshProblem p = problemFor(f, ps);
    const std::vector<Vec3> start = positions(f.net);
    CoarseToFineSettings cs = small();
    cs.minLevelVariables = 100;
    cs.startEdgeError = 0;  // every start, nets too
    CoarseToFineReport rep;
    const std::vector<Vec3> warm = coarseToFineStart(p, start, settings(), cs, {}, &rep);
    QVERIFY2(rep.used, rep.skipped.c_str());
    QVERIFY(!rep.levels.empty());
    QVERIFY2(maxDistance(warm, start) <= 1e-6 * f.net.edgeLength(), qPrintable(QString::number(maxDistance(warm, start))));
  }

  void pinsStayBitForBitAndEveryLevelHasThem() {
    // 41 × 41: levels of 441 and 121 vertices. Pins at three corners are
    // vertices of both; (21, 21) is of neither, so with it no level is made.
    const Fixture f = liftedGrid(41);
    WireMeshProblemSettings ps;
    ps.pinned = {0, 40, 41 * 41 - 1};
    const WireMeshProblem p = problemFor(f, ps);
    const std::vector<Vec3> start = positions(f.net);
    CoarseToFineReport rep;
    const std::vector<Vec3> warm = coarseToFineStart(p, start, settings(), small(), {}, &rep);
    QVERIFY2(rep.used, rep.skipped.c_str());
    QCOMPARE(static_cast<int>(rep.levels.size()), 2);
    for (int v : ps.pinned) QCOMPARE(warm[v], start[v]);
    QVERIFY(measure(p, warm).maxEdgeError < 0.02);

    ps.pinned.push_back(21 * 41 + 21);
    const WireMeshProblem q = problemFor(f, ps);
    coarseToFineStart(q, start, settings(), small(), {}, &rep);
    QVERIFY(!rep.used && rep.levels.empty());
    QVERIFY2(rep.skipped.find("pins") != std::string::npos, rep.skipped.c_str());
  }

  void aNetStartIsLeftAlone() {
    // An exact Phase I net: a coarse level of it is no net (chords of two
    // bent edges are short of 2ℓ), so by default it is not tried.
    const Fixture f = capFixture(4);
    const WireMeshProblem p = problemFor(f);
    QVERIFY(p.vertexOf.size() >= 800);
    const std::vector<Vec3> start = positions(f.net);
    CoarseToFineReport rep;
    const std::vector<Vec3> warm = coarseToFineStart(p, start, settings(), small(), {}, &rep);
    QVERIFY(!rep.used);
    QVERIFY(rep.levels.empty());
    QVERIFY2(rep.skipped.find("net already") != std::string::npos, rep.skipped.c_str());
    QCOMPARE(warm, start);
  }

  void aCancelledOrFailedClimbReturnsTheDesignsStart() {
    const Fixture f = liftedGrid(45);
    const WireMeshProblem p = problemFor(f);
    const std::vector<Vec3> start = positions(f.net);
    CoarseToFineReport rep;
    int calls = 0;
    const std::vector<Vec3> cancelled = coarseToFineStart(
        p, start, settings(), small(),
        [&](const SolverMetrics&, const std::vector<Vec3>& x) {
          ++calls;
          return x.size() == start.size() && calls < 5;  // the fine net's positions, then Stop
        },
        &rep);
    QVERIFY(rep.cancelled && !rep.used);
    QCOMPARE(calls, 5);
    QCOMPARE(cancelled, start);

    CoarseToFineSettings cs = small();
    cs.maxLevelIterations = 2;  // the coarsest level cannot become a net
    const std::vector<Vec3> failed = coarseToFineStart(p, start, settings(), cs, {}, &rep);
    QVERIFY(!rep.used);
    QVERIFY2(rep.skipped.find("infeasible") != std::string::npos, rep.skipped.c_str());
    QCOMPARE(failed, start);
  }

  // Through the ADMM backend, as every run goes: a start of 4000 variables
  // or more that is no net climbs the coarse levels first while the fine
  // matrix is factored on another thread, and the run from their result is
  // feasible; a Stop during the levels ends the run there with the
  // design's start.
  void theBackendClimbsWhileTheFineMatrixIsFactored() {
    const Fixture f = liftedGrid(65);
    const WireMeshProblem p = problemFor(f);
    QVERIFY(p.vertexOf.size() >= 4000);
    const std::vector<Vec3> start = positions(f.net);
    SolverOptions o;
    o.maxIterations = 20000;
    o.backendOptions["newton"] = 0;
    const auto admm = SolverRegistry().get("admm");
    const SolveResult r = admm->solve(p, start, o, {});
    auto detail = [&](const std::string& key) {
      for (const auto& [k, v] : r.details)
        if (k == key) return v;
      return -1.0;
    };
    QVERIFY2(r.stopReason.find("(from the coarse levels)") != std::string::npos, r.stopReason.c_str());
    // The solver built beforehand runs with the run's settings: a warm start.
    QVERIFY2(r.stopReason.find("of a warm start") != std::string::npos, r.stopReason.c_str());
    QCOMPARE(detail("coarse levels"), 1.0);
    QVERIFY(detail("factorization (s)") > 0);
    QVERIFY(isFeasible(r.history.back(), o));
    QVERIFY(r.setupSeconds >= detail("coarse levels (s)"));  // the call's wall time less the solve's

    int calls = 0;
    const SolveResult stopped = admm->solve(p, start, o, [&](const SolverMetrics&, const std::vector<Vec3>&) { return ++calls < 3; });
    QCOMPARE(QString::fromStdString(stopped.stopReason), QString("cancelled (in the coarse levels)"));
    QCOMPARE(stopped.positions, start);

    // Through the document's optimize: a Stop in the levels is a Stop, so
    // nothing is polished or measured after it (the user waits for neither).
    DocumentState state;
    state.guide = std::make_shared<GuideSurface>(f.guide);
    NetLayer layer;
    layer.net = f.net;
    state.nets.push_back(layer);
    state.settings.edgeLength = f.net.edgeLength();
    OptimizeRequest req = optimizeRequestFrom(state.settings, 0);
    req.solver = o;
    calls = 0;
    const OptimizeOutcome outcome =
        runOptimization(state, req, [&](const SolverMetrics&, const std::vector<Vec3>&) { return ++calls < 3; });
    QVERIFY2(outcome.result.stopReason.rfind("cancelled", 0) == 0, outcome.result.stopReason.c_str());
    QVERIFY(!outcome.stationarity.measured);
    for (const auto& [k, v] : outcome.result.details) QVERIFY2(k.rfind("constraint polish", 0) != 0, k.c_str());
    for (int v = 0; v < outcome.net.vertexCount(); ++v) QCOMPARE(outcome.net.vertices()[v].position, start[v]);
  }

  // A start carried up that is no net ends the climb at once, before the
  // finer levels spend their budgets mending it (the femur's subdivided
  // net: 25% off after the coarsest level, 32.7 s in four levels). Here
  // the lifted grid's healthy carry (0.07%) is judged against a tolerance
  // below it: the climb stops after the coarsest of its two levels.
  void aCarriedStartThatIsNoNetEndsTheClimbAtOnce() {
    const Fixture f = liftedGrid(41);
    const WireMeshProblem p = problemFor(f);
    const std::vector<Vec3> start = positions(f.net);
    CoarseToFineReport rep;
    coarseToFineStart(p, start, settings(), small(), {}, &rep);
    QVERIFY2(rep.used, rep.skipped.c_str());
    QCOMPARE(static_cast<int>(rep.levels.size()), 2);
    CoarseToFineSettings cs = small();
    cs.maxWarmEdgeError = 1e-9;
    const std::vector<Vec3> warm = coarseToFineStart(p, start, settings(), cs, {}, &rep);
    QVERIFY(!rep.used);
    QCOMPARE(static_cast<int>(rep.levels.size()), 1);
    QVERIFY2(rep.skipped.find("carried from the level of 121 vertices is off") != std::string::npos, rep.skipped.c_str());
    QCOMPARE(warm, start);
  }
};

QTEST_GUILESS_MAIN(TestCoarseToFine)
#include "test_coarse_to_fine.moc"
