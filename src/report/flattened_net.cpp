#include "report/flattened_net.h"

#include <QFileInfo>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QBuffer>
#include <QStringList>
#include <QSvgGenerator>

#include <algorithm>
#include <functional>
#include <array>
#include <set>
#include <climits>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "design/net_edits.h"
#include "fabrication/flat_pattern.h"

namespace wm::ui {
namespace {

using Extent = SheetExtent;

// The largest font up to `pixels` in which `text` fits `width` (font metrics,
// not a guess: a narrow sheet's caption shrinks instead of running off).
QFont fittedFont(const QString& text, double pixels, double width, QPaintDevice* device) {
  QFont font("Sans");
  font.setPixelSize(std::max(1, static_cast<int>(pixels)));
  // Metrics of the device drawn on: a screen's differ from an image's or a PDF's.
  const double advance = QFontMetricsF(font, device).horizontalAdvance(text);
  if (advance > width && advance > 0)
    font.setPixelSize(std::max(1, static_cast<int>(std::floor(font.pixelSize() * width / advance))));
  // Hinting makes small sizes wider than in proportion: step down until it fits.
  while (font.pixelSize() > 1 && QFontMetricsF(font, device).horizontalAdvance(text) > width)
    font.setPixelSize(font.pixelSize() - 1);
  return font;
}

// Paints the pattern with 1 model unit = `unit` device units, y up. Pens and
// text scale with the margin m (10 mm in files, a share of the sheet in
// thumbnails) and never exceed a share of ℓ, so a fine net stays legible.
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
      p.setPen(QPen(QColor(150, 150, 150), std::min(0.02 * m, 0.05 * ell) * unit, Qt::DashLine));
      p.setBrush(Qt::NoBrush);
    }
    p.drawRect(r);
  }
  // Wires: the edges of live cells, once each. At most a tenth of ℓ wide, so
  // a fine net's wires do not paint over the cells' shading.
  p.setPen(QPen(QColor(20, 50, 110), std::min(0.04 * m, 0.1 * ell) * unit, Qt::SolidLine, Qt::RoundCap));
  for (const auto& [a, b] : patternWires(net)) p.drawLine(pt(a[0], a[1]), pt(b[0], b[1]));
  // §4.2.3 parametric overlaps: crossed in red.
  p.setPen(QPen(QColor(200, 0, 0), std::min(0.05 * m, 0.15 * ell) * unit));
  for (int k : overlappingCells(net)) {
    const NetCell& c = net.cell(k);
    p.drawLine(pt(c.i, c.j), pt(c.i + 1, c.j + 1));
    p.drawLine(pt(c.i + 1, c.j), pt(c.i, c.j + 1));
  }
  // The sheet's outline and its size.
  p.setPen(QPen(Qt::black, 0.03 * m * unit));
  p.setBrush(Qt::NoBrush);
  p.drawRect(QRectF(m * unit, m * unit, info.sheetWidth * unit, info.sheetHeight * unit));
  // A cylinder cut open: the edges where the pattern closes on itself, in
  // orange on both sides (the same wire), to be joined when it is wrapped;
  // over the outline, where they often lie.
  p.setPen(QPen(QColor(230, 120, 0), std::min(0.08 * m, ell) * unit, Qt::SolidLine, Qt::FlatCap));
  for (const ClosingSide& c : closingSides(net))
    for (const std::array<int, 2>& at : {c.from, std::array<int, 2>{c.from[0] + c.partner[0], c.from[1] + c.partner[1]}})
      p.drawLine(pt(at[0], at[1]), c.direction == 0 ? pt(at[0] + 1, at[1]) : pt(at[0], at[1] + 1));
  p.setPen(Qt::black);
  const QString u = QString::fromLatin1(unitSymbol(info.unit));
  const QString text = QObject::tr("sheet %1 × %2 %8, ℓ = %3 %8, %4 live cells, %5 wires%6%7")
                           .arg(info.sheetWidth, 0, 'g', 6)
                           .arg(info.sheetHeight, 0, 'g', 6)
                           .arg(ell, 0, 'g', 6)
                           .arg(info.liveCells)
                           .arg(info.wires)
                           .arg(o.shadeShear > 0 ? QObject::tr(", shaded by shear (yellow at %1°)").arg(o.shadeShear * 180 / kPi, 0, 'g', 4)
                                                 : QString())
                           .arg(o.caption.isEmpty() ? QString() : " — " + o.caption)
                           .arg(u);
  const double width = (info.sheetWidth + 0.9 * m) * unit;  // from x = m to just inside the right margin
  p.setFont(fittedFont(text, 0.4 * m * unit, width, p.device()));
  p.drawText(QPointF(m * unit, 0.7 * m * unit), text);
  if (o.shadeShear > 0) {
    // The colour bar: |γ| from 0 to γmax, and the red beyond it.
    const double x0 = m * unit, y0 = (1.15 * m + info.sheetHeight) * unit, h = 0.2 * m * unit;
    const double w = std::min(info.sheetWidth, 6 * m) * unit * 0.8, beyond = w / 8;
    constexpr int kSteps = 32;
    p.setPen(Qt::NoPen);
    for (int s = 0; s < kSteps; ++s) {
      p.setBrush(shearColour((s + 0.5) / kSteps * o.shadeShear, o.shadeShear));
      p.drawRect(QRectF(x0 + s * w / kSteps, y0, w / kSteps + 0.5, h));
    }
    p.setBrush(shearColour(2 * o.shadeShear, o.shadeShear));
    p.drawRect(QRectF(x0 + w + beyond / 2, y0, beyond, h));
    p.setPen(Qt::black);
    const double deg = o.shadeShear * 180 / kPi;
    const QString labels[3] = {QStringLiteral("0°"), QStringLiteral("γmax = %1°").arg(deg, 0, 'g', 4), QObject::tr("beyond")};
    QFont small = fittedFont(labels[1], 0.22 * m * unit, w / 2, p.device());
    p.setFont(small);
    const double baseline = y0 + h + 0.24 * m * unit;
    p.drawText(QPointF(x0, baseline), labels[0]);
    const QFontMetricsF fm(small, p.device());
    p.drawText(QPointF(x0 + w - fm.horizontalAdvance(labels[1]), baseline), labels[1]);
    p.drawText(QPointF(x0 + w + beyond / 2, baseline), labels[2]);
  }
  // The notes below the sheet, on its one line of the margin (the page
  // ends a margin below the sheet): the overlaps' warning first, in red.
  QStringList notes;
  if (info.overlappingCells > 0)
    notes << QObject::tr("%1 cells overlap in the parameter domain (crossed): cut one side away before cutting the sheet")
                 .arg(info.overlappingCells);
  if (info.closingSides > 0)
    notes << QObject::tr("a cylinder cut open: wrap it and join the orange edges, wire to wire (%1 wires, period (%2, %3))")
                 .arg(info.closingSides)
                 .arg(net.period()[0])
                 .arg(net.period()[1]);
  if (!notes.isEmpty()) {
    p.setPen(info.overlappingCells > 0 ? QColor(200, 0, 0) : QColor(180, 90, 0));
    const QString line = notes.join(QStringLiteral("; "));
    p.setFont(fittedFont(line, 0.3 * m * unit, width, p.device()));
    p.drawText(QPointF(m * unit, (info.sheetHeight + (o.shadeShear > 0 ? 1.9 : 1.6) * m) * unit), line);
  }
}

}  // namespace

