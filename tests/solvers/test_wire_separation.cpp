// Wires apart (§4.2.4 Fig. 15): cells that share no vertex are pushed back to
// the clearance δ on the side they came from — whether a vertex or an edge
// leads through the other sheet — and overlaps the start already had are
// left alone until they have come apart.

#include "spatial/self_intersections.h"
#include "solver_fixtures.h"
#include "solvers/admm/wire_separation.h"
#include "test_support.h"

using namespace wm;
using namespace wm::test;

namespace {

std::vector<Vec3> positionsOf(const ChebyshevNet& net) {
  std::vector<Vec3> x;
  for (const NetVertex& v : net.vertices()) x.push_back(v.position);
  return x;
}

// A 2 × 2 sheet at height z over a 6 × 6 one on z = 0 (the lower sheet's
// 49 vertices first), and its positions.
struct SheetOverSheet {
  ChebyshevNet net;
  std::vector<int> top;
  std::vector<Vec3> start;
};
SheetOverSheet sheetOverSheet(double z) {
  SheetOverSheet s{makePlanarRhombicNet(6, 6, 1.0, kPi / 2), {}, {}};
  s.top = addSquareSheet(s.net, 2, 1.0, 2.3, 2.4, z);
  s.start = positionsOf(s.net);
  return s;
}

}  // namespace

class TestWireSeparation : public QObject {
  Q_OBJECT
 private slots:
  // A sheet that swings through another in one step (one side 0.7ℓ down,
  // more than the contact radius) comes back to its side, δ clear, and the
  // two no longer cross. The swept boxes find the pairs that were far apart
  // before and are far apart after.
  void aSheetThatJumpedThroughComesBackToItsSide() {
    ChebyshevNet net = makePlanarRhombicNet(6, 6, 1.0, kPi / 2);  // z = 0, [0, 6]²
    const int lowerCells = net.cellCount();
    const std::vector<int> top = addSquareSheet(net, 2, 1.0, 2.3, 2.4, 0.5);
    const std::vector<Vec3> before = positionsOf(net);
    std::vector<Vec3> x = before;
    for (int v : top)
      if (x[v].x() < 3) x[v].z() = -0.2;
    QVERIFY(!findSelfIntersections(net, x).empty());

    const double delta = 0.1;
    WireSeparation separation(net, std::vector<char>(net.vertexCount(), 1), delta, before);
    const SeparationReport r = separation.enforce(x, before);
    QVERIFY(r.pushed > 0);
    QVERIFY(findSelfIntersections(net, x).empty());
    // Over the lower sheet, the upper one is δ above it (the lower one gave
    // way by its share: heights are relative).
    for (int v : top) {
      const double h = heightOverLowerSheet(net, x, v, lowerCells);
      QVERIFY2(h > 0.9 * delta, qPrintable(QString("vertex %1: %2").arg(v).arg(h)));
    }
  }

  // Two single cells whose edges cross with no vertex of either over the
  // other within δ: a vertical cell slides into a horizontal one edge first.
  // Only the edge–edge contact sees it.
  void anEdgeFirstCrossingIsStoppedAtTheEdges() {
    ChebyshevNet net(1.0);
    const int a0 = net.addVertex(Vec3(0, 0, 0), 0, 0), a1 = net.addVertex(Vec3(1, 0, 0), 1, 0);
    const int a2 = net.addVertex(Vec3(1, 1, 0), 1, 1), a3 = net.addVertex(Vec3(0, 1, 0), 0, 1);
    net.addCell({a0, a1, a2, a3}, 0, 0);
    // In the plane x = 0.5, y ∈ [1.2, 2.2], z ∈ [−0.5, 0.5]: beside the first cell.
    const int b0 = net.addVertex(Vec3(0.5, 1.2, -0.5), 10, 10), b1 = net.addVertex(Vec3(0.5, 2.2, -0.5), 11, 10);
    const int b2 = net.addVertex(Vec3(0.5, 2.2, 0.5), 11, 11), b3 = net.addVertex(Vec3(0.5, 1.2, 0.5), 10, 11);
    net.addCell({b0, b1, b2, b3}, 10, 10);
    const std::vector<Vec3> before = positionsOf(net);
    std::vector<Vec3> x = before;
    for (int v : {b0, b1, b2, b3}) x[v].y() -= 0.6;  // its leading edge to y = 0.6, inside the first cell
    QCOMPARE(findSelfIntersections(net, x).size(), size_t(1));

    const double delta = 0.1;
    WireSeparation separation(net, std::vector<char>(net.vertexCount(), 1), delta, before);
    separation.enforce(x, before);
    QVERIFY(findSelfIntersections(net, x).empty());
    // The leading edge (b0, b3) stays beyond the first cell's far edge (y = 1).
    QVERIFY2(x[b0].y() - x[a2].y() >= 0.99 * delta, qPrintable(QString::number(x[b0].y() - x[a2].y())));
  }

