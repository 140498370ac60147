// ChebyshevNet: the exact planar rhombic lattice is an oracle for edge
// lengths, shear and the wire/boundary bookkeeping of §4.2.2.

#include <map>

#include "core/chebyshev_net.h"
#include "test_support.h"

using namespace wm;

class TestChebyshevNet : public QObject {
  Q_OBJECT
 private slots:
  void planarRhombicLatticeIsExact() {
    const double alpha = 1.1, ell = 2.5;
    const ChebyshevNet net = makePlanarRhombicNet(5, 4, ell, alpha);
    QCOMPARE(net.vertexCount(), 6 * 5);
    QCOMPARE(net.cellCount(), 20);
    for (const WireEdge& e : net.wireEdges()) QVERIFY(std::abs(net.edgeLengthError(e)) < 1e-14);
    // Every corner has the same signed shear π/2 − α: the +i and +j wires meet at α.
    for (int c = 0; c < net.cellCount(); ++c)
      for (double g : net.cornerShear(c)) QVERIFY(std::abs(g - (kPi / 2 - alpha)) < 1e-12);
  }

  void shearSignFollowsTheWireAngle() {
    QVERIFY(makePlanarRhombicNet(1, 1, 1, kPi / 3).cornerShear(0)[0] > 0);      // wires closing in
    QVERIFY(makePlanarRhombicNet(1, 1, 1, 2 * kPi / 3).cornerShear(0)[0] < 0);  // opening up
    QVERIFY(std::abs(makePlanarRhombicNet(1, 1, 1, kPi / 2).cornerShear(0)[2]) < 1e-15);
  }

  void wiresAndBoundaryOfAFullGrid() {
    const int ni = 4, nj = 3;
    const ChebyshevNet net = makePlanarRhombicNet(ni, nj, 1, kPi / 2);
    QCOMPARE(static_cast<int>(net.wireEdges().size()), ni * (nj + 1) + nj * (ni + 1));
    QCOMPARE(static_cast<int>(net.boundaryEdges().size()), 2 * (ni + nj));
    QCOMPARE(static_cast<int>(net.boundaryVertices().size()), 2 * (ni + nj));
    int alongI = 0;
    for (const WireEdge& e : net.wireEdges()) alongI += e.direction == WireDirection::AlongI;
    QCOMPARE(alongI, ni * (nj + 1));
  }

