#include "report/analysis_report.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QDir>
#include <QGraphicsScene>
#include <QHorizontalBarSeries>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QPdfWriter>
#include <QBuffer>
#include <QSvgGenerator>
#include <QValueAxis>

#include <cmath>
#include <memory>

#include "core/atomic_file.h"
#include "core/error.h"

namespace wm::ui {
namespace {

void saveText(const QString& path, const QByteArray& bytes) {
  writeFileAtomically(path.toStdString(), std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())));
}

void paintChart(QPainter& painter, QChart* chart, const QRectF& target) {
  QGraphicsScene scene;
  scene.addItem(chart);
  chart->resize(target.size());
  scene.render(&painter, target, QRectF(QPointF(0, 0), target.size()));
  scene.removeItem(chart);
}

// One figure as PNG and SVG.
QStringList writeFigure(QChart* chart, const QString& stem, int width, int height) {
  QImage image(width, height, QImage::Format_ARGB32);
  image.fill(Qt::white);
  {
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    paintChart(p, chart, QRectF(0, 0, width, height));
  }
  // Rendered into memory, then written whole (core/atomic_file.h): a full
  // disk is an error, never a truncated figure.
  QBuffer png;
  png.open(QIODevice::WriteOnly);
  if (!image.save(&png, "PNG")) throw WireMeshError(ErrorKind::Io, (stem + ".png").toStdString() + ": the PNG could not be encoded");
  saveText(stem + ".png", png.data());
  QBuffer svgFile;
  svgFile.open(QIODevice::WriteOnly);
  QSvgGenerator svg;
  svg.setOutputDevice(&svgFile);
  svg.setSize(QSize(width, height));
  svg.setViewBox(QRect(0, 0, width, height));
  {
    QPainter p(&svg);
    paintChart(p, chart, QRectF(0, 0, width, height));
  }
  saveText(stem + ".svg", svgFile.data());
  return {stem + ".png", stem + ".svg"};
}

QString deg(double rad) { return QString::number(rad * 180 / kPi, 'f', 2) + "°"; }
QString esc(const QString& s) { return s.toHtmlEscaped(); }

QByteArray histogramCsv(const Histogram& h) {
  QByteArray out = "bin_lo,bin_hi,count\n";
  for (size_t b = 0; b < h.counts.size(); ++b)
    out += QByteArray::number(h.lo + b * h.binWidth(), 'g', 10) + "," + QByteArray::number(h.lo + (b + 1) * h.binWidth(), 'g', 10) +
           "," + QByteArray::number(h.counts[b]) + "\n";
  return out;
}

QJsonObject histogramJson(const Histogram& h) {
  QJsonArray counts, pct;
  for (int c : h.counts) counts.append(c);
  for (double p : h.percentiles) pct.append(p);
  return {{"lo", h.lo}, {"hi", h.hi}, {"counts", counts}, {"total", h.total}, {"mean", h.mean}, {"min", h.min}, {"max", h.max},
          {"percentiles50_90_95_99", pct}};
}

}  // namespace

QChart* makeHistogramChart(const Histogram& h, const QString& title, const QString& unit) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->legend()->hide();
  auto* set = new QBarSet(title);
  set->setColor(QColor(31, 119, 180));
  for (int c : h.counts) *set << c;
  auto* series = new QBarSeries;
  series->append(set);
  series->setBarWidth(1.0);
  chart->addSeries(series);
  auto* x = new QBarCategoryAxis;
  QStringList labels;
  // Every fifth bin edge labelled; the others get distinct blank labels
  // (categories must differ).
  for (size_t b = 0; b < h.counts.size(); ++b)
    labels << (b % (h.counts.size() >= 20 ? 10 : 5) == 0 ? QString::number(h.lo + b * h.binWidth(), 'g', 3)
                                                         : QString(" ").repeated(static_cast<int>(b) + 1));
  x->append(labels);
  x->setTitleText(unit);
  auto* y = new QValueAxis;
  y->setTitleText(QObject::tr("vertices"));
  y->setLabelFormat("%d");
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  int top = 1;
  for (int c : h.counts) top = std::max(top, c);
  y->setRange(0, top);
  return chart;
}

