// The coarse level of a net (the coarse-to-fine start of the optimizer):
// every other vertex in both directions, a cell per 2 × 2 block of live
// cells, ℓ → 2ℓ — the inverse of §4.2.5's subdivision — and positions
// carried back that reproduce what the coarse level did: a rigid motion
// everywhere, a field linear in (i, j) exactly wherever blocks cover, and a
// start that was no net comes back with the coarse net's edges.

#include <set>

#include <Eigen/Geometry>

#include "core/chebyshev_net.h"
#include "solver_fixtures.h"
#include "design/net_edits.h"
#include "solvers/problem/net_coarsening.h"
#include "test_support.h"

using namespace wm;

using wm::test::positions;

class TestNetCoarsening : public QObject {
  Q_OBJECT

 private slots:
  void everyOtherVertexOfAnExactLatticeIsAnExactLatticeOfTwiceTheEdge() {
    // 8 × 6 cells at 70°: 4 × 3 blocks; the coarse net is again a planar
    // rhombic net at 70°, its edges exactly 2ℓ.
    const double ell = 0.3, alpha = 70 * kPi / 180;
    const ChebyshevNet fine = makePlanarRhombicNet(8, 6, ell, alpha);
    const auto coarse = coarsenNet(fine, 1);
    QVERIFY(coarse.has_value());
    QCOMPARE(coarse->net.cellCount(), 12);
    QCOMPARE(coarse->net.vertexCount(), 5 * 4);
    QCOMPARE(coarse->net.edgeLength(), 2 * ell);
    for (const WireEdge& e : coarse->net.wireEdges()) QVERIFY(std::abs(coarse->net.edgeLengthError(e)) < 1e-12);
    for (int c = 0; c < coarse->net.cellCount(); ++c)
      for (double g : coarse->net.cornerShear(c)) QVERIFY(std::abs(g - (kPi / 2 - alpha)) < 1e-12);
    // Each coarse vertex is the fine vertex at twice its coordinates.
    for (int c = 0; c < coarse->net.vertexCount(); ++c) {
      const NetVertex& f = fine.vertex(coarse->fineOf[c]);
      QCOMPARE(f.i, 2 * coarse->net.vertex(c).i + coarse->parity[0]);
      QCOMPARE(f.j, 2 * coarse->net.vertex(c).j + coarse->parity[1]);
      QCOMPARE(f.position, coarse->net.vertex(c).position);
    }
  }

  void subdividingTheCoarseNetGivesTheFineTopologyBack() {
    // §4.2.5: subdivision quadrisects every cell; of an even lattice it is
    // the inverse, cell slots and all.
    const ChebyshevNet fine = makePlanarRhombicNet(6, 4, 1.0, kPi / 2);
    const auto coarse = coarsenNet(fine, 1);
    QVERIFY(coarse.has_value());
    const ChebyshevNet again = subdivideNet(coarse->net);
    std::set<std::pair<int, int>> slotsFine, slotsAgain;
    for (const NetCell& c : fine.cells()) slotsFine.insert({c.i, c.j});
    for (const NetCell& c : again.cells()) slotsAgain.insert({c.i - coarse->parity[0], c.j - coarse->parity[1]});
    QCOMPARE(slotsAgain, slotsFine);
    for (const WireEdge& e : again.wireEdges()) QVERIFY(std::abs(again.edgeLengthError(e)) < 1e-12);
  }

  void theParityKeepsTheMostBlocks() {
    // 7 × 5 cells: with parity (0, 0) 3 × 2 blocks; cutting the cells of the
    // first column leaves 6 × 5, whose blocks start at odd i.
    ChebyshevNet fine = makePlanarRhombicNet(7, 5, 1.0, kPi / 2);
    for (int c = 0; c < fine.cellCount(); ++c)
      if (fine.cell(c).i == 0) fine.setCellLive(c, false);
    const auto coarse = coarsenNet(fine, 1);
    QVERIFY(coarse.has_value());
    QCOMPARE(coarse->parity[0], 1);
    QCOMPARE(coarse->net.cellCount(), 3 * 2);
  }

  void overlapsCylindersAndTinyNetsHaveNoCoarseLevel() {
    QVERIFY(!coarsenNet(makePlanarRhombicNet(8, 8, 1.0, kPi / 2), 17).has_value());  // 16 blocks
    QVERIFY(coarsenNet(makePlanarRhombicNet(8, 8, 1.0, kPi / 2), 16).has_value());
    // A parametric overlap (§4.2.3): a second sheet at the same (i, j).
    ChebyshevNet overlap = makePlanarRhombicNet(4, 4, 1.0, kPi / 2);
    std::array<int, 4> v{};
    const int ij[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int k = 0; k < 4; ++k) v[k] = overlap.addVertex(Vec3(ij[k][0], ij[k][1], 1.0), ij[k][0], ij[k][1]);
    overlap.addCell(v, 0, 0);
    QVERIFY(!coarsenNet(overlap, 1).has_value());
    // A cylinder with the cells of an 8 × 8 lattice (16 blocks as a disk):
    // around an odd period "every other vertex" would not close, so none.
    const ChebyshevNet lattice = makePlanarRhombicNet(8, 8, 1.0, kPi / 2);
    ChebyshevNet cylinder(1.0, NetTopology::Cylinder, {8, 0});
    for (const NetVertex& v : lattice.vertices()) cylinder.addVertex(v.position, v.i, v.j);
    for (const NetCell& c : lattice.cells()) cylinder.addCell(c.v, c.i, c.j);
    QVERIFY(coarsenNet(lattice, 1).has_value());
    QVERIFY(!coarsenNet(cylinder, 1).has_value());
  }

