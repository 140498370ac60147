#include "ui/param_domain_view.h"

#include <QMouseEvent>
#include <QPainter>

#include <climits>
#include <cmath>
#include <map>

namespace wm::ui {

ParamDomainView::ParamDomainView(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setMinimumSize(160, 120);
  setMouseTracking(false);
  setToolTip(tr("The net's parameter domain (the flattened net). Drag to select a rectangle of cells."));
  for (auto signal : {&Document::netsChanged, &Document::documentReset, &Document::settingsChanged})
    connect(doc_, signal, this, [this] { update(); });
  connect(doc_, &Document::netChanged, this, [this] { update(); });
}

void ParamDomainView::setNet(int index) {
  net_ = index;
  update();
}

void ParamDomainView::setSelection(const std::optional<ParamRect>& r) {
  selection_ = r;
  update();
}

ParamDomainView::Frame ParamDomainView::frame() const {
  Frame f;
  if (net_ < 0 || net_ >= static_cast<int>(doc_->nets().size())) return f;
  const ChebyshevNet& net = doc_->nets()[net_].net;
  if (net.cellCount() == 0) return f;
  f.iMin = f.jMin = INT_MAX;
  f.iMax = f.jMax = INT_MIN;
  for (const NetCell& c : net.cells()) {
    f.iMin = std::min(f.iMin, c.i), f.jMin = std::min(f.jMin, c.j);
    f.iMax = std::max(f.iMax, c.i + 1), f.jMax = std::max(f.jMax, c.j + 1);
  }
  const double margin = 8;
  const double w = f.iMax - f.iMin, h = f.jMax - f.jMin;
  f.scale = std::max(1e-3, std::min((width() - 2 * margin) / w, (height() - 2 * margin) / h));
  f.x0 = (width() - f.scale * w) / 2;
  f.y0 = (height() + f.scale * h) / 2;  // j grows upwards
  f.valid = true;
  return f;
}

QPointF ParamDomainView::cellCentre(int i, int j) const {
  const Frame f = frame();
  return {f.x0 + (i - f.iMin + 0.5) * f.scale, f.y0 - (j - f.jMin + 0.5) * f.scale};
}

std::pair<int, int> ParamDomainView::cellAt(const QPointF& p) const {
  const Frame f = frame();
  return {f.iMin + static_cast<int>(std::floor((p.x() - f.x0) / f.scale)),
          f.jMin + static_cast<int>(std::floor((f.y0 - p.y()) / f.scale))};
}

void ParamDomainView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  const Frame f = frame();
  if (!f.valid) {
    p.setPen(Qt::gray);
    p.drawText(rect(), Qt::AlignCenter, tr("no net"));
    return;
  }
  const ChebyshevNet& net = doc_->nets()[net_].net;
  const double gammaMax = doc_->settings().shearLimit;
  std::map<std::pair<int, int>, int> liveAt;
  for (const NetCell& c : net.cells())
    if (c.live) ++liveAt[{c.i, c.j}];
  p.setRenderHint(QPainter::Antialiasing, false);
  for (int c = 0; c < net.cellCount(); ++c) {
    const NetCell& cell = net.cell(c);
    const QRectF r(f.x0 + (cell.i - f.iMin) * f.scale, f.y0 - (cell.j - f.jMin + 1) * f.scale, f.scale, f.scale);
    if (!cell.live) {
      p.setPen(QPen(QColor(170, 170, 170), 0));
      p.setBrush(Qt::NoBrush);
      p.drawRect(r);
      continue;
    }
    double shear = 0;
    for (double g : net.cornerShear(c)) shear += std::abs(g) / 4;
    const double t = std::clamp(shear / gammaMax, 0.0, 1.0);
    const QColor colour = shear > gammaMax ? QColor(215, 25, 25) : QColor::fromHsvF(0.66 - 0.51 * t, 0.85, 0.85 + 0.15 * t);
    p.setPen(f.scale > 6 ? QPen(QColor(255, 255, 255), 0) : Qt::NoPen);
    p.setBrush(colour);
    p.drawRect(r);
    if (liveAt[{cell.i, cell.j}] > 1) {  // parametric overlap
      p.setPen(QPen(QColor(200, 0, 0), std::max(1.0, f.scale / 8)));
      p.drawLine(r.topLeft(), r.bottomRight());
      p.drawLine(r.topRight(), r.bottomLeft());
    }
  }
  auto drawSelection = [&](const ParamRect& s, const QColor& c) {
    const QRectF r(f.x0 + (s.i0 - f.iMin) * f.scale, f.y0 - (s.j1 - f.jMin) * f.scale, s.width() * f.scale, s.height() * f.scale);
    p.setPen(QPen(c, 2));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
  };
  if (selection_) drawSelection(*selection_, QColor(20, 20, 20));
  if (dragFrom_) {
    p.setPen(QPen(QColor(0, 120, 215), 1, Qt::DashLine));
    p.drawRect(QRectF(*dragFrom_, dragTo_).normalized());
  }
}

void ParamDomainView::mousePressEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton || !frame().valid) return;
  dragFrom_ = e->position();
  dragTo_ = e->position();
}

void ParamDomainView::mouseMoveEvent(QMouseEvent* e) {
  if (!dragFrom_) return;
  dragTo_ = e->position();
  update();
}

void ParamDomainView::mouseReleaseEvent(QMouseEvent* e) {
  if (!dragFrom_) return;
  const auto [ia, ja] = cellAt(*dragFrom_);
  const auto [ib, jb] = cellAt(e->position());
  dragFrom_.reset();
  const ParamRect r{std::min(ia, ib), std::min(ja, jb), std::max(ia, ib) + 1, std::max(ja, jb) + 1};
  selection_ = r;
  update();
  emit rectangleSelected(r);
}

}  // namespace wm::ui
