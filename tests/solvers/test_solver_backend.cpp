// Solver backends: the registry names what it has, the built-in ADMM backend
// is the ADMM solver, and options a backend cannot honour are named.

#include <QThread>

#include "solver_fixtures.h"
#include "solvers/admm/admm_solver.h"
#include "solvers/backend/solver_backend.h"
#include "test_support.h"

using namespace wm;
using namespace wm::test;

class TestSolverBackend : public QObject {
  Q_OBJECT
 private slots:
  void admmIsBuiltIn() {
    const SolverRegistry r;
    QVERIFY(r.find("admm") != nullptr);
    const auto admm = r.get("admm");
    QCOMPARE(QString::fromStdString(admm->name()), QString("admm"));
    QVERIFY(!admm->version().empty());
    const BackendCapabilities c = admm->capabilities();
    QVERIFY(c.hardPins && c.shearLimitIsInequality && c.edgeLengthIsConstraint && c.multiThreaded);
  }

  // Every common setting is range-checked where it enters, with its name.
  void settingsOutOfRangeAreRefusedByName() {
    auto with = [](auto change) {
      SolverOptions o;
      change(o);
      return o;
    };
    WM_EXPECT_ERROR(validateSolverOptions(with([](SolverOptions& o) { o.maxIterations = -1; })), ErrorKind::Usage, "iteration count");
    WM_EXPECT_ERROR(validateSolverOptions(with([](SolverOptions& o) { o.threads = 100000; })), ErrorKind::Usage, "thread count");
    WM_EXPECT_ERROR(validateSolverOptions(with([](SolverOptions& o) { o.timeLimitSeconds = -1; })), ErrorKind::Usage, "time limit");
    WM_EXPECT_ERROR(validateSolverOptions(with([](SolverOptions& o) { o.timeLimitSeconds = std::nan(""); })), ErrorKind::Usage,
                    "time limit");
    WM_EXPECT_ERROR(validateSolverOptions(with([](SolverOptions& o) { o.edgeTolerance = 0; })), ErrorKind::Usage, "edge tolerance");
    WM_EXPECT_ERROR(validateSolverOptions(with([](SolverOptions& o) { o.backendOptions["penalty"] = std::nan(""); })),
                    ErrorKind::Usage, "penalty");
    validateSolverOptions(SolverOptions{});  // the defaults pass
    QCOMPARE(effectiveThreads(1), 1);
    QVERIFY(effectiveThreads(0) >= 1);
    QVERIFY(effectiveThreads(1000) <= std::max(1, QThread::idealThreadCount()));
  }

  // A backend's declared options are held to their declared ranges (the
  // GUI's spin boxes use the same ranges); keys it does not declare are left
  // to optionsNotHonoured.
  void backendOptionsOutsideTheirRangeAreRefusedByKey() {
    const auto admm = SolverRegistry().get("admm");
    auto with = [](const char* key, double value) {
      SolverOptions o;
      o.backendOptions[key] = value;
      return o;
    };
    WM_EXPECT_ERROR(validateBackendOptions(*admm, with("clearance", -0.1)), ErrorKind::Usage, "clearance");
    WM_EXPECT_ERROR(validateBackendOptions(*admm, with("clearance", 2)), ErrorKind::Usage, "0…1");
    WM_EXPECT_ERROR(validateBackendOptions(*admm, with("andersonMemory", 100)), ErrorKind::Usage, "andersonMemory");
    WM_EXPECT_ERROR(validateBackendOptions(*admm, with("anderson", 0.5)), ErrorKind::Usage, "0 or 1");
    // Counts and choices are whole numbers: a memory of 2.5 steps or a
    // coarse-to-fine mode of 1.5 is no setting, not one silently truncated.
    WM_EXPECT_ERROR(validateBackendOptions(*admm, with("andersonMemory", 2.5)), ErrorKind::Usage, "andersonMemory", "whole number");
    WM_EXPECT_ERROR(validateBackendOptions(*admm, with("coarseToFine", 1.5)), ErrorKind::Usage, "coarseToFine", "whole number");
    validateBackendOptions(*admm, with("andersonMemory", 3));
    validateBackendOptions(*admm, with("clearance", 0));
    validateBackendOptions(*admm, with("clearance", 1));
    validateBackendOptions(*admm, with("notAnOption", 1e9));
    SolverOptions defaults;
    for (const BackendOption& b : admm->capabilities().options) defaults.backendOptions[b.key] = b.defaultValue;
    validateBackendOptions(*admm, defaults);  // every declared default is in its range
  }

  // NaN weights never reach a solver.
  void nanWeightsAreRefused() {
    const Fixture f = capFixture();
    WM_EXPECT_ERROR(problemFor(f, {std::nan(""), 1.0, kPi / 4, {}}), ErrorKind::Usage, "weights");
    WM_EXPECT_ERROR(problemFor(f, {0.1, std::nan(""), kPi / 4, {}}), ErrorKind::Usage, "weights");
  }

