// The Newton refinement after ADMM (§4.2.4 to its stationary point): from
// ADMM's converged net it lowers the objective and lands where the KKT
// conditions hold — ∇f + Jᵀλ = 0 for the edge rows and the corners at γmax,
// λ the least-squares multipliers — far more closely than ADMM's first-order
// stop; it keeps the constraints, leaves pins alone, never returns a worse
// net, and stops before a step its crossing guard refuses.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <thread>

#include "io/mesh_io.h"
#include "solver_fixtures.h"
#include "solvers/admm/admm_solver.h"
#include "solvers/backend/newton_refinement.h"
#include "solvers/backend/stationarity.h"
#include "spatial/self_intersections.h"
#include "test_support.h"

using namespace wm;
using namespace wm::test;

class TestNewtonRefinement : public QObject {
  Q_OBJECT
 private slots:
  // The cap net shaken, pulled by fairness against closeness: ADMM converges
  // feasible; the refinement is lower still, feasible, and at least five
  // times nearer the KKT conditions.
  void fromAdmmsConvergedNetItReachesTheStationaryPoint() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    const AdmmResult admm = admmToConvergence(p, perturbed(f.net, 0.05 * f.net.edgeLength(), 3));
    SolverOptions o;
    const SolverMetrics before = measure(p, admm.positions);
    QVERIFY2(isFeasible(before, o), infeasibilityText(before, o).c_str());
    std::vector<Vec3> x = admm.positions;
    RefinementSettings rs;
    rs.maxSteps = 100;
    rs.objectiveTolerance = 0;
    rs.windowTolerance = 0;  // to the stationary point, not to where the objective stops mattering
    const RefinementReport r = refineToStationaryPoint(p, x, o, rs);
    QVERIFY(r.attempted);
    QVERIFY2(r.accepted, r.rejected.c_str());
    const SolverMetrics after = measure(p, x);
    QVERIFY2(isFeasible(after, o), infeasibilityText(after, o).c_str());
    QVERIFY(after.objective() < before.objective());
    QCOMPARE(r.objectiveAfter, after.objective());
    const double kktBefore = denseKktResidual(p, admm.positions), kktAfter = denseKktResidual(p, x);
    QVERIFY2(kktAfter < 0.2 * kktBefore, qPrintable(QString("KKT residual %1 → %2").arg(kktBefore).arg(kktAfter)));
  }

  // The window rule (the last steps together gained little) ends the stage
  // only where the KKT residual calls the point stationary or has stopped
  // falling. On a window that lets every full window stop: without the
  // residual the stage ends after its first window; with a tolerance above
  // that point's residual it ends there too, after one check; with one far
  // below it goes on, checking again at each later window.
  void theWindowRuleWaitsForTheKktConditions() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    const AdmmResult admm = admmToConvergence(p, perturbed(f.net, 0.05 * f.net.edgeLength(), 3));
    RefinementSettings rs;
    rs.maxSteps = 100;
    rs.objectiveTolerance = 0;  // the stall rule off: the window decides
    rs.windowTolerance = 1;     // every full window would end the stage
    auto run = [&](double tolerance, std::vector<Vec3>& x) {
      rs.stationarityTolerance = tolerance;
      x = admm.positions;
      const RefinementReport r = refineToStationaryPoint(p, x, SolverOptions{}, rs);
      if (!r.accepted) qWarning("%s", r.rejected.c_str());
      return r;
    };
    std::vector<Vec3> x;
    const RefinementReport windowAlone = run(0, x);
    QVERIFY(windowAlone.accepted);
    QCOMPARE(windowAlone.steps, kProgressWindow);
    QCOMPARE(windowAlone.stationarityChecks, 0);
    const double kkt = measureStationarity(p, x).relative();
    QVERIFY2(kkt > 1e-5, qPrintable(QString::number(kkt)));  // not yet stationary there
    const RefinementReport within = run(10 * kkt, x);
    QCOMPARE(within.steps, kProgressWindow);
    QCOMPARE(within.stationarityChecks, 1);
    const RefinementReport below = run(1e-3 * kkt, x);
    QVERIFY(below.accepted);
    QVERIFY2(below.steps >= 2 * kProgressWindow, qPrintable(QString::number(below.steps)));
    QVERIFY(below.stationarityChecks >= 2);
  }

  // Pinned vertices are not variables: they stay bit for bit.
  void pinsStayPut() {
    const Fixture f = capFixture();
    const std::vector<int> pins{0, 5, 17};
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, pins});
    const std::vector<Vec3> start = perturbed(f.net, 0.05 * f.net.edgeLength(), 4, pins);
    std::vector<Vec3> x = admmToConvergence(p, start).positions;
    const std::vector<Vec3> admm = x;
    const RefinementReport r = refineToStationaryPoint(p, x, SolverOptions{});
    QVERIFY2(r.accepted, r.rejected.c_str());
    QVERIFY(maxDistance(x, admm) > 0);
    for (int v : pins) QVERIFY(x[v] == start[v]);
  }

  // An exact Chebyshev net on its guide with w_fair = 0 is optimal
  // (objective 0, up to rounding): it is a fixed point, no vertex moves by
  // 10⁻⁶ ℓ.
  void anOptimalNetIsAFixedPoint() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.0, 1.0, kPi / 4, {}});
    std::vector<Vec3> x = positions(f.net);
    const std::vector<Vec3> exact = x;
    refineToStationaryPoint(p, x, SolverOptions{});
    QVERIFY2(maxDistance(x, exact) <= 1e-6 * f.net.edgeLength(), qPrintable(QString::number(maxDistance(x, exact))));
  }

  // A guard that refuses every step: the refinement stops before the first
  // and the net is ADMM's, unchanged.
  void aStepTheCrossingGuardRefusesIsNotTaken() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    std::vector<Vec3> x = admmToConvergence(p, perturbed(f.net, 0.05 * f.net.edgeLength(), 3)).positions;
    const std::vector<Vec3> admm = x;
    const RefinementReport r = refineToStationaryPoint(p, x, SolverOptions{}, {}, [](const std::vector<Vec3>&) { return GuardVerdict{true, {}}; });
    QVERIFY(r.stoppedAtCrossing);
    QVERIFY(!r.accepted);
    QVERIFY(x == admm);
  }

  // A guard that says where a trial crosses: here any trial that moves one
  // vertex by 10⁻⁴ ℓ, located at that vertex (the one the unguarded stage
  // moves most). The stage holds it (and its neighbours) and steps elsewhere:
  // it keeps most of the unguarded stage's decrease, and the vertex stays.
  // Shortening the step everywhere instead (the stage before holds) keeps
  // it only with steps too short to matter.
  void aCrossingAtOnePlaceIsHeldThereAndTheStepTakenElsewhere() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    std::vector<Vec3> x = admmToConvergence(p, perturbed(f.net, 0.05 * f.net.edgeLength(), 3)).positions;
    const std::vector<Vec3> admm = x;
    const double ell = f.net.edgeLength();
    std::vector<Vec3> free = x;
    // The stages' lengths are fixed, not left to the stopping rule: ten
    // steps unguarded say which vertex moves most, and the guarded stage
    // gets up to forty to go round it.
    RefinementSettings rs;
    rs.maxSteps = 10;
    rs.objectiveTolerance = 0;
    rs.windowTolerance = 0;
    const RefinementReport unguarded = refineToStationaryPoint(p, free, SolverOptions{}, rs);
    rs.maxSteps = 40;
    QVERIFY(unguarded.accepted);
    int watched = 0;
    for (int v = 0; v < static_cast<int>(x.size()); ++v)
      if ((free[v] - admm[v]).norm() > (free[watched] - admm[watched]).norm()) watched = v;
    QVERIFY((free[watched] - admm[watched]).norm() > 0.01 * ell);
    int refusals = 0;
    const RefinementReport r = refineToStationaryPoint(p, x, SolverOptions{}, rs, [&](const std::vector<Vec3>& z) {
      GuardVerdict v;
      if ((z[watched] - admm[watched]).norm() > 1e-4 * ell) {
        v.refused = true;
        v.vertices = {watched};
        ++refusals;
      }
      return v;
    });
    QVERIFY(refusals > 0);
    QVERIFY2(r.accepted, r.rejected.c_str());
    QVERIFY((x[watched] - admm[watched]).norm() <= 1e-4 * ell);
    // The kept result says which vertices the guard held (for the KKT
    // residual, which takes them as pinned): the watched one and its
    // neighbours, each once.
    const std::vector<int>& held = r.heldNetVertices;
    QVERIFY(std::find(held.begin(), held.end(), watched) != held.end());
    QCOMPARE(static_cast<int>(held.size()), r.heldVertices);
    QCOMPARE(static_cast<int>(std::set<int>(held.begin(), held.end()).size()), r.heldVertices);
    const double freeGain = unguarded.objectiveBefore - unguarded.objectiveAfter, gain = r.objectiveBefore - r.objectiveAfter;
    QVERIFY2(gain >= 0.5 * freeGain, qPrintable(QString("%1 against %2 unguarded").arg(gain).arg(freeGain)));
  }

  // An active corner is an inequality: one inside γmax keeps its shear
  // instead of being pulled out onto γmax. A planar rhombic net sheared
  // 0.3 rad, 0.01° inside γmax, lifted 0.1ℓ off its plane: every corner
  // starts active (within 0.02°), the optimum is the net put back on the
  // plane with its shear unchanged, and no corner's shear moves by 10⁻³°
  // (held as equalities they went out to γmax, 0.01°).
  void aCornerInsideTheLimitIsNotPulledOntoIt() {
    const double shear = 0.3;
    Fixture f = pinnedPlaneFixture(8, 5, kPi / 2 - shear);
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, shear + 0.01 * kPi / 180, {}});
    const double ell = f.net.edgeLength();
    std::vector<Vec3> x = positions(f.net);
    for (Vec3& v : x) v.z() += 0.1 * ell;
    auto shearOf = [&](const std::array<int, 3>& c, const std::vector<Vec3>& z) {
      const Vec3 a = z[c[0]] - z[c[1]], b = z[c[2]] - z[c[1]];
      return std::asin(std::min(1.0, std::abs(a.dot(b)) / (a.norm() * b.norm()))) * 180 / kPi;
    };
    const std::vector<Vec3> start = x;
    const RefinementReport r = refineToStationaryPoint(p, x, SolverOptions{});
    QVERIFY2(r.accepted, r.rejected.c_str());
    double maxZ = 0, maxShearChange = 0;
    for (const Vec3& v : x) maxZ = std::max(maxZ, std::abs(v.z()));
    for (const auto& c : p.corners) maxShearChange = std::max(maxShearChange, std::abs(shearOf(c, x) - shearOf(c, start)));
    QVERIFY2(maxZ <= 1e-3 * ell, qPrintable(QString::number(maxZ / ell)));
    QVERIFY2(maxShearChange <= 1e-3, qPrintable(QString("%1°").arg(maxShearChange)));
  }

  // The time limit holds between the attempts of a step too, not only
  // between steps: with a guard that takes 60 ms and refuses every step,
  // a 0.12 s limit lets it be asked at most three times (not once per
  // attempt of the step's twelve), and the stage says that no step was
  // taken in time.
  void theTimeLimitHoldsWithinAStep() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    std::vector<Vec3> x = admmToConvergence(p, perturbed(f.net, 0.05 * f.net.edgeLength(), 3)).positions;
    const std::vector<Vec3> admm = x;
    RefinementSettings rs;
    rs.timeLimitSeconds = 0.12;
    int asked = 0;
    const RefinementReport r = refineToStationaryPoint(p, x, SolverOptions{}, rs, [&asked](const std::vector<Vec3>&) {
      ++asked;
      std::this_thread::sleep_for(std::chrono::milliseconds(60));
      return GuardVerdict{true, {}};
    });
    QCOMPARE(QString::fromStdString(r.stop), QString("time limit"));
    QVERIFY2(asked <= 3, qPrintable(QString::number(asked)));
    QCOMPARE(QString::fromStdString(r.rejected), QString("the time limit ran out before a step was taken"));
    QVERIFY(!r.accepted);
    QVERIFY(x == admm);
  }

  // The ADMM backend ends with the stage by default, says so in its stop
  // reason and details, and lands lower than with `newton` = 0.
  void theAdmmBackendEndsWithItUnlessTurnedOff() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    const std::vector<Vec3> start = perturbed(f.net, 0.05 * f.net.edgeLength(), 3);
    const auto admm = SolverRegistry::global().get("admm");
    SolverOptions o;
    o.maxIterations = 20000;
    o.threads = 1;
    const SolveResult with = admm->solve(p, start, o, {});
    o.backendOptions["newton"] = 0;
    const SolveResult without = admm->solve(p, start, o, {});
    QVERIFY2(with.stopReason.find("refined (Newton") != std::string::npos, with.stopReason.c_str());
    QVERIFY2(without.stopReason.find("Newton") == std::string::npos, without.stopReason.c_str());
    auto hasDetail = [](const SolveResult& r) {
      for (const auto& [label, value] : r.details)
        if (label.rfind("Newton steps", 0) == 0) return value > 0;
      return false;
    };
    QVERIFY(hasDetail(with));
    QVERIFY(!hasDetail(without));
    QVERIFY(with.history.back().objective() < without.history.back().objective());
    QVERIFY(isFeasible(with.history.back(), o));
  }

  // Whether a net is refined is decided by the size of its factor, which
  // CHOLMOD's analysis predicts before any factorization: over the limit the
  // stage does not run, the net is left as it is and the report says why;
  // the ADMM backend's stop reason tells the user (ADMM's own rule can stop
  // far above the optimum: 12% on an 88k cylinder net on the camel).
  void aNetWhoseFactorWouldBeTooLargeIsNotRefinedAndSaysWhy() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    const std::vector<Vec3> start = perturbed(f.net, 0.05 * f.net.edgeLength(), 3);
    const std::vector<Vec3> admm = admmToConvergence(p, start).positions;
    SolverOptions o;
    RefinementSettings rs;
    std::vector<Vec3> x = admm;
    const RefinementReport within = refineToStationaryPoint(p, x, o, rs);
    QVERIFY(within.attempted);
    QVERIFY(within.skipped.empty());
    x = admm;
    rs.maxFactorEntries = 100;  // the cap net's factor holds thousands
    const RefinementReport over = refineToStationaryPoint(p, x, o, rs);
    QVERIFY(!over.attempted);
    QVERIFY(!over.accepted);
    QVERIFY(x == admm);
    QVERIFY2(over.skipped.find("its factor would hold") != std::string::npos, over.skipped.c_str());

    // A net with more variables than the stage takes is skipped before its
    // system is built; the limit is the user's to raise.
    x = admm;
    rs.maxFactorEntries = RefinementSettings{}.maxFactorEntries;
    const int n = static_cast<int>(p.vertexOf.size());
    rs.maxVariables = n - 1;
    const RefinementReport tooMany = refineToStationaryPoint(p, x, o, rs);
    QVERIFY(!tooMany.attempted && x == admm);
    QCOMPARE(QString::fromStdString(tooMany.skipped), QString("%1 vertices, over the %2 it refines (option newtonMaxVertices; or the net optimized at 2ℓ, "
                                                                        "then subdivided)").arg(n).arg(n - 1));
    rs.maxVariables = n;
    QVERIFY(refineToStationaryPoint(p, x, o, rs).attempted);

    const auto backend = SolverRegistry::global().get("admm");
    o.maxIterations = 20000;
    o.threads = 1;
    o.backendOptions["newtonMaxVertices"] = n - 1;
    const SolveResult few = backend->solve(p, start, o, {});
    QVERIFY2(few.stopReason.find("not refined by Newton steps: " + std::to_string(n) + " vertices") != std::string::npos,
             few.stopReason.c_str());
    o.backendOptions.erase("newtonMaxVertices");
    o.backendOptions["newtonMaxFactor"] = 1e-4;  // × 10⁶ entries
    const SolveResult r = backend->solve(p, start, o, {});
    QVERIFY2(r.stopReason.rfind("converged", 0) == 0, r.stopReason.c_str());
    QVERIFY2(r.stopReason.find("not refined by Newton steps: its factor would hold") != std::string::npos, r.stopReason.c_str());
    bool said = false;
    for (const auto& [label, value] : r.details) {
      QVERIFY2(label.rfind("Newton steps", 0) != 0, label.c_str());
      said = said || label.rfind("Newton stage skipped: its factor would hold", 0) == 0;
    }
    QVERIFY(said);
  }

  // The run's callback is asked after every Newton step: returning false
  // (the Optimizer dock's Stop) ends the stage at once, and what it has is
  // kept only if it is feasible and lower, as ever.
  void aStopDuringTheStageEndsIt() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    const std::vector<Vec3> start = perturbed(f.net, 0.05 * f.net.edgeLength(), 3);
    AdmmSettings s;
    s.maxIterations = 20000;
    s.threads = 1;
    int newtonCalls = 0;
    // One thread: the same iterations every run, so the first run says where
    // ADMM ends and the Newton steps begin. The Stop comes after the first
    // step: from ADMM's converged point the steps gain about 10⁻⁵ each, and
    // the stopping rule may end the stage after two of them (the sanitizer
    // build's arithmetic does).
    const AdmmResult first = AdmmSolver(p, s).solve(start);
    const int admmIterations = first.iterations;
    bool stagesNamed = true;  // the iterations' metrics say so, the steps' say Newton
    const AdmmResult stopped = AdmmSolver(p, s).solve(start, [&](const SolverMetrics& m, const std::vector<Vec3>&) {
      if (m.iteration <= admmIterations && newtonCalls == 0) {
        stagesNamed = stagesNamed && m.stage == SolverStage::Iterations;
        return true;
      }
      ++newtonCalls;
      stagesNamed = stagesNamed && m.stage == SolverStage::Newton;
      return m.iteration < admmIterations + 1;
    });
    QVERIFY(stagesNamed);
    QCOMPARE(stopped.refinement.stop, std::string("stopped"));
    QCOMPARE(stopped.refinement.steps, 1);
    QCOMPARE(newtonCalls, 1);
    QVERIFY2(first.refinement.steps > 1, qPrintable(QString("%1 steps: %2").arg(first.refinement.steps).arg(QString::fromStdString(first.refinement.stop))));
    QVERIFY(isFeasible(stopped.history.back(), s));
  }

  // A Stop during the basin hop ends it at once and keeps what the exact
  // steps before it reached, bit for bit (one thread: the same steps every
  // run); the hop's steps count on from theirs, so the convergence plot
  // goes forward.
  void aStopDuringTheBasinHopKeepsTheExactStepsResult() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    const std::vector<Vec3> admm = admmToConvergence(p, perturbed(f.net, 0.05 * f.net.edgeLength(), 3)).positions;
    RefinementSettings rs;
    rs.threads = 1;
    std::vector<Vec3> exact = admm;
    const RefinementReport plain = refineToStationaryPoint(p, exact, SolverOptions{}, rs);
    QVERIFY2(plain.accepted, plain.rejected.c_str());
    rs.penaltyLevels = 6;
    std::vector<int> seen;
    std::vector<SolverStage> stages;
    rs.proceed = [&](int step, SolverStage stage, const std::vector<Vec3>&) {
      seen.push_back(step);
      stages.push_back(stage);
      return step <= plain.steps;
    };
    std::vector<Vec3> x = admm;
    const RefinementReport r = refineToStationaryPoint(p, x, SolverOptions{}, rs);
    QCOMPARE(r.stop, std::string("stopped"));
    QVERIFY(!r.hopAccepted);
    QCOMPARE(r.continuationSteps, 1);
    QVERIFY(x == exact);
    QCOMPARE(static_cast<int>(seen.size()), plain.steps + 1);
    for (size_t k = 0; k < seen.size(); ++k) QCOMPARE(seen[k], static_cast<int>(k) + 1);
    // The exact steps are Newton's; the step the Stop came at is the hop's
    // (its constraints soft: the plot marks it).
    for (size_t k = 0; k + 1 < stages.size(); ++k) QVERIFY(stages[k] == SolverStage::Newton);
    QVERIFY(stages.back() == SolverStage::BasinHop);
  }

  // The stopping rule's window: the decrease of the last kProgressWindow
  // steps compounded (ten steps of 0.01% are 0.09996%, not 0.1%), none
  // before there are that many, and a step that raised the objective
  // counts against the window.
  void theWindowDecreaseCompoundsTheLastSteps() {
    std::vector<double> gains(kProgressWindow - 1, 1e-4);
    QVERIFY(std::isinf(windowDecrease(gains)));
    gains.push_back(1e-4);
    QVERIFY(std::abs(windowDecrease(gains) - (1 - std::pow(1 - 1e-4, kProgressWindow))) < 1e-15);
    gains.insert(gains.begin(), 0.5);  // older than the window: not counted
    QVERIFY(std::abs(windowDecrease(gains) - (1 - std::pow(1 - 1e-4, kProgressWindow))) < 1e-15);
    gains.back() = -2e-4;
    QVERIFY(windowDecrease(gains) < (kProgressWindow - 3) * 1e-4);
  }

  // A negligible step ends the stage when the one before it was negligible
  // too, or when the stage's gains have fallen a hundredfold (the sphere:
  // 0.38%, then 4·10⁻⁶); one negligible step alone does not, and neither
  // does a step that raised the objective (it restores the constraints).
  void aNegligibleStepStallsTheStageTwiceInARowOrAfterAHundredfoldFall() {
    const double tol = 1e-5;
    QVERIFY(!stepsStalled({}, tol));
    QVERIFY(!stepsStalled({5e-6}, tol));                // the first step: nothing has fallen yet
    QVERIFY(stepsStalled({8e-6, 5e-6}, tol));           // twice in a row
    QVERIFY(!stepsStalled({3.8e-3, 5e-5}, tol));        // not negligible
    QVERIFY(stepsStalled({3.8e-3, 4e-6}, tol));         // once, after a fall of 950×
    QVERIFY(!stepsStalled({3e-4, 4e-6}, tol));          // once, after a fall of 75×: not yet
    QVERIFY(stepsStalled({3e-4, 4e-6, 4e-6}, tol));     // … and again: stalled
    QVERIFY(!stepsStalled({3.8e-3, -2e-6}, tol));       // a raise is no sign of the end
    QVERIFY(!stepsStalled({8e-6, -1e-6, 5e-6}, tol));   // nor does it count as a negligible step
    QVERIFY(stepsStalled({3.8e-3, -2e-6, 4e-6}, tol));  // the fall still counts
  }

  // The violation has stopped falling when a window of steps lowered it by
  // less than a tenth: not before there is a window, not while it falls,
  // and a violation that grows is stalled too (the steps do not tighten).
  void theViolationStallsWhenAWindowOfStepsLowersItByLessThanATenth() {
    QVERIFY(!violationStalled({}));
    QVERIFY(!violationStalled(std::vector<double>(kProgressWindow, 0.5)));  // no window before the last yet
    std::vector<double> flat(kProgressWindow + 1, 0.498);
    QVERIFY(violationStalled(flat));  // the femur's corner: 0.05° of 0.1° for 140 steps
    std::vector<double> falling(kProgressWindow + 1);
    for (size_t k = 0; k < falling.size(); ++k) falling[k] = 0.8 * std::pow(0.95, static_cast<double>(k));
    QVERIFY(!violationStalled(falling));  // 0.95¹⁰ = 0.6: still tightening
    std::vector<double> slow(kProgressWindow + 1, 0.5);
    slow.back() = 0.46;  // 8% lower over the window: stalled
    QVERIFY(violationStalled(slow));
    slow.back() = 0.44;  // 12% lower: not
    QVERIFY(!violationStalled(slow));
    slow.insert(slow.begin(), 5.0);  // older than the window: not counted
    QVERIFY(!violationStalled(slow));
    std::vector<double> rising(kProgressWindow + 1, 0.3);
    rising.back() = 0.6;
    QVERIFY(violationStalled(rising));
  }

  // The stage ends when its last window of steps gained less than the
  // window tolerance, not before: with every window "too little" it stops
  // after exactly one window; with none, it goes on past it.
  void theStageEndsWhenAWindowOfStepsGainsTooLittle() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    const std::vector<Vec3> start = admmToConvergence(p, perturbed(f.net, 0.05 * f.net.edgeLength(), 3)).positions;
    RefinementSettings rs;
    rs.maxSteps = 3 * kProgressWindow;
    rs.objectiveTolerance = 0;
    rs.stepTolerance = 0;
    rs.windowTolerance = 0;
    std::vector<Vec3> x = start;
    const RefinementReport longer = refineToStationaryPoint(p, x, SolverOptions{}, rs);
    QVERIFY2(longer.steps > kProgressWindow, qPrintable(QString::number(longer.steps)));
    rs.windowTolerance = 1;
    x = start;
    const RefinementReport window = refineToStationaryPoint(p, x, SolverOptions{}, rs);
    QCOMPARE(window.steps, kProgressWindow);
    QCOMPARE(QString::fromStdString(window.stop), QString("converged"));
  }

  // Steps the damping has pinned change nothing the tolerances or the
  // objective can see, and end the stage: three in a row end the exact
  // steps, and a level of the basin hop's continuation, not the step limit
  // (nor, on the femur's 33k net, the time limit after 30 s of them). Pinned here by
  // a guard that refuses, naming no vertex, every trial that moves a vertex
  // more than 5·10⁻⁵ℓ from the last one it let through (the stage accepts
  // every trial the guard lets through), so κ grows until a step is that
  // short; with the stopping rules on the objective off, only the pinned
  // rule can end the stage before its 40 steps.
  void stepsPinnedByTheDampingEndTheStage() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    const std::vector<Vec3> start = admmToConvergence(p, perturbed(f.net, 0.05 * f.net.edgeLength(), 3)).positions;
    const double ell = f.net.edgeLength();
    std::vector<Vec3> last;
    int letThrough = 0;
    const CrossingGuard pinning = [&](const std::vector<Vec3>& z) {
      double move = 0;
      for (size_t v = 0; v < z.size(); ++v) move = std::max(move, (z[v] - last[v]).norm());
      GuardVerdict g;
      g.refused = move > 5e-5 * ell;
      if (!g.refused) last = z, ++letThrough;
      return g;
    };
    RefinementSettings rs;
    rs.maxSteps = 40;
    rs.levelSteps = 40;
    rs.objectiveTolerance = 0;
    rs.windowTolerance = 0;
    std::vector<Vec3> x = start;
    last = start;
    const RefinementReport exact = refineToStationaryPoint(p, x, SolverOptions{}, rs, pinning);
    QCOMPARE(exact.steps, 3);
    QCOMPARE(letThrough, 3);
    QVERIFY2(exact.stop.find("pinned") != std::string::npos, exact.stop.c_str());
    // Unpinned, the same stage takes more than three steps.
    x = start;
    QVERIFY(refineToStationaryPoint(p, x, SolverOptions{}, rs).steps > 3);

    // The hop, from a start a little outside the tolerances (so that its
    // levels go on until the pinned one): its first level takes no step
    // (κ grows over its attempts), the next three pinned ones, and the one
    // after would be stuck (the violation not halved), so the hop goes on
    // to its exact steps.
    std::vector<Vec3> outside = start;
    QRandomGenerator rng(5);
    for (Vec3& v : outside) v += 0.002 * ell * Vec3(rng.generateDouble() - 0.5, rng.generateDouble() - 0.5, rng.generateDouble() - 0.5);
    const SolverMetrics m = measure(p, outside);
    QVERIFY2(m.maxEdgeError > 0.002 && m.maxEdgeError < 0.02, qPrintable(QString::number(m.maxEdgeError)));
    rs.penaltyLevels = 3;
    x = outside;
    last = outside;
    const RefinementReport hop = refineToStationaryPoint(p, x, SolverOptions{}, rs, pinning);
    QCOMPARE(hop.continuationSteps, 3);
  }

  // §4.2.4's problem has more than one basin on a real guide, and the exact
  // steps end in the one they start in. On the camel of data/meshes/cgal at
  // ℓ = 0.02 (its flank, fairness-dominated) the exact steps from ADMM's
  // result are run to their stationary point (until a step gains under
  // 10⁻⁹); from there the basin hop (the constraints made soft, taken up
  // again, then exact steps) ends 0.5% lower or more: another stationary
  // point, feasible, kept, and crossing no wires ADMM's result did not.
  // (Measured: 0.9% lower.)
  void theBasinHopLeavesTheBasinTheExactStepsEndIn() {
    // 10 s here; 155 s under AddressSanitizer, against the suite's 300 s
    // limit with another test beside it. The sanitizer build runs the hop's
    // code in aStopDuringTheBasinHopKeepsTheExactStepsResult.
    if (WM_UNDER_SANITIZER) QSKIP("the camel's basin hop takes minutes under the sanitizers; the release suite runs it");
    Fixture f;
    attachGuide(f, readGuideFile(WM_TEST_DATA_DIR "/meshes/cgal/camel.off"));
    const Vec3 flank(0.15286, 0.16321, -0.10535);
    const GuideCurve a = planeSectionNear(f.guide, flank, Vec3(0, 1, 0), flank);
    const GuideCurve b = planeSectionNear(f.guide, flank, Vec3(0, 0, 1), flank);
    IntegrationOptions io;
    io.edgeLength = 0.02;
    f.net = integrateCauchy(*f.q, a, b, io).net;
    const WireMeshProblem p = problemFor(f);
    AdmmSettings admm;
    admm.maxIterations = 3000;
    admm.newton = false;
    admm.threads = 1;
    const std::vector<Vec3> start = AdmmSolver(p, admm).solve(positions(f.net)).positions;
    const SolverOptions o;
    RefinementSettings rs;
    rs.objectiveTolerance = 1e-9;
    rs.windowTolerance = 0;
    std::vector<Vec3> x = start;
    const RefinementReport exact = refineToStationaryPoint(p, x, o, rs);
    QVERIFY2(exact.accepted, exact.rejected.c_str());
    QCOMPARE(exact.stop, std::string("converged"));
    RefinementSettings hs;
    hs.penaltyLevels = 6;
    std::vector<Vec3> y = x;
    const RefinementReport hop = refineToStationaryPoint(p, y, o, hs);
    QVERIFY2(hop.hopAccepted, hop.hopStop.c_str());
    QVERIFY(hop.continuationSteps > 0);
    const SolverMetrics m = measure(p, y);
    QVERIFY2(isFeasible(m, o), infeasibilityText(m, o).c_str());
    QVERIFY2(m.objective() < 0.995 * exact.objectiveAfter,
             qPrintable(QString("%1 after the hop, %2 at the exact steps' end").arg(m.objective()).arg(exact.objectiveAfter)));
    // The report tells what the hop gained and what it cost: from the exact
    // steps' end (here a converged one, so x's own objective) to its own.
    QVERIFY2(std::abs(hop.exactObjective - exact.objectiveAfter) <= 1e-6 * exact.objectiveAfter,
             qPrintable(QString("%1 against %2").arg(hop.exactObjective).arg(exact.objectiveAfter)));
    QCOMPARE(hop.objectiveAfter, hop.hopObjective);
    QVERIFY(hop.hopSeconds > 0 && hop.hopSeconds <= hop.seconds);
    QVERIFY(newSelfIntersectionPairs(findSelfIntersections(f.net, start), findSelfIntersections(f.net, y)).empty());
    QVERIFY(hop.heldNetVertices.empty());  // no guard refused anything
    // A trial of the continuation the guard refuses is shortened, not held,
    // but the kept result still names where it was refused (the KKT
    // residual takes those vertices as the guard's).
    // The guard refuses once, the first time it is asked after the
    // continuation's first step (the exact steps before the hop would hold).
    const int watched = p.vertexOf[p.vertexOf.size() / 2];
    bool inHop = false, refused = false;
    RefinementSettings gs = hs;
    gs.proceed = [&](int, SolverStage stage, const std::vector<Vec3>&) {
      inHop = inHop || stage == SolverStage::BasinHop;
      return true;
    };
    std::vector<Vec3> z = x;
    const RefinementReport guarded = refineToStationaryPoint(p, z, o, gs, [&](const std::vector<Vec3>&) {
      GuardVerdict v;
      if (inHop && !refused) v = {true, {watched}}, refused = true;
      return v;
    });
    QVERIFY(refused);
    QVERIFY2(guarded.hopAccepted, guarded.hopStop.c_str());
    QCOMPARE(guarded.heldVertices, 0);
    const std::vector<int>& named = guarded.heldNetVertices;
    QVERIFY(std::find(named.begin(), named.end(), watched) != named.end());
  }

  // Far outside the constraints it does not try (that is ADMM's work).
  void aFarInfeasibleStartIsNotRefined() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.5, 1.0, kPi / 4, {}});
    std::vector<Vec3> x = perturbed(f.net, 0.2 * f.net.edgeLength(), 5);
    const std::vector<Vec3> start = x;
    const RefinementReport r = refineToStationaryPoint(p, x, SolverOptions{});
    QVERIFY(!r.attempted);
    QVERIFY(x == start);
  }
};

QTEST_APPLESS_MAIN(TestNewtonRefinement)
#include "test_newton_refinement.moc"
