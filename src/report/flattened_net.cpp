#include "report/flattened_net.h"

#include <QFileInfo>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QBuffer>
#include <QSvgGenerator>

#include <algorithm>
#include <climits>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "design/net_edits.h"

namespace wm::ui {
namespace {

struct Extent {
  int iMin = INT_MAX, jMin = INT_MAX, iMax = INT_MIN, jMax = INT_MIN;
};

// Paints the pattern with 1 model unit = `unit` device units, y up.
void paintPattern(QPainter& p, const ChebyshevNet& net, const Extent& e, const FlattenedNetInfo& info, double unit,
                  const FlattenedNetOptions& o) {
  const double ell = net.edgeLength(), m = info.margin;
  auto pt = [&](int i, int j) { return QPointF((m + (i - e.iMin) * ell) * unit, (m + info.sheetHeight - (j - e.jMin) * ell) * unit); };
  p.setRenderHint(QPainter::Antialiasing);
  // Cells: live filled light (or by shear), cut dashed.
  for (int k = 0; k < net.cellCount(); ++k) {
    const NetCell& c = net.cell(k);
    const QRectF r(pt(c.i, c.j + 1), pt(c.i + 1, c.j));
    if (c.live) {
      p.setPen(Qt::NoPen);
      if (o.shadeShear > 0) {
        double shear = 0;
        for (double g : net.cornerShear(k)) shear += std::abs(g) / 4;
        p.setBrush(shearColour(shear, o.shadeShear));
      } else {
        p.setBrush(QColor(232, 238, 246));
      }
    } else {
      p.setPen(QPen(QColor(150, 150, 150), 0.2 * unit, Qt::DashLine));
      p.setBrush(Qt::NoBrush);
    }
    p.drawRect(r);
  }
  // Wires: the edges of live cells, once each.
  p.setPen(QPen(QColor(20, 50, 110), 0.4 * unit, Qt::SolidLine, Qt::RoundCap));
  for (const WireEdge& w : net.wireEdges()) {
    const NetVertex &a = net.vertex(w.a), &b = net.vertex(w.b);
    p.drawLine(pt(a.i, a.j), pt(b.i, b.j));
  }
  // §4.2.3 parametric overlaps: crossed in red.
  p.setPen(QPen(QColor(200, 0, 0), 0.5 * unit));
  for (int k : overlappingCells(net)) {
    const NetCell& c = net.cell(k);
    p.drawLine(pt(c.i, c.j), pt(c.i + 1, c.j + 1));
    p.drawLine(pt(c.i + 1, c.j), pt(c.i, c.j + 1));
  }
  // The sheet's outline and its size.
  p.setPen(QPen(Qt::black, 0.3 * unit));
  p.setBrush(Qt::NoBrush);
  p.drawRect(QRectF(m * unit, m * unit, info.sheetWidth * unit, info.sheetHeight * unit));
  QFont font("Sans");
  font.setPixelSize(std::max(1, static_cast<int>(4 * unit)));
  p.setFont(font);
  p.setPen(Qt::black);
  const QString text = QObject::tr("sheet %1 × %2 (model units, mm), ℓ = %3, %4 live cells, %5 wires%6%7")
                           .arg(info.sheetWidth, 0, 'g', 6)
                           .arg(info.sheetHeight, 0, 'g', 6)
                           .arg(ell, 0, 'g', 6)
                           .arg(info.liveCells)
                           .arg(info.wires)
                           .arg(o.shadeShear > 0 ? QObject::tr(", shaded by shear (yellow at %1°)").arg(o.shadeShear * 180 / kPi, 0, 'g', 4)
                                                 : QString())
                           .arg(o.caption.isEmpty() ? QString() : " — " + o.caption);
  p.drawText(QPointF(m * unit, (m - 3) * unit), text);
  if (info.overlappingCells > 0) {
    p.setPen(QColor(200, 0, 0));
    p.drawText(QPointF(m * unit, (m + info.sheetHeight + 6) * unit),
               QObject::tr("%1 cells overlap in the parameter domain (crossed): cut one side away before cutting the sheet")
                   .arg(info.overlappingCells));
  }
}

}  // namespace

QColor shearColour(double shear, double shearLimit) {
  const double t = std::clamp(shear / shearLimit, 0.0, 1.0);
  return shear > shearLimit ? QColor(215, 25, 25) : QColor::fromHsvF(0.66 - 0.51 * t, 0.85, 0.85 + 0.15 * t);
}

FlattenedNetInfo writeFlattenedNet(const ChebyshevNet& net, const QString& path, const FlattenedNetOptions& options) {
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext != "svg" && ext != "pdf")
    throw WireMeshError(ErrorKind::Usage, path.toStdString() + ": the flattened net is written as .svg or .pdf");
  Extent e;
  FlattenedNetInfo info;
  for (const NetCell& c : net.cells()) {
    e.iMin = std::min(e.iMin, c.i), e.jMin = std::min(e.jMin, c.j);
    e.iMax = std::max(e.iMax, c.i + 1), e.jMax = std::max(e.jMax, c.j + 1);
    (c.live ? info.liveCells : info.cutCells)++;
  }
  if (info.liveCells == 0) throw WireMeshError(ErrorKind::Usage, path.toStdString() + ": the net has no live cells to flatten");
  info.sheetWidth = (e.iMax - e.iMin) * net.edgeLength();
  info.sheetHeight = (e.jMax - e.jMin) * net.edgeLength();
  info.wires = static_cast<int>(net.wireEdges().size());
  info.overlappingCells = static_cast<int>(overlappingCells(net).size());
  const double W = info.sheetWidth + 2 * info.margin, H = info.sheetHeight + 2 * info.margin;  // mm
  // Drawn into memory and written whole (core/atomic_file.h): a full disk is
  // an error, never a truncated pattern on the cutting table.
  QBuffer f;
  f.open(QIODevice::WriteOnly);
  if (ext == "svg") {
    // 254 dots per inch: ten SVG user units per millimetre, so the file's
    // width and height come out in true millimetres.
    QSvgGenerator svg;
    svg.setOutputDevice(&f);
    svg.setResolution(254);
    const double unit = 10.0;
    svg.setSize(QSize(static_cast<int>(std::lround(W * unit)), static_cast<int>(std::lround(H * unit))));
    svg.setViewBox(QRectF(0, 0, W * unit, H * unit));
    svg.setTitle(QObject::tr("Flattened wire-mesh net"));
    QPainter p(&svg);
    paintPattern(p, net, e, info, unit, options);
  } else {
    QPdfWriter pdf(&f);
    pdf.setPageSize(QPageSize(QSizeF(W, H), QPageSize::Millimeter, QObject::tr("sheet")));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setResolution(254);  // 10 device units per millimetre
    pdf.setTitle(QObject::tr("Flattened wire-mesh net"));
    QPainter p(&pdf);
    paintPattern(p, net, e, info, 10.0, options);
  }
  writeFileAtomically(path.toStdString(), std::string_view(f.data().constData(), static_cast<size_t>(f.data().size())));
  return info;
}

}  // namespace wm::ui
