// Phase II edits: cutting follows Fig. 8 (which wires remain), parametric
// overlaps are counted, subdivision keeps even vertices and halves ℓ along
// the original edges exactly (and the centroid edges by the stated amount),
// and every edit is one undo step that restores the identical net.

#include <QJsonDocument>

#include <map>

#include <sstream>

#include "design/net_edits.h"
#include "document/commands.h"
#include "operations/net_operations.h"
#include "operations/recipe.h"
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

// Every cell of the net has edges of ℓ (to 1e-12 relative) and equal
// opposite angles: an exact discrete Chebyshev net.
void checkExactRhombi(const ChebyshevNet& net) {
  for (const WireEdge& e : net.wireEdges()) QVERIFY2(std::abs(net.edgeLengthError(e)) < 1e-12, qPrintable(QString::number(net.edgeLengthError(e))));
  for (int c = 0; c < net.cellCount(); ++c) {
    if (!net.cell(c).live) continue;
    const auto g = net.cornerShear(c);
    QVERIFY(std::abs(std::abs(g[0]) - std::abs(g[2])) < 1e-12 && std::abs(std::abs(g[1]) - std::abs(g[3])) < 1e-12);
  }
}

// A profile in the plane x = 0 from (0, y0, 0): `chords` straight pieces of
// length ℓ, piece k turning by `turn` radians more out of the net's plane
// towards +z, so the translated cells are all different (and non-coplanar).
GuideCurve bendingProfile(double y0, int chords, double ell, double turn, double tiltTowardsX = 0) {
  GuideCurve c;
  Vec3 p(0, y0, 0);
  c.points.push_back(p);
  for (int k = 0; k < chords; ++k) {
    const double a = k * turn;
    const Vec3 dir = Vec3(std::sin(tiltTowardsX), std::cos(tiltTowardsX) * std::cos(a), std::cos(tiltTowardsX) * std::sin(a));
    p += ell * dir.normalized();
    c.points.push_back(p);
  }
  return c;
}

