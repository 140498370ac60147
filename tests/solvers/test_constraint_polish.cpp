// The constraint polish: a slightly infeasible net is moved by a small
// displacement onto ‖xi − xj‖ = ℓ and |γ| ≤ γmax (§4.2.4's constraints),
// pins stay, and what it cannot fix it leaves alone.

#include "solver_fixtures.h"
#include "solvers/backend/constraint_polish.h"
#include "test_support.h"

using namespace wm;
using namespace wm::test;

class TestConstraintPolish : public QObject {
  Q_OBJECT
 private slots:
  // An exact Cauchy net, shaken by noise of 0.4% of ℓ, is 0.5–1% off in its
  // edge lengths; the polish brings it within the tolerances, moving no
  // vertex by more than a few times the noise, and leaves pinned vertices.
  void aSlightlyInfeasibleNetIsPolishedOntoTheConstraints() {
    const Fixture f = capFixture();
    const std::vector<int> pins{0, 7};
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, pins});
    const double ell = f.net.edgeLength();
    std::vector<Vec3> x = perturbed(f.net, 0.004 * ell, 21, pins);
    const std::vector<Vec3> shaken = x;
    SolverOptions o;
    const SolverMetrics before = measure(p, x);
    QVERIFY2(!isFeasible(before, o), qPrintable(QString::number(before.maxEdgeError)));
    const PolishReport r = polishConstraints(p, x, o);
    QVERIFY(r.attempted && r.feasible);
    const SolverMetrics after = measure(p, x);
    QVERIFY2(isFeasible(after, o), infeasibilityText(after, o).c_str());
    QVERIFY2(r.maxMove < 0.01 * ell, qPrintable(QString::number(r.maxMove / ell)));
    QCOMPARE(maxDistance(x, shaken), r.maxMove);
    for (int v : pins) QVERIFY(x[v] == shaken[v]);
  }

  // Corners beyond γmax are straightened too: the cap net judged against
  // γmax = its own largest shear less 0.5°.
  void cornersJustBeyondTheLimitAreBroughtInside() {
    const Fixture f = capFixture();
    double worst = 0;
    {
      const WireMeshProblem probe = problemFor(f, {0.1, 1.0, kPi / 4, {}});
      const SolverMetrics m = measure(probe, positions(f.net));
      QCOMPARE(m.maxShearViolationDeg, 0.0);
      for (const auto& c : probe.corners) {
        const Vec3 a = f.net.position(c[0]) - f.net.position(c[1]), b = f.net.position(c[2]) - f.net.position(c[1]);
        worst = std::max(worst, std::abs(kPi / 2 - std::acos(a.dot(b) / (a.norm() * b.norm()))));
      }
    }
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, worst - 0.5 * kPi / 180, {}});
    std::vector<Vec3> x = positions(f.net);
    SolverOptions o;
    QVERIFY(!isFeasible(measure(p, x), o));
    const PolishReport r = polishConstraints(p, x, o);
    QVERIFY(r.attempted && r.feasible);
    QVERIFY2(isFeasible(measure(p, x), o), infeasibilityText(measure(p, x), o).c_str());
  }

  // Far from feasible (noise of 20% of ℓ) it does not try, and a feasible
  // net is not touched.
  void whatItCannotFixOrNeedNotFixIsLeftAlone() {
    const Fixture f = capFixture();
    const WireMeshProblem p = problemFor(f, {0.1, 1.0, kPi / 4, {}});
    std::vector<Vec3> far = perturbed(f.net, 0.2 * f.net.edgeLength(), 3);
    const std::vector<Vec3> farCopy = far;
    QVERIFY(!polishConstraints(p, far, {}).attempted);
    QVERIFY(far == farCopy);
    std::vector<Vec3> exact = positions(f.net);
    QVERIFY(!polishConstraints(p, exact, {}).attempted);
    QVERIFY(exact == positions(f.net));
  }
};

QTEST_GUILESS_MAIN(TestConstraintPolish)
#include "test_constraint_polish.moc"
