// Phase II edits: cutting follows Fig. 8 (which wires remain), parametric
// overlaps are counted, subdivision keeps even vertices and halves ℓ along
// the original edges exactly (and the centroid edges by the stated amount),
// and every edit is one undo step that restores the identical net.

#include <QJsonDocument>

#include <sstream>

#include "model/commands.h"
#include "model/net_edits.h"
#include "model/recipe.h"
#include "test_support.h"

using namespace wm;

namespace {

int cellAt(const ChebyshevNet& net, int i, int j) {
  for (int c = 0; c < net.cellCount(); ++c)
    if (net.cell(c).i == i && net.cell(c).j == j) return c;
  return -1;
}

int wiresAfterCutting(ChebyshevNet net, const std::vector<std::array<int, 2>>& cells) {
  cutCells(net, cells);
  return static_cast<int>(net.wireEdges().size());
}

}  // namespace

class TestNetEdits : public QObject {
  Q_OBJECT
 private slots:
  // Fig. 8 (1): cutting a boundary cell removes one, two or three wire edges.
  void cuttingABoundaryCellRemovesOneTwoOrThreeWires() {
    const ChebyshevNet grid = makePlanarRhombicNet(4, 4, 1.0, kPi / 2);
    const int all = static_cast<int>(grid.wireEdges().size());
    QCOMPARE(all, 2 * 4 * 5);
    QCOMPARE(all - wiresAfterCutting(grid, {{1, 0}}), 1);  // a side cell: its outer edge
    QCOMPARE(all - wiresAfterCutting(grid, {{0, 0}}), 2);  // a corner cell: its two outer edges
    const ChebyshevNet strip = makePlanarRhombicNet(3, 1, 1.0, kPi / 2);
    QCOMPARE(static_cast<int>(strip.wireEdges().size()) - wiresAfterCutting(strip, {{0, 0}}), 3);  // the end of a strip
  }

  // Fig. 8 (2): an interior cell is marked deleted but no wire goes.
  void cuttingAnInteriorCellRemovesNoWire() {
    ChebyshevNet grid = makePlanarRhombicNet(4, 4, 1.0, kPi / 2);
    const auto before = grid.wireEdges();
    QCOMPARE(cutCells(grid, {{1, 1}}), 1);
    QVERIFY(!grid.cell(cellAt(grid, 1, 1)).live);
    QCOMPARE(grid.wireEdges().size(), before.size());
    QCOMPARE(grid.vertexCount(), 25);  // never stitched: the vertices stay
  }

  // Fig. 8 (3): the wire between two deleted cells goes.
  void theWireBetweenTwoDeletedCellsGoes() {
    ChebyshevNet grid = makePlanarRhombicNet(4, 4, 1.0, kPi / 2);
    const size_t all = grid.wireEdges().size();
    cutCells(grid, {{1, 1}, {2, 1}});
    QCOMPARE(grid.wireEdges().size(), all - 1);
    // The shared edge is v1–v2 of cell (1, 1); it is no longer a wire.
    const NetCell& c = grid.cell(cellAt(grid, 1, 1));
    for (const WireEdge& e : grid.wireEdges())
      QVERIFY(!(std::min(c.v[1], c.v[2]) == e.a && std::max(c.v[1], c.v[2]) == e.b));
    QCOMPARE(cutCells(grid, {{1, 1}}), 0);  // already cut
  }

