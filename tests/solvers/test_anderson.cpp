// Anderson acceleration: on a linear fixed-point map s ← M s + b with memory
// at least the dimension it is a Krylov method (Walker & Ni 2011), so it
// reaches the fixed point in about dim + 1 steps where the plain iteration
// contracts by ρ(M) per step.

#include <Eigen/Dense>

#include <QRandomGenerator>

#include "solvers/admm/anderson.h"
#include "test_support.h"

using namespace wm;

namespace {

struct LinearMap {
  Eigen::MatrixXd M;
  Eigen::VectorXd b;
  Eigen::VectorXd operator()(const Eigen::VectorXd& s) const { return M * s + b; }
  Eigen::VectorXd fixedPoint() const { return (Eigen::MatrixXd::Identity(M.rows(), M.cols()) - M).lu().solve(b); }
};

// A symmetric contraction with spectral radius ρ.
LinearMap randomContraction(int dim, double rho, quint32 seed) {
  QRandomGenerator rng(seed);
  Eigen::MatrixXd A(dim, dim);
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < dim; ++j) A(i, j) = rng.generateDouble() - 0.5;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::MatrixXd Q = qr.householderQ();
  Eigen::VectorXd lambda(dim);
  for (int i = 0; i < dim; ++i) lambda[i] = rho * (2.0 * i / (dim - 1) - 1.0);
  LinearMap g;
  g.M = Q * lambda.asDiagonal() * Q.transpose();
  g.b = Eigen::VectorXd::Ones(dim);
  return g;
}

}  // namespace

class TestAnderson : public QObject {
  Q_OBJECT
 private slots:
  void linearMapConvergesInAboutDimensionSteps() {
    const int dim = 6;
    const LinearMap G = randomContraction(dim, 0.98, 7);
    const Eigen::VectorXd star = G.fixedPoint();
    AndersonAcceleration aa(dim, 8, 1);
    Eigen::VectorXd s = Eigen::VectorXd::Zero(dim);
    aa.restart(s);
    int steps = 0;
    while ((s - star).norm() > 1e-9 * star.norm() && steps < 50) {
      Eigen::VectorXd g = G(s);
      aa.step(g);
      s = g;
      ++steps;
    }
    QVERIFY2(steps <= dim + 2, qPrintable(QString("%1 steps").arg(steps)));
    // The plain iteration needs log(1e-9)/log(0.98) ≈ 1000 steps.
    Eigen::VectorXd p = Eigen::VectorXd::Zero(dim);
    for (int k = 0; k < steps; ++k) p = G(p);
    QVERIFY((p - star).norm() > 1e-3 * star.norm());
  }

  // Each step measures ‖G(s_k) − s_k‖² of the state it was handed, the
  // first after a restart and the extrapolating ones alike.
  void residualIsTheFixedPointResidualOfTheLastState() {
    const LinearMap G = randomContraction(5, 0.5, 3);
    AndersonAcceleration aa(5, 3, 1);
    Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(5, -1, 1);
    aa.restart(s);
    for (int k = 0; k < 4; ++k) {
      Eigen::VectorXd g = G(s);
      const double expected = (g - s).squaredNorm();
      const AndersonAcceleration::Step r = aa.step(g);
      QVERIFY(std::abs(r.residual - expected) <= 1e-15 * std::max(1.0, expected));
      QCOMPARE(r.extrapolated, k > 0);
      s = g;
    }
  }

  // The safeguard: a state whose residual is above the bound is refused,
  // and the caller is handed the plain step taken before it, from which the
  // history starts again.
  void aRefusedStateGoesBackToThePlainStepBeforeIt() {
    const LinearMap G = randomContraction(6, 0.9, 5);
    AndersonAcceleration aa(6, 4, 1);
    Eigen::VectorXd s = Eigen::VectorXd::Zero(6);
    aa.restart(s);
    Eigen::VectorXd g = G(s);
    aa.step(g);
    s = g;
    g = G(s);
    const Eigen::VectorXd plainBefore = g;  // G(s_1): the plain step the second step records
    QVERIFY(aa.step(g).extrapolated);
    s = g;
    g = G(s);
    const AndersonAcceleration::Step refused = aa.step(g, 0.0);
    QVERIFY(refused.refused && !refused.extrapolated);
    QCOMPARE(g, plainBefore);
    QCOMPARE(aa.stored(), 0);
    // The run goes on from there: the next step is the first of a new history.
    Eigen::VectorXd again = G(g);
    const Eigen::VectorXd plain = again;
    const AndersonAcceleration::Step next = aa.step(again);
    QVERIFY(!next.refused && !next.extrapolated);
    QCOMPARE(again, plain);
    QVERIFY(std::abs(next.residual - (plain - plainBefore).squaredNorm()) < 1e-14);
  }

  void firstStepAfterRestartIsThePlainStep() {
    const LinearMap G = randomContraction(4, 0.9, 11);
    AndersonAcceleration aa(4, 5, 1);
    aa.restart(Eigen::VectorXd::Zero(4));
    Eigen::VectorXd g = G(Eigen::VectorXd::Zero(4));
    const Eigen::VectorXd plain = g;
    QVERIFY(!aa.step(g).extrapolated);
    QCOMPARE(g, plain);
    QVERIFY(aa.hasLastPlainStep());
    QCOMPARE(aa.lastPlainStep(), plain);
  }

  void multiThreadedStepsMatchTheSerialOnes() {
    const int dim = 20000;  // large enough to split across threads
    AndersonAcceleration one(dim, 5, 1), two(dim, 5, 2);
    Eigen::VectorXd s = Eigen::VectorXd::Zero(dim);
    one.restart(s);
    two.restart(s);
    Eigen::VectorXd a = s, b = s;
    for (int k = 0; k < 8; ++k) {
      // A diagonal contraction: G(s)_i = c_i s_i + 1.
      Eigen::VectorXd ga(dim), gb(dim);
      for (int i = 0; i < dim; ++i) {
        const double c = 0.5 + 0.49 * std::sin(0.001 * i);
        ga[i] = c * a[i] + 1;
        gb[i] = c * b[i] + 1;
      }
      one.step(ga);
      two.step(gb);
      a = ga;
      b = gb;
    }
    QVERIFY2((a - b).norm() < 1e-9 * a.norm(), qPrintable(QString::number((a - b).norm())));
  }

  void memoryOutsideItsRangeIsAUsageError() {
    WM_EXPECT_ERROR(AndersonAcceleration(10, 0), ErrorKind::Usage, "Anderson memory");
    WM_EXPECT_ERROR(AndersonAcceleration(10, AndersonAcceleration::kMaxMemory + 1), ErrorKind::Usage, "Anderson memory");
  }
};

QTEST_APPLESS_MAIN(TestAnderson)
#include "test_anderson.moc"
