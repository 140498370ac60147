// The Phase I operations against real-world scale: a guide in other units
// than the default ℓ gets an ℓ that fits it, in the import's own undo step,
// and an ℓ too long for the curves is refused by the curve's name with an ℓ
// that fits, before anything is integrated.

#include "operations/design_tools.h"

#include <QTemporaryDir>
#include <QUndoStack>

#include "core/error.h"
#include "design/curve_tools.h"
#include "operations/document_actions.h"
#include "spatial/guide_cache.h"
#include "spatial/guide_queries.h"
#include "test_support.h"

using namespace wm;

namespace {

// A unit-size patch (diagonal ≈ 1.41): a 10 × 10 grid of the unit square, z = 0.1·x·y.
std::string unitPatch(const QTemporaryDir& dir) {
  std::string obj;
  const int n = 10;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      obj += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(0.1 * x * y) + "\n";
    }
  auto id = [n](int i, int j) { return std::to_string(j * (n + 1) + i + 1); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      obj += "f " + id(i, j) + " " + id(i + 1, j) + " " + id(i + 1, j + 1) + "\n";
      obj += "f " + id(i, j) + " " + id(i + 1, j + 1) + " " + id(i, j + 1) + "\n";
    }
  return test::writeText(dir, "patch.obj", obj);
}

}  // namespace

class TestDesignTools : public QObject {
  Q_OBJECT
 private slots:
  void importingAUnitSizeScanFitsTheEdgeLengthInOneStep() {
    QTemporaryDir dir;
    Document doc;  // the default ℓ = 10
    QCOMPARE(doc.settings().edgeLength, 10.0);
    std::string note;
    importGuide(doc, unitPatch(dir), nullptr, false, &note);
    const double diagonal = doc.guide()->boundingBox().diagonal();
    QVERIFY(std::abs(doc.settings().edgeLength - diagonal / 60) < 0.05 * diagonal / 60);  // two digits of diagonal / 60
    QCOMPARE(doc.settings().edgeLength, suggestedEdgeLength(*doc.guide()));
    QVERIFY2(QString::fromStdString(note).contains("ℓ is now"), note.c_str());
    QCOMPARE(doc.undoStack()->count(), 1);  // the guide and its ℓ, one step
    doc.undoStack()->undo();
    QVERIFY(doc.guide() == nullptr);
    QCOMPARE(doc.settings().edgeLength, 10.0);
    // An ℓ that fits is left alone.
    doc.undoStack()->redo();
    const double fitted = doc.settings().edgeLength;
    importGuide(doc, unitPatch(dir), nullptr, false, &note);
    QCOMPARE(doc.settings().edgeLength, fitted);
    QVERIFY(note.empty());
  }

  void anEdgeLengthTooLongForTheCurvesIsRefusedWithOneThatFits() {
    QTemporaryDir dir;
    Document doc;
    importGuide(doc, unitPatch(dir));
    const auto ctx = guideContext(doc.state().guide);
    addCurve(doc, planeSectionNear(*doc.guide(), Vec3(0.5, 0.5, 0), Vec3(1, 0, 0), Vec3(0.5, 0.5, 0)), "across x");
    addCurve(doc, planeSectionNear(*doc.guide(), Vec3(0.5, 0.5, 0), Vec3(0, 1, 0), Vec3(0.5, 0.5, 0)), "across y");
    IntegrationRequest r;
    r.options = integrationOptionsFrom(doc.settings());
    r.options.edgeLength = 0.6;  // each section is about 1 long
    WM_EXPECT_ERROR(runIntegration(doc.state(), ctx.get(), r), ErrorKind::Usage, "too long for curve 'across", "use ℓ ≤ 0.05");
    r.options.edgeLength = 0.05;
    QVERIFY(runIntegration(doc.state(), ctx.get(), r).net.liveCellCount() > 0);
  }
};

QTEST_APPLESS_MAIN(TestDesignTools)
#include "test_design_tools.moc"