  void aTranslationComesBackEverywhereAndALinearFieldWhereBlocksCover() {
    // 7 × 5 cells: the last column of vertices (i = 7) and row (j = 5) lie
    // beyond the blocks and are filled from the moved wires.
    const ChebyshevNet fine = makePlanarRhombicNet(7, 5, 1.0, 80 * kPi / 180);
    const auto coarse = coarsenNet(fine, 1);
    QVERIFY(coarse.has_value());
    const std::vector<Vec3> x0 = positions(fine), c0 = positions(coarse->net);
    const Vec3 shift(0.25, -1.5, 3.0);
    std::vector<Vec3> c1 = c0;
    for (Vec3& p : c1) p += shift;
    const std::vector<Vec3> moved = prolongPositions(*coarse, x0, c1);
    for (size_t v = 0; v < x0.size(); ++v) QVERIFY((moved[v] - x0[v] - shift).norm() < 1e-12);

    // A rigid motion of the coarse net moves the fine one rigidly, the
    // strips too: they continue the moved wires (x_f = 2x_g − x_h), they do
    // not copy a neighbour's displacement.
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    for (size_t c = 0; c < c0.size(); ++c) c1[c] = turn * c0[c] + shift;
    const std::vector<Vec3> rigid = prolongPositions(*coarse, x0, c1);
    for (size_t v = 0; v < x0.size(); ++v) QVERIFY((rigid[v] - (turn * x0[v] + shift)).norm() < 1e-12);

    // Displacement d(i, j) = (i, 2j, i − j)·0.01: bilinear interpolation is
    // exact for it inside the covered range 0 ≤ i ≤ 6, 0 ≤ j ≤ 4.
    auto field = [](int i, int j) -> Vec3 { return Vec3(i, 2.0 * j, i - j) * 0.01; };  // a Vec3, not an expression of a temporary
    for (int c = 0; c < coarse->net.vertexCount(); ++c) {
      const NetVertex& f = fine.vertex(coarse->fineOf[c]);
      c1[c] = c0[c] + field(f.i, f.j);
    }
    const std::vector<Vec3> linear = prolongPositions(*coarse, x0, c1);
    int covered = 0;
    for (size_t v = 0; v < x0.size(); ++v) {
      const NetVertex& f = fine.vertex(static_cast<int>(v));
      if (f.i > 6 || f.j > 4) continue;
      ++covered;
      QVERIFY((linear[v] - x0[v] - field(f.i, f.j)).norm() < 1e-12);
    }
    QCOMPARE(covered, 7 * 5);
  }

  void keptVerticesStayWhereTheyAre() {
    const ChebyshevNet fine = makePlanarRhombicNet(6, 6, 1.0, kPi / 2);
    const auto coarse = coarsenNet(fine, 1);
    QVERIFY(coarse.has_value());
    const std::vector<Vec3> x0 = positions(fine), c0 = positions(coarse->net);
    std::vector<Vec3> c1 = c0;
    for (Vec3& p : c1) p.z() += 1;
    std::vector<char> keep(x0.size(), 0);
    keep[0] = keep[9] = 1;
    const std::vector<Vec3> moved = prolongPositions(*coarse, x0, c1, keep);
    for (size_t v = 0; v < x0.size(); ++v) QCOMPARE(moved[v].z() - x0[v].z(), keep[v] ? 0.0 : 1.0);
  }

  void aStartFarFromANetComesBackWithTheCoarseNetsEdges() {
    // The fine start: a planar square lattice of 7 × 7 cells with every
    // vertex displaced at random by up to 0.4ℓ (edge errors up to 80%).
    // The coarse result: the exact square lattice of edge 2ℓ. Carried back,
    // every fine edge is ℓ again (interpolated inside the blocks, the wires
    // continued in the strip i = 7, j = 7 beside them), not the start's.
    ChebyshevNet fine = makePlanarRhombicNet(7, 7, 1.0, kPi / 2);
    std::vector<Vec3> x0 = positions(fine);
    unsigned seed = 7;
    auto noise = [&] {
      seed = seed * 1103515245u + 12345u;
      return ((seed >> 8) % 1000) / 1000.0 * 0.8 - 0.4;
    };
    for (Vec3& p : x0) p += Vec3(noise(), noise(), 0);
    const auto coarse = coarsenNet(fine, 1);
    QVERIFY(coarse.has_value());
    std::vector<Vec3> c1;
    for (int c = 0; c < coarse->net.vertexCount(); ++c)
      c1.push_back(fine.position(coarse->fineOf[c]));  // the exact lattice, edge 2ℓ
    const std::vector<Vec3> x = prolongPositions(*coarse, x0, c1);
    for (int v = 0; v < fine.vertexCount(); ++v) fine.setPosition(v, x[v]);
    double worst = 0;
    for (const WireEdge& e : fine.wireEdges()) worst = std::max(worst, std::abs(fine.edgeLengthError(e)));
    QVERIFY2(worst < 1e-12, qPrintable(QString::number(worst)));
  }
};

QTEST_GUILESS_MAIN(TestNetCoarsening)
#include "test_net_coarsening.moc"
