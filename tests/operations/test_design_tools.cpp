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

// The patch as a design with the two sections through its centre, "across x"
// and "across y"; returns the guide's context for runIntegration.
std::shared_ptr<GuideContext> patchWithTwoSections(Document& doc, const QTemporaryDir& dir) {
  importGuide(doc, unitPatch(dir));
  addCurve(doc, planeSectionNear(*doc.guide(), Vec3(0.5, 0.5, 0), Vec3(1, 0, 0), Vec3(0.5, 0.5, 0)), "across x");
  addCurve(doc, planeSectionNear(*doc.guide(), Vec3(0.5, 0.5, 0), Vec3(0, 1, 0), Vec3(0.5, 0.5, 0)), "across y");
  return guideContext(doc.state().guide);
}

IntegrationRequest cauchyRequest(const Document& doc) {
  IntegrationRequest r;
  r.options = integrationOptionsFrom(doc.settings());
  return r;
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
    const auto ctx = patchWithTwoSections(doc, dir);
    IntegrationRequest r = cauchyRequest(doc);
    r.options.edgeLength = 0.6;  // each section is about 1 long
    WM_EXPECT_ERROR(runIntegration(doc.state(), ctx.get(), r), ErrorKind::Usage, "too long for curve 'across", "use ℓ ≤ 0.05");
    r.options.edgeLength = 0.05;
    QVERIFY(runIntegration(doc.state(), ctx.get(), r).net.liveCellCount() > 0);
  }

  // A scan in metres: --unit m says so (the file does not), --to mm makes it
  // a millimetre design 1000× larger; the note says what was assumed.
  void anImportTakesTheUnitAndConvertsToAnother() {
    QTemporaryDir dir;
    {
      Document doc;
      std::vector<std::string> notes;
      importGuide(doc, unitPatch(dir), &notes);
      QCOMPARE(doc.guide()->unit(), std::string("mm"));
      QVERIFY(!notes.empty() && notes.back().find("does not declare its unit") != std::string::npos);
    }
    Document plain, converted;
    importGuide(plain, unitPatch(dir));
    GuideImportOptions options;
    options.unit = LengthUnit::Metre;
    options.convertTo = LengthUnit::Millimetre;
    std::vector<std::string> notes;
    importGuide(converted, unitPatch(dir), &notes, false, nullptr, options);
    QCOMPARE(converted.guide()->unit(), std::string("mm"));
    QCOMPARE(converted.guideSource().scale, 1000.0);
    const double d0 = plain.guide()->boundingBox().diagonal(), d1 = converted.guide()->boundingBox().diagonal();
    QVERIFY(std::abs(d1 - 1000 * d0) < 1e-9 * d1);
    const double ell = converted.settings().edgeLength;  // plausible for the converted size: kept or fitted
    QVERIFY(ell <= d1 / 4 && ell >= d1 / 2000);
    options = {};
    options.scale = -2;
    WM_EXPECT_ERROR(importGuide(converted, unitPatch(dir), nullptr, false, nullptr, options), ErrorKind::Usage, "patch.obj",
                    "positive");
  }

  // Converting a design keeps its physical size: every length (guide, curves,
  // nets, ℓ) is multiplied by the conversion, angles and the net's shear stay.
  void convertingADesignKeepsItsShapeAndIsOneUndoStep() {
    QTemporaryDir dir;
    Document doc;
    const auto ctx = patchWithTwoSections(doc, dir);
    IntegrationRequest r = cauchyRequest(doc);
    addIntegratedNet(doc, runIntegration(doc.state(), ctx.get(), r), "net");
    const DocumentState before = doc.state();
    const int steps = doc.undoStack()->count();
    scaleDesign(doc, conversionFactorTo(doc, LengthUnit::Metre), LengthUnit::Metre);  // mm → m
    QCOMPARE(doc.undoStack()->count(), steps + 1);
    QCOMPARE(doc.guide()->unit(), std::string("m"));
    QVERIFY(std::abs(doc.settings().edgeLength - before.settings.edgeLength / 1000) < 1e-15);
    const ChebyshevNet &a = before.nets[0].net, &b = doc.nets()[0].net;
    QCOMPARE(b.edgeLength(), a.edgeLength() / 1000);
    for (int v = 0; v < a.vertexCount(); ++v) QVERIFY((b.position(v) - a.position(v) / 1000).norm() < 1e-15);
    for (int c = 0; c < a.cellCount(); ++c)
      for (int k = 0; k < 4; ++k) QVERIFY(std::abs(a.cornerShear(c)[k] - b.cornerShear(c)[k]) < 1e-9);
    QVERIFY((doc.curves()[0].curve.points[1] - before.curves[0].curve.points[1] / 1000).norm() < 1e-15);
    doc.undoStack()->undo();
    QVERIFY(doc.nets()[0].net == a);
    QCOMPARE(doc.guide()->unit(), std::string("mm"));
    WM_EXPECT_ERROR(scaleDesign(doc, 0), ErrorKind::Usage, "positive");
  }
};

QTEST_APPLESS_MAIN(TestDesignTools)
#include "test_design_tools.moc"
