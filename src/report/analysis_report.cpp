#include "report/analysis_report.h"

#include <QAreaSeries>
#include <QBarCategoryAxis>
#include <QBarSet>
#include <QBuffer>
#include <QChart>
#include <QDir>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QHorizontalStackedBarSeries>
#include <QImage>
#include <QJsonDocument>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <QTextDocument>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/atomic_file.h"
#include "core/error.h"
#include "report/flattened_net.h"
#include "report/net_picture.h"

namespace wm::ui {
namespace {

constexpr double kDeg = 180 / kPi;

void saveText(const QString& path, const QByteArray& bytes) {
  writeFileAtomically(path.toStdString(), std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())));
}

QByteArray pngBytes(const QImage& image, const QString& path) {
  QBuffer png;
  png.open(QIODevice::WriteOnly);
  if (!image.save(&png, "PNG")) throw WireMeshError(ErrorKind::Io, path.toStdString() + ": the PNG could not be encoded");
  return png.data();
}

// Lays the chart out at `logical` size (its fonts are sized for that) and
// draws it scaled into `target`; an empty `logical` is the target's own size.
void paintChart(QPainter& painter, QChart* chart, const QRectF& target, QSizeF logical = {}) {
  if (logical.isEmpty()) logical = target.size();
  QGraphicsScene scene;
  scene.addItem(chart);
  chart->resize(logical);
  scene.render(&painter, target, QRectF(QPointF(0, 0), logical));
  scene.removeItem(chart);
}