QColor shearColour(double shear, double shearLimit) {
  const double t = std::clamp(shear / shearLimit, 0.0, 1.0);
  return shear > shearLimit ? QColor(215, 25, 25) : QColor::fromHsvF(0.66 - 0.51 * t, 0.85, 0.85 + 0.15 * t);
}

namespace {

Extent measure(const ChebyshevNet& net, FlattenedNetInfo& info, LengthUnit unit) {
  const Extent e = sheetExtent(net);
  info.unit = unit;
  info.margin = 10.0 / millimetresPer(unit);  // 10 mm on the page, whatever the unit
  info.liveCells = net.liveCellCount();
  info.cutCells = net.cellCount() - info.liveCells;
  info.sheetWidth = e.width() * net.edgeLength();
  info.sheetHeight = e.height() * net.edgeLength();
  info.wires = static_cast<int>(net.wireEdges().size());
  info.overlappingCells = static_cast<int>(overlappingCells(net).size());
  info.closingSides = static_cast<int>(closingSides(net).size());
  return e;
}

}  // namespace

QImage renderFlattenedNet(const ChebyshevNet& net, QSize size, const FlattenedNetOptions& options) {
  FlattenedNetInfo info;
  const Extent e = measure(net, info, options.unit);
  QImage image(size, QImage::Format_ARGB32);
  image.fill(Qt::white);
  if (info.liveCells == 0) return image;
  // The margin in proportion to the sheet, so a small sheet is not a speck.
  info.margin = 0.08 * std::max(info.sheetWidth, info.sheetHeight);
  const double W = info.sheetWidth + 2 * info.margin, H = info.sheetHeight + 2 * info.margin;
  const double unit = std::min(size.width() / W, size.height() / H);
  QPainter p(&image);
  paintPattern(p, net, e, info, unit, options);
  return image;
}

