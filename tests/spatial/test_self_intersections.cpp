// Self-intersections (Fig. 15): none in exact nets, found where a net passes
// through itself.

#include "spatial/self_intersections.h"
#include "test_support.h"

using namespace wm;

class TestSelfIntersections : public QObject {
  Q_OBJECT
 private slots:
  void flatAndBentNetsHaveNone() {
    QVERIFY(findSelfIntersections(makePlanarRhombicNet(12, 9, 2.0, 1.1)).empty());
    // Rolled into most of a cylinder: bent, but not through itself.
    ChebyshevNet net = makePlanarRhombicNet(20, 6, 1.0, kPi / 2);
    const double R = 20 / (1.6 * kPi);
    for (int v = 0; v < net.vertexCount(); ++v) {
      const Vec3 p = net.position(v);
      net.setPosition(v, Vec3(R * std::cos(p.x() / R), R * std::sin(p.x() / R), p.y()));
    }
    QVERIFY(findSelfIntersections(net).empty());
  }

  void aStripThroughTheNetIsFound() {
    ChebyshevNet net = makePlanarRhombicNet(4, 4, 1.0, kPi / 2);  // z = 0, [0, 4]²
    // A vertical strip x = 1.5, y ∈ [0, 1], z ∈ [−1, 1]: crosses cells (1, 0) only.
    const int a = net.addVertex(Vec3(1.5, 0.2, -1), 10, 10), b = net.addVertex(Vec3(1.5, 0.8, -1), 11, 10);
    const int c = net.addVertex(Vec3(1.5, 0.8, 1), 11, 11), d = net.addVertex(Vec3(1.5, 0.2, 1), 10, 11);
    const int strip = net.addCell({a, b, c, d}, 10, 10);
    const auto pairs = findSelfIntersections(net);
    QCOMPARE(pairs.size(), size_t(1));
    QCOMPARE(pairs[0].second, strip);
    QCOMPARE(pairs[0].first, 1);  // cell (1, 0)
    QCOMPARE(selfIntersectingCells(pairs), (std::vector<int>{1, strip}));
    net.setCellLive(strip, false);  // cut away: gone
    QVERIFY(findSelfIntersections(net).empty());
  }
};

QTEST_GUILESS_MAIN(TestSelfIntersections)
#include "test_self_intersections.moc"