  // Pinned vertices (inverse mass 0) never move: the free sheet takes the
  // whole correction.
  void pinnedVerticesStayPut() {
    ChebyshevNet net = makePlanarRhombicNet(4, 4, 1.0, kPi / 2);
    const int lower = net.vertexCount();
    const std::vector<int> top = addSquareSheet(net, 1, 1.0, 1.4, 1.3, 0.4);
    std::vector<char> movable(net.vertexCount(), 0);
    for (int v : top) movable[v] = 1;
    const std::vector<Vec3> before = positionsOf(net);
    std::vector<Vec3> x = before;
    for (int v : top) x[v].z() = 0.02;
    WireSeparation separation(net, movable, 0.1, before);
    separation.enforce(x, before);
    for (int v = 0; v < lower; ++v) QVERIFY(x[v] == before[v]);
    for (int v : top) QVERIFY2(x[v].z() >= 0.1 - 1e-12, qPrintable(QString::number(x[v].z())));
  }

  // Sheets that overlap at the start (closer than δ: a Cauchy net's quadrants
  // meeting round a closed guide) have no side to keep: they may slide
  // through each other, even after coming apart. A cell away from the
  // overlap is still held on its side.
  void anOverlapTheStartHadIsLeftAloneButOnlyThere() {
    ChebyshevNet net = makePlanarRhombicNet(8, 4, 1.0, kPi / 2);  // z = 0, [0, 8] × [0, 4]
    const int lowerCells = net.cellCount();
    const std::vector<int> overlap = addSquareSheet(net, 1, 1.0, 1.4, 1.3, 0.03);
    const std::vector<int> apart = addSquareSheet(net, 1, 1.0, 5.4, 1.3, 0.5);
    const std::vector<Vec3> start = positionsOf(net);
    WireSeparation separation(net, std::vector<char>(net.vertexCount(), 1), 0.1, start);
    QVERIFY(separation.overlappedAtStart(net.cellCount() - 2));
    QVERIFY(!separation.overlappedAtStart(net.cellCount() - 1));
    std::vector<Vec3> x = start;
    for (int v : overlap) x[v].z() = -0.03;  // through the lower sheet
    SeparationReport r = separation.enforce(x, start);
    QCOMPARE(r.pushed, 0);
    for (int v : overlap) QCOMPARE(x[v].z(), -0.03);

    std::vector<Vec3> previous = x;  // apart by 0.25 below the lower sheet …
    for (int v : overlap) x[v].z() = previous[v].z() = -0.25;
    separation.enforce(x, previous);
    previous = x;
    for (int v : overlap) x[v].z() = 0.2;  // … and back up through it: still the design's overlap
    for (int v : apart) x[v].z() = -0.2;   // the other cell through the lower sheet: pushed back
    r = separation.enforce(x, previous);
    QVERIFY(r.pushed > 0);
    for (int v : overlap) QCOMPARE(x[v].z(), 0.2);
    for (int v : apart) {
      const double h = heightOverLowerSheet(net, x, v, lowerCells);
      QVERIFY2(h > 0.09, qPrintable(QString("vertex %1: %2").arg(v).arg(h)));
    }
  }

  // Contacts switched on after some iterations without them: a crossing the
  // iterate made meanwhile is no side to keep, so a sheet that went through
  // may come back out. (The solver's usual first call, at the very start,
  // has no such crossing and skips looking for one.)
  void aCrossingMadeBeforeTheContactsStartedMayComeApart() {
    ChebyshevNet net = makePlanarRhombicNet(6, 6, 1.0, kPi / 2);
    const std::vector<int> top = addSquareSheet(net, 2, 1.0, 2.3, 2.4, 0.5);
    const std::vector<Vec3> start = positionsOf(net);
    WireSeparation separation(net, std::vector<char>(net.vertexCount(), 1), 0.1, start);
    std::vector<Vec3> previous = start;  // half the sheet through the lower one
    for (int v : top)
      if (previous[v].x() < 3) previous[v].z() = -0.2;
    QVERIFY(!findSelfIntersections(net, previous).empty());
    std::vector<Vec3> x = start;
    for (int v : top) x[v].z() = 0.3;  // all of it back above
    const std::vector<Vec3> given = x;
    const SeparationReport r = separation.enforce(x, previous);
    QCOMPARE(r.pushed, 0);
    QVERIFY(x == given);
    QVERIFY(findSelfIntersections(net, x).empty());
  }