int vertexAtParams(const ChebyshevNet& net, int i, int j) {
  for (int v = 0; v < net.vertexCount(); ++v)
    if (net.vertex(v).i == i && net.vertex(v).j == j) return v;
  return -1;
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

  // §4.2.1: a corner inclusion is completed by p1 + p2 − p.
  void reflectionCompletesACornerInclusion() {
    ChebyshevNet net = makePlanarRhombicNet(4, 4, 1.5, kPi / 2 - 0.2);
    const Vec3 corner = net.position(net.cell(cellAt(net, 3, 3)).v[2]);
    cutCells(net, {{3, 3}});
    const ReflectionResult r = reflectCells(net, {{3, 3}}, {});
    QCOMPARE(r.made, 1);
    const NetCell& made = net.cell(net.cellCount() - 1);
    QVERIFY(made.live && made.i == 3 && made.j == 3);
    QVERIFY((net.position(made.v[2]) - corner).norm() < 1e-12);  // the lattice point itself
    checkExactRhombi(net);
  }

  // §4.2.1: at a boundary edge the cell is mirrored across it.
  void reflectionMirrorsTheCellAcrossABoundaryEdge() {
    ChebyshevNet net = makePlanarRhombicNet(3, 3, 1.0, kPi / 2 - 0.3);
    const ReflectionResult r = reflectCells(net, {{1, 3}}, {});
    QCOMPARE(r.made, 1);
    checkExactRhombi(net);
    const int made = net.cellCount() - 1, below = cellAt(net, 1, 2);
    // Mirrored: the same |γ|, the opposite sense, in the same plane.
    QVERIFY(std::abs(std::abs(net.cornerShear(made)[0]) - 0.3) < 1e-12);
    QVERIFY(std::abs(net.cornerShear(made)[0] + net.cornerShear(below)[0]) < 1e-12);
    for (int v : net.cell(made).v) QVERIFY(std::abs(net.position(v).z()) < 1e-12);
  }

  // Extending the whole boundary ring: adjacent extensions share their new
  // vertices, and corner slots wait for their neighbours.
  void reflectingTheWholeBoundaryKeepsAdjacentExtensionsCompatible() {
    ChebyshevNet net = makePlanarRhombicNet(3, 2, 1.0, kPi / 2 - 0.1);
    const auto ring = boundarySlots(net);
    QCOMPARE(ring.size(), size_t(5 * 4 - 3 * 2));
    const ReflectionResult r = reflectCells(net, ring, {});
    QVERIFY2(r.refused.empty(), r.refused.empty() ? "" : r.refused.front().c_str());
    QCOMPARE(r.made, static_cast<int>(ring.size()));
    checkExactRhombi(net);
    std::map<std::pair<int, int>, int> perParam;
    for (const NetVertex& v : net.vertices()) ++perParam[{v.i, v.j}];
    for (const auto& [ij, n] : perParam) QCOMPARE(n, 1);  // one vertex per (i, j): nothing duplicated
    QCOMPARE(static_cast<int>(net.vertices().size()), 6 * 5);
  }

  void theStrictVariantNeverExceedsTheLimitAndTheRelaxedOneOnlyByItsFraction() {
    const double gamma = 0.3, gammaMax = 0.25;
    const ChebyshevNet base = makePlanarRhombicNet(3, 3, 1.0, kPi / 2 - gamma);
    ReflectionOptions strict;
    strict.shearLimit = gammaMax;
    ChebyshevNet a = base;
    const ReflectionResult rs = reflectCells(a, {{1, 3}, {3, 1}}, strict);
    QCOMPARE(rs.made, 0);
    QCOMPARE(rs.refused.size(), size_t(2));
    QVERIFY2(QString::fromStdString(rs.refused[0]).contains("beyond the limit"), rs.refused[0].c_str());
    ReflectionOptions relaxed = strict;
    relaxed.variant = ReflectionVariant::Relaxed;
    relaxed.relaxFraction = 0.1;  // up to 0.275 < 0.3: still refused
    ChebyshevNet b = base;
    QCOMPARE(reflectCells(b, {{1, 3}}, relaxed).made, 0);
    relaxed.relaxFraction = 0.25;  // up to 0.3125 ≥ 0.3
    QCOMPARE(reflectCells(b, {{1, 3}, {3, 1}}, relaxed).made, 2);
    for (int c = 0; c < b.cellCount(); ++c)
      for (double g : b.cornerShear(c)) QVERIFY(std::abs(g) <= gammaMax * 1.25 + 1e-12);
    ChebyshevNet c = base;
    const ReflectionResult far = reflectCells(c, {{7, 7}, {1, 1}}, {});
    QCOMPARE(far.made, 0);
    QString both;
    for (const auto& s : far.refused) both += QString::fromStdString(s) + "\n";
    QVERIFY2(both.contains("(7, 7): not next to the net") && both.contains("(1, 1): already a cell"), qPrintable(both));
  }

  // Existing corners at neighbouring coordinates need not be ℓ apart (two
  // pieces of material placed independently): completing a rhombus across
  // them would stretch a wire, so the slot is refused and every cell made
  // keeps sides of exactly ℓ.
  void reflectionRefusesToJoinCornersThatAreNotEllApart() {
    ChebyshevNet net = makePlanarRhombicNet(2, 1, 1.0, kPi / 2);  // slots (0, 0), (1, 0)
    // A cell at slot (0, 2) whose lower corners sit ½ℓ above the strip's top, not ℓ.
    const int a = net.addVertex(Vec3(0, 1.5, 0), 0, 2), b = net.addVertex(Vec3(1, 1.5, 0), 1, 2),
              c = net.addVertex(Vec3(1, 2.5, 0), 1, 3), d = net.addVertex(Vec3(0, 2.5, 0), 0, 3);
    net.addCell({a, b, c, d}, 0, 2);
    // Slot (1, 1) is a corner inclusion: (1, 1), (2, 1) from the strip and (1, 2) from the cell.
    const ReflectionResult r = reflectCells(net, {{1, 1}}, {});
    QCOMPARE(r.made, 0);
    QVERIFY2(!r.refused.empty() && QString::fromStdString(r.refused[0]).contains("(1, 1): its existing corners are not ℓ apart"),
             r.refused.empty() ? "" : r.refused[0].c_str());
    checkExactRhombi(net);
  }

  // §4.2.1 translational surface tool: the boundary's straight stretches.
  void boundaryRunsAreTheStraightStretchesOfTheBoundary() {
    ChebyshevNet net = makePlanarRhombicNet(4, 3, 1.0, kPi / 2);
    std::vector<BoundaryRun> runs = boundaryRuns(net);
    QCOMPARE(runs.size(), size_t(4));
    QCOMPARE(runs[0].edgeCount(), 4);
    QCOMPARE(runs[3].edgeCount(), 3);
    const auto top = boundaryRunAt(net, WireDirection::AlongI, 2, 3);
    QVERIFY(top && top->line == 3 && top->from == 0 && top->to == 4 && top->outward == 1);
    const auto left = boundaryRunAt(net, WireDirection::AlongJ, 0, 1);
    QVERIFY(left && left->line == 0 && left->from == 0 && left->to == 3 && left->outward == -1);
    QVERIFY(!boundaryRunAt(net, WireDirection::AlongI, 1, 1));  // interior
    QVERIFY(!boundaryRunAt(net, WireDirection::AlongI, 1, 7));  // off the net
    // Cutting the corner cell (0, 2) splits the top into a step: j = 3 from 1
    // and j = 2 from 0 to 1, plus the new stub facing −i at i = 1.
    cutCells(net, {{0, 2}});
    runs = boundaryRuns(net);
    QCOMPARE(runs.size(), size_t(6));
    const auto step = boundaryRunAt(net, WireDirection::AlongI, 2, 3);
    QVERIFY(step && step->from == 1 && step->to == 4);
    const auto lower = boundaryRunAt(net, WireDirection::AlongI, 0, 2);
    QVERIFY(lower && lower->from == 0 && lower->to == 1 && lower->outward == 1);
    QCOMPARE(QString::fromStdString(step->describe()), QStringLiteral("+j side at j = 3, i 1…4 (3 edges)"));
  }

  // §3.3 translation surface: every new vertex is x_s + (p_k − p_0), so every
  // new cell is an exact planar rhombus, and the column at the profile's
  // start point follows the profile's chord samples.
  void translationMakesExactRhombiThatTranslateTheBoundaryAlongTheProfile() {
    ChebyshevNet net = makePlanarRhombicNet(4, 3, 1.0, kPi / 2);
    const ChebyshevNet before = net;
    const auto run = boundaryRunAt(net, WireDirection::AlongI, 0, 3);
    QVERIFY(run);
    // The profile starts at vertex (0, 3) = (0, 3, 0) and bends up out of the plane.
    const GuideCurve profile = bendingProfile(3.0, 5, 1.0, 0.25);
    TranslationOptions o;
    o.limits.variant = ReflectionVariant::Strict;
    const TranslationResult r = extendByTranslation(net, *run, profile, o);
    QCOMPARE(r.made, 4 * 5);
    QCOMPARE(r.rows, 5);
    QVERIFY(r.refused.empty());
    QVERIFY(r.profileGap < 1e-12);
    checkExactRhombi(net);
    // Each new cell is planar: its corners span a plane (p3 = p1 + p2 − p).
    for (int c = before.cellCount(); c < net.cellCount(); ++c) {
      const auto v = net.cell(c).v;
      QVERIFY((net.position(v[2]) - (net.position(v[1]) + net.position(v[3]) - net.position(v[0]))).norm() < 1e-12);
    }
    // Column 0 is the profile: its samples by chords of ℓ (here its own points).
    for (int k = 1; k <= 5; ++k) {
      const int v = vertexAtParams(net, 0, 3 + k);
      QVERIFY(v >= 0);
      QVERIFY((net.position(v) - profile.points[k]).norm() < 1e-9);
      // Every column is the same translate of the run.
      for (int s = 1; s <= 4; ++s) {
        const Vec3 t = net.position(vertexAtParams(net, s, 3 + k)) - net.position(vertexAtParams(net, s, 3));
        QVERIFY((t - (profile.points[k] - profile.points[0])).norm() < 1e-9);
      }
    }
    // New vertices are shared between neighbouring columns: 5 rows × 5 vertices.
    QCOMPARE(net.vertexCount(), before.vertexCount() + 5 * 5);
    QVERIFY(overlappingCells(net).empty());
    // The profile is walked away from the net whichever way it was drawn.
    ChebyshevNet again = before;
    GuideCurve reversed = profile;
    std::reverse(reversed.points.begin(), reversed.points.end());
    QCOMPARE(extendByTranslation(again, *run, reversed, o).made, 20);
    QCOMPARE(again.vertexCount(), net.vertexCount());
    for (int v = 0; v < net.vertexCount(); ++v) QVERIFY((again.position(v) - net.position(v)).norm() < 1e-9);
    // maxRows caps the columns.
    ChebyshevNet capped = before;
    o.maxRows = 2;
    QCOMPARE(extendByTranslation(capped, *run, profile, o).made, 8);
  }

  // Every plane section of a closed guide is a closed curve. Swept along
  // one, the rows would go round the loop and back onto the net's own
  // boundary: they stop a chord before the profile returns to its start.
  // Here a circle rising out of the net's plane at its +j side (square
  // cells all the way round, so no shear limit stops a column).
  void translationAlongAClosedProfileStopsBeforeComingBackToTheNet() {
    ChebyshevNet net = makePlanarRhombicNet(4, 3, 1.0, kPi / 2);
    const ChebyshevNet before = net;
    const auto run = boundaryRunAt(net, WireDirection::AlongI, 0, 3);
    QVERIFY(run);
    GuideCurve circle;
    circle.closed = true;
    const double R = 2;
    const int points = 48;
    for (int k = 0; k < points; ++k) {
      const double t = 2 * kPi * k / points;
      circle.points.push_back(Vec3(0, 3 + R * std::sin(t), R - R * std::cos(t)));
    }
    const TranslationResult r = extendByTranslation(net, *run, circle, TranslationOptions{});
    // 12.6 around: 11 chords of ℓ leave more than one ℓ to the start.
    QCOMPARE(r.profileSamples, 11);
    QCOMPARE(r.rows, 11);
    checkExactRhombi(net);
    for (int v = before.vertexCount(); v < net.vertexCount(); ++v)
      for (int w = 0; w < before.vertexCount(); ++w)
        QVERIFY2((net.position(v) - net.position(w)).norm() > 0.5,
                 qPrintable(QString("new vertex (%1, %2) on the net").arg(net.vertex(v).i).arg(net.vertex(v).j)));
    // An open profile along the same points goes on to its end.
    ChebyshevNet open = before;
    GuideCurve arc = circle;
    arc.closed = false;
    QCOMPARE(extendByTranslation(open, *run, arc, TranslationOptions{}).profileSamples, 12);
  }

  // The strict variant never makes a cell beyond γmax, the relaxed one never
  // beyond (1 + fraction)·γmax; a column stops at its first refused cell.
  void translationRespectsTheShearLimitOfItsVariant() {
    const ChebyshevNet grid = makePlanarRhombicNet(3, 2, 1.0, kPi / 2);
    const auto run = boundaryRunAt(grid, WireDirection::AlongI, 0, 2);
    // Chords tilted towards +x by 30°, 40°, 48°, 52°, 60°: the cells' shear.
    GuideCurve profile;
    profile.points.push_back(Vec3(0, 2, 0));
    for (double deg : {30.0, 40.0, 48.0, 52.0, 60.0}) {
      const double a = deg * kPi / 180;
      profile.points.push_back(profile.points.back() + Vec3(std::sin(a), std::cos(a), 0));
    }
    auto extend = [&](ReflectionVariant v, double fraction, ChebyshevNet* out) {
      *out = grid;
      TranslationOptions o;
      o.limits.variant = v;
      o.limits.relaxFraction = fraction;
      return extendByTranslation(*out, *run, profile, o);
    };
    ChebyshevNet strict, relaxed, wide;
    const TranslationResult rs = extend(ReflectionVariant::Strict, 0.1, &strict);
    QCOMPARE(rs.rows, 2);  // 30°, 40° pass; 48° > 45°
    QCOMPARE(rs.made, 3 * 2);
    QCOMPARE(rs.refused.size(), size_t(3));  // one per column
    QVERIFY2(QString::fromStdString(rs.refused[0]).contains("shear 48° beyond the limit 45°"), rs.refused[0].c_str());
    QCOMPARE(extend(ReflectionVariant::Relaxed, 0.1, &relaxed).rows, 3);  // 48 ≤ 49.5 < 52
    QCOMPARE(extend(ReflectionVariant::Relaxed, 0.2, &wide).rows, 4);     // 52 ≤ 54 < 60
    for (const auto& [net, limit] : {std::pair{&strict, 45.0}, std::pair{&relaxed, 49.5}, std::pair{&wide, 54.0}})
      for (int c = 0; c < net->cellCount(); ++c)
        for (double g : net->cornerShear(c)) QVERIFY(std::abs(g) * 180 / kPi <= limit + 1e-9);
    checkExactRhombi(wide);
  }

  // Around a cylinder the run is the whole ring; the new rows close up on
  // themselves (n new vertices a row, not n + 1).
  void translationAroundACylinderClosesEveryRow() {
    const int n = 12;
    ChebyshevNet net = test::squareCylinder(n, 2, 2 * std::sin(kPi / n));  // round a circle of radius 1
    const auto run = boundaryRunAt(net, WireDirection::AlongI, 3, 2);
    QVERIFY(run);
    QCOMPARE(run->edgeCount(), n);
    QCOMPARE(boundaryRuns(net).size(), size_t(2));  // top and bottom rings
    GuideCurve up;
    up.points = {net.position(vertexAtParams(net, 5, 2)), net.position(vertexAtParams(net, 5, 2)) + Vec3(0, 0, 10)};
    const int vertices = net.vertexCount();
    const TranslationResult r = extendByTranslation(net, *run, up, {});
    QCOMPARE(r.made, n * static_cast<int>(10 / net.edgeLength()));
    QCOMPARE(net.vertexCount(), vertices + n * r.rows);
    checkExactRhombi(net);
    QVERIFY(overlappingCells(net).empty());
  }

  // Bad requests are refused by name, and the document operation is one undo step.
  void translationIsOneUndoStepAndRefusesWhatItCannotDo() {
    Document doc;
    doc.push(new AddNetCommand(&doc, NetLayer{"grid", makePlanarRhombicNet(4, 3, 1.0, kPi / 2), true}));
    doc.push(new AddCurveCommand(&doc, CurveLayer{"profile", bendingProfile(3.0, 3, 1.0, 0.3), true}));
    const ChebyshevNet original = doc.nets()[0].net;
    const BoundaryRun run = *boundaryRunAt(original, WireDirection::AlongI, 0, 3);
    QCOMPARE(translateInDocument(doc, 0, run, 0, {}).made, 12);
    QCOMPARE(doc.undoStack()->count(), 3);
    const ChebyshevNet grown = doc.nets()[0].net;
    doc.undoStack()->undo();
    QVERIFY(doc.nets()[0].net == original);
    doc.undoStack()->redo();
    QVERIFY(doc.nets()[0].net == grown);
    WM_EXPECT_ERROR(translateInDocument(doc, 0, run, 3, {}), ErrorKind::Usage, "no curve 3");
    WM_EXPECT_ERROR(translateInDocument(doc, 0, run, 0, {}), ErrorKind::Usage, "not on the net's boundary at (0, 3)");
    GuideCurve dot;
    dot.points = {Vec3(0, 6, 0), Vec3(0, 6.5, 0)};
    doc.push(new AddCurveCommand(&doc, CurveLayer{"short", dot, true}));
    const BoundaryRun top = *boundaryRunAt(doc.nets()[0].net, WireDirection::AlongI, 0, 6);
    WM_EXPECT_ERROR(translateInDocument(doc, 0, top, 1, {}), ErrorKind::Usage, "shorter than one edge");
  }

  // §4.2.3: an overlap is resolved by cutting either side, so cuts can name
  // particular cells; by (i, j) both sides would go.
  void anOverlapIsResolvedByCuttingOneSideByIndex() {
    ChebyshevNet net = makePlanarRhombicNet(2, 1, 1.0, kPi / 2);
    const int a = net.addVertex(Vec3(0, 0, 1), 0, 0), b = net.addVertex(Vec3(1, 0, 1), 1, 0),
              c = net.addVertex(Vec3(1, 1, 1), 1, 1), d = net.addVertex(Vec3(0, 1, 1), 0, 1);
    const int upper = net.addCell({a, b, c, d}, 0, 0);
    QCOMPARE(overlappingCells(net).size(), size_t(2));
    ChebyshevNet byParams = net;
    QCOMPARE(cutCells(byParams, {{0, 0}}), 2);  // both sides
    QCOMPARE(cutCellsById(net, {upper, upper}), 1);
    QVERIFY(overlappingCells(net).empty());
    QVERIFY(net.cell(0).live && !net.cell(upper).live);
    WM_EXPECT_ERROR(cutCellsById(net, {7}), ErrorKind::Usage, "no cell 7");
    Document doc;
    doc.push(new AddNetCommand(&doc, NetLayer{"n", byParams, true}));
    std::ostringstream log;
    const QJsonObject recipe = QJsonDocument::fromJson(R"({"format": "wiremesh-recipe", "version": 1, "operations": [
        {"op": "cut", "cellIndices": [1]}]})").object();
    runRecipe(doc, recipe, "inline.json", log);
    QVERIFY2(QString::fromStdString(log.str()).contains("cut 1 of 1 cells"), log.str().c_str());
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
    const ChebyshevNet beforeReflect = doc.nets()[0].net;
    QVERIFY(reflectInDocument(doc, 0, boundarySlots(beforeReflect), {}).made > 0);
    doc.undoStack()->undo();
    QVERIFY(doc.nets()[0].net == beforeReflect);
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
        {"op": "reflect", "cells": [[0, 0]]},
        {"op": "subdivide"}]})").object();
    runRecipe(doc, recipe, "inline.json", log);
    // The translational surface tool from the net's longest +j stretch, along curve b.
    const int before = doc.nets()[0].net.liveCellCount();
    const QJsonObject translate = QJsonDocument::fromJson(R"({"format": "wiremesh-recipe", "version": 1, "operations": [
        {"op": "translate", "curve": "b", "side": "-j", "rows": 2, "variant": "relaxed"}]})").object();
    runRecipe(doc, translate, "inline.json", log);
    QVERIFY2(QString::fromStdString(log.str()).contains("translate net 0 from −j side at j = "), log.str().c_str());
    QVERIFY(doc.nets()[0].net.liveCellCount() > before);
    const QJsonObject badSide = QJsonDocument::fromJson(R"({"format": "wiremesh-recipe", "version": 1, "operations": [
        {"op": "translate", "curve": "b", "side": "up"}]})").object();
    WM_EXPECT_ERROR(runRecipe(doc, badSide, "bad.json", log), ErrorKind::Parse, "bad.json", "side", "expected \"+i\"");
    QVERIFY2(QString::fromStdString(log.str()).contains("cut 2 of 2 cells"), log.str().c_str());
    QVERIFY2(QString::fromStdString(log.str()).contains("reflect (strict) net 0: 1 cells made"), log.str().c_str());
    QCOMPARE(doc.nets()[0].net.edgeLength(), 5.0);
    const QJsonObject bad = QJsonDocument::fromJson(R"({"format": "wiremesh-recipe", "version": 1, "operations": [
        {"op": "cut", "net": 0, "cells": [[0]]}]})").object();
    WM_EXPECT_ERROR(runRecipe(doc, bad, "bad.json", log), ErrorKind::Parse, "bad.json", "cells[0]", "expected [i, j]");
  }
};

QTEST_APPLESS_MAIN(TestNetEdits)
#include "test_net_edits.moc"
