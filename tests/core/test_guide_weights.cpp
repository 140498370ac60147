// GuideWeights: the painted W of §4.2.4 as a value of the design — 1 where
// unpainted, interpolated across faces, checked, and never changed under a
// reader that holds a copy.

#include "core/guide_weights.h"
#include "test_support.h"

using namespace wm;

class TestGuideWeights : public QObject {
  Q_OBJECT
 private slots:
  void unpaintedWeightsAreOneOnAnyGuide() {
    const GuideWeights w;
    QVERIFY(!w.isPainted());
    QVERIFY(w.fits(4) && w.fits(1000));
    QCOMPARE(w.at(3), 1.0);
    QCOMPARE(w.values(4), std::vector<double>(4, 1.0));
    QVERIFY(w == GuideWeights(std::vector<double>(4, 1.0), 4));  // all ones is unpainted, however stored
  }

  void weightsInterpolateBarycentricallyAcrossAFace() {
    const GuideWeights w({0.0, 1.0, 2.0, 3.0}, 4);
    QVERIFY(w.isPainted());
    QCOMPARE(w.at({0, 1, 2}, Vec3(1.0 / 3, 1.0 / 3, 1.0 / 3)), 1.0);
    QCOMPARE(w.at({0, 2, 3}, Vec3(0, 0, 1)), 3.0);
    QCOMPARE(w.at({1, 2, 3}, Vec3(0.5, 0.5, 0)), 1.5);
  }

  void impossibleWeightsAreRefused() {
    WM_EXPECT_ERROR(GuideWeights({1.0}, 4), ErrorKind::Usage, "one per guide vertex");
    WM_EXPECT_ERROR(GuideWeights({1, 1, -1, 1}, 4), ErrorKind::Usage, "non-negative");
    WM_EXPECT_ERROR(GuideWeights({1, 1, std::nan(""), 1}, 4), ErrorKind::Usage, "finite");
    const GuideWeights w;
    WM_EXPECT_ERROR(w.withValues(4, {7}, {2.0}), ErrorKind::Usage, "vertex 7");
    WM_EXPECT_ERROR(w.withValues(4, {1}, {-2.0}), ErrorKind::Usage, "non-negative");
    WM_EXPECT_ERROR(GuideWeights({1, 2}, 2).values(3), ErrorKind::Usage, "the guide has 3");
    QVERIFY(!GuideWeights({1, 2}, 2).fits(3));
  }

  // A stroke makes a new value: a copy taken before it (a worker's snapshot
  // of the design state) reads what it read before, with no lock.
  void aStrokeMakesANewValueAndLeavesCopiesAlone() {
    const GuideWeights before;
    const GuideWeights copy = before;
    const GuideWeights after = before.withValues(4, {0, 2}, {5.0, 0.5});
    QCOMPARE(after.at(0), 5.0);
    QCOMPARE(after.at(1), 1.0);
    QCOMPARE(after.at(2), 0.5);
    QVERIFY(!copy.isPainted());
    QCOMPARE(copy.at(0), 1.0);
    const GuideWeights again = after.withValues(4, {0}, {1.0});
    QCOMPARE(after.at(0), 5.0);
    QCOMPARE(again.at(0), 1.0);
    QCOMPARE(again.at(2), 0.5);
  }
};

QTEST_GUILESS_MAIN(TestGuideWeights)
#include "test_guide_weights.moc"
