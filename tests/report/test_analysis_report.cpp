// The report's figures are report-ready: nice tick steps, nothing elided or
// off the figure at the default size, γmax drawn on the shear histogram, a
// budget scale that a huge value cannot squash, and a PDF that is a document
// (title page, tables, figures) with the pictures of the net and the pattern.

#include "fabrication/flat_pattern.h"
#include "report/analysis_report.h"

#include <QApplication>
#include <QBarCategoryAxis>
#include <QBuffer>
#include <QChart>
#include <QDir>
#include <QFile>
#include <QLineSeries>
#include <QTemporaryDir>
#include <QValueAxis>

#include <cmath>
#include <memory>

#include "design/curve_tools.h"
#include "design/example_guides.h"
#include "design/integration.h"
#include "report/flattened_net.h"
#include "report/net_picture.h"
#include "design_fixtures.h"
#include "spatial/guide_queries.h"
#include "test_support.h"

using namespace wm;
using namespace wm::ui;

namespace {

// A design on the example cap with one Cauchy net, analysed as the report does.
DocumentState capDesign() { return test::capCauchyDesign(8); }

bool isNiceStep(double step) {
  const double f = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
  return std::abs(f - 1) < 1e-9 || std::abs(f - 2) < 1e-9 || std::abs(f - 5) < 1e-9;
}

}  // namespace

class TestAnalysisReport : public QObject {
  Q_OBJECT
 private slots:
  void tickStepsAreOneTwoOrFiveTimesAPowerOfTen() {
    for (double span : {409.3, 62.0, 251.0, 1.0, 7.3e-4, 3.0e-16, 1e9, 0.95}) {
      const double step = niceTickStep(span, 6);
      QVERIFY2(isNiceStep(step), qPrintable(QString("%1 → %2").arg(span).arg(step)));
      const double ticks = span / step;
      QVERIFY2(ticks >= 2 && ticks <= 12, qPrintable(QString("%1 → %2 ticks").arg(span).arg(ticks)));
    }
    QCOMPARE(niceTickStep(0), 1.0);
    QCOMPARE(niceTickStep(std::nan("")), 1.0);
  }

  // Every text of every figure fits at the default 1200 × 800 (the check
  // itself finds the elided labels of a chart squeezed to 260 × 160).
  void theFiguresHaveNoClippedText() {
    const DocumentState s = capDesign();
    const AnalysisResult r = analyzeDesign(s, 0, ParamRect{-3, -3, 3, 3});
    QVERIFY2(r.hazzidakis && r.distributions, r.hazzidakisError.c_str());
    std::vector<std::unique_ptr<QChart>> charts;
    charts.emplace_back(makeBudgetChart(r));
    charts.emplace_back(makeHistogramChart(r.distributions->shear, "Shear |γ| per vertex", "shear |γ| (degrees)",
                                           {{45, "γmax = 45°", Qt::red}}));
    charts.emplace_back(makeHistogramChart(r.distributions->deviationHistogram, "Distance to the guide per vertex",
                                           "distance (model units; ℓ = 8)", {}, 8e-3));
    for (auto& c : charts) {
      const QStringList clipped = clippedChartTexts(c.get(), QSize(1200, 800));
      QVERIFY2(clipped.isEmpty(), qPrintable(c->title() + ": " + clipped.join("; ")));
      for (QAbstractAxis* a : c->axes()) {
        auto* v = qobject_cast<QValueAxis*>(a);
        if (v && v->tickType() == QValueAxis::TicksDynamic) QVERIFY2(isNiceStep(v->tickInterval()), qPrintable(c->title()));
      }
    }
    std::unique_ptr<QChart> squeezed(makeBudgetChart(r));
    QVERIFY(!clippedChartTexts(squeezed.get(), QSize(260, 160)).isEmpty());
  }

  void theShearHistogramMarksGammaMax() {
    Histogram h = makeHistogram({1, 2, 3, 10, 20}, 10);
    std::unique_ptr<QChart> c(makeHistogramChart(h, "shear", "degrees", {{45, "γmax = 45°", Qt::red}}));
    bool marker = false;
    for (QAbstractSeries* s : c->series())
      if (auto* line = qobject_cast<QLineSeries*>(s); line && line->name() == "γmax = 45°")
        marker = line->count() == 2 && line->at(0).x() == 45 && line->at(1).x() == 45;
    QVERIFY(marker);
    // The axis reaches γmax even when every vertex is far below it.
    for (QAbstractAxis* a : c->axes(Qt::Horizontal)) QVERIFY(qobject_cast<QValueAxis*>(a)->max() >= 45);
  }

