#include "ui/views/param_domain_view.h"

#include <QMouseEvent>
#include <QPainter>

#include <climits>
#include <cmath>
#include <map>
#include <set>

#include "design/net_edits.h"
#include "fabrication/flat_pattern.h"
#include "report/flattened_net.h"
#include "ui/models/selection_model.h"

namespace wm::ui {

ParamDomainView::ParamDomainView(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setMinimumSize(160, 120);
  setMouseTracking(false);
  setToolTip(tr("The net's parameter domain (the flattened net). Drag to select a rectangle of cells. "
                "A cylinder is drawn cut open: the magenta edges on either side of the cut are the same wires."));
  for (auto signal : {&Document::netsChanged, &Document::documentReset, &Document::settingsChanged})
    connect(doc_, signal, this, [this] {
      seams_.reset();
      update();
    });
  connect(doc_, &Document::netChanged, this, [this] {
    seams_.reset();
    update();
  });
}

void ParamDomainView::setNet(int index) {
  net_ = index;
  seams_.reset();
  update();
}

void ParamDomainView::setSelection(const std::optional<ParamRect>& r) {
  selection_ = r;
  update();
}

void ParamDomainView::setSelectionModel(NetSelectionModel* model) {
  tools_ = model;
  connect(model, &NetSelectionModel::changed, this, [this] { update(); });
  update();
}

QPointF ParamDomainView::paramPoint(double i, double j) const {
  const Frame f = frame();
  return {f.x0 + (i - f.iMin) * f.scale, f.y0 - (j - f.jMin) * f.scale};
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
    const QColor colour = shearColour(shear, gammaMax);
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
  if (tools_ && tools_->net() == net_) {
    const NetSelection& s = tools_->selection();
    p.setPen(QPen(QColor(120, 90, 0), 1));
    p.setBrush(QColor(255, 215, 25, 150));
    // Selected cells where they are drawn (a cylinder's cells keep their own
    // (i, j); the selection holds canonical slots), then selected empty slots.
    std::set<std::array<int, 2>> empty = s.cells;
    for (int c = 0; c < net.cellCount(); ++c) {
      const NetCell& cell = net.cell(c);
      empty.erase(net.canonicalParams(cell.i, cell.j));
      if (s.contains(net, c))
        p.drawRect(QRectF(f.x0 + (cell.i - f.iMin) * f.scale, f.y0 - (cell.j - f.jMin + 1) * f.scale, f.scale, f.scale));
    }
    for (const auto& c : empty)
      p.drawRect(QRectF(f.x0 + (c[0] - f.iMin) * f.scale, f.y0 - (c[1] - f.jMin + 1) * f.scale, f.scale, f.scale));
    if (const auto& run = tools_->run()) {
        const auto a = run->params(run->from, run->line), b = run->params(run->to, run->line);
        p.setPen(QPen(QColor(255, 115, 0), std::max(3.0, f.scale / 4), Qt::SolidLine, Qt::RoundCap));
        p.drawLine(paramPoint(a[0], a[1]), paramPoint(b[0], b[1]));
      }
  }
  if (selection_) {
    // The block the user selected, and inside it (dashed) the dual rectangle
    // between its corner cells' centres: the region Eq. 2's 2π − Σα measures.
    drawSelection(*selection_, QColor(20, 20, 20));
    const ParamRect& s = *selection_;
    if (s.width() > 1 && s.height() > 1) {
      const QRectF dual(f.x0 + (s.i0 + 0.5 - f.iMin) * f.scale, f.y0 - (s.j1 - 0.5 - f.jMin) * f.scale, (s.width() - 1) * f.scale,
                        (s.height() - 1) * f.scale);
      p.setPen(QPen(QColor(20, 20, 20), 1.5, Qt::DashLine));
      p.setBrush(Qt::NoBrush);
      p.drawRect(dual);
    }
  }
  // A cylinder is drawn cut open (§3.3, Fig. 7): each cell at its own
  // (i, j). The sides where it closes on itself are drawn on both edges of
  // the cut, so the user sees which edges are one wire (the pattern and the
  // DXF mark the same sides; the selected run is orange, so these are not).
  // Over the selection: a selected block often ends at the seam, and at a
  // pixel or two per cell its outline would hide it.
  if (net.topology() == NetTopology::Cylinder) {
    p.setPen(QPen(kClosingSeamColour, std::max(3.0, f.scale / 4), Qt::SolidLine, Qt::FlatCap));
    // Found once per net and edit, not per paint: 7 ms at 42k cells, and a
    // rubber-band drag repaints at every mouse move.
    if (!seams_) seams_ = closingSides(net);
    for (const ClosingSide& c : *seams_)
      for (const std::array<int, 2>& at : {c.from, std::array<int, 2>{c.from[0] + c.partner[0], c.from[1] + c.partner[1]}})
        p.drawLine(paramPoint(at[0], at[1]), c.direction == 0 ? paramPoint(at[0] + 1, at[1]) : paramPoint(at[0], at[1] + 1));
  }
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
  const QPointF from = *dragFrom_;
  const auto [ia, ja] = cellAt(from);
  const auto [ib, jb] = cellAt(e->position());
  dragFrom_.reset();
  const bool click = (e->position() - from).manhattanLength() < 4;
  const Qt::KeyboardModifiers mods = e->modifiers();
  if (click && (mods & Qt::ShiftModifier)) {
    // The grid line nearest the cursor: a boundary edge selects its run.
    const Frame f = frame();
    const double u = (from.x() - f.x0) / f.scale + f.iMin, v = (f.y0 - from.y()) / f.scale + f.jMin;
    const double du = std::abs(u - std::round(u)), dv = std::abs(v - std::round(v));
    const ParamEdge edge = du < dv ? ParamEdge{WireDirection::AlongJ, static_cast<int>(std::round(u)), static_cast<int>(std::floor(v))}
                                   : ParamEdge{WireDirection::AlongI, static_cast<int>(std::floor(u)), static_cast<int>(std::round(v))};
    if (tools_ && tools_->net() == net_ && boundaryRunAt(doc_->nets()[net_].net, edge.direction, edge.i, edge.j)) {
      NetSelection s = tools_->selection();
      s.edge = edge;
      tools_->setSelection(s);
    }
    update();
    return;
  }
  const ParamRect r{std::min(ia, ib), std::min(ja, jb), std::max(ia, ib) + 1, std::max(ja, jb) + 1};
  if (tools_ && tools_->net() == net_) {
    // Slots are kept canonical, so a cylinder's cells match wherever they are drawn.
    const ChebyshevNet& n = doc_->nets()[net_].net;
    NetSelection s = (mods & Qt::ControlModifier) ? tools_->selection() : NetSelection{};
    if (click && (mods & Qt::ControlModifier)) {
      s.toggle(n.canonicalParams(ia, ja));
    } else {
      for (const auto& c : NetSelection::rectangle(r.i0, r.j0, r.i1, r.j1).cells) s.cells.insert(n.canonicalParams(c[0], c[1]));
    }
    tools_->setSelection(s);
  }
  selection_ = r;
  update();
  emit rectangleSelected(r);
}

}  // namespace wm::ui