namespace {

// Writes an SVG or PDF page of W × H design units at true scale (`mm` page
// millimetres per unit), drawn by `paint` with the device units per design
// unit. Composed in memory and written whole (core/atomic_file.h): a full
// disk is an error, never a truncated drawing on the cutting table.
void writeTrueScale(const QString& path, double W, double H, double mm, const QString& title,
                    const std::function<void(QPainter&, double)>& paint) {
  const QString ext = QFileInfo(path).suffix().toLower();
  QBuffer f;
  f.open(QIODevice::WriteOnly);
  // 254 dots per inch: ten device units per millimetre, so an SVG's width
  // and height come out in true millimetres.
  const double unit = 10.0 * mm;
  if (ext == "svg") {
    QSvgGenerator svg;
    svg.setOutputDevice(&f);
    svg.setResolution(254);
    svg.setSize(QSize(static_cast<int>(std::lround(W * unit)), static_cast<int>(std::lround(H * unit))));
    svg.setViewBox(QRectF(0, 0, W * unit, H * unit));
    svg.setTitle(title);
    QPainter p(&svg);
    paint(p, unit);
  } else {
    QPdfWriter pdf(&f);
    pdf.setPageSize(QPageSize(QSizeF(W * mm, H * mm), QPageSize::Millimeter, QObject::tr("sheet")));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setResolution(254);
    pdf.setTitle(title);
    QPainter p(&pdf);
    paint(p, unit);
  }
  writeFileAtomically(path.toStdString(), std::string_view(f.data().constData(), static_cast<size_t>(f.data().size())));
}

void requireVectorExtension(const QString& path, const char* what) {
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext != "svg" && ext != "pdf") throw WireMeshError(ErrorKind::Usage, path.toStdString() + ": " + what + " is written as .svg or .pdf");
}

}  // namespace

FlattenedNetInfo writeFlattenedNet(const ChebyshevNet& net, const QString& path, const FlattenedNetOptions& options) {
  requireVectorExtension(path, "the flattened net");
  FlattenedNetInfo info;
  const Extent e = measure(net, info, options.unit);
  if (info.liveCells == 0) throw WireMeshError(ErrorKind::Usage, path.toStdString() + ": the net has no live cells to flatten");
  const double W = info.sheetWidth + 2 * info.margin, H = info.sheetHeight + 2 * info.margin;  // in the design's unit
  writeTrueScale(path, W, H, millimetresPer(options.unit), QObject::tr("Flattened wire-mesh net"),
                 [&](QPainter& p, double unit) { paintPattern(p, net, e, info, unit, options); });
  return info;
}

namespace {

QColor sheetColour(int k) {
  static const QColor palette[] = {QColor(166, 206, 227), QColor(178, 223, 138), QColor(251, 154, 153), QColor(253, 191, 111),
                                   QColor(202, 178, 214), QColor(255, 255, 153), QColor(141, 211, 199), QColor(217, 217, 217)};
  return palette[k % 8];
}

}  // namespace

