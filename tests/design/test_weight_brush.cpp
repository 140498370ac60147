// §4.2.4 the weight brush: a dab changes W by strength·f(d) inside its radius
// and nowhere else, subtracting never goes below 0, smoothing obeys the
// maximum principle and leaves a constant field alone, and a stroke of many
// dabs is one undo step.

#include <QJsonDocument>

#include <sstream>

#include "core/guide_mesh.h"
#include "design/example_guides.h"
#include "design/weight_brush.h"
#include "document/commands.h"
#include "operations/paint_weights.h"
#include "operations/recipe.h"
#include "test_support.h"

using namespace wm;

namespace {
Document* capDocument() {
  auto* doc = new Document;
  doc->push(new SetGuideCommand(doc, std::make_shared<GuideSurface>(makeExampleGuide("cap")), GuideSource{{}, "cap", true}));
  return doc;
}
}  // namespace

class TestWeightBrush : public QObject {
  Q_OBJECT
 private slots:
  void theFalloffIsOneAtTheCentreAndZeroFromTheRadiusOn() {
    QCOMPARE(brushFalloff(0, 2), 1.0);
    QCOMPARE(brushFalloff(1, 2), 0.5625);  // (1 − ¼)²
    QCOMPARE(brushFalloff(2, 2), 0.0);
    QCOMPARE(brushFalloff(5, 2), 0.0);
    for (double d = 0; d < 2; d += 0.01) QVERIFY(brushFalloff(d + 0.01, 2) <= brushFalloff(d, 2));
  }

  void addingChangesExactlyTheVerticesInsideTheRadius() {
    const GuideSurface guide = makeExampleGuide("cap");
    const Vec3 c = guide.position(guide.vertexCount() / 2);
    WeightBrush b;
    b.radius = 20;
    b.strength = 0.75;
    const auto change = brushDab(guide, {}, c, b);
    QVERIFY(change.size() > 5);
    for (int v = 0; v < guide.vertexCount(); ++v) {
      const double d = (guide.position(v) - c).norm();
      const auto it = change.find(v);
      if (d >= b.radius) {
        QVERIFY(it == change.end());
      } else {
        QVERIFY(it != change.end());
        QVERIFY(std::abs(it->second - (1 + 0.75 * brushFalloff(d, b.radius))) < 1e-15);
      }
    }
    QCOMPARE(change.at(guide.vertexCount() / 2), 1.75);
  }

  void subtractingNeverGoesBelowZeroAndAddingNeverAboveTheLargestWeight() {
    const GuideSurface guide = makeExampleGuide("cap");
    WeightBrush b;
    b.mode = BrushMode::Subtract;
    b.radius = 30;
    b.strength = 5;
    for (const auto& [v, w] : brushDab(guide, {}, guide.position(0), b)) QVERIFY(w >= 0);
    QCOMPARE(brushDab(guide, {}, guide.position(0), b).at(0), 0.0);
    b.mode = BrushMode::Add;
    b.maxWeight = 2;
    for (const auto& [v, w] : brushDab(guide, {}, guide.position(0), b)) QVERIFY(w <= 2);
  }

  void smoothingLeavesAConstantFieldAloneAndObeysTheMaximumPrinciple() {
    GuideSurface guide = makeExampleGuide("cap");
    WeightBrush b;
    b.mode = BrushMode::Smooth;
    b.radius = 1e4;
    b.strength = 1;
    QVERIFY(brushDab(guide, {}, guide.position(0), b).empty());  // W = 1 everywhere
    std::vector<double> w(guide.vertexCount(), 1.0);
    const int spike = guide.vertexCount() / 3;
    w[spike] = 9;
    const GuideWeights painted(w, guide.vertexCount());
    const auto change = brushDab(guide, painted, guide.position(spike), b);
    QVERIFY(change.at(spike) < 9);
    for (const auto& [v, nw] : change) QVERIFY(nw >= 1 - 1e-12 && nw <= 9);
    // The spike spread to its one ring (mean over the ring went up).
    QVERIFY(change.size() > 3);
  }