QImage chartImage(QChart* chart, int width, int height) {
  QImage image(width, height, QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  paintChart(p, chart, QRectF(0, 0, width, height));
  return image;
}

// One figure as PNG and SVG. Rendered into memory, then written whole
// (core/atomic_file.h): a full disk is an error, never a truncated figure.
QStringList writeFigure(QChart* chart, const QString& stem, int width, int height) {
  saveText(stem + ".png", pngBytes(chartImage(chart, width, height), stem + ".png"));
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

// Degrees with as many decimals as the size needs (none above 100°).
QString degText(double deg) { return QString::number(deg, 'f', std::abs(deg) < 10 ? 2 : std::abs(deg) < 100 ? 1 : 0) + "°"; }
QString deg(double rad) { return degText(rad * kDeg); }
QString num(double v, int digits = 5) { return QString::number(v, 'g', digits); }
QString esc(const QString& s) { return s.toHtmlEscaped(); }

// A printf format with the decimals a tick step needs.
QString tickFormat(double step) {
  if (step < 1e-3 || step >= 1e7) return "%.3g";  // 1e-16, not 0.0000000000000001
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return QString("%.%1f").arg(decimals);
}

void niceAxis(QValueAxis* axis, double lo, double hi, int targetTicks, bool integers) {
  double step = niceTickStep(hi - lo, targetTicks);
  if (integers) step = std::max(step, 1.0);
  const double a = std::floor(lo / step + 1e-9) * step, b = std::ceil(hi / step - 1e-9) * step;
  axis->setRange(a, b > a ? b : a + step);
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setTickAnchor(a);
  axis->setTickInterval(step);
  axis->setLabelFormat(integers ? QString("%d") : tickFormat(step));
}

QByteArray histogramCsv(const Histogram& h) {
  QByteArray out = "bin_lo,bin_hi,count\n";
  for (size_t b = 0; b < h.counts.size(); ++b)
    out += QByteArray::number(h.lo + b * h.binWidth(), 'g', 10) + "," + QByteArray::number(h.lo + (b + 1) * h.binWidth(), 'g', 10) +
           "," + QByteArray::number(h.counts[b]) + "\n";
  return out;
}

}  // namespace

double niceTickStep(double span, int targetTicks) {
  if (!(span > 0) || !std::isfinite(span)) return 1;
  const double raw = span / std::max(1, targetTicks);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * p;
}

QChart* makeHistogramChart(const Histogram& h, const QString& title, const QString& unit, const std::vector<ChartMarker>& markers,
                           double minSpan) {
  auto* chart = new QChart;
  chart->setTitle(title);
  // The bins as one stepped outline filled down to zero, on a numeric axis.
  auto* outline = new QLineSeries;
  int top = 1;
  const size_t bins = std::max<size_t>(h.counts.size(), 1);
  QString name = QObject::tr("%1 vertices in %2 bins").arg(h.total).arg(h.counts.size());
  if (h.hi - h.lo < minSpan / bins) {
    // All of it narrower than one bin of the shown axis: one bar, and the
    // legend says how narrow (a net on its guide: distances of 1e-16).
    const double w = minSpan / bins;
    outline->append(h.lo, 0);
    outline->append(h.lo, h.total);
    outline->append(h.lo + w, h.total);
    outline->append(h.lo + w, 0);
    top = std::max(top, h.total);
    name = QObject::tr("all %1 vertices within [%2, %3]").arg(h.total).arg(num(h.min, 3), num(h.max, 3));
  } else {
    const double w = h.binWidth();
    outline->append(h.lo, 0);
    for (size_t b = 0; b < h.counts.size(); ++b) {
      outline->append(h.lo + b * w, h.counts[b]);
      outline->append(h.lo + (b + 1) * w, h.counts[b]);
      top = std::max(top, h.counts[b]);
    }
    outline->append(h.hi, 0);
  }
  auto* area = new QAreaSeries(outline);
  area->setName(name);
  area->setColor(QColor(31, 119, 180));
  area->setBorderColor(QColor(20, 80, 130));
  chart->addSeries(area);
  double xLo = h.lo, xHi = h.hi > h.lo ? h.hi : h.lo + 1;
  for (const ChartMarker& m : markers) xLo = std::min(xLo, m.x), xHi = std::max(xHi, m.x + 0.04 * (xHi - xLo));
  // Qt Charts drops an axis whose span is near rounding (a net lying on its
  // guide: distances of 1e-16); the caller's floor keeps it readable.
  xHi = std::max(xHi, xLo + minSpan);
  auto* x = new QValueAxis;
  x->setTitleText(unit);
  niceAxis(x, xLo, xHi, 8, false);
  auto* y = new QValueAxis;
  y->setTitleText(QObject::tr("vertices"));
  niceAxis(y, 0, top * 1.05, 5, true);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  area->attachAxis(x);
  area->attachAxis(y);
  for (const ChartMarker& m : markers) {
    auto* line = new QLineSeries;
    line->setName(m.label);
    line->append(m.x, 0);
    line->append(m.x, y->max());
    QPen pen(m.colour, 2.5, Qt::DashLine);
    line->setPen(pen);
    chart->addSeries(line);
    line->attachAxis(x);
    line->attachAxis(y);
  }
  chart->legend()->setAlignment(Qt::AlignBottom);
  return chart;
}

QChart* makeBudgetChart(const AnalysisResult& r) {
  struct Bar {
    QString name;
    double degrees;
    bool budget;
  };
  std::vector<Bar> bars;
  const CurvatureBudget& b = r.budget;
  bars.push_back({QObject::tr("guide, whole"), std::abs(b.guide.total) * kDeg, false});
  if (b.covered) bars.push_back({QObject::tr("guide under the net"), std::abs(b.covered->total) * kDeg, false});
  if (b.net) {
    bars.push_back({QObject::tr("the net covers"), std::abs(b.net->covered) * kDeg, false});
    bars.push_back({QObject::tr("net vertex defects (Table 1 K)"), std::abs(b.net->total) * kDeg, false});
  }
  if (r.hazzidakis) {
    const HazzidakisCheck& h = *r.hazzidakis;
    bars.push_back({QObject::tr("selected block"), std::abs(h.curvatureUsed) * kDeg, false});
    bars.push_back({QObject::tr("dual rectangle 2π − Σα"), std::abs(h.hazzidakis) * kDeg, false});
  }
  bars.push_back({QObject::tr("budget 4γmax (one rectangle)"), b.shearBudget * kDeg, true});
  if (b.domainCorners && !b.domainIsRectangle)
    bars.push_back({QObject::tr("the net's domain: %1·γmax").arg(*b.domainCorners), b.domainShearBound * kDeg, true});
  bars.push_back({QObject::tr("budget 2π"), 360, true});
  // The scale: 2π and the budgets always readable; values beyond twice 2π
  // are cut at the axis and their value goes in the label.
  double largest = 360;
  for (const Bar& bar : bars)
    if (bar.degrees <= 720) largest = std::max(largest, bar.degrees);
  const double step = niceTickStep(1.1 * largest, 8);
  const double axisTop = std::ceil(1.1 * largest / step) * step;
  auto* chart = new QChart;
  chart->setTitle(b.domainCorners && !b.domainIsRectangle
                      ? QObject::tr("Curvature budget: |∫K| against 4γmax and 2π (one rectangle) and the net's own bound")
                      : QObject::tr("Curvature budget: |∫K| against 4γmax and 2π"));
  auto* measured = new QBarSet(QObject::tr("measured |∫K|"));
  measured->setColor(QColor(214, 39, 40));
  auto* budget = new QBarSet(QObject::tr("budget"));
  budget->setColor(QColor(150, 150, 150));
  QStringList categories;
  // Bottom to top: reversed, so the chart reads top-down like the table.
  for (auto it = bars.rbegin(); it != bars.rend(); ++it) {
    const bool off = it->degrees > axisTop;
    categories << QString("%1  %2%3").arg(it->name, degText(it->degrees), off ? QObject::tr(" (off scale)") : QString());
    *measured << (it->budget ? 0.0 : std::min(it->degrees, axisTop));
    *budget << (it->budget ? it->degrees : 0.0);
  }
  auto* series = new QHorizontalStackedBarSeries;
  series->append(measured);
  series->append(budget);
  series->setBarWidth(0.7);
  chart->addSeries(series);
  auto* y = new QBarCategoryAxis;
  y->append(categories);
  auto* x = new QValueAxis;
  x->setTitleText(QObject::tr("degrees"));
  x->setRange(0, axisTop);
  x->setTickType(QValueAxis::TicksDynamic);
  x->setTickAnchor(0);
  x->setTickInterval(step);
  x->setLabelFormat(tickFormat(step));
  chart->addAxis(y, Qt::AlignLeft);
  chart->addAxis(x, Qt::AlignBottom);
  series->attachAxis(x);
  series->attachAxis(y);
  chart->legend()->setAlignment(Qt::AlignBottom);
  return chart;
}

void makeCompact(QChart* chart) {
  chart->legend()->hide();
  for (QAbstractAxis* a : chart->axes()) {
    auto* v = qobject_cast<QValueAxis*>(a);
    if (!v || v->tickType() != QValueAxis::TicksDynamic) continue;
    const bool integers = v->labelFormat() == "%d";
    // Long labels (1e-06) get fewer ticks.
    const bool wide = v->labelFormat() == "%.3g";
    niceAxis(v, v->min(), v->max(), wide ? 2 : 3, integers);
  }
}

QStringList clippedChartTexts(QChart* chart, QSize size) {
  QGraphicsScene scene;
  scene.addItem(chart);
  chart->resize(size);
  // Lay out as rendering would.
  QImage probe(size, QImage::Format_ARGB32);
  {
    QPainter p(&probe);
    scene.render(&p, QRectF(QPointF(0, 0), size), QRectF(QPointF(0, 0), size));
  }
  QStringList out;
  const QRectF bounds(QPointF(0, 0), size);
  for (QGraphicsItem* item : scene.items()) {
    if (!item->isVisible()) continue;
    QString text;
    if (auto* t = dynamic_cast<QGraphicsTextItem*>(item)) text = t->toPlainText();
    else if (auto* s = dynamic_cast<QGraphicsSimpleTextItem*>(item)) text = s->text();
    else continue;
    if (text.isEmpty()) continue;
    if (text.contains(QChar(0x2026)) || text.contains("...")) out << text + " (elided)";
    else if (!bounds.adjusted(-1, -1, 1, 1).contains(item->sceneBoundingRect())) out << text + " (outside the figure)";
  }
  scene.removeItem(chart);
  return out;
}

namespace {

// Tables as HTML: the same markup goes into report.html and, through
// QTextDocument, into report.pdf (its border attributes are what
// QTextDocument draws; the page's CSS styles them in a browser).
const char* kTable = "<table border=\"1\" cellspacing=\"0\" cellpadding=\"4\">";

QString row(const QString& a, const QString& b) { return "<tr><td>" + a + "</td><td>" + b + "</td></tr>"; }

QString designHtml(const AnalysisResult& r, const AnalysisMeta& m) {
  QString h = "<h2>Design</h2>" + QString(kTable);
  h += row("project", esc(QString::fromStdString(m.project)));
  h += row("guide", esc(QString::fromStdString(m.guide)));
  if (m.netIndex >= 0) h += row("net", esc(QString::fromStdString(m.netName)) + QString(" (net %1)").arg(m.netIndex));
  h += row("edge length ℓ", num(m.edgeLength, 6) + " " + esc(QString::fromStdString(m.unit)));
  h += row("shear limit γmax", degText(m.shearLimit * kDeg));
  h += row("generated", esc(QString::fromStdString(m.generated)) + ", WireMesh Workbench " + esc(QString::fromStdString(m.softwareVersion)));
  h += "</table>";
  if (r.table1) {
    const Table1Row& t = *r.table1;
    h += "<h2>Table 1 (§5)</h2>" + QString(kTable) +
         "<tr><th>N (vertices)</th><th>K (vertex defects)</th><th>γmax</th><th>ℓ</th><th>cells</th><th>sheet (" + esc(QString::fromStdString(m.unit)) + ")</th></tr>"
         "<tr><td>" +
         QString::number(t.vertices) + "</td><td>" + deg(t.curvature) + "</td><td>" + degText(t.shearLimitDeg) + "</td><td>" +
         num(t.edgeLength, 4) + "</td><td>" + QString::number(t.cells) + "</td><td>" + num(t.sheetWidth) + " × " +
         num(t.sheetHeight) + "</td></tr></table>";
  }
  if (r.distributions) {
    const NetDistributions& d = *r.distributions;
    h += "<h2>Constraints and contacts</h2>" + QString(kTable);
    h += row("edge-length error", QString("max %1%, mean %2%").arg(num(100 * d.maxEdgeError, 3), num(100 * d.meanEdgeError, 3)));
    h += row("corners beyond γmax", QString("%1 of %2 (by up to %3)").arg(d.cornersOverLimit).arg(d.corners).arg(degText(d.maxShearViolationDeg)));
    if (r.selfIntersections) {
      const SelfIntersectionReport& si = *r.selfIntersections;
      QString where;
      for (size_t k = 0; k < std::min<size_t>(si.pairs.size(), 4); ++k) {
        const auto& ij = si.ij[k];
        const Vec3& at = si.locations[k];
        where += QString("%1(%2, %3)×(%4, %5) at (%6 %7 %8)")
                     .arg(k ? ", " : "; ")
                     .arg(ij[0]).arg(ij[1]).arg(ij[2]).arg(ij[3])
                     .arg(num(at.x(), 4), num(at.y(), 4), num(at.z(), 4));
      }
      if (si.pairs.size() > 4) where += ", … (analysis.json lists all)";
      h += row("self-intersections", QString("%1 crossing cell pairs (%2 cells)").arg(si.pairs.size()).arg(si.cells) + esc(where));
    }
    h += row("parametric overlaps", QString("%1 live cells share their (i, j) with another").arg(r.parametricOverlapCells));
    // Whether the net is an optimum's candidate of the problem "optimize"
    // poses (a report read later should say whether it was optimized).
    if (r.stationarity)
      h += row("optimality (KKT residual)", esc(QString::fromStdString(stationarityText(*r.stationarity))));
    else if (!r.stationarityError.empty())
      h += row("optimality (KKT residual)", "not measured: " + esc(QString::fromStdString(r.stationarityError)));
    h += "</table>";
  }
  return h;
}

QString analysisHtml(const AnalysisResult& r, const AnalysisMeta& m) {
  const QString unit = esc(QString::fromStdString(m.unit));
  const CurvatureBudget& b = r.budget;
  QString h = "<h2>Curvature budget (§3.1)</h2>" + QString(kTable) + "<tr><th>quantity</th><th>∫K</th></tr>";
  h += row("guide, whole (total / positive / negative)", deg(b.guide.total) + " / " + deg(b.guide.positive) + " / " + deg(b.guide.negative));
  if (b.covered) h += row("guide under the net", deg(b.covered->total));
  if (b.region) h += row("guide in the region", deg(b.region->total));
  if (b.net) {
    h += row("the net covers (Gauss–Bonnet of its boundary wires)", deg(b.net->covered));
    h += row("net vertex defects Σ K_v (Table 1's K); its skew cells' deficit", deg(b.net->total) + "; " + deg(b.net->cellDeficit));
  }
  h += row("budgets 4γmax / 2π", deg(b.shearBudget) + " / 360°");
  h += row(b.covered ? "share of 4γmax used by the guide under the net (one axis-aligned rectangle's bound)"
                     : "share of 4γmax used by the whole guide (one axis-aligned rectangle's bound)",
           QString::number(100 * b.fractionOfShearBudget, 'f', 1) + "%");
  if (b.domainCorners) {
    // §3.1: the bound that binds this net is its own domain's (parameterDomainCorners).
    const QString used = b.fractionOfDomainBound
                             ? QString::number(100 * *b.fractionOfDomainBound, 'f', 1) + "% used" +
                                   (b.overDomainBound() ? " (over)" : "")
                             : QString("a band round an axis-periodic cylinder: ∫K = 0");
    h += row(b.domainIsRectangle ? QString("the net's domain: one axis-aligned rectangle, bound 4γmax")
                                 : QString("the net's domain: %1 corners, bound %1·γmax = %2").arg(*b.domainCorners).arg(deg(b.domainShearBound)),
             used);
  }
  h += "</table>";
  if (r.hazzidakis) {
    const HazzidakisCheck& z = *r.hazzidakis;
    h += "<h2>Hazzidakis check (§3.1, Eq. 2)</h2>" + QString(kTable);
    h += "<tr><th></th><th>selected block</th><th>dual rectangle (what Eq. 2 measures)</th></tr>";
    h += QString("<tr><td>region</td><td>cells [%1, %2) × [%3, %4): %5 cells</td><td>between the corner cells' centres</td></tr>")
             .arg(z.rect.i0).arg(z.rect.i1).arg(z.rect.j0).arg(z.rect.j1).arg(z.rect.width() * z.rect.height());
    h += "<tr><td>area (" + unit + "²)</td><td>" + num(z.blockArea) + "</td><td>" + num(z.dualArea) + "</td></tr>";
    if (z.guideCurvatureCells)
      h += "<tr><td>guide's ∫K under it</td><td>" + deg(*z.guideCurvatureCells) + "</td><td>" + deg(*z.guideCurvatureDual) + "</td></tr>";
    h += "<tr><td>the net's value</td><td>" + deg(z.blockNetCurvature) + " (covers)</td><td>" + deg(z.hazzidakis) + " (2π − Σα)</td></tr>";
    h += "</table>" + QString(kTable);
    h += row("corner angles α", deg(z.cornerAngles[0]) + ", " + deg(z.cornerAngles[1]) + ", " + deg(z.cornerAngles[2]) + ", " + deg(z.cornerAngles[3]));
    h += row("identity Σ K_v = 2π − Σα + skew term",
             deg(z.netCurvature) + " (skew " + num(z.skewTerm, 4) + " rad, residual " + num(z.identityResidual, 2) + ")");
    h += "</table><p><b>" + esc(QString::fromStdString(z.verdict)) + "</b></p>";
  } else if (!r.hazzidakisError.empty()) {
    h += "<h2>Hazzidakis check (§3.1, Eq. 2)</h2><p>" + esc(QString::fromStdString(r.hazzidakisError)) + "</p>";
  }
  if (r.distributions) {
    const NetDistributions& d = *r.distributions;
    auto stats = [](const Histogram& hh, const QString& unit) {
      return QString("mean %1%5, median %2%5, 95% %3%5, max %4%5")
          .arg(num(hh.mean, 4), num(hh.percentiles[0], 4), num(hh.percentiles[2], 4), num(hh.max, 4), unit);
    };
    h += "<h2>Distributions (Fig. 10)</h2>" + QString(kTable);
    h += row("shear |γ| per vertex", esc(stats(d.shear, "°")));
    h += row("distance to the guide per vertex", esc(stats(d.deviationHistogram, " " + QString::fromStdString(m.unit))));
    h += "</table>";
  }
  return h;
}

const char* kDocumentStyle = "body{font-family:sans-serif;font-size:10pt;color:#222} h1{font-size:16pt} h2{font-size:12pt;margin-top:10px}"
                             " th{background:#eee;text-align:left} td,th{padding:3px 8px}";

// Draws `html` into `box`, scaled down if it is taller than the box: nothing
// runs off the page.
void drawHtml(QPainter& p, const QString& html, const QRectF& box) {
  QTextDocument doc;
  doc.setDefaultStyleSheet(kDocumentStyle);
  doc.setHtml(html);
  doc.setTextWidth(box.width());
  const double h = doc.size().height();
  const double scale = h > box.height() ? box.height() / h : 1.0;
  if (scale < 1) doc.setTextWidth(box.width() / scale);
  p.save();
  p.translate(box.topLeft());
  p.scale(scale, scale);
  doc.drawContents(&p);
  p.restore();
}

void drawImageFitted(QPainter& p, const QImage& image, const QRectF& box) {
  const QSizeF s = QSizeF(image.size()).scaled(box.size(), Qt::KeepAspectRatio);
  p.drawImage(QRectF(box.topLeft() + QPointF((box.width() - s.width()) / 2, 0), s), image);
}

}  // namespace

ReportPictures renderReportPictures(const DocumentState& state, int netIndex, double shearLimit, const std::string& netName) {
  ReportPictures p;
  if (netIndex < 0 || netIndex >= static_cast<int>(state.nets.size())) return p;
  const ChebyshevNet& net = state.nets[netIndex].net;
  if (net.liveCellCount() == 0) return p;
  p.net = renderNetPicture(state.guide.get(), net, shearLimit, QSize(1200, 900));
  FlattenedNetOptions o;
  o.caption = QString::fromStdString(netName);
  o.shadeShear = shearLimit;
  if (state.guide) o.unit = state.guide->lengthUnit();
  p.pattern = renderFlattenedNet(net, QSize(1200, 900), o);
  return p;
}

QStringList writeAnalysisReport(const AnalysisResult& r, const AnalysisMeta& meta, const DocumentState& state, int netIndex,
                                const QString& dir, int width, int height, const ReportPictures* given) {
  if (!QDir().mkpath(dir)) throw WireMeshError(ErrorKind::Io, dir.toStdString() + ": the folder cannot be created");
  const QDir d(dir);
  QStringList written;
  const ChebyshevNet* net =
      netIndex >= 0 && netIndex < static_cast<int>(state.nets.size()) ? &state.nets[netIndex].net : nullptr;
  const QString title = QObject::tr("Realizability report: %1").arg(QString::fromStdString(meta.project));
  // The figures: made once, drawn into PNG, SVG and the PDF.
  struct Figure {
    QString stem, caption;
    std::unique_ptr<QChart> chart;
  };
  std::vector<Figure> figures;
  figures.push_back({"curvature_budget",
                     QObject::tr("Curvature budget: the guide's |∫K| (whole, under the net), what the net covers, the selected block "
                                 "and Eq. 2's dual rectangle against 4γmax and 2π."),
                     std::unique_ptr<QChart>(makeBudgetChart(r))});
  if (r.distributions) {
    const double g = meta.shearLimit * kDeg;
    figures.push_back({"shear_histogram", QObject::tr("Shear |γ| per vertex (mean over its live cells' corners); dashed: γmax."),
                       std::unique_ptr<QChart>(makeHistogramChart(
                           r.distributions->shear, QObject::tr("Shear |γ| per vertex"), QObject::tr("shear |γ| (degrees)"),
                           {{g, QObject::tr("γmax = %1").arg(degText(g)), QColor(214, 39, 40)}}))});
    figures.push_back({"deviation_histogram", QObject::tr("Exact distance of each vertex to the guide (closest points)."),
                       std::unique_ptr<QChart>(makeHistogramChart(r.distributions->deviationHistogram,
                                                                  QObject::tr("Distance to the guide per vertex"),
                                                                  QObject::tr("distance (%2; ℓ = %1 %2)").arg(num(meta.edgeLength, 4), QString::fromStdString(meta.unit)),
                                                                  {}, 1e-3 * meta.edgeLength))});
  }
  for (Figure& f : figures) written << writeFigure(f.chart.get(), d.filePath(f.stem), width, height);
  // The net on its guide and the flattened pattern, as pictures.
  const ReportPictures pictures = given ? *given : renderReportPictures(state, netIndex, meta.shearLimit, meta.netName);
  const QImage &picture = pictures.net, &pattern = pictures.pattern;
  if (net && !picture.isNull()) {
    saveText(d.filePath("net.png"), pngBytes(picture, d.filePath("net.png")));
    saveText(d.filePath("pattern.png"), pngBytes(pattern, d.filePath("pattern.png")));
    written << d.filePath("net.png") << d.filePath("pattern.png");
  }
  {
    const QString path = d.filePath("report.pdf");
    QBuffer f;
    f.open(QIODevice::WriteOnly);
    QPdfWriter pdf(&f);
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setPageOrientation(QPageLayout::Landscape);
    pdf.setPageMargins(QMarginsF(12, 10, 12, 10), QPageLayout::Millimeter);
    pdf.setResolution(150);
    pdf.setTitle(title);
    pdf.setCreator("WireMesh Workbench " + QString::fromStdString(meta.softwareVersion));
    QPainter p(&pdf);
    const QRectF page(QPointF(0, 0), QSizeF(p.viewport().size()));
    // Page 1: the title block and the design, the picture and the pattern.
    const double titleHeight = 0.09 * page.height();
    drawHtml(p, "<h1>" + esc(title) + "</h1>", QRectF(page.left(), page.top(), page.width(), titleHeight));
    const QRectF body(page.left(), page.top() + titleHeight, page.width(), page.height() - titleHeight);
    const bool pictures = !picture.isNull();
    drawHtml(p, designHtml(r, meta), QRectF(body.left(), body.top(), pictures ? 0.52 * body.width() : body.width(), body.height()));
    if (pictures) {
      const QRectF right(body.left() + 0.55 * body.width(), body.top(), 0.45 * body.width(), body.height());
      const double captionHeight = 0.05 * body.height();
      const QRectF top(right.left(), right.top(), right.width(), 0.5 * right.height() - captionHeight);
      drawImageFitted(p, picture, top);
      drawHtml(p, "<p>" + QObject::tr("The net on the guide, cells shaded by shear (blue none, yellow at γmax, red beyond).") + "</p>",
               QRectF(right.left(), top.bottom(), right.width(), captionHeight));
      const QRectF bottom(right.left(), right.top() + 0.5 * right.height(), right.width(), 0.5 * right.height() - captionHeight);
      drawImageFitted(p, pattern, bottom);
      drawHtml(p, "<p>" + QObject::tr("The flattened pattern (the sheet to cut), shaded by shear.") + "</p>",
               QRectF(right.left(), bottom.bottom(), right.width(), captionHeight));
    }
    // Page 2: the analysis tables.
    pdf.newPage();
    drawHtml(p, analysisHtml(r, meta), page);
    // Then one figure a page, with its caption.
    for (Figure& fig : figures) {
      pdf.newPage();
      const double captionHeight = 0.06 * page.height();
      // Laid out as the 1200-pixel PNG is, so the PDF's text has the PNG's proportions.
      const QRectF target(page.left(), page.top(), page.width(), page.height() - captionHeight);
      paintChart(p, fig.chart.get(), target, QSizeF(width, width * target.height() / target.width()));
      drawHtml(p, "<p>" + esc(fig.caption) + "</p>", QRectF(page.left(), page.bottom() - captionHeight, page.width(), captionHeight));
    }
    p.end();
    saveText(path, f.data());
    written << path;
  }
  // Data: CSV per figure, JSON of everything (the `analyze --json` schema).
  const CurvatureBudget& b = r.budget;
  QByteArray budgetCsv = "quantity,radians\n";
  auto budgetRow = [&](const char* name, double v) { budgetCsv += QByteArray(name) + "," + QByteArray::number(v, 'g', 12) + "\n"; };
  budgetRow("guide_total", b.guide.total);
  budgetRow("guide_positive", b.guide.positive);
  budgetRow("guide_negative", b.guide.negative);
  budgetRow("guide_absolute", b.guide.absolute);
  if (b.covered) budgetRow("under_net_total", b.covered->total);
  if (b.net) {
    budgetRow("net_covered", b.net->covered);
    budgetRow("net_vertex_defects_K", b.net->total);
    budgetRow("net_cell_deficit", b.net->cellDeficit);
  }
  if (r.hazzidakis) {
    budgetRow("block_curvature_used", r.hazzidakis->curvatureUsed);
    budgetRow("dual_rectangle_2pi_minus_sum_alpha", r.hazzidakis->hazzidakis);
  }
  budgetRow("shear_budget_4_gamma_max", b.shearBudget);
  if (b.domainCorners) budgetRow("net_domain_bound_C_gamma_max", b.domainShearBound);
  budgetRow("hazzidakis_budget_2pi", b.hazzidakisBudget);
  saveText(d.filePath("curvature_budget.csv"), budgetCsv);
  written << d.filePath("curvature_budget.csv");
  if (r.distributions) {
    saveText(d.filePath("shear_histogram.csv"), histogramCsv(r.distributions->shear));
    saveText(d.filePath("deviation_histogram.csv"), histogramCsv(r.distributions->deviationHistogram));
    written << d.filePath("shear_histogram.csv") << d.filePath("deviation_histogram.csv");
  }
  if (r.hazzidakis) {
    const HazzidakisCheck& h = *r.hazzidakis;
    QByteArray csv = "quantity,value\n";
    auto line = [&](const char* name, double v) { csv += QByteArray(name) + "," + QByteArray::number(v, 'g', 12) + "\n"; };
    csv += "rect," + QByteArray::number(h.rect.i0) + " " + QByteArray::number(h.rect.j0) + " " + QByteArray::number(h.rect.i1) + " " +
           QByteArray::number(h.rect.j1) + "\n";
    for (int k = 0; k < 4; ++k) csv += "corner_angle_" + QByteArray::number(k) + "_rad," + QByteArray::number(h.cornerAngles[k], 'g', 12) + "\n";
    line("block_area", h.blockArea);
    line("block_net_covered", h.blockNetCurvature);
    if (h.guideCurvatureCells) line("block_guide", *h.guideCurvatureCells);
    line("dual_area", h.dualArea);
    line("dual_two_pi_minus_sum_alpha", h.hazzidakis);
    if (h.guideCurvatureDual) line("dual_guide", *h.guideCurvatureDual);
    line("net_sum_K_v", h.netCurvature);
    line("skew_term", h.skewTerm);
    line("identity_residual", h.identityResidual);
    saveText(d.filePath("hazzidakis.csv"), csv);
    written << d.filePath("hazzidakis.csv");
  }
  if (r.table1) {
    const Table1Row& t = *r.table1;
    saveText(d.filePath("table1.csv"), "vertices,K,shear_limit_deg,edge_length,cells,sheet_width,sheet_height\n" +
                                           QByteArray::number(t.vertices) + "," + QByteArray::number(t.curvature, 'g', 10) + "," +
                                           QByteArray::number(t.shearLimitDeg) + "," + QByteArray::number(t.edgeLength, 'g', 10) + "," +
                                           QByteArray::number(t.cells) + "," + QByteArray::number(t.sheetWidth, 'g', 10) + "," +
                                           QByteArray::number(t.sheetHeight, 'g', 10) + "\n");
    written << d.filePath("table1.csv");
  }
  saveText(d.filePath("analysis.json"), QJsonDocument(analysisJson(r, meta)).toJson());
  written << d.filePath("analysis.json");
  // The HTML page: the same tables and the figures beside it (relative names only).
  QString html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + esc(title) +
                 "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
                 "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:4px 10px;text-align:left}"
                 "th{background:#eee}img{max-width:100%;border:1px solid #ddd;margin:1em 0}.pics img{max-width:49%}</style></head><body>\n";
  html += "<h1>" + esc(title) + "</h1>\n" + designHtml(r, meta) + "\n";
  if (!picture.isNull())
    html += "<div class=\"pics\"><img src=\"net.png\" alt=\"the net on the guide\"> <img src=\"pattern.png\" alt=\"the flattened "
            "pattern\"></div>\n";
  html += analysisHtml(r, meta) + "\n";
  for (const Figure& f : figures) html += "<figure><img src=\"" + f.stem + ".png\" alt=\"" + esc(f.stem) + "\"><figcaption>" + esc(f.caption) + "</figcaption></figure>\n";
  html += "<p>Data: <a href=\"analysis.json\">analysis.json</a>, <a href=\"curvature_budget.csv\">curvature_budget.csv</a>; "
          "the whole report in <a href=\"report.pdf\">report.pdf</a>.</p>\n</body></html>\n";
  saveText(d.filePath("report.html"), html.toUtf8());
  written << d.filePath("report.html");
  return written;
}

}  // namespace wm::ui
