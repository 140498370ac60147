// Constraint metrics: exact nets measure zero, known distortions measure what
// they should.

#include "solvers/problem/net_metrics.h"
#include "test_support.h"

using namespace wm;

class TestNetMetrics : public QObject {
  Q_OBJECT
 private slots:
  void exactNetWithinTheLimitHasNoViolation() {
    const ChebyshevNet net = makePlanarRhombicNet(6, 5, 2.0, kPi / 2 - 0.3);
    const NetMetrics m = computeNetMetrics(net, kPi / 4);
    QCOMPARE(m.liveCells, 30);
    QCOMPARE(m.liveVertices, 42);
    QVERIFY(m.maxEdgeError < 1e-14);
    QVERIFY(std::abs(m.maxAbsShear - 0.3) < 1e-12);
    QVERIFY(std::abs(m.meanAbsShear - 0.3) < 1e-12);
    QCOMPARE(m.maxShearViolation, 0.0);
    QCOMPARE(m.cornersOverLimit, 0);
  }

  void shearBeyondTheLimitIsMeasuredInExcess() {
    const double gamma = 1.0;  // 57°, beyond π/4
    const NetMetrics m = computeNetMetrics(makePlanarRhombicNet(2, 2, 1, kPi / 2 - gamma), kPi / 4);
    QVERIFY(std::abs(m.maxShearViolation - (gamma - kPi / 4)) < 1e-12);
    QCOMPARE(m.cornersOverLimit, 16);
  }

  void stretchedEdgeShowsAsRelativeError() {
    ChebyshevNet net = makePlanarRhombicNet(1, 1, 2.0, kPi / 2);
    net.setPosition(1, net.position(1) * 1.1);  // edge 0–1 now 2.2
    const NetMetrics m = computeNetMetrics(net, kPi / 4);
    QVERIFY(std::abs(m.maxEdgeError - 0.1) < 1e-12);
    QCOMPARE(m.wireEdges, 4);
  }

  void deletedCellsDoNotCount() {
    ChebyshevNet net = makePlanarRhombicNet(2, 1, 1, kPi / 2);
    net.setPosition(0, Vec3(-5, -5, 0));  // wreck the first cell, then cut it
    net.setCellLive(0, false);
    const NetMetrics m = computeNetMetrics(net, kPi / 4);
    QCOMPARE(m.liveCells, 1);
    QVERIFY(m.maxEdgeError < 1e-14);
    QVERIFY(m.maxAbsShear < 1e-14);
  }
};

QTEST_GUILESS_MAIN(TestNetMetrics)
#include "test_net_metrics.moc"