  void overlapsAreCountedAndCuttingOneSideResolvesThem() {
    ChebyshevNet net(1.0);
    // Two separate cells that both claim (0, 0), as a net grown around an
    // obstacle can, and one elsewhere.
    for (double x : {0.0, 5.0}) {
      const int a = net.addVertex(Vec3(x, 0, 0), 0, 0), b = net.addVertex(Vec3(x + 1, 0, 0), 1, 0);
      const int c = net.addVertex(Vec3(x + 1, 1, 0), 1, 1), d = net.addVertex(Vec3(x, 1, 0), 0, 1);
      net.addCell({a, b, c, d}, 0, 0);
    }
    const int e = net.addVertex(Vec3(9, 0, 0), 2, 0);
    net.addCell({1, e, net.addVertex(Vec3(9, 1, 0), 2, 1), 2}, 1, 0);
    QCOMPARE(overlappingCells(net), (std::vector<int>{0, 1}));
    net.setCellLive(1, false);
    QVERIFY(overlappingCells(net).empty());
    // On a cylinder, cells a period apart are the same cell.
    ChebyshevNet cyl(1.0, NetTopology::Cylinder, {3, 0});
    for (int i : {0, 3}) {
      const int a = cyl.addVertex(Vec3(i, 0, 0), i, 0), b = cyl.addVertex(Vec3(i + 1, 0, 0), i + 1, 0);
      const int c = cyl.addVertex(Vec3(i + 1, 1, 0), i + 1, 1), d = cyl.addVertex(Vec3(i, 1, 0), i, 1);
      cyl.addCell({a, b, c, d}, i, 0);
    }
    QCOMPARE(overlappingCells(cyl).size(), size_t(2));
  }

  void subdivisionKeepsEvenVerticesAndHalvesTheOriginalEdges() {
    ChebyshevNet net = makePlanarRhombicNet(3, 2, 2.0, kPi / 2 - 0.35);
    cutCells(net, {{2, 1}});
    const ChebyshevNet sub = subdivideNet(net);
    QCOMPARE(sub.edgeLength(), 1.0);
    for (int v = 0; v < net.vertexCount(); ++v) {
      QCOMPARE(sub.position(v), net.position(v));
      QCOMPARE(sub.vertex(v).i, 2 * net.vertex(v).i);
      QCOMPARE(sub.vertex(v).j, 2 * net.vertex(v).j);
    }
    QCOMPARE(sub.cellCount(), 4 * net.cellCount());
    QCOMPARE(sub.liveCellCount(), 4 * net.liveCellCount());
    // Planar rhombi: every sub-edge is ℓ/2, the centroid ones included.
    for (const WireEdge& e : sub.wireEdges()) QVERIFY2(std::abs(sub.edgeLengthError(e)) < 1e-12, qPrintable(QString::number(sub.edgeLengthError(e))));
    // No wire inside the deleted parent (2, 1): its centroid (5, 3) has no wire at all.
    int centroid = -1;
    for (int v = 0; v < sub.vertexCount(); ++v)
      if (sub.vertex(v).i == 5 && sub.vertex(v).j == 3) centroid = v;
    QVERIFY(centroid >= 0);
    for (const WireEdge& e : sub.wireEdges()) QVERIFY(e.a != centroid && e.b != centroid);
    // A cylinder's period doubles with its coordinates.
    const ChebyshevNet cyl(1.0, NetTopology::Cylinder, {4, 4});
    QCOMPARE(subdivideNet(cyl).period(), (ChebyshevNet::Period{8, 8}));
  }

