#include "ui/panels/analysis_panel.h"

#include <QBoxLayout>
#include <QCheckBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QResizeEvent>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSeries>
#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QValueAxis>

#include <climits>
#include <functional>
#include <tuple>
#include <cmath>

#include "core/error.h"
#include "operations/design_tools.h"
#include "report/analysis_report.h"
#include "spatial/guide_bvh.h"
#include "spatial/guide_queries.h"
#include "ui/views/design_scene.h"
#include "ui/panels/form_grid.h"
#include "ui/panels/net_choice.h"

namespace wm::ui {

AnalysisPanel::AnalysisPanel(Document* doc, DesignScene* scene, QWidget* parent) : QWidget(parent), doc_(doc), scene_(scene) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new FormGrid();
  net_ = new NetChoice(doc_, this);
  form->addRow(tr("Net"), net_);
  // Two rows (i0 j0 / i1 j1), so the dock stays narrow.
  auto* rectRow = new QGridLayout();
  int slot = 0;
  for (QSpinBox** s : {&i0_, &j0_, &i1_, &j1_}) {
    *s = new QSpinBox(this);
    (*s)->setRange(-100000, 100000);
    rectRow->addWidget(*s, slot / 2, slot % 2);
    ++slot;
  }
  i0_->setToolTip(tr("i0: first cell column"));
  j0_->setToolTip(tr("j0: first cell row"));
  i1_->setToolTip(tr("i1: one past the last cell column"));
  j1_->setToolTip(tr("j1: one past the last cell row"));
  form->addRow(tr("Rectangle i0 j0 i1 j1"), rectRow);
  auto* buttons = new QVBoxLayout();
  auto* whole = new QPushButton(tr("Whole net"), this);
  whole->setToolTip(tr("The net's whole parameter rectangle, or the largest rectangle of live cells around its seed when "
                       "the net is not a full rectangle"));
  auto* scan = new QPushButton(tr("Largest around (i0, j0)"), this);
  scan->setToolTip(tr("Grow a rectangle around cell (i0, j0) while it stays live and within 4γmax"));
  buttons->addWidget(whole);
  buttons->addWidget(scan);
  form->addRow(QString(), buttons);
  colourMap_ = new QCheckBox(tr("Colour the guide by K"), this);
  colourMap_->setToolTip(tr("Colour the guide by its Gaussian curvature K (angle defect per area)"));
  colourMap_->setObjectName("curvatureColourMap");
  form->addRow(QString(), colourMap_);
  layout->addLayout(form);

