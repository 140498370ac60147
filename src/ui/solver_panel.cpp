#include "ui/solver_panel.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QLogValueAxis>
#include <QtCharts/QValueAxis>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

#include "analysis/self_intersections.h"
#include "ui/design_scene.h"

namespace wm::ui {

SolverPanel::SolverPanel(Document* doc, DesignScene* scene, QWidget* parent)
    : QWidget(parent), doc_(doc), scene_(scene) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout();
  net_ = new QComboBox(this);
  backend_ = new QLabel(tr("ADMM projection solver (built in), Anderson-accelerated"), this);
  backend_->setWordWrap(true);
  fairness_ = new QDoubleSpinBox(this);
  fairness_->setDecimals(4);
  fairness_->setRange(0, 1e6);
  shear_ = new QDoubleSpinBox(this);
  shear_->setRange(1, 89);
  shear_->setSuffix("°");
  iterations_ = new QSpinBox(this);
  iterations_->setRange(1, 1000000);
  tolerance_ = new QDoubleSpinBox(this);
  tolerance_->setDecimals(5);
  tolerance_->setRange(1e-5, 0.5);
  tolerance_->setValue(1e-3);
  tolerance_->setToolTip(tr("Stop when every wire is within this fraction of ℓ and the shear limit holds within 0.1°"));
  anderson_ = new QCheckBox(tr("Anderson acceleration"), this);
  anderson_->setChecked(true);
  threads_ = new QSpinBox(this);
  threads_->setRange(0, 64);
  threads_->setSpecialValueText(tr("all cores"));
  form->addRow(tr("Net"), net_);
  form->addRow(tr("Backend"), backend_);
  form->addRow(tr("Fairness w_fair"), fairness_);
  form->addRow(tr("Shear limit γmax"), shear_);
  form->addRow(tr("Iterations"), iterations_);
  form->addRow(tr("Edge tolerance"), tolerance_);
  form->addRow(QString(), anderson_);
  form->addRow(tr("Threads"), threads_);
  layout->addLayout(form);
  auto* buttons = new QHBoxLayout();
  runButton_ = new QPushButton(tr("Run"), this);
  runButton_->setObjectName("optimizeRunButton");
  stopButton_ = new QPushButton(tr("Stop"), this);
  stopButton_->setEnabled(false);
  buttons->addWidget(runButton_);
  buttons->addWidget(stopButton_);
  layout->addLayout(buttons);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);

  auto* chart = new QChart();
  chart->setTitle(tr("Convergence"));
  edgeSeries_ = new QLineSeries(chart);
  edgeSeries_->setName(tr("max edge error (%)"));
  shearSeries_ = new QLineSeries(chart);
  shearSeries_->setName(tr("shear violation (°)"));
  deviationSeries_ = new QLineSeries(chart);
  deviationSeries_->setName(tr("mean deviation"));
  chart->addSeries(edgeSeries_);
  chart->addSeries(shearSeries_);
  chart->addSeries(deviationSeries_);
  xAxis_ = new QValueAxis(chart);
  xAxis_->setTitleText(tr("iteration"));
  xAxis_->setLabelFormat("%d");
  yAxis_ = new QLogValueAxis(chart);
  yAxis_->setBase(10);
  yAxis_->setLabelFormat("%.0e");
  chart->addAxis(xAxis_, Qt::AlignBottom);
  chart->addAxis(yAxis_, Qt::AlignLeft);
  for (QLineSeries* s : {edgeSeries_, shearSeries_, deviationSeries_}) {
    s->attachAxis(xAxis_);
    s->attachAxis(yAxis_);
  }
  chartView_ = new QChartView(chart, this);
  chartView_->setMinimumHeight(220);
  chartView_->setRenderHint(QPainter::Antialiasing);
  layout->addWidget(chartView_, 1);

  connect(runButton_, &QPushButton::clicked, this, &SolverPanel::run);
  connect(stopButton_, &QPushButton::clicked, this, &SolverPanel::stop);
  connect(&watcher_, &QFutureWatcher<void>::finished, this, &SolverPanel::finished);
  connect(doc_, &Document::netsChanged, this, &SolverPanel::refreshNets);
  connect(doc_, &Document::documentReset, this, &SolverPanel::refreshNets);
  connect(doc_, &Document::layerRenamed, this, &SolverPanel::refreshNets);
  auto syncSettings = [this] {
    fairness_->setValue(doc_->settings().fairnessWeight);
    shear_->setValue(doc_->settings().shearLimit * 180 / kPi);
    iterations_->setValue(std::max(1, doc_->settings().iterations));
  };
  connect(doc_, &Document::settingsChanged, this, syncSettings);
  syncSettings();
  refreshNets();
}

SolverPanel::~SolverPanel() {
  if (stopFlag_) *stopFlag_ = true;
  watcher_.waitForFinished();
}

bool SolverPanel::isRunning() const { return watcher_.isRunning(); }
void SolverPanel::setIterations(int n) { iterations_->setValue(n); }
int SolverPanel::plottedPoints() const { return static_cast<int>(edgeSeries_->count()); }

void SolverPanel::refreshNets() {
  const int keep = net_->currentIndex();
  net_->clear();
  for (const NetLayer& n : doc_->nets()) net_->addItem(QString::fromStdString(n.name));
  net_->setCurrentIndex(std::clamp(keep, 0, net_->count() - 1));
  runButton_->setEnabled(net_->count() > 0 && !isRunning());
}