QChart* makeBudgetChart(const AnalysisResult& r) {
  auto* chart = new QChart;
  chart->setTitle(QObject::tr("Curvature budget: |∫K| against 4γmax and 2π (degrees)"));
  auto* measured = new QBarSet(QObject::tr("measured |∫K|"));
  measured->setColor(QColor(214, 39, 40));
  auto* budget = new QBarSet(QObject::tr("budget"));
  budget->setColor(QColor(150, 150, 150));
  QStringList cats;
  auto add = [&](const QString& name, double m, double b) {
    cats << name;
    *measured << m * 180 / kPi;
    *budget << b * 180 / kPi;
  };
  add(QObject::tr("guide"), std::abs(r.budget.guide.total), 0);
  if (r.budget.covered) add(QObject::tr("under the net"), std::abs(r.budget.covered->total), 0);
  if (r.budget.net) add(QObject::tr("net's own K"), std::abs(r.budget.net->total), 0);
  if (r.hazzidakis) add(QObject::tr("rectangle 2π − Σα"), std::abs(r.hazzidakis->hazzidakis), 0);
  add(QObject::tr("4γmax"), 0, r.budget.shearBudget);
  add(QObject::tr("2π"), 0, r.budget.hazzidakisBudget);
  auto* series = new QHorizontalBarSeries;
  series->append(measured);
  series->append(budget);
  chart->addSeries(series);
  auto* y = new QBarCategoryAxis;
  y->append(cats);
  auto* x = new QValueAxis;
  x->setTitleText(QObject::tr("degrees"));
  chart->addAxis(y, Qt::AlignLeft);
  chart->addAxis(x, Qt::AlignBottom);
  series->attachAxis(x);
  series->attachAxis(y);
  double top = 360;
  for (int k = 0; k < measured->count(); ++k) top = std::max(top, measured->at(k));
  x->setRange(0, top * 1.05);
  return chart;
}