  budgetText_ = new QLabel(this);
  budgetText_->setWordWrap(true);
  budgetText_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(budgetText_);
  budgetBar_ = new QProgressBar(this);
  budgetBar_->setObjectName("budgetBar");
  budgetBar_->setRange(0, 100);
  budgetBar_->setFormat(tr("%p% of 4γmax"));
  layout->addWidget(budgetBar_);
  hazzidakis_ = new QTableWidget(0, 2, this);
  hazzidakis_->setObjectName("hazzidakisTable");
  hazzidakis_->setHorizontalHeaderLabels({tr("Hazzidakis check"), tr("value")});
  hazzidakis_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  hazzidakis_->verticalHeader()->hide();
  hazzidakis_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  hazzidakis_->setMinimumHeight(150);
  layout->addWidget(hazzidakis_);
  verdict_ = new QLabel(this);
  verdict_->setObjectName("hazzidakisVerdict");
  verdict_->setWordWrap(true);
  layout->addWidget(verdict_);
  table1_ = new QLabel(this);
  table1_->setWordWrap(true);
  layout->addWidget(table1_);
  // A finding and a button that marks where it is in the 3D view: `marks`
  // gives the points (in `colour`, a DesignScene marker) of the last result.
  auto markedRow = [&](const char* labelName, const char* buttonName, const QString& buttonText, const QString& tip,
                       std::function<std::vector<Vec3>(const AnalysisResult&)> marks, int colour, const QString& said) {
    auto* row = new QHBoxLayout();
    auto* label = new QLabel(this);
    label->setObjectName(labelName);
    label->setWordWrap(true);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* button = new QPushButton(buttonText, this);
    button->setObjectName(buttonName);
    button->setToolTip(tip);
    button->setEnabled(false);
    row->addWidget(label, 1);
    row->addWidget(button);
    layout->addLayout(row);
    connect(button, &QPushButton::clicked, this, [this, marks, colour, said] {
      if (!result_) return;
      std::vector<std::pair<Vec3, int>> points;
      for (const Vec3& p : marks(*result_)) points.emplace_back(p, colour);
      scene_->setStopMarkers(points);
      emit message(said.arg(points.size()));
    });
    return std::make_pair(label, button);
  };
  // §4.2.4 Fig. 15: where the net passes through itself, as an analysis result.
  std::tie(crossings_, markCrossings_) = markedRow(
      "selfIntersections", "markSelfIntersections", tr("&Mark in 3D"), tr("Mark the self-intersecting cells in the 3D view (red points)"),
      [](const AnalysisResult& r) { return r.selfIntersections ? r.selfIntersections->locations : std::vector<Vec3>{}; }, 1,
      tr("Marked %1 self-intersections in red"));
  // How near an optimum the net is (the KKT residual of the problem
  // "optimize" would solve), and where it is least balanced.
  std::tie(optimality_, markUnbalanced_) = markedRow(
      "optimality", "markUnbalanced", tr("Mar&k in 3D"),
      tr("Mark the vertices where the net is least balanced in the 3D view (blue points)"),
      [](const AnalysisResult& r) { return r.unbalancedLocations; }, DesignScene::kUnbalancedMarker,
      tr("Marked the %1 least balanced vertices in blue"));
  charts_ = new QBoxLayout(QBoxLayout::LeftToRight);
  shearChart_ = new QChartView(this);
  deviationChart_ = new QChartView(this);
  shearChart_->setObjectName("shearChart");
  deviationChart_->setObjectName("deviationChart");
  for (QChartView* v : {shearChart_, deviationChart_}) {
    v->setMinimumHeight(180);
    v->setRenderHint(QPainter::Antialiasing);
    charts_->addWidget(v);
  }
  layout->addLayout(charts_, 1);
  arrangeCharts();

  debounce_ = new QTimer(this);
  debounce_->setSingleShot(true);
  debounce_->setInterval(300);
  connect(debounce_, &QTimer::timeout, this, &AnalysisPanel::refresh);
  connect(&job_, &BackgroundJob::finished, this, &AnalysisPanel::finished);
  for (auto signal : {&Document::guideChanged, &Document::netsChanged, &Document::settingsChanged, &Document::documentReset})
    connect(doc_, signal, this, &AnalysisPanel::schedule);
  connect(doc_, &Document::netChanged, this, &AnalysisPanel::schedule);
  connect(net_, &NetChoice::currentIndexChanged, this, &AnalysisPanel::schedule);
  connect(net_, &NetChoice::currentIndexChanged, this, &AnalysisPanel::netIndexChanged);
  for (QSpinBox* s : {i0_, j0_, i1_, j1_}) {
    connect(s, &QSpinBox::valueChanged, this, &AnalysisPanel::schedule);
    connect(s, &QSpinBox::valueChanged, this, [this] { emit rectangleChanged(rectangle()); });
  }
  connect(whole, &QPushButton::clicked, this, &AnalysisPanel::wholeNet);
  connect(scan, &QPushButton::clicked, this, &AnalysisPanel::scanAroundCorner);
  connect(colourMap_, &QCheckBox::toggled, this, [this](bool on) {
    if (!on) scene_->setGuideColouring({}, "");
    else if (result_) scene_->setGuideColouring(result_->curvatureDensity, "K (1/area)");
  });
  schedule();
}

AnalysisPanel::~AnalysisPanel() = default;  // the job waits

bool AnalysisPanel::isBusy() const { return job_.isRunning() || debounce_->isActive(); }

void AnalysisPanel::setRectangle(const ParamRect& r) {
  emit rectangleChanged(r);
  for (auto [s, v] : {std::pair{i0_, r.i0}, std::pair{j0_, r.j0}, std::pair{i1_, r.i1}, std::pair{j1_, r.j1}}) {
    const QSignalBlocker block(s);
    s->setValue(v);
  }
  schedule();
}

int AnalysisPanel::netIndex() const { return net_->currentIndex(); }

ParamRect AnalysisPanel::rectangle() const { return {i0_->value(), j0_->value(), i1_->value(), j1_->value()}; }

