#include "report/comparison_plots.h"

#include <QChart>
#include <QDir>
#include <QGraphicsScene>
#include <QImage>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPainter>
#include <QScatterSeries>
#include <QBuffer>
#include <QSvgGenerator>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/atomic_file.h"
#include "core/error.h"

namespace wm::ui {
namespace {

struct MetricInfo {
  const char* title;
  const char* unit;
  double floor;  // the log axis' lowest value; smaller values are drawn there
};

// `unit`: the guide's length unit, for the distance (the design's, not a
// generic "model units": a report plot must say what its numbers are).
MetricInfo infoOf(ConvergenceMetric m, const std::string& unit) {
  switch (m) {
    case ConvergenceMetric::EdgeError: return {"Max edge-length error", "%", 1e-6};
    case ConvergenceMetric::ShearViolation: return {"Max shear beyond γmax", "°", 1e-4};
    case ConvergenceMetric::MeanDeviation: return {"Mean distance to the guide", unit.empty() ? "model units" : unit.c_str(), 1e-6};
    case ConvergenceMetric::Objective: return {"Objective w_fair·F_fair + F_close", "", 1e-9};
  }
  return {"", "", 1e-9};
}

double valueOf(const SolverMetrics& m, ConvergenceMetric metric) {
  switch (metric) {
    case ConvergenceMetric::EdgeError: return 100 * m.maxEdgeError;
    case ConvergenceMetric::ShearViolation: return m.maxShearViolationDeg;
    case ConvergenceMetric::MeanDeviation: return m.meanDeviation;
    case ConvergenceMetric::Objective: return m.fairness + m.closeness;
  }
  return 0;
}

const QColor kColours[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44), QColor(148, 103, 189)};

// Paints `charts` in a grid of `cols` columns onto `painter` over `area`.
void paintGrid(QPainter& painter, const QRectF& area, const std::vector<QChart*>& charts, int cols) {
  const int rows = static_cast<int>((charts.size() + cols - 1) / cols);
  const double w = area.width() / cols, h = area.height() / rows;
  for (size_t k = 0; k < charts.size(); ++k) {
    QGraphicsScene scene;
    scene.addItem(charts[k]);
    charts[k]->resize(w, h);
    const QRectF target(area.left() + (k % cols) * w, area.top() + (k / cols) * h, w, h);
    scene.render(&painter, target, QRectF(0, 0, w, h));
    scene.removeItem(charts[k]);
  }
}

}  // namespace