void SolverPanel::addPoint(const SolverMetrics& m) {
  // Log axes need positive values: clamp at a floor below any meaningful level.
  auto pos = [](double v) { return std::max(v, 1e-12); };
  edgeSeries_->append(m.iteration, pos(100 * m.maxEdgeError));
  shearSeries_->append(m.iteration, pos(m.maxShearViolationDeg));
  deviationSeries_->append(m.iteration, pos(m.meanDeviation));
  xAxis_->setRange(0, std::max(10, m.iteration));
  // Running range of the plotted values: O(1) per point on the UI thread.
  for (double y : {100 * m.maxEdgeError, m.maxShearViolationDeg, m.meanDeviation})
    if (y > 1e-12) {
      plotLo_ = std::min(plotLo_, y);
      plotHi_ = std::max(plotHi_, y);
    }
  if (plotHi_ > 0)
    yAxis_->setRange(std::pow(10, std::floor(std::log10(plotLo_))), std::pow(10, std::ceil(std::log10(plotHi_))));
  status_->setText(tr("iteration %1: edge error %2%, shear +%3°, mean deviation %4")
                       .arg(m.iteration)
                       .arg(100 * m.maxEdgeError, 0, 'g', 3)
                       .arg(m.maxShearViolationDeg, 0, 'g', 3)
                       .arg(m.meanDeviation, 0, 'g', 3));
}

void SolverPanel::run() {
  if (isRunning() || net_->currentIndex() < 0) return;
  OptimizeRequest req = optimizeRequestFrom(doc_->settings(), net_->currentIndex());
  req.problem.fairnessWeight = fairness_->value();
  req.problem.shearLimit = shear_->value() * kPi / 180;
  req.solver.maxIterations = iterations_->value();
  req.solver.edgeTolerance = tolerance_->value();
  req.solver.backendOptions["anderson"] = anderson_->isChecked() ? 1 : 0;
  req.solver.threads = threads_->value();
  for (QLineSeries* s : {edgeSeries_, shearSeries_, deviationSeries_}) s->clear();
  plotLo_ = 1e300;
  plotHi_ = 0;
  // The worker gets a copy of the design (the guide is shared, immutable).
  auto state = std::make_shared<DocumentState>(doc_->state());
  stopFlag_ = std::make_shared<std::atomic<bool>>(false);
  outcome_ = std::make_shared<OptimizeOutcome>();
  error_ = std::make_shared<QString>();
  runningNet_ = req.net;
  runButton_->setEnabled(false);
  stopButton_->setEnabled(true);
  emit message(tr("Optimizing net %1…").arg(net_->currentText()));
  QPointer<SolverPanel> self(this);
  auto stopFlag = stopFlag_;
  auto outcome = outcome_;
  auto error = error_;
  watcher_.setFuture(QtConcurrent::run([state, req, self, stopFlag, outcome, error] {
    try {
      *outcome = runOptimization(*state, req, [&](const SolverMetrics& m, const std::vector<Vec3>& x) {
        // Every few iterations, hand the metrics (and now and then the
        // positions) to the UI thread; never block on it.
        if (m.iteration % 2 == 0 || m.iteration < 10) {
          const bool redraw = m.iteration % 10 == 0;
          std::vector<Vec3> positions = redraw ? x : std::vector<Vec3>{};
          QMetaObject::invokeMethod(
              qApp,
              [self, m, positions, net = req.net] {
                if (!self) return;
                self->addPoint(m);
                if (!positions.empty()) self->scene_->showNetPreview(net, positions);
              },
              Qt::QueuedConnection);
        }
        return !stopFlag->load();
      });
    } catch (const std::exception& e) {
      *error = QString::fromStdString(e.what());
    }
  }));
}

void SolverPanel::stop() {
  if (stopFlag_) *stopFlag_ = true;
}

void SolverPanel::finished() {
  stopButton_->setEnabled(false);
  runButton_->setEnabled(net_->count() > 0);
  if (!error_->isEmpty()) {
    scene_->rebuildNet(runningNet_);  // drop the preview
    lastMessage_ = *error_;
    status_->setText(lastMessage_);
    emit failed(lastMessage_);
    return;
  }
  const SolveResult& r = outcome_->result;
  if (r.history.empty()) return;
  for (const SolverMetrics& m : {r.history.back()}) addPoint(m);
  applyOptimization(*doc_, runningNet_, *outcome_);  // redraws the net from the document
  // Fig. 15: where the optimized net passes through itself, mark the cells.
  const auto crossings = findSelfIntersections(outcome_->net);
  std::vector<std::pair<Vec3, int>> marks;
  for (int c : selfIntersectingCells(crossings)) {
    Vec3 centre = Vec3::Zero();
    for (int v : outcome_->net.cell(c).v) centre += 0.25 * outcome_->net.position(v);
    marks.push_back({centre, 1});
  }
  scene_->setStopMarkers(marks);
  lastSelfIntersections_ = static_cast<int>(crossings.size());
  const SolverMetrics& m = r.history.back();
  lastMessage_ = tr("Optimized in %1 iterations (%2, %3 s): edge error %4%, shear +%5°, mean deviation %6")
                     .arg(r.iterations)
                     .arg(QString::fromStdString(r.stopReason))
                     .arg(r.solveSeconds, 0, 'g', 3)
                     .arg(100 * m.maxEdgeError, 0, 'g', 3)
                     .arg(m.maxShearViolationDeg, 0, 'g', 3)
                     .arg(m.meanDeviation, 0, 'g', 3);
  lastMessage_ += tr("; %n self-intersection(s)", nullptr, lastSelfIntersections_);
  status_->setText(lastMessage_);
  emit message(lastMessage_);
}

}  // namespace wm::ui