void AnalysisPanel::setCurvatureColouring(bool on) { colourMap_->setChecked(on); }

int AnalysisPanel::histogramCount(int which) const {
  if (!result_ || !result_->distributions) return 0;
  return which == 0 ? result_->distributions->shear.total : result_->distributions->deviationHistogram.total;
}

void AnalysisPanel::schedule() { debounce_->start(); }

void AnalysisPanel::refresh() {
  debounce_->stop();
  if (job_.isRunning()) {
    again_ = true;  // one more pass with the newest design when this one ends
    return;
  }
  ParamRect r = rectangle();
  // No rectangle chosen yet: start from the whole net (or its largest live
  // rectangle), not from an empty 0 0 0 0 the check would refuse.
  if ((r.width() <= 0 || r.height() <= 0) && net_->currentIndex() >= 0 &&
      net_->currentIndex() < static_cast<int>(doc_->nets().size()))
    if (const auto d = defaultCheckRectangle(doc_->nets()[net_->currentIndex()].net)) {
      r = *d;
      for (auto [s, v] : {std::pair{i0_, r.i0}, std::pair{j0_, r.j0}, std::pair{i1_, r.i1}, std::pair{j1_, r.j1}}) {
        const QSignalBlocker block(s);
        s->setValue(v);
      }
      emit rectangleChanged(r);
    }
  const std::optional<ParamRect> rect = r.width() > 0 && r.height() > 0 ? std::optional<ParamRect>(r) : std::nullopt;
  auto state = std::make_shared<DocumentState>(doc_->state());
  const int net = net_->currentIndex();
  runningNet_ = net;
  pending_ = std::make_shared<AnalysisResult>();
  job_.start([state, net, rect, out = pending_, cache = netCache_](const std::atomic<bool>&) {
    *out = analyzeDesign(*state, net, rect, {}, cache.get());
  });
}

void AnalysisPanel::wholeNet() {
  const int k = net_->currentIndex();
  if (k < 0 || k >= static_cast<int>(doc_->nets().size())) return;
  if (const auto r = defaultCheckRectangle(doc_->nets()[k].net)) setRectangle(*r);
}

void AnalysisPanel::scanAroundCorner() {
  const int k = net_->currentIndex();
  if (k < 0 || k >= static_cast<int>(doc_->nets().size())) return;
  const auto r = largestRealizableRectangle(doc_->nets()[k].net, i0_->value(), j0_->value(), doc_->settings().shearLimit);
  if (!r) {
    emit message(tr("Cell (%1, %2) is missing, cut, or over the shear budget by itself").arg(i0_->value()).arg(j0_->value()));
    return;
  }
  setRectangle(*r);
  emit message(tr("Largest rectangle within 4γmax around (%1, %2): [%3, %4) × [%5, %6)")
                   .arg(i0_->value()).arg(j0_->value()).arg(r->i0).arg(r->i1).arg(r->j0).arg(r->j1));
}

void AnalysisPanel::finished() {
  // A failed analysis is shown as one, in the Hazzidakis box, never thrown into the UI thread.
  if (!job_.error().isEmpty()) {
    *pending_ = AnalysisResult{};
    pending_->hazzidakisError = "the analysis failed: " + job_.error().toStdString();
  }
  result_ = *pending_;
  resultNet_ = runningNet_;
  show(*result_);
  if (colourMap_->isChecked()) scene_->setGuideColouring(result_->curvatureDensity, "K (1/area)");
  if (again_) {
    again_ = false;
    refresh();
  }
}