QChart* makeConvergenceChart(const SolverComparison& c, ConvergenceMetric metric, ConvergenceAxis axis) {
  const MetricInfo info = infoOf(metric, c.unit);
  auto* chart = new QChart;
  chart->setTitle(info.title);
  chart->legend()->setAlignment(Qt::AlignTop);
  auto* x = new QValueAxis;
  x->setTitleText(axis == ConvergenceAxis::Iteration ? "iteration" : "wall time (s)");
  x->setLabelFormat(axis == ConvergenceAxis::Iteration ? "%d" : "%.3g");
  auto* y = new QLogValueAxis;
  y->setBase(10);
  y->setLabelFormat("%.0e");
  y->setMinorTickCount(8);
  // Zero (a met shear limit, say) has no place on a log axis: say where it is drawn.
  y->setTitleText(QString("%1log; ≤ %2 drawn at %2)")
                      .arg(*info.unit ? QString::fromUtf8(info.unit) + " (" : QString("("))
                      .arg(info.floor, 0, 'g', 1));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  double xMax = 0, lo = 1e300, hi = 0;
  for (size_t k = 0; k < c.runs.size(); ++k) {
    auto* s = new QLineSeries;
    s->setName(QString::fromStdString(c.runs[k].backend));
    QPen pen(kColours[k % 4]);
    pen.setWidthF(2);
    s->setPen(pen);
    // The basin hop's constraints are soft on purpose (edge errors of a few
    // percent, shear past γmax): its points are marked, so the rise there
    // does not read as the backend failing.
    QScatterSeries* hop = nullptr;
    for (const SolverMetrics& m : c.runs[k].result.history) {
      const double t = axis == ConvergenceAxis::Iteration ? m.iteration : m.seconds;
      const double v = std::max(valueOf(m, metric), info.floor);
      s->append(t, v);
      if (m.stage == SolverStage::BasinHop) {
        if (!hop) {
          hop = new QScatterSeries;
          hop->setName(QString::fromStdString(c.runs[k].backend) + ": basin hop (soft constraints)");
          hop->setColor(kColours[k % 4]);
          hop->setBorderColor(kColours[k % 4]);
          hop->setMarkerSize(6);
        }
        hop->append(t, v);
      }
      xMax = std::max(xMax, t);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    for (QXYSeries* series : std::initializer_list<QXYSeries*>{s, hop}) {
      if (!series) continue;
      chart->addSeries(series);
      series->attachAxis(x);
      series->attachAxis(y);
    }
  }
  x->setRange(0, xMax > 0 ? xMax : 1);
  if (hi > 0) y->setRange(std::pow(10, std::floor(std::log10(lo))), std::pow(10, std::ceil(std::log10(hi)) + (hi == lo)));
  return chart;
}

QStringList writeComparisonPlots(const SolverComparison& c, const QString& dir, int width, int height) {
  if (!QDir().mkpath(dir)) throw WireMeshError(ErrorKind::Io, dir.toStdString() + ": the folder cannot be created");
  QStringList written;
  const std::pair<ConvergenceAxis, const char*> figures[] = {{ConvergenceAxis::Iteration, "convergence_by_iteration"},
                                                             {ConvergenceAxis::WallTime, "convergence_by_time"}};
  for (const auto& [axis, stem] : figures) {
    auto make = [&] {
      std::vector<std::unique_ptr<QChart>> owned;
      for (ConvergenceMetric m : {ConvergenceMetric::EdgeError, ConvergenceMetric::ShearViolation,
                                  ConvergenceMetric::MeanDeviation, ConvergenceMetric::Objective})
        owned.emplace_back(makeConvergenceChart(c, m, axis));
      return owned;
    };
    const QDir d(dir);
    {
      const QString path = d.filePath(QString(stem) + ".png");
      QImage image(width, height, QImage::Format_ARGB32);
      image.fill(Qt::white);
      QPainter painter(&image);
      painter.setRenderHint(QPainter::Antialiasing);
      auto charts = make();
      std::vector<QChart*> raw;
      for (auto& ch : charts) raw.push_back(ch.get());
      paintGrid(painter, QRectF(0, 0, width, height), raw, 2);
      painter.end();
      QBuffer f;
      f.open(QIODevice::WriteOnly);
      if (!image.save(&f, "PNG")) throw WireMeshError(ErrorKind::Io, path.toStdString() + ": the PNG could not be encoded");
      writeFileAtomically(path.toStdString(), std::string_view(f.data().constData(), static_cast<size_t>(f.data().size())));
      written << path;
    }
    {
      const QString path = d.filePath(QString(stem) + ".svg");
      QBuffer f;
      f.open(QIODevice::WriteOnly);
      QSvgGenerator svg;
      svg.setOutputDevice(&f);
      svg.setSize(QSize(width, height));
      svg.setViewBox(QRect(0, 0, width, height));
      svg.setTitle(QString("WireMesh solver comparison: %1").arg(stem));
      QPainter painter(&svg);
      auto charts = make();
      std::vector<QChart*> raw;
      for (auto& ch : charts) raw.push_back(ch.get());
      paintGrid(painter, QRectF(0, 0, width, height), raw, 2);
      painter.end();
      writeFileAtomically(path.toStdString(), std::string_view(f.data().constData(), static_cast<size_t>(f.data().size())));
      written << path;
    }
  }
  return written;
}

}  // namespace wm::ui
