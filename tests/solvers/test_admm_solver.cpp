// The ADMM projection solver (§4.2.4): each projection against brute force,
// and the solver against exact nets, pins, weights and cancellation.

#include <QRandomGenerator>

#include "solver_fixtures.h"
#include "solvers/admm/admm_solver.h"
#include "solvers/problem/projections.h"
#include "spatial/self_intersections.h"
#include "test_support.h"

using namespace wm;

namespace {

using namespace wm::test;

double cornerObjective(const Vec3& v1, const Vec3& v2, const Vec3& w1, const Vec3& w2) {
  return (w1 - v1).squaredNorm() + (w2 - v2).squaredNorm();
}

}  // namespace

class TestAdmmSolver : public QObject {
  Q_OBJECT
 private slots:
  void edgeProjectionIsTheNearestVectorOfLengthEll() {
    QRandomGenerator rng(1);
    for (int k = 0; k < 100; ++k) {
      const Vec3 v(rng.generateDouble() - 0.5, rng.generateDouble() - 0.5, rng.generateDouble() - 0.5);
      const Vec3 w = projectToLength(v, 2.0);
      QVERIFY(std::abs(w.norm() - 2.0) < 1e-12);
      // Brute force over directions: no vector of length 2 is nearer.
      for (int s = 0; s < 200; ++s) {
        const Vec3 d = Vec3(rng.generateDouble() - 0.5, rng.generateDouble() - 0.5, rng.generateDouble() - 0.5).normalized() * 2.0;
        QVERIFY((w - v).norm() <= (d - v).norm() + 1e-12);
      }
    }
  }

  void cornerProjectionBeatsBruteForce() {
    QRandomGenerator rng(2);
    const double ell = 1.5, gmax = kPi / 4, tmin = kPi / 2 - gmax, tmax = kPi / 2 + gmax;
    for (int k = 0; k < 60; ++k) {
      auto rnd = [&]() -> Vec3 { return 4 * Vec3(rng.generateDouble() - 0.5, rng.generateDouble() - 0.5, rng.generateDouble() - 0.5); };
      const Vec3 v1 = rnd(), v2 = rnd();
      const auto [w1, w2] = projectCorner(v1, v2, ell, tmin, tmax);
      QVERIFY(std::abs(w1.norm() - ell) < 1e-12);
      QVERIFY(std::abs(w2.norm() - ell) < 1e-12);
      const double angle = angleBetween(w1, w2);
      QVERIFY(angle >= tmin - 1e-12 && angle <= tmax + 1e-12);
      const double ours = cornerObjective(v1, v2, w1, w2);
      // Brute force: random feasible pairs, refined by random local moves.
      double best = 1e300;
      for (int s = 0; s < 4000; ++s) {
        const Vec3 r1 = rnd(), r2 = rnd();
        const Vec3 d1 = r1.normalized();
        const Vec3 axis = r2.cross(d1).normalized();
        const Vec3 side = axis.cross(d1);
        const double a = tmin + (tmax - tmin) * rng.generateDouble();
        const Vec3 d2 = std::cos(a) * d1 + std::sin(a) * side;
        best = std::min(best, cornerObjective(v1, v2, ell * d1, ell * d2));
      }
      QVERIFY2(ours <= best + 1e-9, qPrintable(QString("ours %1, brute force %2").arg(ours).arg(best)));
    }
  }

  void cornerInsideTheLimitOnlyNormalizesLengths() {
    const Vec3 v1(2, 0, 0), v2(0.3, 1.7, 0.2);
    const auto [w1, w2] = projectCorner(v1, v2, 1.0, kPi / 4, 3 * kPi / 4);
    QVERIFY((w1 - v1.normalized()).norm() < 1e-12);
    QVERIFY((w2 - v2.normalized()).norm() < 1e-12);
  }

