// Selection for the Phase II tools: rectangles, toggling, and picking a cell
// or a boundary edge along a view ray (what a click in the 3D view sends).

#include "design/net_edits.h"
#include "design/net_selection.h"
#include "test_support.h"

using namespace wm;

class TestNetSelection : public QObject {
  Q_OBJECT
 private slots:
  void rectanglesToggleAndBounds() {
    NetSelection s = NetSelection::rectangle(2, 1, 0, 3);  // corners in any order
    QCOMPARE(s.cells.size(), size_t(4));
    QVERIFY(s.cells.count({0, 1}) && s.cells.count({1, 2}) && !s.cells.count({2, 1}));
    s.toggle({1, 2});
    QCOMPARE(s.cells.size(), size_t(3));
    s.toggle({5, -4});  // an L-shaped, non-rectangular selection
    QCOMPARE(s.cells.size(), size_t(4));
    const auto b = s.bounds();
    QVERIFY(b && (*b == std::array<int, 4>{0, -4, 6, 3}));
    QVERIFY(!NetSelection{}.bounds());
    QVERIFY(NetSelection{}.empty());
    // Picked cells by index: kept while the net has them.
    const ChebyshevNet net = makePlanarRhombicNet(2, 2, 1.0, kPi / 2);  // cells 0…3
    NetSelection picked;
    picked.toggleId(1);
    picked.toggleId(9);
    QVERIFY(!picked.empty() && picked.contains(net, 1) && !picked.contains(net, 0));
    QVERIFY((picked.restrictedTo(net).cellIds == std::set<int>{1}));
    picked.toggleId(1);
    QVERIFY((picked.cellIds == std::set<int>{9}));
    const NetSelection bySlot = NetSelection::rectangle(1, 1, 2, 2);
    QVERIFY(bySlot.contains(net, 3) && !bySlot.contains(net, 2));
    // On a cylinder a cell drawn at (i + period, j) is the slot (i, j).
    ChebyshevNet ring(1.0, NetTopology::Cylinder, {2, 0});
    const int r0 = ring.addVertex(Vec3(0, 0, 0), 2, 0), r1 = ring.addVertex(Vec3(1, 0, 0), 3, 0),
              r2 = ring.addVertex(Vec3(1, 1, 0), 3, 1), r3 = ring.addVertex(Vec3(0, 1, 0), 2, 1);
    ring.addCell({r0, r1, r2, r3}, 2, 0);
    QVERIFY(NetSelection::rectangle(0, 0, 1, 1).contains(ring, 0));
  }

  // Growing a pick into a region follows the wires: corner neighbours, ring
  // by ring, and not the other side of an overlap that shares no vertex.
  void aPickGrowsIntoARegionAlongTheNet() {
    ChebyshevNet net = makePlanarRhombicNet(5, 5, 1.0, kPi / 2);  // cell (i, j) has index 5j + i
    const int a = net.addVertex(Vec3(2, 2, 3), 2, 2), b = net.addVertex(Vec3(3, 2, 3), 3, 2),
              c = net.addVertex(Vec3(3, 3, 3), 3, 3), d = net.addVertex(Vec3(2, 3, 3), 2, 3);
    const int above = net.addCell({a, b, c, d}, 2, 2);  // overlaps the centre cell, 3 above it
    NetSelection s;
    s.cellIds = {5 * 2 + 2};
    const NetSelection one = s.grown(net);
    QCOMPARE(one.cellIds.size(), size_t(9));  // the centre and its 8 corner neighbours
    QVERIFY(!one.cellIds.count(above));
    QCOMPARE(s.grown(net, 2).cellIds.size(), size_t(25));
    QCOMPARE(s.grown(net, 7).cellIds.size(), size_t(25));  // it stops at the net's edge
    net.setCellLive(5 * 2 + 3, false);                       // a cut cell is not grown into
    QCOMPARE(s.grown(net).cellIds.size(), size_t(8));
  }

