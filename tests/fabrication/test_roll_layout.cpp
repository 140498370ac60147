// Roll widths: a net that fits is one sheet; one that does not is cut along
// wires into sheets that never split a cell and each fit the roll, laid on
// the roll without overlapping, with every seam between them listed, and
// the material used and wasted accounted for exactly.

#include <QtTest>

#include <cmath>
#include <map>
#include <set>

#include "core/error.h"
#include "fabrication/roll_layout.h"
#include "test_support.h"

using namespace wm;

namespace {

// A disk of radius r cells (a round part), ℓ = 2.
ChebyshevNet roundPart(int r) {
  ChebyshevNet net = makePlanarRhombicNet(2 * r, 2 * r, 2.0, kPi / 2);
  for (int c = 0; c < net.cellCount(); ++c) {
    const double x = net.cell(c).i + 0.5 - r, y = net.cell(c).j + 0.5 - r;
    if (x * x + y * y > r * r) net.setCellLive(c, false);
  }
  return net;
}

// The properties every layout must have, checked from first principles.
void checkLayout(const ChebyshevNet& net, const RollLayout& l) {
  const double ell = net.edgeLength(), W = l.roll.width;
  // Every live cell in exactly one sheet.
  std::map<std::array<int, 2>, int> owner;
  for (size_t s = 0; s < l.sheets.size(); ++s)
    for (const auto& c : l.sheets[s].cells) QVERIFY2(owner.emplace(c, static_cast<int>(s)).second, "a cell in two sheets");
  int live = 0;
  for (const NetCell& c : net.cells())
    if (c.live) {
      ++live;
      QVERIFY(owner.count({c.i, c.j}));
    }
  QCOMPARE(static_cast<int>(owner.size()), live);
  // Each sheet's footprint — from its cells' corners in the roll's frame —
  // fits across the roll, and it lies on the roll without overlapping another.
  for (const RollSheet& s : l.sheets) {
    double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
    for (const auto& c : s.cells)
      for (int di = 0; di < 2; ++di)
        for (int dj = 0; dj < 2; ++dj) {
          const double x = (c[0] + di) * ell, y = (c[1] + dj) * ell;
          const double a = l.roll.wires == WireOrientation::Bias ? (y - x) / std::sqrt(2.0) : x;
          const double b = l.roll.wires == WireOrientation::Bias ? (x + y) / std::sqrt(2.0) : y;
          a0 = std::min(a0, a), a1 = std::max(a1, a), b0 = std::min(b0, b), b1 = std::max(b1, b);
        }
    const double across = s.turned ? b1 - b0 : a1 - a0, along = s.turned ? a1 - a0 : b1 - b0;
    QVERIFY(std::abs(across - s.across) < 1e-9 && std::abs(along - s.along) < 1e-9);
    QVERIFY2(s.across <= W + 1e-9, qPrintable(QString("%1 across a roll of %2").arg(s.across).arg(W)));
    QVERIFY(s.x >= -1e-9 && s.x + s.across <= W + 1e-9 && s.y >= -1e-9 && s.y + s.along <= l.lengthUsed + 1e-9);
  }
  for (size_t p = 0; p < l.sheets.size(); ++p)
    for (size_t q = p + 1; q < l.sheets.size(); ++q) {
      const RollSheet &a = l.sheets[p], &b = l.sheets[q];
      const bool apart = a.x + a.across + l.roll.gap <= b.x + 1e-9 || b.x + b.across + l.roll.gap <= a.x + 1e-9 ||
                         a.y + a.along + l.roll.gap <= b.y + 1e-9 || b.y + b.along + l.roll.gap <= a.y + 1e-9;
      QVERIFY2(apart, "two sheets overlap on the roll");
    }
  // The seams are exactly the sides shared by cells of different sheets,
  // and on a cylinder the sides where the flattened net closes on itself
  // (the neighbour stored a period away), whichever sheets hold them.
  int shared = 0;
  const auto P = net.period();
  for (const auto& [c, s] : owner)
    for (const auto& n : {std::array<int, 2>{c[0] + 1, c[1]}, std::array<int, 2>{c[0], c[1] + 1}}) {
      auto it = owner.find(n);
      if (it != owner.end() && it->second != s) ++shared;
      if (it == owner.end() && net.topology() == NetTopology::Cylinder)
        shared += owner.count({n[0] + P[0], n[1] + P[1]}) + owner.count({n[0] - P[0], n[1] - P[1]});
    }
  QVERIFY(std::abs(l.seamLength() - shared * ell) < 1e-9);
  // Material: the roll used, the net, the rest is waste; no layout beats area / width.
  QVERIFY(std::abs(l.netArea - live * ell * ell) < 1e-9);
  QVERIFY(std::abs(l.materialArea - l.lengthUsed * W) < 1e-9 * l.materialArea);
  QVERIFY(std::abs(l.waste - (l.materialArea - l.netArea)) < 1e-9 * l.materialArea);
  QVERIFY(l.lengthUsed >= l.netArea / W - 1e-9);
}

}  // namespace

class TestRollLayout : public QObject {
  Q_OBJECT
 private slots:
  void aNetThatFitsIsOneSheetLaidShortSideAlong() {
    const ChebyshevNet net = makePlanarRhombicNet(10, 30, 1.0, kPi / 2);
    RollLayout l = planRollLayout(net, {12.0});
    checkLayout(net, l);
    QVERIFY(l.fitsWhole);
    QCOMPARE(l.sheets.size(), size_t(1));
    QVERIFY(l.seams.empty());
    QCOMPARE(l.lengthUsed, 30.0);
    QVERIFY(std::abs(l.waste - (12 - 10) * 30.0) < 1e-12);
    l = planRollLayout(net, {35.0});  // wide enough to turn it: 10 along, not 30
    QCOMPARE(l.lengthUsed, 10.0);
    QVERIFY(l.sheets[0].turned);
  }