  void blockedSolveSolvesTheGlobalSystem() {
    // ℓ = 10 gives one part (a small system); ℓ = 3 is large enough for the
    // dissection into two parts and a separator solved on two threads.
    for (double ell : {10.0, 3.0}) {
      const Fixture f = capFixture(ell);
      const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
      const int n = static_cast<int>(p.vertexOf.size());
      Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> b = Eigen::MatrixXd::Random(n, 3), x2 = b, x1 = b;
      AdmmSettings two, one;
      two.threads = 2;
      one.threads = 1;
      const AdmmSolver solver(p, two);
      solver.solveInPlace(x2.data());
      const Eigen::MatrixXd r = solver.systemMatrix() * Eigen::MatrixXd(x2) - Eigen::MatrixXd(b);
      QVERIFY2(r.norm() < 1e-9 * b.norm(), qPrintable(QString("n = %1: residual %2").arg(n).arg(r.norm())));
      AdmmSolver(p, one).solveInPlace(x1.data());
      QVERIFY2(x1 == x2, "the solve does not depend on the thread count");
      if (ell < 5) QVERIFY2(n > 256, qPrintable(QString::number(n)));
    }
  }

  // §3.3's exact net lies on its guide with every edge ℓ and every corner
  // within γmax; with w_fair = 0 nothing pulls it anywhere: P(x) = x is exact
  // (the closest points are exact, not a grid's), so one iteration moves no
  // vertex by more than 10⁻⁶ ℓ. With pins too: their part of the edge and
  // corner rows is a constant of the right-hand side, and the vertices
  // next to them stay where they are.
  void exactNetOnItsGuideIsAFixedPoint() {
    const Fixture f = capFixture();
    for (const std::vector<int>& pins : {std::vector<int>{}, std::vector<int>{0, 5, 17, 40, 41}}) {
      const WireMeshProblem p = problemFor(f, {0.0, 1.0, kPi / 4, pins});
      AdmmSettings s;
      s.maxIterations = 1;
      AdmmSolver solver(p, s);
      const std::vector<Vec3> start = positions(f.net);
      std::vector<Vec3> first;
      solver.solve(start, [&](const SolverMetrics&, const std::vector<Vec3>& x) {
        first = x;
        return true;
      });
      QCOMPARE(first.size(), start.size());
      const double moved = maxDistance(first, start) / f.net.edgeLength();
      QVERIFY2(moved < 1e-6, qPrintable(QString("%1 pins: moved %2 ℓ").arg(pins.size()).arg(moved)));
    }
  }