  void askingForAMissingBackendListsWhatIsThere() {
    const SolverRegistry r;
    QVERIFY(r.find("simplex") == nullptr);
    WM_EXPECT_ERROR(r.get("simplex"), ErrorKind::Usage, "no solver backend 'simplex'", "available: admm");
  }

  void theAdmmBackendIsTheAdmmSolver() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
    const std::vector<Vec3> start = perturbed(f.net, 1.0, 3);
    SolverOptions o;
    o.maxIterations = 60;
    o.threads = 1;
    o.backendOptions["anderson"] = 0;
    const SolveResult viaBackend = SolverRegistry().get("admm")->solve(p, start, o, {});
    AdmmSettings s;
    s.maxIterations = 60;
    s.threads = 1;
    s.anderson = false;
    const AdmmResult direct = AdmmSolver(p, s).solve(start);
    QCOMPARE(viaBackend.iterations, direct.iterations);
    QCOMPARE(viaBackend.positions, direct.positions);
    QCOMPARE(QString::fromStdString(viaBackend.backend), QString("admm"));
    QCOMPARE(viaBackend.history.size(), direct.history.size());
  }

  void optionsABackendCannotHonourAreNamed() {
    const SolverRegistry r;
    const auto admm = r.get("admm");
    SolverOptions o;
    o.backendOptions["anderson"] = 0;
    o.backendOptions["penalty"] = 20;
    QVERIFY(optionsNotHonoured(*admm, o).empty());
    o.backendOptions["initialPenalty"] = 5;  // a Ceres option
    const auto missing = optionsNotHonoured(*admm, o);
    QCOMPARE(missing.size(), size_t(1));
    QCOMPARE(QString::fromStdString(missing[0]), QString("initialPenalty"));
  }

  // §4.2.4's problem is not convex, and which basin ADMM ends in depends on
  // its path. On a small net started as a net, a converged accelerated run
  // is followed by a plain one, and the lower admissible end is kept: the
  // result is the lower of the two paths' ends, never above the accelerated
  // path alone, and the iterations are both paths'.
  void onASmallNetTheLowerOfTwoPathsIsKept() {
    const Fixture f = saddleFixture(12);
    const WireMeshProblem p = problemFor(f, {1.0, 1.0, kPi / 4, {}});
    SolverOptions o;
    o.maxIterations = 6000;
    o.edgeTolerance = 1e-4;
    o.shearToleranceDeg = 0.01;
    o.stepTolerance = 1e-9;
    o.threads = 1;
    const auto admm = SolverRegistry().get("admm");
    const SolveResult both = admm->solve(p, positions(f.net), o, {});
    o.backendOptions["twoPaths"] = 0;
    const SolveResult one = admm->solve(p, positions(f.net), o, {});
    auto detail = [&](const char* key) {
      for (const auto& [k, v] : both.details)
        if (k == key) return v;
      return -1.0;
    };
    QVERIFY2(both.stopReason.find("the lower of two paths") != std::string::npos, both.stopReason.c_str());
    QVERIFY(one.stopReason.find("two paths") == std::string::npos);
    const double accelerated = detail("two paths: accelerated objective"), plain = detail("two paths: plain objective");
    QCOMPARE(accelerated, one.history.back().objective());  // the first path is the one-path run
    const double kept = both.history.back().objective();
    QVERIFY(isFeasible(both.history.back(), o));
    QCOMPARE(kept, std::min(accelerated, plain));
    QVERIFY(kept <= one.history.back().objective());
    QVERIFY(both.iterations > one.iterations);
    for (size_t k = 1; k < both.history.size(); ++k) QVERIFY(both.history[k].iteration > both.history[k - 1].iteration);
    qInfo("accelerated %.6g, plain %.6g: %s", accelerated, plain, both.stopReason.c_str());
  }

  void aTimeLimitStopsTheRun() {
    const Fixture f = capFixture(5);
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
    SolverOptions o;
    o.maxIterations = 100000;
    o.edgeTolerance = 1e-12;  // never met
    o.timeLimitSeconds = 0.2;
    const SolveResult r = SolverRegistry().get("admm")->solve(p, perturbed(f.net, 1.0, 3), o, {});
    QCOMPARE(QString::fromStdString(r.stopReason), QString("time limit reached"));
    QVERIFY2(r.solveSeconds < 2.0, qPrintable(QString::number(r.solveSeconds)));
  }

  void aReplacedBackendKeepsOneEntry() {
    SolverRegistry r;
    r.add(r.get("admm"));
    QCOMPARE(r.names().size(), size_t(1));
  }
};

QTEST_GUILESS_MAIN(TestSolverBackend)
#include "test_solver_backend.moc"