QStringList writeAnalysisReport(const AnalysisResult& r, const ReportInfo& info, const QString& dir, int width, int height) {
  if (!QDir().mkpath(dir)) throw WireMeshError(ErrorKind::Io, dir.toStdString() + ": the folder cannot be created");
  const QDir d(dir);
  QStringList written;
  // The figures: made once, drawn into PNG, SVG and the PDF.
  std::vector<std::pair<QString, std::unique_ptr<QChart>>> figures;
  figures.emplace_back("curvature_budget", makeBudgetChart(r));
  if (r.distributions) {
    figures.emplace_back("shear_histogram", makeHistogramChart(r.distributions->shear, QObject::tr("Shear |γ| per vertex"), "degrees"));
    figures.emplace_back("deviation_histogram", makeHistogramChart(r.distributions->deviationHistogram,
                                                                   QObject::tr("Distance to the guide per vertex"), "model units"));
  }
  for (auto& [stem, chart] : figures) written << writeFigure(chart.get(), d.filePath(stem), width, height);
  {
    const QString path = d.filePath("report.pdf");
    QBuffer f;
    f.open(QIODevice::WriteOnly);
    QPdfWriter pdf(&f);
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setPageOrientation(QPageLayout::Landscape);
    pdf.setResolution(150);
    pdf.setTitle(QObject::tr("Realizability report: %1").arg(info.title));
    QPainter p(&pdf);
    for (size_t k = 0; k < figures.size(); ++k) {
      if (k > 0) pdf.newPage();
      const QRect page = p.viewport();
      paintChart(p, figures[k].second.get(), QRectF(0, 0, page.width(), page.height()));
    }
    p.end();
    saveText(path, f.data());
    written << path;
  }
  // Data: CSV per figure, JSON of everything.
  const CurvatureBudget& b = r.budget;
  QByteArray budgetCsv = "quantity,radians\n";
  auto budgetRow = [&](const char* name, double v) { budgetCsv += QByteArray(name) + "," + QByteArray::number(v, 'g', 12) + "\n"; };
  budgetRow("guide_total", b.guide.total);
  budgetRow("guide_positive", b.guide.positive);
  budgetRow("guide_negative", b.guide.negative);
  budgetRow("guide_absolute", b.guide.absolute);
  if (b.covered) budgetRow("under_net_total", b.covered->total);
  if (b.net) budgetRow("net_own_K", b.net->total), budgetRow("net_cell_deficit", b.net->cellDeficit);
  if (r.hazzidakis) budgetRow("rectangle_2pi_minus_sum_alpha", r.hazzidakis->hazzidakis);
  budgetRow("shear_budget_4_gamma_max", b.shearBudget);
  budgetRow("hazzidakis_budget_2pi", b.hazzidakisBudget);
  saveText(d.filePath("curvature_budget.csv"), budgetCsv);
  written << d.filePath("curvature_budget.csv");
  QJsonObject root{{"format", "wiremesh-analysis"}, {"version", 1}, {"title", info.title}, {"net", info.netName}};
  root["curvatureBudget"] = QJsonObject{{"guideTotal", b.guide.total},
                                        {"guidePositive", b.guide.positive},
                                        {"guideNegative", b.guide.negative},
                                        {"underTheNet", b.covered ? QJsonValue(b.covered->total) : QJsonValue()},
                                        {"netOwnK", b.net ? QJsonValue(b.net->total) : QJsonValue()},
                                        {"shearBudget", b.shearBudget},
                                        {"fractionOfShearBudget", b.fractionOfShearBudget}};
  if (r.distributions) {
    saveText(d.filePath("shear_histogram.csv"), histogramCsv(r.distributions->shear));
    saveText(d.filePath("deviation_histogram.csv"), histogramCsv(r.distributions->deviationHistogram));
    written << d.filePath("shear_histogram.csv") << d.filePath("deviation_histogram.csv");
    root["shearHistogramDeg"] = histogramJson(r.distributions->shear);
    root["deviationHistogram"] = histogramJson(r.distributions->deviationHistogram);
  }
  if (r.hazzidakis) {
    const HazzidakisCheck& h = *r.hazzidakis;
    QByteArray csv = "quantity,value\n";
    csv += "rect," + QByteArray::number(h.rect.i0) + " " + QByteArray::number(h.rect.j0) + " " + QByteArray::number(h.rect.i1) + " " +
           QByteArray::number(h.rect.j1) + "\n";
    for (int k = 0; k < 4; ++k) csv += "corner_angle_" + QByteArray::number(k) + "_rad," + QByteArray::number(h.cornerAngles[k], 'g', 12) + "\n";
    csv += "two_pi_minus_sum_alpha," + QByteArray::number(h.hazzidakis, 'g', 12) + "\n";
    csv += "net_sum_K_v," + QByteArray::number(h.netCurvature, 'g', 12) + "\n";
    csv += "skew_term," + QByteArray::number(h.skewTerm, 'g', 12) + "\n";
    csv += "identity_residual," + QByteArray::number(h.identityResidual, 'g', 6) + "\n";
    if (h.guideCurvatureDual) csv += "guide_dual," + QByteArray::number(*h.guideCurvatureDual, 'g', 12) + "\n";
    saveText(d.filePath("hazzidakis.csv"), csv);
    written << d.filePath("hazzidakis.csv");
    root["hazzidakis"] = QJsonObject{{"rect", QJsonArray{h.rect.i0, h.rect.j0, h.rect.i1, h.rect.j1}},
                                     {"hazzidakis", h.hazzidakis},
                                     {"netCurvature", h.netCurvature},
                                     {"skewTerm", h.skewTerm},
                                     {"identityResidual", h.identityResidual},
                                     {"verdict", QString::fromStdString(h.verdict)}};
  }
  if (r.table1) {
    const Table1Row& t = *r.table1;
    saveText(d.filePath("table1.csv"), "vertices,K,shear_limit_deg,edge_length,cells,sheet_width,sheet_height\n" +
                                           QByteArray::number(t.vertices) + "," + QByteArray::number(t.curvature, 'g', 10) + "," +
                                           QByteArray::number(t.shearLimitDeg) + "," + QByteArray::number(t.edgeLength, 'g', 10) + "," +
                                           QByteArray::number(t.cells) + "," + QByteArray::number(t.sheetWidth, 'g', 10) + "," +
                                           QByteArray::number(t.sheetHeight, 'g', 10) + "\n");
    written << d.filePath("table1.csv");
    root["table1"] = QJsonObject{{"vertices", t.vertices}, {"K", t.curvature}, {"shearLimitDeg", t.shearLimitDeg},
                                 {"edgeLength", t.edgeLength}, {"cells", t.cells}, {"sheetWidth", t.sheetWidth},
                                 {"sheetHeight", t.sheetHeight}};
  }
  saveText(d.filePath("analysis.json"), QJsonDocument(root).toJson());
  written << d.filePath("analysis.json");
  // The HTML page: tables and the figures beside it (relative names only).
  QString html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
                 esc(QObject::tr("Realizability report: %1").arg(info.title)) +
                 "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
                 "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:4px 10px;text-align:left}"
                 "img{max-width:100%;border:1px solid #ddd;margin:1em 0}.verdict{font-weight:bold}</style></head><body>\n";
  html += "<h1>" + esc(QObject::tr("Realizability report: %1").arg(info.title)) + "</h1>\n";
  if (!info.netName.isEmpty()) html += "<p>" + esc(QObject::tr("Net: %1").arg(info.netName)) + "</p>\n";
  html += "<h2>Curvature budget</h2>\n<table><tr><th>quantity</th><th>∫K</th></tr>";
  html += "<tr><td>guide (total / positive / negative)</td><td>" + deg(b.guide.total) + " / " + deg(b.guide.positive) + " / " +
          deg(b.guide.negative) + "</td></tr>";
  if (b.covered) html += "<tr><td>guide under the net</td><td>" + deg(b.covered->total) + "</td></tr>";
  if (b.net) html += "<tr><td>the net's own K (vertex defects); its cells' deficit</td><td>" + deg(b.net->total) + "; " + deg(b.net->cellDeficit) + "</td></tr>";
  html += "<tr><td>budgets 4γmax / 2π</td><td>" + deg(b.shearBudget) + " / 360°</td></tr>";
  html += "<tr><td>share of 4γmax used</td><td>" + QString::number(100 * b.fractionOfShearBudget, 'f', 1) + "%</td></tr></table>\n";
  html += "<img src=\"curvature_budget.png\" alt=\"curvature budget\">\n";
  if (r.hazzidakis) {
    const HazzidakisCheck& h = *r.hazzidakis;
    html += "<h2>Hazzidakis check</h2>\n<p>" +
            esc(QString("cells [%1, %2) × [%3, %4)").arg(h.rect.i0).arg(h.rect.i1).arg(h.rect.j0).arg(h.rect.j1)) + "</p><table>";
    html += "<tr><td>corner angles</td><td>" + deg(h.cornerAngles[0]) + ", " + deg(h.cornerAngles[1]) + ", " + deg(h.cornerAngles[2]) +
            ", " + deg(h.cornerAngles[3]) + "</td></tr>";
    html += "<tr><td>2π − Σα</td><td>" + deg(h.hazzidakis) + "</td></tr>";
    html += "<tr><td>net Σ K_v = 2π − Σα + skew term</td><td>" + deg(h.netCurvature) + " (skew " + QString::number(h.skewTerm, 'g', 4) +
            ", residual " + QString::number(h.identityResidual, 'g', 2) + ")</td></tr>";
    if (h.guideCurvatureDual) html += "<tr><td>guide under it (dual rectangle)</td><td>" + deg(*h.guideCurvatureDual) + "</td></tr>";
    html += "</table>\n<p class=\"verdict\">" + esc(QString::fromStdString(h.verdict)) + "</p>\n";
  } else if (!r.hazzidakisError.empty()) {
    html += "<h2>Hazzidakis check</h2>\n<p>" + esc(QString::fromStdString(r.hazzidakisError)) + "</p>\n";
  }
  if (r.distributions) {
    const NetDistributions& dist = *r.distributions;
    auto stats = [&](const Histogram& h, const QString& unit) {
      return QString("mean %1%5, median %2%5, 95%% %3%5, max %4%5")
          .arg(h.mean, 0, 'g', 4).arg(h.percentiles[0], 0, 'g', 4).arg(h.percentiles[2], 0, 'g', 4).arg(h.max, 0, 'g', 4).arg(unit);
    };
    html += "<h2>Distributions</h2>\n<table><tr><td>shear |γ|</td><td>" + esc(stats(dist.shear, "°")) + "</td></tr>";
    html += "<tr><td>deviation</td><td>" + esc(stats(dist.deviationHistogram, "")) + "</td></tr>";
    html += "<tr><td>edge-length error</td><td>max " + QString::number(100 * dist.maxEdgeError, 'g', 3) + "%, mean " +
            QString::number(100 * dist.meanEdgeError, 'g', 3) + "%</td></tr>";
    html += "<tr><td>corners beyond γmax</td><td>" + QString::number(dist.cornersOverLimit) + " of " + QString::number(dist.corners) +
            "</td></tr></table>\n<img src=\"shear_histogram.png\" alt=\"shear histogram\">\n"
            "<img src=\"deviation_histogram.png\" alt=\"deviation histogram\">\n";
  }
  if (r.table1) {
    const Table1Row& t = *r.table1;
    html += "<h2>Table 1</h2>\n<table><tr><th>N</th><th>K</th><th>γmax</th><th>ℓ</th><th>cells</th><th>sheet</th></tr><tr><td>" +
            QString::number(t.vertices) + "</td><td>" + QString::number(t.curvature, 'g', 4) + "</td><td>" +
            QString::number(t.shearLimitDeg, 'g', 3) + "°</td><td>" + QString::number(t.edgeLength, 'g', 4) + "</td><td>" +
            QString::number(t.cells) + "</td><td>" + QString::number(t.sheetWidth, 'g', 5) + " × " + QString::number(t.sheetHeight, 'g', 5) +
            "</td></tr></table>\n";
  }
  html += "<p>Data: <a href=\"analysis.json\">analysis.json</a>, <a href=\"curvature_budget.csv\">curvature_budget.csv</a>; "
          "all figures in <a href=\"report.pdf\">report.pdf</a>.</p>\n</body></html>\n";
  saveText(d.filePath("report.html"), html.toUtf8());
  written << d.filePath("report.html");
  return written;
}

}  // namespace wm::ui
