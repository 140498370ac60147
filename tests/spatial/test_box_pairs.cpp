// The shared broad phase (spatial/box_pairs.h): every overlapping pair exactly
// once, against brute force, also when some boxes are huge, far off, empty or
// not finite — the cases a diverging iterate or a damaged file produce.

#include <QRandomGenerator>

#include <limits>
#include <map>

#include "spatial/box_pairs.h"
#include "test_support.h"

using namespace wm;

namespace {

BoundingBox box(const Vec3& lo, const Vec3& hi) {
  BoundingBox b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

std::map<std::pair<int, int>, int> gridPairs(const std::vector<BoundingBox>& boxes, double cell) {
  std::map<std::pair<int, int>, int> seen;
  forEachOverlappingBoxPair(boxes, cell, [&](int a, int b) {
    QVERIFY(a < b);
    ++seen[{a, b}];
  });
  return seen;
}

std::map<std::pair<int, int>, int> brutePairs(const std::vector<BoundingBox>& boxes) {
  std::map<std::pair<int, int>, int> seen;
  auto ok = [](const BoundingBox& b) { return !b.empty() && isFinite(b.min) && isFinite(b.max); };
  for (int a = 0; a < static_cast<int>(boxes.size()); ++a)
    for (int b = a + 1; b < static_cast<int>(boxes.size()); ++b)
      if (ok(boxes[a]) && ok(boxes[b]) && boxesOverlap(boxes[a], boxes[b])) seen[{a, b}] = 1;
  return seen;
}

}  // namespace

class TestBoxPairs : public QObject {
  Q_OBJECT
 private slots:
  void everyOverlappingPairOnceAsBruteForceFindsThem() {
    QRandomGenerator rng(7);
    std::vector<BoundingBox> boxes;
    for (int k = 0; k < 600; ++k) {
      const Vec3 lo(rng.bounded(20.0) - 10, rng.bounded(20.0) - 10, rng.bounded(4.0));
      boxes.push_back(box(lo, lo + Vec3(rng.bounded(1.5), rng.bounded(1.5), rng.bounded(1.5))));
    }
    boxes.push_back(box(Vec3(1, 1, 1), Vec3(2, 2, 2)));  // touching faces overlap (closed boxes)
    boxes.push_back(box(Vec3(2, 1, 1), Vec3(3, 2, 2)));
    const auto grid = gridPairs(boxes, 1.0);
    QVERIFY(grid.size() > 100);
    QCOMPARE(grid, brutePairs(boxes));
  }

  // A few boxes across the whole scene, one far beyond a grid coordinate's
  // reach, one empty and one with NaN: found as brute force finds them, and
  // quickly (they are compared directly, not entered in every grid cell).
  void hugeFarEmptyAndNanBoxesAreHandled() {
    QRandomGenerator rng(11);
    std::vector<BoundingBox> boxes;
    for (int k = 0; k < 400; ++k) {
      const Vec3 lo(rng.bounded(10.0), rng.bounded(10.0), rng.bounded(10.0));
      boxes.push_back(box(lo, lo + Vec3::Constant(0.5)));
    }
    boxes.push_back(box(Vec3::Constant(-1e6), Vec3::Constant(1e6)));          // covers everything
    boxes.push_back(box(Vec3(5, 5, 5), Vec3(5, 5, 1e300)));                   // reaches very far
    boxes.push_back(box(Vec3::Constant(1e300), Vec3::Constant(1e300 * 1.5)));  // far off, alone
    boxes.push_back(BoundingBox{});                                           // empty
    boxes.push_back(box(Vec3(std::nan(""), 0, 0), Vec3(1, 1, 1)));            // not finite
    QCOMPARE(gridPairs(boxes, 1.0), brutePairs(boxes));
    // Most of them large: the grid is coarsened and the answer is the same.
    std::vector<BoundingBox> big;
    for (int k = 0; k < 200; ++k) {
      const Vec3 lo(rng.bounded(100.0), rng.bounded(100.0), 0);
      big.push_back(box(lo, lo + Vec3(30, 30, 1)));
    }
    QCOMPARE(gridPairs(big, 0.01), brutePairs(big));
  }

  // A scene wider than 2²¹ grid cells: the keys wrap, so boxes 2²¹ cells
  // apart share a run of entries. Each overlapping pair is still reported
  // once, and no pair of far-apart boxes is.
  void keysThatWrapStillGiveEachPairOnce() {
    QRandomGenerator rng(5);
    std::vector<BoundingBox> boxes;
    const double period = double(1 << 21);  // grid cells of 1
    for (int k = 0; k < 300; ++k) {
      const double shift = period * rng.bounded(3);
      const Vec3 lo(shift + rng.bounded(6.0), rng.bounded(6.0), rng.bounded(6.0));
      boxes.push_back(box(lo, lo + Vec3(rng.bounded(2.0), rng.bounded(2.0), rng.bounded(2.0))));
    }
    const auto grid = gridPairs(boxes, 1.0);
    QVERIFY(grid.size() > 50);
    QCOMPARE(grid, brutePairs(boxes));
  }
};

QTEST_GUILESS_MAIN(TestBoxPairs)
#include "test_box_pairs.moc"