  void aStrokeIsOneUndoStep() {
    std::unique_ptr<Document> doc(capDocument());
    const std::vector<double> before = doc->weights().values(doc->guide()->vertexCount());
    const int steps = doc->undoStack()->count();
    WeightBrush b;
    b.radius = 15;
    b.strength = 0.2;
    const Vec3 a = doc->guide()->position(10), c = doc->guide()->position(doc->guide()->vertexCount() - 10);
    const int touched = paintStroke(*doc, {a, 0.5 * (a + c), c}, b);
    QVERIFY(touched > 10);
    QCOMPARE(doc->undoStack()->count(), steps + 1);  // many dabs, one step
    QVERIFY(doc->weights().isPainted());
    const std::vector<double> painted = doc->weights().values(doc->guide()->vertexCount());
    doc->undoStack()->undo();
    QVERIFY(doc->weights().values(doc->guide()->vertexCount()) == before);
    doc->undoStack()->redo();
    QVERIFY(doc->weights().values(doc->guide()->vertexCount()) == painted);
    // Two strokes are two steps.
    paintStroke(*doc, {a}, b);
    QCOMPARE(doc->undoStack()->count(), steps + 2);
  }

  void aStrokeOfSmallDabsEqualsDabbingEveryVertexOneDabAfterAnother() {
    // The reference: each dab scans every vertex of the guide and applies
    // the falloff formula to W as the dabs before it left it (for smoothing,
    // the one-ring mean before the dab). BrushStroke visits only the cells
    // near each centre, here a radius of 1/40 of the guide.
    const GuideSurface guide = makeExampleGuide("cap");
    const GuideMesh& mesh = guide.mesh();
    const double r = guide.boundingBox().diagonal() / 40;
    std::vector<double> start(guide.vertexCount(), 1.0);
    for (int v = 0; v < guide.vertexCount(); v += 7) start[v] = 1 + (v % 5);
    const GuideWeights painted(start, guide.vertexCount());
    for (BrushMode mode : {BrushMode::Add, BrushMode::Subtract, BrushMode::Smooth}) {
      WeightBrush b;
      b.mode = mode;
      b.radius = r;
      b.strength = 0.6;
      b.maxWeight = 4;
      BrushStroke stroke(guide, painted, b);
      std::vector<double> w = start;
      for (int d = 0; d < 60; ++d) {
        const Vec3 c = guide.position((d * 97) % guide.vertexCount()) + Vec3(0.3 * r, 0, 0) * (d % 3);
        stroke.dab(c);
        std::vector<double> next = w;
        for (int v = 0; v < guide.vertexCount(); ++v) {
          const double f = brushFalloff((guide.position(v) - c).norm(), r);
          if (f <= 0) continue;
          double ring = 0;
          int n = 0;
          for (auto vv = mesh.cvv_iter(mesh.vertex_handle(v)); vv.is_valid(); ++vv, ++n) ring += w[vv->idx()];
          const double step = mode == BrushMode::Add ? b.strength * f
                              : mode == BrushMode::Subtract ? -b.strength * f
                                                            : b.strength * f * (ring / n - w[v]);
          next[v] = std::clamp(w[v] + step, 0.0, b.maxWeight);
        }
        w = next;
      }
      const std::map<int, double> got = stroke.changed();
      int differing = 0;
      for (int v = 0; v < guide.vertexCount(); ++v) {
        const auto it = got.find(v);
        const double mine = it != got.end() ? it->second : start[v];
        QVERIFY2(std::abs(mine - w[v]) < 1e-12, qPrintable(QString("%1: vertex %2: %3 against %4").arg(brushModeName(mode)).arg(v).arg(mine).arg(w[v])));
        if (w[v] != start[v]) ++differing;
      }
      QVERIFY(differing > 20);
      QCOMPARE(static_cast<int>(got.size()), differing);
    }
  }