void AnalysisPanel::show(const AnalysisResult& r) {
  const CurvatureBudget& b = r.budget;
  auto deg = [](double rad) { return QString::number(rad * 180 / kPi, 'f', 1) + "°"; };
  QString text = tr("Guide: ∫K = %1 (positive %2, negative %3).").arg(deg(b.guide.total), deg(b.guide.positive), deg(b.guide.negative));
  if (b.covered) text += tr(" Under the net: %1.").arg(deg(b.covered->total));
  if (b.net)
    text += tr(" The net covers %1 (Gauss–Bonnet of its boundary wires); its vertex defects, Table 1's K, sum to %2.")
                .arg(deg(b.net->covered), deg(b.net->total));
  text += tr(" Budgets: 2π = 360°, 4γmax = %1 for one axis-aligned rectangle (%2% used).")
              .arg(deg(b.shearBudget))
              .arg(std::round(100 * b.fractionOfShearBudget));
  // §3.1: 4γmax binds an axis-aligned rectangle only; the net's own domain
  // is bound by its corners (parameterDomainCorners).
  if (b.domainCorners) {
    if (b.domainIsRectangle)
      text += tr(" The net's domain is one axis-aligned rectangle, so 4γmax is its bound.");
    else if (*b.domainCorners > 0)
      text += tr(" The net's parameter domain is not one axis-aligned rectangle: its %1 corners bound what it can cover "
                 "by %1·γmax = %2 (4γmax binds each rectangle inside it: the check below).")
                  .arg(*b.domainCorners)
                  .arg(deg(b.domainShearBound));
    else
      text += tr(" The net is a whole band round an axis-periodic cylinder: Hazzidakis leaves it ∫K = 0 to cover.");
  }
  budgetText_->setText(text);
  const bool net = b.domainCorners.has_value();
  const double used = net ? b.fractionOfDomainBound.value_or(0) : b.fractionOfShearBudget;
  const bool over = net ? b.overDomainBound() : used > 1;
  const QString what = !net ? tr("4γmax (one rectangle chart)")
                       : b.domainIsRectangle ? tr("4γmax, the bound of the net's rectangle")
                                             : tr("the net's bound %1·γmax").arg(*b.domainCorners);
  budgetBar_->setValue(static_cast<int>(std::min(100.0, std::round(100 * used))));
  budgetBar_->setStyleSheet(over ? "QProgressBar::chunk { background: #d62728; }" : QString());
  if (net && !b.fractionOfDomainBound)
    budgetBar_->setFormat(tr("bound: ∫K = 0 (an axis-periodic band)"));
  else if (over)
    budgetBar_->setFormat(tr("%1% of %2 (over)").arg(std::round(100 * used)).arg(what));
  else
    budgetBar_->setFormat(tr("%p% of %1").arg(what));

  hazzidakis_->setRowCount(0);
  if (r.hazzidakis) {
    const HazzidakisCheck& h = *r.hazzidakis;
    auto row = [&](const QString& what, const QString& value) {
      const int n = hazzidakis_->rowCount();
      hazzidakis_->insertRow(n);
      hazzidakis_->setItem(n, 0, new QTableWidgetItem(what));
      hazzidakis_->setItem(n, 1, new QTableWidgetItem(value));
    };
    // Both regions: the block the user selected (the verdict's) and the dual
    // rectangle between the corner cells' centres (what Eq. 2 measures).
    // The unit squared is one argument: in "%3²" QString::arg reads the
    // superscript as a digit (a 32nd placeholder) and drops the ².
    const QString areaUnit = (doc_->guide() ? QString::fromStdString(doc_->guide()->unit()) : QStringLiteral("mm")) + QStringLiteral("²");
    row(tr("selected block"), tr("%1 cells, area %2 %3").arg(h.rect.width() * h.rect.height()).arg(h.blockArea, 0, 'g', 5).arg(areaUnit));
    if (h.guideCurvatureCells) row(tr("  guide's ∫K under it"), deg(*h.guideCurvatureCells));
    row(tr("  the net covers"), deg(h.blockNetCurvature));
    row(tr("dual rectangle (Eq. 2)"), tr("area %1 %2").arg(h.dualArea, 0, 'g', 5).arg(areaUnit));
    if (h.guideCurvatureDual) row(tr("  guide's ∫K under it"), deg(*h.guideCurvatureDual));
    row(tr("  2π − Σα"), QString("%1 (%2 rad)").arg(deg(h.hazzidakis)).arg(h.hazzidakis, 0, 'g', 5));
    row(tr("corner angles α"), QString("%1, %2, %3, %4").arg(deg(h.cornerAngles[0]), deg(h.cornerAngles[1]), deg(h.cornerAngles[2]), deg(h.cornerAngles[3])));
    row(tr("identity Σ K_v = 2π − Σα + skew"),
        tr("%1 = %2 + %3 (residual %4)").arg(deg(h.netCurvature), deg(h.hazzidakis)).arg(h.skewTerm, 0, 'g', 4).arg(h.identityResidual, 0, 'g', 2));
    verdict_->setText(QString::fromStdString(h.verdict));
  } else {
    verdict_->setText(r.hazzidakisError.empty() ? tr("Choose a rectangle of live cells (or Whole net).")
                                                : QString::fromStdString(r.hazzidakisError));
  }
  if (r.table1)
    table1_->setText(tr("Table 1: N = %1, K = %2, γmax = %3°, ℓ = %4 %8, %5 cells, sheet %6 × %7 %8")
                         .arg(r.table1->vertices)
                         .arg(r.table1->curvature, 0, 'g', 4)
                         .arg(r.table1->shearLimitDeg, 0, 'g', 3)
                         .arg(r.table1->edgeLength, 0, 'g', 4)
                         .arg(r.table1->cells)
                         .arg(r.table1->sheetWidth, 0, 'g', 5)
                         .arg(r.table1->sheetHeight, 0, 'g', 5)
                         .arg(doc_->guide() ? QString::fromStdString(doc_->guide()->unit()) : QStringLiteral("mm")));
  else
    table1_->clear();
  if (r.selfIntersections) {
    const SelfIntersectionReport& si = *r.selfIntersections;
    QString text = tr("Self-intersections: %1 crossing cell pairs (%2 cells)").arg(si.pairs.size()).arg(si.cells);
    if (!si.pairs.empty()) {
      const auto& ij = si.ij[0];
      text += tr("; the first (%1, %2)×(%3, %4) at (%5, %6, %7)")
                  .arg(ij[0]).arg(ij[1]).arg(ij[2]).arg(ij[3])
                  .arg(si.locations[0].x(), 0, 'g', 4).arg(si.locations[0].y(), 0, 'g', 4).arg(si.locations[0].z(), 0, 'g', 4);
    }
    if (r.parametricOverlapCells > 0) text += tr(". Parametric overlaps: %1 cells").arg(r.parametricOverlapCells);
    crossings_->setText(text);
    markCrossings_->setEnabled(!si.pairs.empty());
  } else {
    crossings_->clear();
    markCrossings_->setEnabled(false);
  }
  if (r.stationarity) {
    optimality_->setText(tr("Optimality: %1").arg(QString::fromStdString(stationarityText(*r.stationarity))));
    markUnbalanced_->setEnabled(r.stationarity->located());
  } else {
    optimality_->setText(r.stationarityError.empty() ? QString() : tr("Optimality: not measured (%1)").arg(QString::fromStdString(r.stationarityError)));
    markUnbalanced_->setEnabled(false);
  }
  for (QChartView* v : {shearChart_, deviationChart_}) {
    QChart* old = v->chart();
    v->setChart(new QChart);
    delete old;
  }
  if (r.distributions) {
    QChart* old = shearChart_->chart();
    const double g = doc_->settings().shearLimit * 180 / kPi;
    QChart* shear = makeHistogramChart(r.distributions->shear, tr("shear |γ| (dashed: γmax)"), tr("degrees"),
                                       {{g, tr("γmax = %1°").arg(g, 0, 'g', 3), QColor(214, 39, 40)}});
    makeCompact(shear);
    shearChart_->setChart(shear);
    delete old;
    old = deviationChart_->chart();
    const double ell = r.table1 ? r.table1->edgeLength : doc_->settings().edgeLength;
    QChart* deviation =
        makeHistogramChart(r.distributions->deviationHistogram, tr("distance to the guide"),
                           doc_->guide() ? QString::fromStdString(doc_->guide()->unit()) : QStringLiteral("mm"), {}, 1e-3 * ell);
    makeCompact(deviation);
    deviationChart_->setChart(deviation);
    delete old;
  }
}

// The dock is often a third of the window or less: side by side, each
// histogram got under 150 pixels at 1500 × 1700 and its title and axes were
// elided to "…". Stacked, each takes the dock's width.
void AnalysisPanel::arrangeCharts() {
  const QBoxLayout::Direction d = width() < 2 * kChartWidth + 40 ? QBoxLayout::TopToBottom : QBoxLayout::LeftToRight;
  if (charts_->direction() != d) charts_->setDirection(d);
}

bool AnalysisPanel::chartsStacked() const { return charts_->direction() == QBoxLayout::TopToBottom; }

void AnalysisPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  arrangeCharts();
}

}  // namespace wm::ui
