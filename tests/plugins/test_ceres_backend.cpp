// The Ceres reference backend against the ADMM solver on small problems
// (≤ 2,000 vertices): both meet the constraint tolerances, their objective
// terms agree, and where the optimum is unique (a planar net with its Cauchy
// data pinned, §3.3) they find the same net. Also: the plugin is found in the
// build tree, and a missing, foreign or broken plugin is reported while ADMM
// goes on working.

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include "../solvers/solver_fixtures.h"
#include "solvers/backend/solver_backend.h"
#include "test_support.h"

using namespace wm;
using namespace wm::test;

namespace {

SolverRegistry registryWithPlugins() {
  SolverRegistry r;
  r.loadPlugins({WM_PLUGIN_DIR});
  return r;
}

struct Pair {
  SolveResult admm, ceres;
};

Pair solveBoth(const WireMeshProblem& p, const std::vector<Vec3>& start, double edgeTolerance) {
  const SolverRegistry r = registryWithPlugins();
  SolverOptions o;
  // One ADMM path: the backends are compared in the basin both start
  // towards (the two-path rule may end ADMM in another, as low).
  o.backendOptions["twoPaths"] = 0;
  // ADMM's closeness converges slowly (docs/solvers.md): a generous budget
  // and a step tolerance that only a settled net meets.
  o.maxIterations = 6000;
  o.edgeTolerance = edgeTolerance;
  o.shearToleranceDeg = 0.01;
  o.stepTolerance = 1e-9;
  Pair out{r.get("admm")->solve(p, start, o, {}), r.get("ceres")->solve(p, start, o, {})};
  for (const SolveResult* s : {&out.admm, &out.ceres}) {
    const SolverMetrics& m = s->history.back();
    qInfo("%s: %d iterations (%s), edge %.3g%%, shear +%.3g°, fairness %.6g, closeness %.6g, mean deviation %.4g",
          s->backend.c_str(), s->iterations, s->stopReason.c_str(), 100 * m.maxEdgeError, m.maxShearViolationDeg,
          m.fairness, m.closeness, m.meanDeviation);
  }
  return out;
}

double relativeDifference(double a, double b) { return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300}); }

}  // namespace

class TestCeresBackend : public QObject {
  Q_OBJECT
 private slots:
  void theRegistryFindsThePluginInTheBuildTree() {
    const SolverRegistry r = registryWithPlugins();
    const auto ceres = r.find("ceres");
    QVERIFY2(ceres, "the Ceres plugin was not loaded from " WM_PLUGIN_DIR);
    QVERIFY(QString::fromStdString(ceres->version()).contains("Ceres Solver"));
    QVERIFY(ceres->capabilities().hardPins);
    QVERIFY(!ceres->capabilities().shearLimitIsInequality);
    QVERIFY(r.pluginProblems().empty());
    bool reported = false;
    for (const PluginReport& rep : r.pluginReports()) reported |= rep.loaded && rep.backend == "ceres";
    QVERIFY(reported);
  }

  void withTheSearchPathEmptiedAdmmStillRunsAndTheMissingPluginIsReported() {
    SolverRegistry r;
    r.loadPlugins({});
    QVERIFY(r.find("ceres") == nullptr);
    const auto problems = r.pluginProblems();
    QCOMPARE(problems.size(), size_t(1));
    QVERIFY2(QString::fromStdString(problems[0]).contains("ceres") &&
                 QString::fromStdString(problems[0]).contains("search path is empty"),
             problems[0].c_str());
    WM_EXPECT_ERROR(r.get("ceres"), ErrorKind::Usage, "no solver backend 'ceres'", "available: admm", "search path is empty");
    const Fixture f = capFixture();
    SolverOptions o;
    o.maxIterations = 400;
    const SolveResult res = r.get("admm")->solve(problemFor(f), perturbed(f.net, 1.0, 2), o, {});
    QVERIFY(isFeasible(res.history.back(), o));
  }

  void foreignAndBrokenPluginsAreReportedOnceWithTheReason() {
    QTemporaryDir dir;
    QVERIFY(QFile::copy(WM_WRONG_INTERFACE_PLUGIN, dir.filePath("libwm_old_backend.so")));
    writeText(dir, "libwm_garbage.so", "this is not a shared library\n");
    SolverRegistry r;
    r.loadPlugins({dir.path().toStdString()});
    QCOMPARE(r.names().size(), size_t(1));  // ADMM only
    const auto problems = r.pluginProblems();
    QCOMPARE(problems.size(), size_t(3));  // the old one, the garbage, the missing Ceres plugin
    QString all;
    for (const auto& p : problems) all += QString::fromStdString(p) + "\n";
    QVERIFY2(all.contains("libwm_old_backend.so: built for solver interface 0, this program has interface 2"), qPrintable(all));
    QVERIFY2(all.contains("libwm_garbage.so: not a Qt plugin"), qPrintable(all));
    QVERIFY2(all.contains("ceres backend: not found in " + dir.path()), qPrintable(all));
  }

