// Distributions over a net: histogram counts add up to the vertices,
// percentiles are nearest-rank, a uniform rhombic net has one shear value, a
// net lying on a planar guide has no deviation, and Table 1's row states the
// sheet the flattened net is cut from.

#include <numeric>

#include "analysis/distributions.h"
#include "spatial/guide_bvh.h"
#include "test_support.h"

using namespace wm;

class TestDistributions : public QObject {
  Q_OBJECT
 private slots:
  void histogramCountsAddUpAndPercentilesAreNearestRank() {
    std::vector<double> v;
    for (int k = 1; k <= 100; ++k) v.push_back(k);
    const Histogram h = makeHistogram(v, 10);
    QCOMPARE(h.total, 100);
    QCOMPARE(std::accumulate(h.counts.begin(), h.counts.end(), 0), 100);
    for (int c : h.counts) QCOMPARE(c, 10);
    QCOMPARE(h.percentiles[0], 50.0);
    QCOMPARE(h.percentiles[1], 90.0);
    QCOMPARE(h.percentiles[3], 99.0);
    QCOMPARE(h.mean, 50.5);
    QCOMPARE(h.min, 1.0);
    QCOMPARE(h.max, 100.0);
    // Values outside a given range land in the end bins.
    const Histogram clipped = makeHistogram({-5, 0.5, 1.5, 99}, 2, 0, 2);
    QCOMPARE(clipped.counts[0], 2);
    QCOMPARE(clipped.counts[1], 2);
    QCOMPARE(makeHistogram({}, 4).total, 0);
  }

  void aUniformRhombicNetOnItsPlaneHasOneShearAndNoDeviation() {
    const double gamma = 0.3;
    const ChebyshevNet net = makePlanarRhombicNet(8, 6, 2.0, kPi / 2 - gamma);
    TriangleSoup s;
    s.vertices = {Vec3(-50, -50, 0), Vec3(50, -50, 0), Vec3(50, 50, 0), Vec3(-50, 50, 0)};
    s.faces = {{0, 1, 2}, {0, 2, 3}};
    const GuideSurface plane = GuideSurface::fromSoup(s, "plane");
    const GuideBvh bvh(plane);
    const NetDistributions d = netDistributions(net, kPi / 4, &bvh, 12);
    QCOMPARE(static_cast<int>(d.shearDeg.size()), net.vertexCount());
    QCOMPARE(d.shear.total, net.vertexCount());
    QCOMPARE(std::accumulate(d.shear.counts.begin(), d.shear.counts.end(), 0), net.vertexCount());
    QVERIFY(std::abs(d.shear.max - gamma * 180 / kPi) < 1e-9 && std::abs(d.shear.min - gamma * 180 / kPi) < 1e-9);
    QCOMPARE(*std::max_element(d.shear.counts.begin(), d.shear.counts.end()), net.vertexCount());  // one bin
    QVERIFY(d.deviationHistogram.max < 1e-12);
    QCOMPARE(d.cornersOverLimit, 0);
    QCOMPARE(d.corners, 4 * 8 * 6);
    QVERIFY(d.maxEdgeError < 1e-12);
    // Beyond the limit, every corner counts.
    QCOMPARE(netDistributions(net, 0.2, nullptr).cornersOverLimit, 4 * 8 * 6);
  }

  void table1RowStatesTheSheet() {
    const ChebyshevNet net = makePlanarRhombicNet(8, 6, 2.5, kPi / 2 - 0.4);
    const Table1Row r = table1Row(net, kPi / 4);
    QCOMPARE(r.vertices, 9 * 7);
    QCOMPARE(r.cells, 48);
    QCOMPARE(r.edgeLength, 2.5);
    QCOMPARE(r.shearLimitDeg, 45.0);
    QCOMPARE(r.sheetWidth, 8 * 2.5);   // the flattened net is the unsheared grid of pitch ℓ
    QCOMPARE(r.sheetHeight, 6 * 2.5);
    QVERIFY(std::abs(r.curvature) < 1e-12);  // planar
  }
};

QTEST_APPLESS_MAIN(TestDistributions)
#include "test_distributions.moc"