  // On a skew rhombus the edges from the centroid to an edge midpoint are
  // half the mean of the two opposite edges: short of ℓ/2 by ℓ/2·(1 − cos(φ/2)).
  void centroidEdgesOfASkewRhombusFallShortByTheStatedAmount() {
    const double h = std::sqrt(0.5);
    ChebyshevNet net(1.0);
    const int a = net.addVertex(Vec3(0, 0, 0), 0, 0), b = net.addVertex(Vec3(1, 0, 0), 1, 0);
    const int c = net.addVertex(Vec3(0.5, 0.5, h), 1, 1), d = net.addVertex(Vec3(0, 1, 0), 0, 1);
    net.addCell({a, b, c, d}, 0, 0);
    for (const WireEdge& e : net.wireEdges()) QVERIFY(std::abs(net.edgeLengthError(e)) < 1e-12);  // a true (skew) rhombus
    const ChebyshevNet sub = subdivideNet(net);
    const Vec3 centre = 0.25 * (net.position(a) + net.position(b) + net.position(c) + net.position(d));
    // Centroid to the midpoint of v0–v1: parallel to the j edges v0–v3 and v1–v2.
    const Vec3 ej1 = net.position(d) - net.position(a), ej2 = net.position(c) - net.position(b);
    const double phi = angleBetween(ej1, ej2);
    QVERIFY(phi > 0.1);
    const double predicted = 0.5 * (1 - std::cos(phi / 2));
    const Vec3 m01 = 0.5 * (net.position(a) + net.position(b));
    const double actual = 0.5 - (centre - m01).norm();
    QVERIFY2(std::abs(actual - predicted) < 1e-12, qPrintable(QString("%1 vs %2").arg(actual).arg(predicted)));
    // And the subdivided net's wire from that midpoint to the centroid has exactly that length.
    bool found = false;
    for (const WireEdge& e : sub.wireEdges()) {
      const Vec3 pa = sub.position(e.a), pb = sub.position(e.b);
      if (((pa - m01).norm() < 1e-12 && (pb - centre).norm() < 1e-12) || ((pb - m01).norm() < 1e-12 && (pa - centre).norm() < 1e-12)) {
        QVERIFY(std::abs(sub.edgeLengthError(e) - (-predicted / 0.5)) < 1e-12);
        found = true;
      }
    }
    QVERIFY(found);
  }

  void eachEditIsOneUndoStepRestoringTheIdenticalNet() {
    Document doc;
    doc.push(new AddNetCommand(&doc, NetLayer{"grid", makePlanarRhombicNet(4, 3, 1.0, kPi / 2 - 0.2), true}));
    const ChebyshevNet original = doc.nets()[0].net;
    QCOMPARE(cutCellsInDocument(doc, 0, {{0, 0}, {3, 2}, {9, 9}}), 2);
    const ChebyshevNet cut = doc.nets()[0].net;
    subdivideInDocument(doc, 0);
    QCOMPARE(doc.nets()[0].net.edgeLength(), 0.5);
    doc.undoStack()->undo();
    QVERIFY(doc.nets()[0].net == cut);
    doc.undoStack()->undo();
    QVERIFY(doc.nets()[0].net == original);
    doc.undoStack()->redo();
    doc.undoStack()->redo();
    QVERIFY(doc.nets()[0].net == subdivideNet(cut));
    WM_EXPECT_ERROR(subdivideInDocument(doc, 4), ErrorKind::Usage, "no net 4");
  }

  void cutAndSubdivideAreRecipeOperations() {
    Document doc;
    std::ostringstream log;
    const QJsonObject recipe = QJsonDocument::fromJson(R"({"format": "wiremesh-recipe", "version": 1, "operations": [
        {"op": "example", "name": "cap"},
        {"op": "settings", "edgeLength": 10},
        {"op": "curve", "name": "a", "plane": {"origin": [0, 0, 0], "normal": [0, 1, 0]}},
        {"op": "curve", "name": "b", "plane": {"origin": [0, 0, 0], "normal": [1, 0, 0]}},
        {"op": "integrate", "method": "cauchy", "curves": ["a", "b"]},
        {"op": "cut", "cells": [[0, 0], [1, 0]]},
        {"op": "subdivide"}]})").object();
    runRecipe(doc, recipe, "inline.json", log);
    QVERIFY2(QString::fromStdString(log.str()).contains("cut 2 of 2 cells"), log.str().c_str());
    QCOMPARE(doc.nets()[0].net.edgeLength(), 5.0);
    const QJsonObject bad = QJsonDocument::fromJson(R"({"format": "wiremesh-recipe", "version": 1, "operations": [
        {"op": "cut", "net": 0, "cells": [[0]]}]})").object();
    WM_EXPECT_ERROR(runRecipe(doc, bad, "bad.json", log), ErrorKind::Parse, "bad.json", "cells[0]", "expected [i, j]");
  }
};

QTEST_APPLESS_MAIN(TestNetEdits)
#include "test_net_edits.moc"