  // The clearance as constraint rows, for the KKT residual of a result: a
  // sheet brought down to 1.02δ over another gives rows h = δ − d whose
  // values are the gaps and whose gradients are those of the distance
  // (central differences of the rows made again at moved positions), for
  // vertex–triangle and edge–edge contacts alike. Farther than the reach,
  // none.
  void theClearanceRowsAreTheGapsAndTheirGradients() {
    const SheetOverSheet s = sheetOverSheet(0.5);
    const std::vector<int>& top = s.top;
    const std::vector<Vec3>& start = s.start;
    const WireSeparation separation(s.net, std::vector<char>(s.net.vertexCount(), 1), 0.1, start);
    std::vector<Vec3> x = start;
    // Tilted and turned a little, so wires cross over wires (edge–edge) and
    // vertices over faces; its lowest point 0.102 above the lower sheet.
    const double turn = 0.35;
    for (int v : top) {
      const Vec3 rel = start[v] - Vec3(3.3, 3.4, 0.5);
      x[v] = Vec3(3.3 + std::cos(turn) * rel.x() - std::sin(turn) * rel.y(), 3.4 + std::sin(turn) * rel.x() + std::cos(turn) * rel.y(),
                  0.102 + 0.004 * (start[v].x() - 2.3));
    }
    const std::vector<ConstraintRow> rows = separation.contactRows(x, 0.12);
    QVERIFY(!rows.empty());
    bool sawEdgeEdge = false;
    const double h = 1e-6;
    for (const ConstraintRow& r : rows) {
      QCOMPARE(r.count, 4);
      QVERIFY2(r.value <= 0.1 - 0.102 + 1e-12 && r.value >= 0.1 - 0.12, qPrintable(QString::number(r.value)));
      const bool bothSheets = (r.vertex[0] >= 49) != (r.vertex[3] >= 49);
      QVERIFY(bothSheets);
      sawEdgeEdge = sawEdgeEdge || (r.vertex[0] >= 49) == (r.vertex[1] >= 49);
      for (int a = 0; a < 4; ++a)
        for (int d = 0; d < 3; ++d) {
          double value[2] = {0, 0};
          for (int side = 0; side < 2; ++side) {
            std::vector<Vec3> moved = x;
            moved[r.vertex[a]][d] += side == 0 ? h : -h;
            for (const ConstraintRow& m : separation.contactRows(moved, 0.12))
              if (m.vertex == r.vertex) value[side] = m.value;
          }
          const double numeric = (value[0] - value[1]) / (2 * h);
          QVERIFY2(std::abs(numeric - r.grad[a][d]) < 1e-6,
                   qPrintable(QString("row (%1 %2 %3 %4), vertex %5, axis %6: %7 against %8")
                                  .arg(r.vertex[0]).arg(r.vertex[1]).arg(r.vertex[2]).arg(r.vertex[3]).arg(a).arg(d)
                                  .arg(r.grad[a][d]).arg(numeric)));
        }
    }
    QVERIFY(sawEdgeEdge);
    for (int v : top) x[v].z() += 0.1;
    QVERIFY(separation.contactRows(x, 0.12).empty());
  }

  // Sheets that overlapped at the start slide over each other: their
  // contacts are no constraints, so they give no rows.
  void theStartsOverlapsGiveNoClearanceRows() {
    const SheetOverSheet s = sheetOverSheet(0.05);
    const std::vector<char> movable(s.net.vertexCount(), 1);
    std::vector<Vec3> x = s.start;
    for (int v : s.top) x[v].z() = 0.101;
    QVERIFY(WireSeparation(s.net, movable, 0.1, s.start).contactRows(x, 0.105).empty());
    std::vector<Vec3> apartAtStart = s.start;
    for (int v : s.top) apartAtStart[v].z() = 0.5;
    QVERIFY(!WireSeparation(s.net, movable, 0.1, apartAtStart).contactRows(x, 0.105).empty());
  }

  void aClearanceThatIsNotALengthIsRefused() {
    const ChebyshevNet net = makePlanarRhombicNet(2, 2, 1.0, kPi / 2);
    const std::vector<Vec3> x = positionsOf(net);
    for (double bad : {0.0, -1.0, std::nan("")})
      test::expectError([&] { WireSeparation(net, std::vector<char>(net.vertexCount(), 1), bad, x); }, ErrorKind::Usage, {"clearance"});
  }
};

QTEST_GUILESS_MAIN(TestWireSeparation)
#include "test_wire_separation.moc"