  // A cylinder's flattened net is the cylinder cut open (§3.3, Fig. 7): the
  // run where it closes on itself is a seam too, from a sheet to itself
  // when the net fits whole, and between the end sheets when it is cut.
  void aCylindersClosingSeamIsListed() {
    const ChebyshevNet tube = test::squareCylinder(12, 5);
    RollLayout l = planRollLayout(tube, {20.0});
    checkLayout(tube, l);
    QCOMPARE(l.sheets.size(), size_t(1));
    QCOMPARE(l.seams.size(), size_t(1));
    const RollSeam& m = l.seams[0];
    QVERIFY(m.closing());
    QCOMPARE(m.sheetA, 0);
    QCOMPARE(m.sheetB, 0);
    // Cell 11's +i side, the line i = 12, is cell 0's −i side, the line i = 0.
    QCOMPARE(m.direction, 1);
    QCOMPARE(m.line, 12);
    QCOMPARE(m.from, 0);
    QCOMPARE(m.to, 5);
    QCOMPARE(m.closesTo, (std::array<int, 2>{-12, 0}));
    QCOMPARE(l.seamLength(), 5.0);
    // Cut into strips (a roll 4 wide: the net is 12 × 5), the closing runs
    // go on beside the ordinary seams: still 5 wires in all, whichever
    // sheets they join.
    l = planRollLayout(tube, {4.0});
    checkLayout(tube, l);
    QVERIFY(l.sheets.size() >= 2);
    double closing = 0;
    for (const RollSeam& s : l.seams) closing += s.closing() ? s.length : 0;
    QCOMPARE(closing, 5.0);
    // A disk has none.
    for (const RollSeam& s : planRollLayout(roundPart(10), {9.0}).seams) QVERIFY(!s.closing());
  }

  void aWideNetIsCutAlongWiresIntoSheetsThatFit() {
    const ChebyshevNet net = roundPart(20);  // 80 across
    for (double W : {30.0, 25.0, 9.0}) {
      const RollLayout l = planRollLayout(net, {W, WireOrientation::Straight, 1.0});
      checkLayout(net, l);
      QVERIFY(!l.fitsWhole);
      QVERIFY(l.sheets.size() >= 3);
      QVERIFY(!l.seams.empty());
    }
  }

  void onTheBiasTheFootprintIsTurned45Degrees() {
    // A 10 × 10 square on the bias is 20ℓ/√2 ≈ 28.3 across: it fits a roll of 29, not of 28.
    const ChebyshevNet square = makePlanarRhombicNet(10, 10, 2.0, kPi / 2);
    RollLayout l = planRollLayout(square, {29.0, WireOrientation::Bias});
    checkLayout(square, l);
    QVERIFY(l.fitsWhole);
    l = planRollLayout(square, {28.0, WireOrientation::Bias});
    checkLayout(square, l);
    QVERIFY(!l.fitsWhole);
    const ChebyshevNet round = roundPart(15);
    checkLayout(round, planRollLayout(round, {20.0, WireOrientation::Bias, 0.5}));
  }

  // An L of 40 × 40 cells (arms 10 wide) fits a 40-wide roll whole, 40
  // long and mostly waste; cut along a wire line it lies in 30 of roll.
  void seamsForMaterialWhenAskedOnly() {
    ChebyshevNet l = makePlanarRhombicNet(40, 40, 1.0, kPi / 2);
    for (int c = 0; c < l.cellCount(); ++c)
      if (l.cell(c).i >= 10 && l.cell(c).j >= 10) l.setCellLive(c, false);
    RollSpec roll{40.0};
    const RollLayout whole = planRollLayout(l, roll);
    QVERIFY(whole.fitsWhole);
    QCOMPARE(whole.sheets.size(), size_t(1));
    QCOMPARE(whole.lengthUsed, 40.0);
    roll.splitToSave = true;
    const RollLayout cut = planRollLayout(l, roll);
    checkLayout(l, cut);
    QVERIFY(cut.fitsWhole);
    QVERIFY(cut.sheets.size() >= 2);
    QVERIFY2(cut.lengthUsed <= 30 + 1e-9, qPrintable(QString::number(cut.lengthUsed)));
    QVERIFY(cut.waste < whole.waste);
  }

  void impossibleRollsAreRefused() {
    const ChebyshevNet net = roundPart(5);
    WM_EXPECT_ERROR(planRollLayout(net, {1.0}), ErrorKind::Usage, "narrower than one cell");
    WM_EXPECT_ERROR(planRollLayout(net, {2.5, WireOrientation::Bias}), ErrorKind::Usage, "narrower than one cell", "bias");
    WM_EXPECT_ERROR(planRollLayout(net, {-3.0}), ErrorKind::Usage, "positive");
    WM_EXPECT_ERROR(planRollLayout(net, {10.0, WireOrientation::Straight, -1}), ErrorKind::Usage, "gap");
    WM_EXPECT_ERROR(planRollLayout(ChebyshevNet(1.0), {10.0}), ErrorKind::Usage, "no live cells");
  }
};

QTEST_APPLESS_MAIN(TestRollLayout)
#include "test_roll_layout.moc"