  // The paper's vertex-defect K of a fine net (thousands of degrees) must not
  // squash 2π and 4γmax: the axis stops at twice 2π, the value is in the label.
  void aHugeValueDoesNotSquashTheBudgets() {
    AnalysisResult r;
    r.budget.guide.total = 4 * kPi;
    r.budget.shearBudget = kPi;
    r.budget.hazzidakisBudget = 2 * kPi;
    r.budget.net = NetCurvature{};
    r.budget.net->total = 250.9;  // 14,375.5°
    r.budget.net->covered = -4.3;
    std::unique_ptr<QChart> c(makeBudgetChart(r));
    double top = 0;
    for (QAbstractAxis* a : c->axes(Qt::Horizontal)) top = qobject_cast<QValueAxis*>(a)->max();
    QVERIFY2(top >= 720 && top <= 1000, qPrintable(QString::number(top)));
    bool labelled = false;
    for (QAbstractAxis* a : c->axes(Qt::Vertical))
      for (const QString& cat : qobject_cast<QBarCategoryAxis*>(a)->categories()) labelled |= cat.contains("1437") && cat.contains("off scale");
    QVERIFY(labelled);
  }

  // The picture of the net is the net, in its shear colours, over the grey guide.
  void theNetPictureShowsTheNetOverTheGuide() {
    const DocumentState s = capDesign();
    const QImage img = renderNetPicture(s.guide.get(), s.nets[0].net, kPi / 4, QSize(400, 300));
    QCOMPARE(img.size(), QSize(400, 300));
    int grey = 0, coloured = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        const QColor c = img.pixelColor(x, y);
        if (c == Qt::white) continue;
        (std::abs(c.red() - c.blue()) < 8 && std::abs(c.green() - c.blue()) < 8 ? grey : coloured)++;
      }
    QVERIFY2(coloured > 0.25 * img.width() * img.height(), qPrintable(QString("%1 coloured, %2 grey").arg(coloured).arg(grey)));
  }

  // A closed-loop zig-zag net is a cylinder (§3.3, Fig. 7): its pattern is the
  // unrolled parameter domain, every wire one ℓ on the sheet (the seam's wires
  // once ran diagonally across it), and its sheet is Table 1's.
  void aCylindersPatternHasOnlyShortWiresAndTable1sSheet() {
    const GuideSurface vase = makeExampleGuide("vase");
    const GuideQueries q(vase);
    IntegrationOptions o;
    o.edgeLength = 7;
    o.angle = 80 * kPi / 180;
    const BoundingBox& box = vase.boundingBox();
    const GuideCurve loop = planeSectionNear(vase, box.center(), Vec3::UnitZ(), box.center() + Vec3(box.size().x(), 0, 0));
    const ChebyshevNet net = integrateZigZag(q, loop, o).net;
    QCOMPARE(net.topology(), NetTopology::Cylinder);
    const auto wires = patternWires(net);
    QVERIFY(!wires.empty());
    for (const auto& [a, b] : wires) {
      const double length = net.edgeLength() * std::hypot(b[0] - a[0], b[1] - a[1]);
      QVERIFY2(length <= net.edgeLength() * std::sqrt(2.0) + 1e-12, qPrintable(QString("(%1, %2)–(%3, %4)").arg(a[0]).arg(a[1]).arg(b[0]).arg(b[1])));
    }
    QTemporaryDir dir;
    const FlattenedNetInfo info = writeFlattenedNet(net, QDir(dir.path()).filePath("p.svg"));
    const Table1Row row = table1Row(net, kPi / 4);
    QCOMPARE(info.sheetWidth, row.sheetWidth);
    QCOMPARE(info.sheetHeight, row.sheetHeight);
  }

  void theReportPdfIsADocument() {
    const DocumentState s = capDesign();
    const AnalysisResult r = analyzeDesign(s, 0, ParamRect{-3, -3, 3, 3});
    QTemporaryDir dir;
    const QStringList files = writeAnalysisReport(r, analysisMeta(s, 0, "cap.wmd", "test"), s, 0, dir.path());
    QFile pdf(QDir(dir.path()).filePath("report.pdf"));
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    const QByteArray bytes = pdf.readAll();
    // Title page, tables, and the three figures.
    QCOMPARE(bytes.count("/Type /Page\n") + bytes.count("/Type /Page\r") + bytes.count("/Type /Page "), qsizetype(5));
    QFile html(QDir(dir.path()).filePath("report.html"));
    QVERIFY(html.open(QIODevice::ReadOnly));
    const QString page = QString::fromUtf8(html.readAll());
    QVERIFY(!page.contains("%%"));  // "95%", not "95%%"
    for (const char* what : {"selected block", "dual rectangle", "self-intersections", "the net covers", "generated", "net.png", "pattern.png",
                             "optimality (KKT residual)", "unbalanced force"})
      QVERIFY2(page.contains(what), what);
  }
};

QTEST_MAIN(TestAnalysisReport)
#include "test_analysis_report.moc"