  // Both terms shape the result at w_fair = 1, and each agrees within 5%.
  // At w_fair = 0.1 on the saddle closeness is 1% of the objective: the split
  // between the terms is ill-conditioned there (ADMM and Ceres land 18% apart
  // in closeness), but the objectives agree within 1%. A fine distance grid
  // (256) keeps its interpolation error below the deviations compared; at 96
  // the grid's own error was of their size.
  void bothBackendsMeetTheConstraintsAndTheirTermsAgree_data() {
    QTest::addColumn<QString>("problem");
    QTest::addColumn<double>("wfair");
    QTest::addColumn<bool>("termsAgree");
    QTest::newRow("perturbed exact cap net") << "perturbed cap" << 1.0 << true;
    QTest::newRow("integrated cap net") << "cap" << 1.0 << true;
    QTest::newRow("integrated saddle net") << "saddle" << 1.0 << true;
    QTest::newRow("integrated saddle net, weak fairness") << "saddle" << 0.1 << false;
  }

  void bothBackendsMeetTheConstraintsAndTheirTermsAgree() {
    QFETCH(QString, problem);
    QFETCH(double, wfair);
    QFETCH(bool, termsAgree);
    const Fixture f = problem == "saddle" ? saddleFixture(12) : capFixture(10);
    QVERIFY2(f.net.vertexCount() <= 2000, qPrintable(QString::number(f.net.vertexCount())));
    const WireMeshProblem p = problemFor(f, {wfair, 1.0, kPi / 4, {}});
    const std::vector<Vec3> start = problem == "perturbed cap" ? perturbed(f.net, 1.0, 9) : positions(f.net);
    const Pair r = solveBoth(p, start, 1e-4);
    for (const SolveResult* s : {&r.admm, &r.ceres}) {
      const SolverMetrics& m = s->history.back();
      QVERIFY2(m.exactDeviation, s->backend.c_str());
      QVERIFY2(m.maxEdgeError < 0.01, s->backend.c_str());
      QVERIFY2(m.maxShearViolationDeg < 1.0, s->backend.c_str());
    }
    const SolverMetrics &a = r.admm.history.back(), &c = r.ceres.history.back();
    QVERIFY2(relativeDifference(a.fairness + a.closeness, c.fairness + c.closeness) < 0.01,
             qPrintable(QString("objective %1 vs %2").arg(a.fairness + a.closeness).arg(c.fairness + c.closeness)));
    if (!termsAgree) return;
    QVERIFY2(relativeDifference(a.fairness, c.fairness) < 0.05, qPrintable(QString("fairness %1 vs %2").arg(a.fairness).arg(c.fairness)));
    QVERIFY2(relativeDifference(a.closeness, c.closeness) < 0.05,
             qPrintable(QString("closeness %1 vs %2").arg(a.closeness).arg(c.closeness)));
  }

  void whereTheOptimumIsUniqueBothFindTheSameNet() {
    Fixture f = pinnedPlaneFixture();
    const std::vector<int> pins = cauchyPins(f.net);
    const WireMeshProblem p = problemFor(f, {0.0, 1.0, kPi / 4, pins});
    const std::vector<Vec3> exact = positions(f.net);
    const std::vector<Vec3> start = perturbed(f.net, 0.2 * f.net.edgeLength(), 4, pins);
    const Pair r = solveBoth(p, start, 1e-5);
    const double ell = f.net.edgeLength();
    for (int v : pins) QVERIFY(r.ceres.positions[v] == exact[v] && r.admm.positions[v] == exact[v]);
    QVERIFY2(maxDistance(r.admm.positions, r.ceres.positions) < 0.01 * ell,
             qPrintable(QString::number(maxDistance(r.admm.positions, r.ceres.positions) / ell)));
    QVERIFY2(maxDistance(r.admm.positions, exact) < 0.01 * ell, qPrintable(QString::number(maxDistance(r.admm.positions, exact) / ell)));
    QVERIFY2(maxDistance(r.ceres.positions, exact) < 0.01 * ell, qPrintable(QString::number(maxDistance(r.ceres.positions, exact) / ell)));
  }

  void cancellationStopsCeresAndKeepsTheNetWhole() {
    const Fixture f = capFixture();
    const SolverRegistry r = registryWithPlugins();
    SolverOptions o;
    o.maxIterations = 1000;
    o.edgeTolerance = 1e-12;
    int calls = 0;
    const SolveResult res = r.get("ceres")->solve(problemFor(f), perturbed(f.net, 1.0, 5), o,
                                                  [&](const SolverMetrics&, const std::vector<Vec3>&) { return ++calls < 3; });
    QCOMPARE(QString::fromStdString(res.stopReason), QString("cancelled"));
    QCOMPARE(calls, 3);
    for (const Vec3& x : res.positions) QVERIFY(isFinite(x));
    // Stopped within the first penalty stage, that stage is reported as run
    // (a report of "penalty stages 0" after its iterations read as if Ceres
    // had done nothing).
    double stages = -1;
    for (const auto& [name, value] : res.details)
      if (name == "penalty stages") stages = value;
    QCOMPARE(stages, 1.0);
  }
};

QTEST_GUILESS_MAIN(TestCeresBackend)
#include "test_ceres_backend.moc"