  // A solver built before its run's settings were known (the fine level's,
  // factored while the coarse levels run) runs with the settings it is
  // given; changing what its matrix was made of is refused.
  void theRunSettingsAreTheOnesGivenLast() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
    AdmmSettings s;
    s.maxIterations = 40;
    s.newton = false;
    AdmmSolver solver(p, s);
    AdmmSettings run = s;
    run.maxIterations = 7;
    solver.setRunSettings(run);
    QCOMPARE(solver.solve(perturbed(f.net, 1.0, 3)).iterations, 7);
    run.penalty = 3 * solver.penalty();
    QVERIFY_THROWS_EXCEPTION(std::logic_error, solver.setRunSettings(run));
    run = s;
    run.fairnessInMatrix = !s.fairnessInMatrix;
    QVERIFY_THROWS_EXCEPTION(std::logic_error, solver.setRunSettings(run));
  }

  // A history prepared before the run (the fine level's, while the coarse
  // levels run) changes nothing about the run: the same iterates, bit for
  // bit, as a history made by the run itself; one that no longer fits the
  // run's settings is not used, and a second solve makes its own.
  void aPreparedHistoryRunsLikeAFreshOne() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
    AdmmSettings s;
    s.maxIterations = 60;
    s.newton = false;
    const std::vector<Vec3> start = perturbed(f.net, 1.0, 3);
    const AdmmResult plain = AdmmSolver(p, s).solve(start);
    AdmmSolver prepared(p, s);
    prepared.prepareIterationMemory();
    const AdmmResult first = prepared.solve(start), second = prepared.solve(start);
    QVERIFY(first.positions == plain.positions);
    QVERIFY(second.positions == plain.positions);
    QCOMPARE(first.iterations, plain.iterations);
    QCOMPARE(first.andersonRejected, plain.andersonRejected);
    QVERIFY(first.preparedHistoryUsed);  // it was the run's, not one made beside it
    QVERIFY(!second.preparedHistoryUsed && !plain.preparedHistoryUsed);
    AdmmSolver changed(p, s);
    changed.prepareIterationMemory();
    AdmmSettings run = s;
    run.andersonMemory = 3;
    changed.setRunSettings(run);
    const AdmmResult refitted = changed.solve(start);
    QVERIFY(!refitted.preparedHistoryUsed);
    QVERIFY(refitted.positions == AdmmSolver(p, run).solve(start).positions);
  }

  // "--iterations 0" measures the start: one history entry, the start kept.
  void zeroIterationsMeasureTheStart() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
    AdmmSettings s;
    s.maxIterations = 0;
    const std::vector<Vec3> start = perturbed(f.net, 1.0, 8);
    const AdmmResult r = AdmmSolver(p, s).solve(start);
    QCOMPARE(r.iterations, 0);
    QCOMPARE(r.history.size(), size_t(1));
    QVERIFY(r.positions == start);
    QCOMPARE(r.stopReason, std::string("no iterations requested"));
    QVERIFY(r.history.back().maxEdgeError > 0);
  }

  // A run that is stopped by its budget reports "iteration budget spent" and
  // not "converged", and one that converges is stationary: running on from
  // its result lowers the objective by less than 1%.
  void convergedMeansStationaryNotJustFeasible() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
    AdmmSettings s;
    s.newton = false;  // the first-order iteration's own stopping rule
    s.maxIterations = 30;
    const AdmmResult shortRun = AdmmSolver(p, s).solve(perturbed(f.net, 1.0, 3));
    QVERIFY(!shortRun.converged);
    QCOMPARE(shortRun.stopReason, std::string("iteration budget spent"));
    s.maxIterations = 20000;
    const AdmmResult r = AdmmSolver(p, s).solve(perturbed(f.net, 1.0, 3));
    QVERIFY2(r.converged, r.stopReason.c_str());
    s.dualTolerance = 1e-9;  // never stop early: run on to see what was left
    s.maxIterations = 3000;
    const AdmmResult more = AdmmSolver(p, s).solve(r.positions);
    const double f0 = r.history.back().objective(), f1 = more.history.back().objective();
    qInfo("converged after %d iterations at %g; 3000 more reach %g", r.iterations, f0, f1);
    QVERIFY2(f1 > 0.99 * f0, qPrintable(QString("%1 → %2").arg(f0).arg(f1)));
  }

  // A crawl is a linear tail: three windows running, each lowering the
  // objective by less than the rate (of the last objective). A geometric
  // tail that is still falling fast, a window that rose, or too short a
  // history is not one.
  void aCrawlIsThreeSlowWindowsRunning() {
    auto linear = [](double perWindow, int n) {
      std::vector<double> f;
      for (int k = 0; k < n; ++k) f.push_back(1.0 - perWindow * k / 50.0);
      return f;
    };
    QVERIFY(objectiveCrawls(linear(5e-4, 151), 50, 1e-3, 0));
    QVERIFY(!objectiveCrawls(linear(5e-4, 150), 50, 1e-3, 0));  // 149 iterations: under three windows
    QVERIFY(!objectiveCrawls(linear(2e-3, 400), 50, 1e-3, 0));
    std::vector<double> rose = linear(5e-4, 400);
    for (size_t k = 300; k < rose.size(); ++k) rose[k] += 1e-3;  // the last window but one went up
    QVERIFY(!objectiveCrawls(rose, 50, 1e-3, 0));
    std::vector<double> fastThenSlow;
    for (int k = 0; k < 800; ++k) fastThenSlow.push_back(1.0 + std::exp(-k / 60.0));
    QVERIFY(!objectiveCrawls(std::vector<double>(fastThenSlow.begin(), fastThenSlow.begin() + 200), 50, 1e-3, 0));
    QVERIFY(objectiveCrawls(fastThenSlow, 50, 1e-3, 0));
    // The floor: an objective near 0 is compared with it, not with itself
    // (10% a window of 10⁻¹² is no descent to wait for).
    std::vector<double> tiny = linear(0.1, 151);
    for (double& x : tiny) x *= 1e-12;
    QVERIFY(!objectiveCrawls(tiny, 50, 1e-3, 0));
    QVERIFY(objectiveCrawls(tiny, 50, 1e-3, 1e-9));
    // The backend option is in percent; by default 0.1% a window.
    SolverOptions o;
    QCOMPARE(AdmmSettings::from(o).newtonHandOver, 1e-3);
    o.backendOptions["newtonHandOver"] = 0.05;
    QCOMPARE(AdmmSettings::from(o).newtonHandOver, 5e-4);
  }

  // On a net of kHandOverVertices or more, a feasible run that crawls
  // (here: any rate counts, and the stopping rule is off) stops after
  // kHandOverIterations and hands over to the Newton stage; on a smaller net
  // it runs its budget.
  void aCrawlingRunHandsOverToNewtonOnlyOnLargeNets() {
    for (double ell : {10.0, 3.0}) {
      const Fixture f = capFixture(ell);
      const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
      const bool large = static_cast<int>(p.vertexOf.size()) >= kHandOverVertices;
      AdmmSettings s;
      s.maxIterations = kHandOverIterations + 200;
      s.dualTolerance = 1e-12;  // never "converged" by the stopping rule
      s.newtonHandOver = 0.1;
      s.newtonContinuation = 0;
      const AdmmResult r = AdmmSolver(p, s).solve(positions(f.net));
      qInfo("ℓ = %g, %zu variables: %d iterations, %s", ell, p.vertexOf.size(), r.iterations, r.stopReason.c_str());
      QVERIFY(r.refinement.attempted);
      if (large) {
        QCOMPARE(r.iterations, kHandOverIterations);
        QVERIFY2(r.stopReason.rfind("crawling (the objective fell by less than 10% in each", 0) == 0, r.stopReason.c_str());
      } else {
        QCOMPARE(r.iterations, s.maxIterations);
        QVERIFY2(r.stopReason.rfind("iteration budget spent", 0) == 0, r.stopReason.c_str());
      }
      QVERIFY(isFeasible(r.history.back(), s));
      QVERIFY(r.handOverRefused.empty());
      if (!large) continue;
      // A stage whose factor would be over its limit is not handed the
      // crawl: it would be skipped, and the run would end on the crawl.
      s.newtonMaxFactorEntries = 1e3;
      const AdmmResult refused = AdmmSolver(p, s).solve(positions(f.net));
      QCOMPARE(refused.iterations, s.maxIterations);
      QVERIFY2(refused.stopReason.rfind("iteration budget spent", 0) == 0, refused.stopReason.c_str());
      QVERIFY2(refused.handOverRefused.rfind("its factor would hold", 0) == 0, refused.handOverRefused.c_str());
      QVERIFY(!refused.refinement.attempted && !refused.refinement.skipped.empty());
      QVERIFY(refused.history.back().objective() <= r.history[kHandOverIterations - 1].objective());
    }
  }

  // An exact net perturbed by noise returns to a Chebyshev net: edge error
  // < 0.1% and shear violation < 0.1° (and the iterates settle), and Anderson
  // acceleration reaches the same solution in fewer iterations.
  void perturbedNetReturnsToAChebyshevNet() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
    AdmmResult results[2];
    for (bool anderson : {false, true}) {
      AdmmSettings s;
      s.newton = false;  // the iteration's own fixed point (the cap's symmetry lets Newton slide the net round it)
      s.maxIterations = 3000;
      s.anderson = anderson;
      s.edgeTolerance = 1e-4;
      s.shearToleranceDeg = 0.01;
      s.stepTolerance = 3e-5;
      AdmmSolver solver(p, s);
      results[anderson] = solver.solve(perturbed(f.net, 1.0, 3));
      const AdmmResult& r = results[anderson];
      qInfo("anderson %d: %d iterations (%d rejected), edge %g, shear %g°, mean deviation %g, %s", anderson, r.iterations,
            r.andersonRejected, r.history.back().maxEdgeError, r.history.back().maxShearViolationDeg,
            r.history.back().meanDeviation, r.stopReason.c_str());
      QVERIFY(r.converged);
      QVERIFY(r.history.back().maxEdgeError < 1e-3);
      QVERIFY(r.history.back().maxShearViolationDeg < 0.1);
    }
    QVERIFY2(results[1].iterations < results[0].iterations,
             qPrintable(QString("%1 vs %2").arg(results[1].iterations).arg(results[0].iterations)));
    double apart = 0;
    for (size_t v = 0; v < results[0].positions.size(); ++v)
      apart = std::max(apart, (results[0].positions[v] - results[1].positions[v]).norm());
    QVERIFY2(apart < 0.05 * f.net.edgeLength(), qPrintable(QString::number(apart)));
  }

  // The linearized fairness term (the default) and the paper's global step
  // with w_fair·FᵀF in the matrix have the same fixed points: with fairness
  // strong enough to shape the result, both reach the same net.
  void linearizedFairnessReachesThePapersSolution() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {1.0, 1.0, kPi / 4, {}});
    AdmmResult results[2];
    for (bool inMatrix : {false, true}) {
      AdmmSettings s;
      s.maxIterations = 3000;
      s.fairnessInMatrix = inMatrix;
      s.edgeTolerance = 1e-4;
      s.shearToleranceDeg = 0.01;
      s.stepTolerance = 1e-6;
      results[inMatrix] = AdmmSolver(p, s).solve(perturbed(f.net, 1.0, 5));
      const AdmmResult& r = results[inMatrix];
      qInfo("fairness in matrix %d: %d iterations, edge %g, fairness %g, closeness %g, %s", inMatrix, r.iterations,
            r.history.back().maxEdgeError, r.history.back().fairness, r.history.back().closeness, r.stopReason.c_str());
      QVERIFY(r.converged);
    }
    double apart = 0;
    for (size_t v = 0; v < results[0].positions.size(); ++v)
      apart = std::max(apart, (results[0].positions[v] - results[1].positions[v]).norm());
    QVERIFY2(apart < 0.01 * f.net.edgeLength(), qPrintable(QString::number(apart)));
    const double f0 = results[0].history.back().fairness, f1 = results[1].history.back().fairness;
    QVERIFY2(std::abs(f0 - f1) < 0.01 * f1, qPrintable(QString("%1 vs %2").arg(f0).arg(f1)));
  }

  void flatNetOnAPlaneStaysFlatAndExact() {
    Fixture f;
    TriangleSoup s;
    s.vertices = {Vec3(-100, -100, 0), Vec3(100, -100, 0), Vec3(100, 100, 0), Vec3(-100, 100, 0)};
    s.faces = {{0, 1, 2}, {0, 2, 3}};
    f.guide = GuideSurface::fromSoup(s, "plane");
    f.q = std::make_unique<GuideQueries>(f.guide);
    f.net = makePlanarRhombicNet(10, 10, 5.0, 1.2);
    for (int v = 0; v < f.net.vertexCount(); ++v) f.net.setPosition(v, f.net.position(v) - Vec3(25, 20, 0));
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
    AdmmSettings st;
    st.maxIterations = 50;
    AdmmSolver solver(p, st);
    const AdmmResult r = solver.solve(positions(f.net));
    for (const Vec3& x : r.positions) QVERIFY(std::abs(x.z()) < 1e-6);
    QVERIFY(r.history.back().maxEdgeError < 1e-6);
  }

  // A sheet pulled onto another by closeness (both on the plane z = 0)
  // stops the clearance δ above it instead of passing into it; with the
  // clearance off it lies in the other sheet's plane. §4.2.4 Fig. 15.
  void aSheetPulledOntoAnotherStopsAtTheClearance() {
    Fixture f;
    attachGuide(f, planeGuide(0, 50));
    f.net = makePlanarRhombicNet(8, 8, 1.0, kPi / 2);
    const int lowerCells = f.net.cellCount();
    const std::vector<int> upper = addSquareSheet(f.net, 2, 1.0, 3.3, 3.2, 0.6);
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
    for (double clearance : {0.1, 0.0}) {
      AdmmSettings s;
      s.maxIterations = 3000;
      s.clearance = clearance;
      const AdmmResult r = AdmmSolver(p, s).solve(positions(f.net));
      QVERIFY(r.history.back().maxEdgeError < 1e-3);
      for (int v : upper) {
        const double h = heightOverLowerSheet(f.net, r.positions, v, lowerCells);
        if (clearance > 0) QVERIFY2(h > 0.9 * clearance && h < 1.3 * clearance, qPrintable(QString("vertex %1: %2").arg(v).arg(h)));
        else QVERIFY2(std::abs(h) < 0.02, qPrintable(QString("vertex %1: %2").arg(v).arg(h)));
      }
      if (clearance > 0) QVERIFY(findSelfIntersections(f.net, r.positions).empty());
    }
  }

  // Wires forced through a sheet at the start come out of it: a small sheet
  // on its guide (z = 0.5) with one corner pushed through a pinned panel at
  // z = 0 ends on the guide, the crossing gone and the panel untouched.
  void aForcedCrossingIsUndone() {
    Fixture f;
    attachGuide(f, planeGuide(0.5, 50));
    f.net = makePlanarRhombicNet(6, 6, 1.0, kPi / 2);
    std::vector<int> panel(f.net.vertexCount());
    for (int v = 0; v < f.net.vertexCount(); ++v) panel[v] = v;
    const std::vector<int> sheet = addSquareSheet(f.net, 2, 1.0, 2.3, 2.2, 0.5);
    std::vector<Vec3> start = positions(f.net);
    start[sheet[0]].z() = -0.3;  // a corner through the panel
    QVERIFY(!findSelfIntersections(f.net, start).empty());
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, panel});
    AdmmSettings s;
    s.maxIterations = 3000;
    const AdmmResult r = AdmmSolver(p, s).solve(start);
    QVERIFY(findSelfIntersections(f.net, r.positions).empty());
    for (int v : panel) QVERIFY(r.positions[v] == start[v]);
    for (int v : sheet) QVERIFY2(std::abs(r.positions[v].z() - 0.5) < 0.01, qPrintable(QString::number(r.positions[v].z())));
    QVERIFY(r.history.back().maxEdgeError < 1e-3);
  }

  void pinsHoldExactly() {
    const Fixture f = capFixture();
    const std::vector<int> pins{0, 5, 17};
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, pins});
    AdmmSettings s;
    s.maxIterations = 50;
    AdmmSolver solver(p, s);
    const std::vector<Vec3> start = perturbed(f.net, 1.0, 9);
    const AdmmResult r = solver.solve(start);
    for (int v : pins) QVERIFY(r.positions[v] == start[v]);
  }

  // A warm start (the coarse levels' result) is one iterate among others:
  // the design's own start, exact and at the optimum (w_fair = 0), is kept
  // when the run from the warm start ends worse; a warm start through
  // itself is never the fallback, and the run's crossings are counted
  // against the design's start.
  void theDesignsStartBeatsAWorseWarmStart() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.0, 1.0, kPi / 4, {}});
    AdmmSettings s;
    s.maxIterations = 3;
    s.newton = false;
    s.warmStart = true;
    const std::vector<Vec3> design = positions(f.net), warm = perturbed(f.net, 1.5, 21);
    const AdmmResult r = AdmmSolver(p, s).solve(warm, {}, &design);
    QVERIFY(r.positions == design);
    QVERIFY2(r.stopReason.find("design's own start") != std::string::npos, r.stopReason.c_str());
    QCOMPARE(r.newCrossings, 0);

    // Without it, the same three iterations keep an iterate of the warm run.
    const AdmmResult alone = AdmmSolver(p, s).solve(warm);
    QVERIFY(alone.positions != design);
  }

  void cancellationStopsAtOnceAndKeepsTheBestIterate() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
    AdmmSettings s;
    s.maxIterations = 500;
    AdmmSolver solver(p, s);
    int calls = 0;
    const AdmmResult r = solver.solve(perturbed(f.net, 1.0, 4), [&](const SolverMetrics&, const std::vector<Vec3>&) {
      return ++calls < 7;
    });
    QCOMPARE(r.iterations, 7);
    QCOMPARE(r.stopReason, std::string("cancelled"));
    const SolverMetrics kept = measure(p, r.positions);
    double best = 1e300;
    for (const auto& m : r.history) best = std::min(best, std::max(m.maxEdgeError / s.edgeTolerance, m.maxShearViolationDeg / s.shearToleranceDeg));
    QVERIFY(std::abs(std::max(kept.maxEdgeError / s.edgeTolerance, kept.maxShearViolationDeg / s.shearToleranceDeg) - best) < 1e-9);
  }

  void nanStartIsRejectedWithAClearMessage() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
    AdmmSolver solver(p, {});
    std::vector<Vec3> start = positions(f.net);
    start[3] = Vec3(std::nan(""), 0, 0);
    WM_EXPECT_ERROR(solver.solve(start), ErrorKind::Numerical, "NaN");
  }
};

QTEST_GUILESS_MAIN(TestAdmmSolver)
#include "test_admm_solver.moc"