  // §4.2.3: either side of every overlap, and cutting it leaves one cell a slot.
  void eitherSideOfTheOverlapsCanBeSelected() {
    ChebyshevNet net = makePlanarRhombicNet(3, 1, 1.0, kPi / 2);  // cells 0, 1, 2 at (0..2, 0)
    for (int k = 0; k < 2; ++k) {  // two newer layers over cell (1, 0)
      const double z = 1.0 + k;
      const int a = net.addVertex(Vec3(1, 0, z), 1, 0), b = net.addVertex(Vec3(2, 0, z), 2, 0),
                c = net.addVertex(Vec3(2, 1, z), 2, 1), d = net.addVertex(Vec3(1, 1, z), 1, 1);
      net.addCell({a, b, c, d}, 1, 0);  // cells 3, 4
    }
    QVERIFY((overlapSide(net, true).cellIds == std::set<int>{3, 4}));
    QVERIFY((overlapSide(net, false).cellIds == std::set<int>{1, 3}));
    ChebyshevNet cut = net;
    cutCellsById(cut, {3, 4});
    QVERIFY(overlappingCells(cut).empty() && cut.cell(1).live);
    QVERIFY(overlapSide(makePlanarRhombicNet(2, 2, 1.0, kPi / 2), true).empty());
  }

  // The ray meets the cell under it, the nearer of two stacked cells (a
  // parametric overlap seen from either side), and nothing beside the net.
  void aRayPicksTheFirstLiveCellItMeets() {
    ChebyshevNet net = makePlanarRhombicNet(3, 2, 1.0, kPi / 2);
    const Vec3 down(0, 0, -1);
    auto picked = pickCell(net, Vec3(1.5, 0.5, 10), down);
    QVERIFY(picked);
    QCOMPARE(net.cell(*picked).i, 1);
    QCOMPARE(net.cell(*picked).j, 0);
    QVERIFY(!pickCell(net, Vec3(4.5, 0.5, 10), down));
    QVERIFY(!pickCell(net, Vec3(1.5, 0.5, 10), -down));  // behind the ray's origin
    // A second layer one unit above cell (1, 0), with the same coordinates.
    const int a = net.addVertex(Vec3(1, 0, 1), 1, 0), b = net.addVertex(Vec3(2, 0, 1), 2, 0),
              c = net.addVertex(Vec3(2, 1, 1), 2, 1), d = net.addVertex(Vec3(1, 1, 1), 1, 1);
    const int upper = net.addCell({a, b, c, d}, 1, 0);
    QCOMPARE(*pickCell(net, Vec3(1.5, 0.5, 10), down), upper);
    QVERIFY(*pickCell(net, Vec3(1.5, 0.5, -10), -down) != upper);
    net.setCellLive(upper, false);  // deleted cells are not picked
    QVERIFY(*pickCell(net, Vec3(1.5, 0.5, 10), down) != upper);
  }

  void aRayNearABoundaryWirePicksThatEdge() {
    const ChebyshevNet net = makePlanarRhombicNet(3, 2, 1.0, kPi / 2);
    // Just outside the top wire between (1, 2) and (2, 2), looking down.
    const auto top = pickBoundaryEdge(net, Vec3(1.4, 2.05, 10), Vec3(0, 0, -1), 0.1);
    QVERIFY(top);
    QVERIFY((*top == ParamEdge{WireDirection::AlongI, 1, 2}));
    QVERIFY((top->end() == std::array<int, 2>{2, 2}));
    const auto side = pickBoundaryEdge(net, Vec3(3.02, 0.3, 10), Vec3(0, 0, -1), 0.1);
    QVERIFY(side && (*side == ParamEdge{WireDirection::AlongJ, 3, 0}));
    // An interior wire is not a boundary edge; far from the boundary: nothing.
    QVERIFY(!pickBoundaryEdge(net, Vec3(1.5, 1.0, 10), Vec3(0, 0, -1), 0.1));
    // A ray seen edge-on, along the wire's own line, still finds it.
    QVERIFY(pickBoundaryEdge(net, Vec3(-5, 2.0, 0), Vec3(1, 0, 0), 0.1));
  }
};

QTEST_APPLESS_MAIN(TestNetSelection)
#include "test_net_selection.moc"
