// The flattened pattern as geometry: the live region's outline encloses
// exactly the live squares (signed areas, holes negative), the wire runs
// cover exactly the live squares' sides, and the sheet spans every cell.

#include <QtTest>

#include <cmath>
#include <set>

#include "fabrication/flat_pattern.h"
#include "test_support.h"

using namespace wm;

namespace {

// A 6 × 5 grid with a hole at (2, 2), and its corner square (5, 4) left
// touching the rest only at a point (its neighbours (5, 3) and (4, 4) cut).
ChebyshevNet awkwardRegion() {
  ChebyshevNet net = makePlanarRhombicNet(6, 5, 2.0, kPi / 2);
  for (int c = 0; c < net.cellCount(); ++c) {
    const NetCell& k = net.cell(c);
    const bool hole = k.i == 2 && k.j == 2;
    const bool pinch = (k.i == 5 && k.j == 3) || (k.i == 4 && k.j == 4);
    if (hole || pinch) net.setCellLive(c, false);
  }
  return net;
}

}  // namespace

class TestFlatPattern : public QObject {
  Q_OBJECT
 private slots:
  void theOutlineEnclosesTheLiveArea() {
    const ChebyshevNet net = awkwardRegion();
    const auto loops = liveOutline(net);
    long long twice = 0;
    for (const auto& l : loops) twice += twiceSignedArea(l);
    QCOMPARE(twice, 2LL * net.liveCellCount());
    // Outer loop, the hole, and the corner square (5, 4) that touches the
    // rest only at the point (5, 4): three loops, none crossing itself.
    QCOMPARE(static_cast<int>(loops.size()), 3);
    int negative = 0;
    for (const auto& l : loops) {
      if (twiceSignedArea(l) < 0) ++negative;
      std::set<std::array<int, 2>> seen(l.begin(), l.end());
      QCOMPARE(seen.size(), l.size());  // no point visited twice
      for (size_t k = 0; k < l.size(); ++k) {  // axis-parallel sides, corners only
        const auto &p = l[k], &q = l[(k + 1) % l.size()];
        QVERIFY((p[0] == q[0]) != (p[1] == q[1]));
      }
    }
    QCOMPARE(negative, 1);  // the hole
  }

  void wireRunsCoverExactlyTheLiveSides() {
    const ChebyshevNet net = awkwardRegion();
    const auto unit = patternWires(net);
    const auto runs = wireRuns(net);
    int total = 0;
    std::set<std::array<int, 3>> covered;
    for (const WireRun& r : runs) {
      QVERIFY(r.length() > 0);
      total += r.length();
      for (int s = 0; s < r.length(); ++s) {
        std::array<int, 3> side{r.from[0], r.from[1], r.direction};
        side[r.direction] += s;
        QVERIFY(covered.insert(side).second);
      }
    }
    QCOMPARE(total, static_cast<int>(unit.size()));
    // Maximal: no two runs on one line meet end to end.
    for (const WireRun& a : runs)
      for (const WireRun& b : runs) QVERIFY(!(a.direction == b.direction && a.to == b.from));
    // A full rectangle has one run per grid line: (6 + 1) + (5 + 1).
    QCOMPARE(static_cast<int>(wireRuns(makePlanarRhombicNet(6, 5, 1.0, kPi / 2)).size()), 13);
  }

  // A cylinder cut open closes on itself where a cell's neighbour is
  // stored a period away: n square cells round, `rows` high, close along the
  // line i = n, each side's partner on the line i = 0 (the same wire). A
  // disk has no such side; nor has a cylinder cut through.
  void aCylinderClosesOnItselfAlongOneWireLine() {
    const int n = 12, rows = 5;
    ChebyshevNet tube = test::squareCylinder(n, rows);
    const std::vector<ClosingSide> sides = closingSides(tube);
    QCOMPARE(static_cast<int>(sides.size()), rows);
    for (const ClosingSide& c : sides) {
      QCOMPARE(c.from[0], n);
      QCOMPARE(c.direction, 1);
      QCOMPARE(c.partner, (std::array<int, 2>{-n, 0}));
    }
    QVERIFY(closingSides(makePlanarRhombicNet(4, 4, 1.0, kPi / 2)).empty());
    for (int c = 0; c < tube.cellCount(); ++c)
      if (tube.cell(c).i == n - 1) tube.setCellLive(c, false);  // the column beside the seam cut away
    QVERIFY(closingSides(tube).empty());
  }

  void theSheetSpansEveryCell() {
    const ChebyshevNet net = awkwardRegion();
    const SheetExtent e = sheetExtent(net);
    QCOMPARE(e.width(), 6);
    QCOMPARE(e.height(), 5);
    QCOMPARE(sheetExtent(ChebyshevNet(1.0)).width(), 0);
  }
};

QTEST_APPLESS_MAIN(TestFlatPattern)
#include "test_flat_pattern.moc"