  void aLongStrokeFromFarOffTheGuideIsPaintedAsOneStep() {
    // A recipe's stroke that starts 600 diagonals away: 12,000 dabs, each
    // projected onto the guide. Before dabs ran in memory every dab rewrote
    // all of W (the fuzzer found it taking 8.8 s under ASan).
    std::unique_ptr<Document> doc(capDocument());
    WeightBrush b;
    b.radius = 20;
    b.strength = 1.5;
    const int steps = doc->undoStack()->count();
    const int touched = paintStroke(*doc, {Vec3(-61001, 0, 80), Vec3(0, 0, 100), Vec3(60, 0, 80)}, b);
    QVERIFY(touched > 100);
    QCOMPARE(doc->undoStack()->count(), steps + 1);
    QVERIFY(doc->weights().isPainted());
  }

  void dabsPaintedTogetherEqualDabsPaintedOneByOne() {
    // The mouse's fill-in: several dabs in one command give the W of the
    // same dabs pushed one at a time, and both merge into the stroke's one step.
    std::unique_ptr<Document> one(capDocument()), together(capDocument());
    WeightBrush b;
    b.radius = 12;
    b.strength = 0.4;
    std::vector<Vec3> centres;
    for (int k = 0; k < 9; ++k) centres.push_back(one->guide()->position((k * 131) % one->guide()->vertexCount()));
    const int steps = one->undoStack()->count();
    const int strokeA = newStrokeId(), strokeB = newStrokeId();
    for (const Vec3& c : centres) paintDab(*one, strokeA, c, b);
    paintDabs(*together, strokeB, {centres.begin(), centres.begin() + 4}, b);
    paintDabs(*together, strokeB, {centres.begin() + 4, centres.end()}, b);
    const int n = one->guide()->vertexCount();
    const std::vector<double> a = one->weights().values(n), c = together->weights().values(n);
    for (int v = 0; v < n; ++v) QVERIFY2(std::abs(a[v] - c[v]) < 1e-12, qPrintable(QString::number(v)));
    QVERIFY(one->weights().isPainted());
    QCOMPARE(one->undoStack()->count(), steps + 1);
    QCOMPARE(together->undoStack()->count(), steps + 1);
  }

  void impossibleBrushesAreRefusedByName() {
    std::unique_ptr<Document> doc(capDocument());
    WeightBrush b;
    b.radius = 0;
    WM_EXPECT_ERROR(paintStroke(*doc, {Vec3::Zero()}, b), ErrorKind::Usage, "radius");
    b.radius = 1;
    b.mode = BrushMode::Smooth;
    b.strength = 1.5;
    WM_EXPECT_ERROR(paintStroke(*doc, {Vec3::Zero()}, b), ErrorKind::Usage, "[0, 1]");
    Document empty;
    b.strength = 0.5;
    WM_EXPECT_ERROR(paintStroke(empty, {Vec3::Zero()}, b), ErrorKind::Usage, "no guide");
  }

  void paintIsARecipeOperation() {
    std::unique_ptr<Document> doc(capDocument());
    std::ostringstream log;
    const QJsonObject recipe = QJsonDocument::fromJson(R"({"format": "wiremesh-recipe", "version": 1, "operations": [
        {"op": "paint", "points": [[0, 0, 0], [20, 0, 0]], "radius": 25, "strength": 2, "mode": "add"}]})").object();
    runRecipe(*doc, recipe, "inline.json", log);
    QVERIFY2(QString::fromStdString(log.str()).contains("paint (add, radius 25, strength 2)"), log.str().c_str());
    QVERIFY(doc->weights().isPainted());
    const QJsonObject bad = QJsonDocument::fromJson(R"({"format": "wiremesh-recipe", "version": 1, "operations": [
        {"op": "paint", "points": [[0, 0, 0]], "radius": 5, "mode": "erase"}]})").object();
    WM_EXPECT_ERROR(runRecipe(*doc, bad, "bad.json", log), ErrorKind::Parse, "bad.json", "mode", "erase");
  }
};

QTEST_APPLESS_MAIN(TestWeightBrush)
#include "test_weight_brush.moc"