  void cornersFollowTheDocumentedOrder() {
    const ChebyshevNet net = makePlanarRhombicNet(2, 2, 1, kPi / 2);
    const auto c = net.cellCorners(3);  // cell (1, 1)
    QCOMPARE(net.cell(3).i, 1);
    QCOMPARE(net.cell(3).j, 1);
    const int expect[4][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
    for (int k = 0; k < 4; ++k) {
      QCOMPARE(net.vertex(c[k]).i, expect[k][0]);
      QCOMPARE(net.vertex(c[k]).j, expect[k][1]);
    }
  }

  void neighboursFollowWires() {
    const ChebyshevNet net = makePlanarRhombicNet(2, 2, 1, kPi / 2);
    const auto nb = net.vertexNeighbours();
    QCOMPARE(nb[4].size(), size_t(4));  // the centre vertex (1, 1)
    QCOMPARE(nb[0].size(), size_t(2));  // a corner
    QCOMPARE(nb[1].size(), size_t(3));  // a boundary vertex
  }

  // §4.2.2 / Fig. 8 (2): cutting an interior cell removes no wire.
  void cuttingAnInteriorCellKeepsAllWires() {
    ChebyshevNet net = makePlanarRhombicNet(3, 3, 1, kPi / 2);
    const size_t before = net.wireEdges().size();
    net.setCellLive(4, false);  // the centre cell
    QCOMPARE(net.wireEdges().size(), before);
    QCOMPARE(net.boundaryEdges().size(), size_t(12 + 4));  // the hole's rim is boundary now
    QCOMPARE(net.liveCellCount(), 8);
  }

  // The vertices a net has are those of its live cells (the wires'); a
  // corner cut away leaves its outer vertex stored but outside them, and
  // the count says so.
  void theVerticesCountedAreThoseOfLiveCells() {
    ChebyshevNet net = makePlanarRhombicNet(3, 3, 1, kPi / 2);
    QCOMPARE(net.liveVertexCount(), 16);
    QCOMPARE(netVertexCountText(net), std::string("16 vertices"));
    net.setCellLive(4, false);  // the centre: its corners stay on live cells
    QCOMPARE(net.liveVertexCount(), 16);
    net.setCellLive(0, false);  // a corner cell: vertex (0, 0) is left alone
    QCOMPARE(net.liveVertexCount(), 15);
    QCOMPARE(net.vertexCount(), 16);
    QCOMPARE(netVertexCountText(net), std::string("15 vertices (and 1 outside any live cell)"));
  }

  // What cuts make of a net, counted as a surface: χ = V − E + F, and for
  // a disk net holes = pieces − χ (every piece is planar).
  void theShapeCountsPiecesLoopsAndHoles() {
    ChebyshevNet net = makePlanarRhombicNet(5, 5, 1, kPi / 2);
    NetShape s = netShape(net);
    QCOMPARE(s.pieces, 1);
    QCOMPARE(s.boundaryLoops, 1);
    QCOMPARE(s.eulerCharacteristic, 1);
    QCOMPARE(netShapeText(net), std::string("disk"));
    net.setCellLive(6, false);  // (1, 1) and (1, 3): two holes
    net.setCellLive(16, false);
    s = netShape(net);
    QCOMPARE(s.boundaryLoops, 3);
    QCOMPARE(s.eulerCharacteristic, -1);
    QCOMPARE(s.holes(), 2);
    QCOMPARE(netShapeText(net), std::string("disk with 2 holes"));
    for (int j = 0; j < 5; ++j) net.setCellLive(5 * j + 3, false);  // column 3: two pieces, the holes in one
    s = netShape(net);
    QCOMPARE(s.pieces, 2);
    QCOMPARE(s.boundaryLoops, 4);
    QCOMPARE(netShapeText(net), std::string("disk in 2 pieces, 2 holes"));
  }

  // Fig. 8 (1): cutting a corner cell removes two wires, an edge cell one.
  void cuttingBoundaryCellsRemovesTheirOuterWires() {
    ChebyshevNet net = makePlanarRhombicNet(3, 3, 1, kPi / 2);
    const size_t before = net.wireEdges().size();
    net.setCellLive(0, false);  // corner
    QCOMPARE(net.wireEdges().size(), before - 2);
    net.setCellLive(1, false);  // its neighbour on the boundary: one outer wire plus the shared one
    QCOMPARE(net.wireEdges().size(), before - 4);
  }

  void vertexMaskKnowsLiveCorners() {
    ChebyshevNet net = makePlanarRhombicNet(2, 1, 1, kPi / 2);
    net.setCellLive(0, false);
    const auto mask = net.liveVertexMask();
    QCOMPARE(std::count(mask.begin(), mask.end(), 1), 4L);
  }

  // §4.2.3: parametric coordinates are an attribute; overlapping cells may exist.
  void overlappingCellsAreAllowed() {
    ChebyshevNet net = makePlanarRhombicNet(1, 1, 1, kPi / 2);
    const int a = net.addVertex(Vec3(0, 0, 1), 0, 0), b = net.addVertex(Vec3(1, 0, 1), 1, 0);
    const int c = net.addVertex(Vec3(1, 1, 1), 1, 1), d = net.addVertex(Vec3(0, 1, 1), 0, 1);
    net.addCell({a, b, c, d}, 0, 0);
    QCOMPARE(net.cellCount(), 2);
    QCOMPARE(net.cell(0).i, net.cell(1).i);
    QCOMPARE(net.wireEdges().size(), size_t(8));
  }

  void badCellsAndParametersAreRejected() {
    ChebyshevNet net(1.0);
    net.addVertex(Vec3::Zero(), 0, 0);
    WM_EXPECT_ERROR(net.addCell({0, 0, 0, 0}, 0, 0), ErrorKind::Validation, "distinct");
    WM_EXPECT_ERROR(net.addCell({0, 1, 2, 3}, 0, 0), ErrorKind::Validation, "not a vertex");
    WM_EXPECT_ERROR(ChebyshevNet(-1.0), ErrorKind::Usage, "edge length");
    WM_EXPECT_ERROR(ChebyshevNet(1.0, NetTopology::Cylinder, {0, 0}), ErrorKind::Usage, "period");
    WM_EXPECT_ERROR(makePlanarRhombicNet(2, 2, 1, 0.0), ErrorKind::Usage, "angle");
  }

  void cylinderWrapsAroundI() {
    // A ring of P cells: vertex columns 0..P-1, the last cell reuses column 0.
    const int P = 6;
    ChebyshevNet net(1.0, NetTopology::Cylinder, {P, 0});
    std::vector<int> bottom, top;
    const double R = 0.5 / std::sin(kPi / P);  // chord between neighbours = 1
    for (int i = 0; i < P; ++i) {
      const double t = 2 * kPi * i / P;
      bottom.push_back(net.addVertex(Vec3(R * std::cos(t), R * std::sin(t), 0), i, 0));
      top.push_back(net.addVertex(Vec3(R * std::cos(t), R * std::sin(t), 1), i, 1));
    }
    for (int i = 0; i < P; ++i)
      net.addCell({bottom[i], bottom[(i + 1) % P], top[(i + 1) % P], top[i]}, i, 0);
    QCOMPARE(net.wireEdges().size(), size_t(3 * P));
    QCOMPARE(net.boundaryEdges().size(), size_t(2 * P));  // two rims, no seam
    for (const WireEdge& e : net.wireEdges()) QVERIFY(std::abs(net.edgeLengthError(e)) < 1e-12);
    for (int c = 0; c < P; ++c)
      for (double g : net.cornerShear(c)) QVERIFY(std::abs(g) < 1e-12);
    // A band around: χ = 0, two rims. Cut once, it is a strip with one.
    QCOMPARE(netShape(net).eulerCharacteristic, 0);
    QCOMPARE(netShape(net).boundaryLoops, 2);
    QCOMPARE(netShapeText(net), std::string("cylinder"));
    net.setCellLive(0, false);
    QCOMPARE(netShape(net).eulerCharacteristic, 1);
    QCOMPARE(netShape(net).wrappingPieces, 0);
    QCOMPARE(netShapeText(net), std::string("cylinder cut open (a disk)"));
  }

  // χ and the rims cannot tell a band with a hole from a strip with two
  // (an annulus is a disk with a hole): whether a piece goes round the
  // cylinder is found by walking it, and the text says which it is.
  void aCylindersPiecesAreToldByWhetherTheyGoRoundIt() {
    auto tube = [](std::initializer_list<std::pair<int, int>> cut) {
      ChebyshevNet net = test::squareCylinder(12, 5);
      for (int c = 0; c < net.cellCount(); ++c)
        for (const auto& [i, j] : cut)
          if ((i < 0 || net.cell(c).i == i) && net.cell(c).j == j) net.setCellLive(c, false);
      return net;
    };
    QCOMPARE(netShapeText(tube({})), std::string("cylinder"));
    QCOMPARE(netShape(tube({})).wrappingPieces, 1);
    const ChebyshevNet holed = tube({{4, 2}});
    QCOMPARE(netShape(holed).boundaryLoops, 3);
    QCOMPARE(netShape(holed).holes(), 1);
    QCOMPARE(netShapeText(holed), std::string("cylinder with 1 hole"));
    // A column cut all the way up and one more cell: a strip with a hole, three rims too.
    ChebyshevNet strip = test::squareCylinder(12, 5);
    for (int c = 0; c < strip.cellCount(); ++c)
      if (strip.cell(c).i == 11 || (strip.cell(c).i == 4 && strip.cell(c).j == 2)) strip.setCellLive(c, false);
    QCOMPARE(netShape(strip).boundaryLoops, 2);
    QCOMPARE(netShapeText(strip), std::string("cylinder cut open (a disk with 1 hole)"));
    // Row 2 cut all round: two bands, each round the cylinder.
    const ChebyshevNet bands = tube({{-1, 2}});
    QCOMPARE(netShape(bands).pieces, 2);
    QCOMPARE(netShape(bands).wrappingPieces, 2);
    QCOMPARE(netShapeText(bands), std::string("cylinder in 2 pieces (2 round it)"));
    // The seam itself is where the walk carries the offset: a zig-zag net's period (n, n) too.
    ChebyshevNet diagonal(1.0, NetTopology::Cylinder, {4, 4});
    std::map<std::pair<int, int>, int> id;
    auto vertex = [&](int i, int j) {
      const auto c = diagonal.canonicalParams(i, j);
      auto [it, made] = id.try_emplace({c[0], c[1]}, -1);
      if (made) it->second = diagonal.addVertex(Vec3(c[0], c[1], 0), c[0], c[1]);
      return it->second;
    };
    for (int i = 0; i < 4; ++i)  // a band of cells along the diagonal, (i, i) and (i + 1, i)
      for (int s = 0; s < 2; ++s) {
        const int ci = i + s, cj = i;
        diagonal.addCell({vertex(ci, cj), vertex(ci + 1, cj), vertex(ci + 1, cj + 1), vertex(ci, cj + 1)}, ci, cj);
      }
    QCOMPARE(netShape(diagonal).wrappingPieces, 1);
    QCOMPARE(netShapeText(diagonal), std::string("cylinder"));
  }

  void canonicalParamsReduceModuloThePeriod() {
    const ChebyshevNet ring(1.0, NetTopology::Cylinder, {6, 0});
    QVERIFY((ring.canonicalParams(7, 3) == std::array<int, 2>{1, 3}));
    QVERIFY((ring.canonicalParams(-1, 3) == std::array<int, 2>{5, 3}));
    const ChebyshevNet zigzag(1.0, NetTopology::Cylinder, {5, 5});
    QVERIFY((zigzag.canonicalParams(6, 2) == std::array<int, 2>{1, -3}));
    QVERIFY((zigzag.canonicalParams(1, -3) == std::array<int, 2>{1, -3}));
    const ChebyshevNet disk(1.0);
    QVERIFY((disk.canonicalParams(-7, 9) == std::array<int, 2>{-7, 9}));
  }

  void equalityIsExact() {
    ChebyshevNet a = makePlanarRhombicNet(2, 2, 1, 1.0), b = a;
    QVERIFY(a == b);
    b.setPosition(0, b.position(0) + Vec3(1e-15, 0, 0));
    QVERIFY(a != b);
  }
};

QTEST_GUILESS_MAIN(TestChebyshevNet)
#include "test_chebyshev_net.moc"