void writeRollLayout(const ChebyshevNet& net, const RollLayout& layout, LengthUnit unit, const QString& path, const QString& caption) {
  requireVectorExtension(path, "the roll layout");
  if (layout.sheets.empty()) throw WireMeshError(ErrorKind::Usage, path.toStdString() + ": the layout has no sheets");
  const double ell = net.edgeLength(), m = 10.0 / millimetresPer(unit), R = layout.roll.width;
  const SheetExtent e = sheetExtent(net);
  const double netW = e.width() * ell, netH = e.height() * ell;
  const double W = std::max(netW, layout.lengthUsed) + 2 * m;
  const double H = netH + R + 4 * m + 0.012 * (std::max(netW, layout.lengthUsed) + netH + R);  // room for the caption
  const QString u = QString::fromLatin1(unitSymbol(unit));
  writeTrueScale(path, W, H, millimetresPer(unit), QObject::tr("Wire-mesh roll layout"), [&](QPainter& p, double s) {
    p.setRenderHint(QPainter::Antialiasing);
    const double pen = std::min(0.03 * m, 0.1 * ell) * s;
    // The net, each cell in its sheet's colour, the seams in red.
    auto net2page = [&](double i, double j) { return QPointF((m + (i - e.iMin) * ell) * s, (m + netH - (j - e.jMin) * ell) * s); };
    for (size_t k = 0; k < layout.sheets.size(); ++k) {
      p.setPen(Qt::NoPen);
      p.setBrush(sheetColour(static_cast<int>(k)));
      for (const auto& c : layout.sheets[k].cells) p.drawRect(QRectF(net2page(c[0], c[1] + 1), net2page(c[0] + 1, c[1])));
    }
    p.setPen(QPen(QColor(200, 0, 0), std::max(3 * pen, 0.003 * std::max(W, H) * s), Qt::SolidLine, Qt::RoundCap));
    for (const RollSeam& seam : layout.seams) {
      // A cylinder's closing seam is drawn on both of the pattern's edges it joins.
      for (int copy = 0; copy < (seam.closing() ? 2 : 1); ++copy) {
        const int di = copy * seam.closesTo[0], dj = copy * seam.closesTo[1];
        if (seam.direction == 0) p.drawLine(net2page(seam.from + di, seam.line + dj), net2page(seam.to + di, seam.line + dj));
        else p.drawLine(net2page(seam.line + di, seam.from + dj), net2page(seam.line + di, seam.to + dj));
      }
    }
    // Each sheet's number at its middle cell, as on the roll.
    const double labelSize = std::max(0.5 * m, 0.015 * std::max(W, H));
    QFont numbers("Sans");
    numbers.setPixelSize(std::max(1, static_cast<int>(labelSize * s)));
    p.setFont(numbers);
    p.setPen(Qt::black);
    for (size_t k = 0; k < layout.sheets.size(); ++k) {
      const auto& c = layout.sheets[k].cells[layout.sheets[k].cells.size() / 2];
      p.drawText(net2page(c[0], c[1]), QString::number(k + 1));
    }
    // The roll below, its length running to the right: each sheet's cells in
    // the roll's frame (turned 45° on the bias, 90° when laid turned).
    const double top = netH + 2.5 * m;
    const double captionSize = std::max(0.4 * m, 0.012 * std::max(W, H));
    p.setPen(QPen(Qt::black, pen));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(m * s, top * s, layout.lengthUsed * s, R * s));
    const bool bias = layout.roll.wires == WireOrientation::Bias;
    const double r2 = std::sqrt(2.0);
    const double textSize = labelSize;  // readable on the whole drawing, not only at true scale
    const QFont& font = numbers;
    for (size_t k = 0; k < layout.sheets.size(); ++k) {
      const RollSheet& sh = layout.sheets[k];
      // Frame coordinates (a across, b along) of a grid point, then the
      // sheet's box in them, so it can be placed at (x, y).
      auto frame = [&](double i, double j) {
        const double x = i * ell, y = j * ell;
        return bias ? std::array<double, 2>{(y - x) / r2, (x + y) / r2} : std::array<double, 2>{x, y};
      };
      double a0 = 1e300, a1 = -1e300, b0 = 1e300;
      for (const auto& c : sh.cells)
        for (int di = 0; di < 2; ++di)
          for (int dj = 0; dj < 2; ++dj) {
            const auto f = frame(c[0] + di, c[1] + dj);
            a0 = std::min(a0, f[0]), a1 = std::max(a1, f[0]), b0 = std::min(b0, f[1]);
          }
      auto roll2page = [&](double i, double j) {
        const auto f = frame(i, j);
        const double across = sh.turned ? f[1] - b0 : f[0] - a0, along = sh.turned ? a1 - f[0] : f[1] - b0;
        return QPointF((m + sh.y + along) * s, (top + sh.x + across) * s);
      };
      p.setPen(Qt::NoPen);  // cell outlines at a fine ℓ would paint the sheet dark
      p.setBrush(sheetColour(static_cast<int>(k)));
      for (const auto& c : sh.cells)
        p.drawPolygon(QPolygonF({roll2page(c[0], c[1]), roll2page(c[0] + 1, c[1]), roll2page(c[0] + 1, c[1] + 1), roll2page(c[0], c[1] + 1)}));
      p.setPen(Qt::black);
      p.setFont(font);
      p.drawText(QPointF((m + sh.y + 0.2 * textSize) * s, (top + sh.x + 1.1 * textSize) * s), QString::number(k + 1));
    }
    const QString text = QObject::tr("roll %1 %2 wide, wires %3: %4 sheet(s), %5 seam(s) of %6 %2, %7 %2 of roll, waste %8%%9")
                             .arg(R, 0, 'g', 6)
                             .arg(u)
                             .arg(QString::fromLatin1(wireOrientationName(layout.roll.wires)))
                             .arg(layout.sheets.size())
                             .arg(layout.seams.size())
                             .arg(layout.seamLength(), 0, 'g', 5)
                             .arg(layout.lengthUsed, 0, 'g', 6)
                             .arg(100 * layout.wasteFraction(), 0, 'f', 1)
                             .arg(caption.isEmpty() ? QString() : " — " + caption);
    p.setPen(Qt::black);
    p.setFont(fittedFont(text, captionSize * s, (W - 2 * m) * s, p.device()));
    p.drawText(QPointF(m * s, (top + R + 0.5 * m + captionSize) * s), text);
  });
}

}  // namespace wm::ui
