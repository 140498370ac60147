#include "ui/panels/tools_panel.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "design/net_selection.h"
#include "operations/design_tools.h"
#include "operations/paint_weights.h"
#include "ui/panels/form_grid.h"
#include "ui/panels/length_spin_box.h"
#include "ui/views/design_scene.h"
#include "ui/models/selection_model.h"
#include "ui/views/vtk_view.h"

namespace wm::ui {

namespace {
QToolButton* buttonFor(QAction* a, QWidget* parent) {
  auto* b = new QToolButton(parent);
  b->setDefaultAction(a);
  b->setToolButtonStyle(Qt::ToolButtonTextOnly);
  b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  return b;
}
}  // namespace

ToolsPanel::ToolsPanel(Document* doc, NetSelectionModel* selection, VtkView* view, DesignScene* scene, QWidget* parent)
    : QWidget(parent), doc_(doc), selection_(selection), view_(view), scene_(scene) {
  auto* layout = new QVBoxLayout(this);
  summary_ = new QLabel(this);
  summary_->setObjectName("selectionSummary");
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  auto* hint = new QLabel(tr("<small>3D (Select mode): click a cell, Ctrl+click adds or removes it, Shift+click a boundary "
                             "wire; Alt+drag turns the camera. Parameter domain: drag a rectangle, Ctrl+drag adds, Shift+click an edge.</small>"),
                          this);
  hint->setWordWrap(true);
  layout->addWidget(hint);
  actionsLayout_ = new QVBoxLayout;
  layout->addLayout(actionsLayout_);

  // §4.2.1 translational surface tool: a boundary run and a profile curve.
  auto* tr_ = new QGroupBox(tr("Translational surface (§4.2.1)"), this);
  auto* tf = new FormGrid(tr_);
  runs_ = new QComboBox(tr_);
  runs_->setObjectName("translationRun");
  runs_->setToolTip(tr("The straight stretch of boundary to extend (Shift+click a boundary wire to choose it)"));
  profiles_ = new QComboBox(tr_);
  profiles_->setObjectName("translationProfile");
  profiles_->setToolTip(tr("A curve drawn on the guide: the new material follows it as a translation surface"));
  rows_ = new QSpinBox(tr_);
  rows_->setRange(0, 100000);
  rows_->setSpecialValueText(tr("to the profile's end"));
  tf->addRow(tr("Boundary run"), runs_);
  tf->addRow(tr("Profile curve"), profiles_);
  tf->addRow(tr("Rows"), rows_);
  translateButtons_ = new QHBoxLayout;
  tf->addRow(QString(), translateButtons_);
  layout->addWidget(tr_);

  // §4.2.4 the weight brush.
  auto* br = new QGroupBox(tr("Painted weights W (§4.2.4)"), this);
  auto* bf = new FormGrid(br);
  mode_ = new QComboBox(br);
  mode_->setObjectName("brushMode");
  for (BrushMode m : {BrushMode::Add, BrushMode::Subtract, BrushMode::Smooth})
    mode_->addItem(QString::fromLatin1(brushModeName(m)), static_cast<int>(m));
  radius_ = new LengthSpinBox(br);
  radius_->setObjectName("brushRadius");
  radius_->setRange(1e-4, 1e7);
  radius_->setValue(10);
  strength_ = new QDoubleSpinBox(br);
  strength_->setObjectName("brushStrength");
  strength_->setDecimals(3);
  strength_->setRange(0, 1000);
  strength_->setSingleStep(0.1);
  strength_->setValue(0.5);
  strength_->setToolTip(tr("Add/subtract: W per dab at the centre. Smooth: the blend towards the neighbours' mean, 0–1."));
  maxWeight_ = new QDoubleSpinBox(br);
  maxWeight_->setDecimals(2);
  maxWeight_->setRange(0.01, 1e6);
  maxWeight_->setValue(100);
  bf->addRow(tr("Mode"), mode_);
  bf->addRow(tr("Radius"), radius_);
  bf->addRow(tr("Strength"), strength_);
  bf->addRow(tr("Largest W"), maxWeight_);
  brushButtons_ = new QHBoxLayout;
  bf->addRow(QString(), brushButtons_);
  layout->addWidget(br);
  layout->addStretch(1);

  // The run list is the net's (recomputed when the net changes); a new
  // selected edge only moves its run to the front. Picking cells leaves it.
  connect(selection_, &NetSelectionModel::changed, this, [this] {
    describeSelection();
    if (selection_->net() != runsNet_) refreshRuns();
    else if (!(selection_->selection().edge == runsEdge_)) showRuns();
  });
  for (auto signal : {&Document::netsChanged, &Document::documentReset})
    connect(doc_, signal, this, [this] {
      refreshRuns();
      refreshProfiles();
      describeSelection();
    });
  // (The selection model has already followed the edit and said so.)
  connect(doc_, &Document::netChanged, this, [this](int n) {
    if (n == selection_->net()) refreshRuns();
  });
  connect(doc_, &Document::curvesChanged, this, &ToolsPanel::refreshProfiles);
  connect(doc_, &Document::layerRenamed, this, &ToolsPanel::refreshProfiles);
  // A radius that suits the guide: 5% of its diagonal.
  auto fitRadius = [this] {
    if (doc_->guide()) radius_->setValue(0.05 * doc_->guide()->boundingBox().diagonal());
  };
  connect(doc_, &Document::guideChanged, this, fitRadius);
  connect(doc_, &Document::guideChanged, this, [this] { context_.reset(); });
  fitRadius();
  connect(view_, &VtkView::rayPressed, this, &ToolsPanel::pressed);
  connect(view_, &VtkView::rayDragged, this, &ToolsPanel::dragged);
  connect(view_, &VtkView::rayReleased, this, [this] { lastDab_.reset(); });
  refreshRuns();
  refreshProfiles();
  describeSelection();
}

void ToolsPanel::addActionRow(const QString& heading, const QList<QAction*>& actions) {
  auto* row = new QHBoxLayout;
  auto* label = new QLabel(heading, this);
  label->setMinimumWidth(90);
  row->addWidget(label);
  for (QAction* a : actions) row->addWidget(buttonFor(a, this));
  actionsLayout_->addLayout(row);
}

void ToolsPanel::setTranslateAction(QAction* translate) { translateButtons_->addWidget(buttonFor(translate, this)); }

void ToolsPanel::setBrushActions(QAction* paint, QAction* reset) {
  brushButtons_->addWidget(buttonFor(paint, this));
  brushButtons_->addWidget(buttonFor(reset, this));
}

std::optional<BoundaryRun> ToolsPanel::chosenRun() const {
  const int k = runs_->currentIndex();
  if (k < 0 || k >= static_cast<int>(runList_.size())) return std::nullopt;
  return runList_[k];
}

int ToolsPanel::chosenProfile() const { return profiles_->currentIndex(); }
int ToolsPanel::rows() const { return rows_->value(); }

WeightBrush ToolsPanel::brush() const {
  WeightBrush b;
  b.mode = static_cast<BrushMode>(mode_->currentData().toInt());
  b.radius = radius_->value();
  b.strength = b.mode == BrushMode::Smooth ? std::min(1.0, strength_->value()) : strength_->value();
  b.maxWeight = maxWeight_->value();
  return b;
}

void ToolsPanel::refreshRuns() {
  allRuns_.clear();
  runsNet_ = selection_->net();
  const int n = runsNet_;
  if (n >= 0 && n < static_cast<int>(doc_->nets().size())) {
    allRuns_ = boundaryRuns(doc_->nets()[n].net);  // longest first
    constexpr size_t kMaxListed = 200;
    if (allRuns_.size() > kMaxListed) allRuns_.resize(kMaxListed);
  }
  showRuns();
}

void ToolsPanel::showRuns() {
  const std::optional<BoundaryRun> previous = chosenRun();
  const QSignalBlocker block(runs_);
  runs_->clear();
  runList_ = allRuns_;
  runsEdge_ = selection_->selection().edge;
  const int n = selection_->net();
  if (n < 0 || n >= static_cast<int>(doc_->nets().size())) return;
  // The run through the selected edge comes first when there is one.
  const std::optional<BoundaryRun>& picked = selection_->run();
  if (picked && std::find(runList_.begin(), runList_.end(), *picked) == runList_.end()) runList_.insert(runList_.begin(), *picked);
  for (const BoundaryRun& r : runList_) runs_->addItem(QString::fromStdString(r.describe()));
  const auto want = picked ? picked : previous;
  if (want)
    if (const auto it = std::find(runList_.begin(), runList_.end(), *want); it != runList_.end())
      runs_->setCurrentIndex(static_cast<int>(it - runList_.begin()));
}

void ToolsPanel::refreshProfiles() {
  const int previous = profiles_->currentIndex();
  const QSignalBlocker block(profiles_);
  profiles_->clear();
  for (const CurveLayer& c : doc_->curves()) profiles_->addItem(QString::fromStdString(c.name));
  // A new curve is most likely the profile just drawn.
  profiles_->setCurrentIndex(profiles_->count() > previous + 1 ? profiles_->count() - 1 : std::max(previous, 0));
  if (profiles_->count() == 0) profiles_->setCurrentIndex(-1);
}

void ToolsPanel::describeSelection() {
  const int n = selection_->net();
  const NetSelection& s = selection_->selection();
  if (n < 0 || n >= static_cast<int>(doc_->nets().size())) {
    summary_->setText(tr("No net."));
    return;
  }
  QString text = tr("Net '%1': ").arg(QString::fromStdString(doc_->nets()[n].name));
  if (s.empty()) {
    text += tr("nothing selected (reflection then extends the whole boundary).");
  } else {
    text += tr("%n cell slot(s)", nullptr, static_cast<int>(s.cells.size()));
    if (!s.cellIds.empty()) text += tr(" and %n picked cell(s)", nullptr, static_cast<int>(s.cellIds.size()));
    text += tr(" selected");
    if (s.edge) {
      const auto& run = selection_->run();
      text += tr("; edge from (%1, %2) to (%3, %4)%5")
                  .arg(s.edge->i)
                  .arg(s.edge->j)
                  .arg(s.edge->end()[0])
                  .arg(s.edge->end()[1])
                  .arg(run ? tr(", on the run %1").arg(QString::fromStdString(run->describe())) : tr(" (no longer on the boundary)"));
    }
    text += ".";
  }
  summary_->setText(text);
}

void ToolsPanel::setSelecting(bool on) {
  selecting_ = on;
  if (on) painting_ = false;
  view_->setToolMode(on ? VtkView::ToolMode::Select : (painting_ ? VtkView::ToolMode::Paint : VtkView::ToolMode::Navigate));
  scene_->setWeightsShown(painting_);
}

void ToolsPanel::setPainting(bool on) {
  painting_ = on;
  if (on) selecting_ = false;
  view_->setToolMode(on ? VtkView::ToolMode::Paint : (selecting_ ? VtkView::ToolMode::Select : VtkView::ToolMode::Navigate));
  scene_->setWeightsShown(on);
}

void ToolsPanel::pressed(const QPointF& pos, Qt::KeyboardModifiers mods) {
  if (painting_) {
    if (paintAllowed_ && !paintAllowed_()) {
      emit message(tr("The weights cannot change while a solver reads them; wait for it to finish or stop it."));
      return;
    }
    stroke_ = newStrokeId();
    lastDab_.reset();
    dab(pos);
    return;
  }
  if (!selecting_) return;
  const int n = selection_->net();
  if (n < 0 || n >= static_cast<int>(doc_->nets().size())) return;
  const ChebyshevNet& net = doc_->nets()[n].net;
  double o[3], d[3];
  view_->rayAt(pos, o, d);
  const Vec3 origin(o[0], o[1], o[2]), direction(d[0], d[1], d[2]);
  NetSelection s = selection_->selection();
  if (mods & Qt::ShiftModifier) {
    if (const auto e = pickBoundaryEdge(net, origin, direction, 0.35 * net.edgeLength())) {
      s.edge = e;
      selection_->setSelection(s);
    } else {
      emit message(tr("No boundary wire of the net under the cursor."));
    }
    return;
  }
  const std::optional<int> c = pickCell(net, origin, direction);
  if (!c) {
    if (!(mods & Qt::ControlModifier)) selection_->clear();
    return;
  }
  // The picked cell itself, not its (i, j): of two overlapping cells the one
  // under the cursor (§4.2.3).
  if (mods & Qt::ControlModifier) {
    const auto ij = net.canonicalParams(net.cell(*c).i, net.cell(*c).j);
    if (s.cells.count(ij)) s.cells.erase(ij);  // selected by slot in 2D: Ctrl+click takes it out
    else s.toggleId(*c);
  } else {
    s = NetSelection{};
    s.cellIds.insert(*c);
  }
  selection_->setSelection(s);
}

void ToolsPanel::dragged(const QPointF& pos) {
  if (painting_ && stroke_ > 0) dab(pos);
}

void ToolsPanel::dab(const QPointF& pos) {
  if (!doc_->guide()) return;
  double o[3], d[3];
  view_->rayAt(pos, o, d);
  // Held while the guide stays the same: guideContext caches weakly, so a
  // context nobody holds is rebuilt (BVH and hash) on the next call — once
  // per dab, before this was kept.
  if (!context_ || context_->guide != doc_->state().guide) context_ = guideContext(doc_->state().guide);
  const auto& ctx = context_;
  const SurfacePoint hit = ctx->queries->bvh().raycast(Vec3(o[0], o[1], o[2]), Vec3(d[0], d[1], d[2]));
  if (!hit.valid()) return;
  const WeightBrush b = brush();
  // Dabs a quarter radius apart, filled in along the guide between mouse
  // events: an even stroke however fast the mouse moves.
  const double spacing = b.radius / 4;
  std::vector<Vec3> centres;
  if (!lastDab_) {
    centres.push_back(hit.point);
  } else {
    const double gap = (hit.point - *lastDab_).norm();
    if (gap < spacing) return;
    const int steps = static_cast<int>(std::ceil(gap / spacing));
    for (int k = 1; k <= steps; ++k)
      centres.push_back(ctx->queries->closestPoint(*lastDab_ + (hit.point - *lastDab_) * (static_cast<double>(k) / steps)).point);
  }
  try {
    paintDabs(*doc_, stroke_, centres, b);  // one command and one redraw per mouse move
    lastDab_ = hit.point;
  } catch (const std::exception& e) {
    emit message(QString::fromStdString(e.what()));
  }
}

}  // namespace wm::ui
