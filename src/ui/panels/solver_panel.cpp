#include "ui/panels/solver_panel.h"

#include "document/commands.h"
#include "ui/panels/form_grid.h"
#include "ui/panels/net_choice.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QLogValueAxis>
#include <QtCharts/QValueAxis>

#include <cmath>

#include "spatial/self_intersections.h"
#include "ui/views/design_scene.h"
#include "ui/app/operation_control.h"

namespace wm::ui {

SolverPanel::SolverPanel(Document* doc, DesignScene* scene, QWidget* parent)
    : QWidget(parent), doc_(doc), scene_(scene) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new FormGrid();
  net_ = new NetChoice(doc_, this);
  backend_ = new QComboBox(this);
  backend_->setObjectName("solverBackend");
  const SolverRegistry& registry = SolverRegistry::global();
  for (const std::string& name : registry.names()) {
    const auto b = registry.get(name);
    backend_->addItem(QString::fromStdString(b->title()), QString::fromStdString(name));
    backend_->setItemData(backend_->count() - 1, QString::fromStdString(name + " " + b->version()), Qt::ToolTipRole);
  }
  backendInfo_ = new QLabel(this);
  backendInfo_->setWordWrap(true);
  optionsBox_ = new QWidget(this);
  optionsForm_ = new FormGrid(optionsBox_);
  optionsForm_->setContentsMargins(0, 0, 0, 0);
  timeLimit_ = new QDoubleSpinBox(this);
  timeLimit_->setRange(0, 1e6);
  timeLimit_->setDecimals(1);
  timeLimit_->setSuffix(tr(" s"));
  timeLimit_->setSpecialValueText(tr("none"));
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
  threads_ = new QSpinBox(this);
  threads_->setRange(0, 64);
  threads_->setSpecialValueText(tr("all cores"));
  polish_ = new QCheckBox(tr("Polish onto the constraints"), this);
  polish_->setObjectName("optimizePolish");
  polish_->setChecked(true);
  polish_->setToolTip(tr("A result a few percent outside the tolerances is moved by the least displacement that meets "
                         "them (Gauss–Newton projection, docs/solvers.md)"));
  form->addRow(tr("Net"), net_);
  form->addRow(tr("Backend"), backend_);
  form->addRow(QString(), backendInfo_);
  form->addRow(tr("Fairness w_fair"), fairness_);
  form->addRow(tr("Shear limit γmax"), shear_);
  form->addRow(tr("Iterations"), iterations_);
  form->addRow(tr("Edge tolerance"), tolerance_);
  form->addRow(tr("Time limit"), timeLimit_);
  form->addRow(tr("Threads"), threads_);
  form->addRow(QString(), polish_);
  layout->addLayout(form);
  layout->addWidget(optionsBox_);
  auto* buttons = new QHBoxLayout();
  runButton_ = new QPushButton(tr("Run"), this);
  runButton_->setObjectName("optimizeRunButton");
  bindOperation(runButton_, "optimize");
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
  // The basin hop makes the constraints soft on purpose (edge errors of a
  // few percent) and takes them up again: its points are marked, so a
  // rising edge error there does not read as the solver failing.
  hopSeries_ = new QScatterSeries(chart);
  hopSeries_->setName(tr("basin hop (soft constraints)"));
  hopSeries_->setMarkerSize(7);
  chart->addSeries(edgeSeries_);
  chart->addSeries(shearSeries_);
  chart->addSeries(deviationSeries_);
  chart->addSeries(hopSeries_);
  xAxis_ = new QValueAxis(chart);
  xAxis_->setTitleText(tr("iteration"));
  xAxis_->setLabelFormat("%d");
  yAxis_ = new QLogValueAxis(chart);
  yAxis_->setBase(10);
  yAxis_->setLabelFormat("%.0e");
  chart->addAxis(xAxis_, Qt::AlignBottom);
  chart->addAxis(yAxis_, Qt::AlignLeft);
  for (QXYSeries* s : std::initializer_list<QXYSeries*>{edgeSeries_, shearSeries_, deviationSeries_, hopSeries_}) {
    s->attachAxis(xAxis_);
    s->attachAxis(yAxis_);
  }
  chartView_ = new QChartView(chart, this);
  chartView_->setMinimumHeight(220);
  chartView_->setRenderHint(QPainter::Antialiasing);
  layout->addWidget(chartView_, 1);

  connect(backend_, &QComboBox::currentIndexChanged, this, &SolverPanel::rebuildBackendOptions);
  rebuildBackendOptions();
  connect(runButton_, &QPushButton::clicked, this, &SolverPanel::run);
  connect(stopButton_, &QPushButton::clicked, this, &SolverPanel::stop);
  connect(&job_, &BackgroundJob::finished, this, &SolverPanel::finished);
  connect(net_, &NetChoice::refreshed, this, [this] { runButton_->setEnabled(net_->count() > 0 && !isRunning()); });
  auto syncSettings = [this] {
    fairness_->setValue(doc_->settings().fairnessWeight);
    shear_->setValue(doc_->settings().shearLimit * 180 / kPi);
    iterations_->setValue(std::max(1, doc_->settings().iterations));
  };
  connect(doc_, &Document::settingsChanged, this, syncSettings);
  syncSettings();
  // One source of truth: w_fair, γmax and the iteration budget are the
  // design's settings (the Properties dock shows them too); an edit here is
  // one undoable settings command, and both docks follow the document.
  fairness_->setObjectName("optimizerFairness");
  shear_->setObjectName("optimizerShearLimit");
  iterations_->setObjectName("optimizerIterations");
  auto commit = [this] {
    DesignSettings s = doc_->settings();
    if (std::abs(fairness_->value() - s.fairnessWeight) > 0.5e-4) s.fairnessWeight = fairness_->value();
    if (std::abs(shear_->value() - s.shearLimit * 180 / kPi) > 0.5e-2) s.shearLimit = shear_->value() * kPi / 180;
    if (iterations_->value() != std::max(1, s.iterations)) s.iterations = iterations_->value();
    if (s == doc_->settings()) return;
    try {
      doc_->push(new SetSettingsCommand(doc_, s));
    } catch (const std::exception& e) {
      emit failed(QString::fromStdString(e.what()));
    }
  };
  connect(fairness_, &QDoubleSpinBox::editingFinished, this, commit);
  connect(shear_, &QDoubleSpinBox::editingFinished, this, commit);
  connect(iterations_, &QSpinBox::editingFinished, this, commit);
  runButton_->setEnabled(net_->count() > 0);
}

SolverPanel::~SolverPanel() = default;  // the job stops and waits

bool SolverPanel::isRunning() const { return job_.isRunning(); }

QString SolverPanel::backend() const { return backend_->currentData().toString(); }

bool SolverPanel::setBackend(const QString& name) {
  const int k = backend_->findData(name);
  if (k < 0) return false;
  backend_->setCurrentIndex(k);
  return true;
}

double SolverPanel::backendOption(const std::string& key) const {
  if (const auto it = optionValues_.find(key); it != optionValues_.end()) return it->second;
  for (const std::string& name : SolverRegistry::global().names())
    for (const BackendOption& o : SolverRegistry::global().get(name)->capabilities().options)
      if (o.key == key) return o.defaultValue;
  return 0;
}

QString SolverPanel::lengthUnit() const {
  return doc_->guide() ? QString::fromStdString(doc_->guide()->unit()) : QStringLiteral("mm");
}

void SolverPanel::setBackendOption(const std::string& key, double value) {
  optionValues_[key] = value;
  rebuildBackendOptions();
}

// The chosen backend's own options as widgets; values live in optionValues_
// by key, so a switch and a switch back keep them. The note says which of
// the previous backend's settings the new one cannot honour.
void SolverPanel::rebuildBackendOptions() {
  const SolverRegistry& registry = SolverRegistry::global();
  const auto chosen = registry.find(backend().toStdString());
  if (!chosen) return;
  optionsForm_->clear();
  const BackendCapabilities caps = chosen->capabilities();
  for (const BackendOption& o : caps.options) {
    const double value = backendOption(o.key);
    if (o.isSwitch) {
      auto* box = new QCheckBox(QString::fromStdString(o.label), optionsBox_);
      box->setObjectName(QString::fromStdString("option_" + o.key));
      box->setChecked(value != 0);
      box->setToolTip(QString::fromStdString(o.help));
      connect(box, &QCheckBox::toggled, this, [this, key = o.key](bool on) { optionValues_[key] = on ? 1 : 0; });
      optionsForm_->addRow(QString(), box);
    } else {
      auto* spin = new QDoubleSpinBox(optionsBox_);
      spin->setObjectName(QString::fromStdString("option_" + o.key));
      spin->setRange(o.minimum, o.maximum);
      spin->setDecimals(o.isInteger ? 0 : o.maximum - o.minimum > 100 ? 2 : 3);
      spin->setValue(value);
      spin->setToolTip(QString::fromStdString(o.help));
      if (o.defaultValue == 0 && o.minimum == 0) spin->setSpecialValueText(tr("automatic"));
      connect(spin, &QDoubleSpinBox::valueChanged, this, [this, key = o.key](double v) { optionValues_[key] = v; });
      optionsForm_->addRow(QString::fromStdString(o.label), spin);
    }
  }
  QStringList ignored;
  if (const auto previous = registry.find(previousBackend_.toStdString()); previous && previous != chosen) {
    for (const BackendOption& o : previous->capabilities().options) {
      const bool shared = std::any_of(caps.options.begin(), caps.options.end(), [&](const BackendOption& b) { return b.key == o.key; });
      if (!shared) ignored << QString::fromStdString(o.label);
    }
  }
  const QString form = tr("edge length as %1, shear limit as %2%3")
                           .arg(caps.edgeLengthIsConstraint ? tr("a constraint") : tr("a penalty"))
                           .arg(caps.shearLimitIsInequality ? tr("an inequality") : tr("a penalty"))
                           .arg(caps.hardPins ? tr(", hard pins") : QString());
  backendNote_ = ignored.isEmpty() ? QString()
                                   : tr("%1 does not use: %2 (kept for %3)")
                                         .arg(backend_->currentText(), ignored.join(", "),
                                              QString::fromStdString(registry.get(previousBackend_.toStdString())->title()));
  backendInfo_->setText(QString::fromStdString(chosen->version()) + " — " + form +
                        (backendNote_.isEmpty() ? QString() : "\n" + backendNote_));
  previousBackend_ = backend();
}
void SolverPanel::setIterations(int n) { iterations_->setValue(n); }
int SolverPanel::plottedPoints() const { return static_cast<int>(edgeSeries_->count()); }
int SolverPanel::plottedHopPoints() const { return static_cast<int>(hopSeries_->count()); }
bool SolverPanel::plotGoesForward() const {
  for (int k = 1; k < edgeSeries_->count(); ++k)
    if (edgeSeries_->at(k).x() < edgeSeries_->at(k - 1).x()) return false;
  return true;
}


void SolverPanel::addPoint(const SolverMetrics& m, int stepNumber) {
  // Log axes need positive values: clamp at a floor below any meaningful level.
  auto pos = [](double v) { return std::max(v, 1e-12); };
  edgeSeries_->append(m.iteration, pos(100 * m.maxEdgeError));
  shearSeries_->append(m.iteration, pos(m.maxShearViolationDeg));
  deviationSeries_->append(m.iteration, pos(m.meanDeviation));
  if (m.stage == SolverStage::BasinHop) hopSeries_->append(m.iteration, pos(100 * m.maxEdgeError));
  plotLastIteration_ = std::max(plotLastIteration_, m.iteration);
  xAxis_->setRange(0, std::max(10, plotLastIteration_));
  // Running range of the plotted values: O(1) per point on the UI thread.
  for (double y : {100 * m.maxEdgeError, m.maxShearViolationDeg, m.meanDeviation})
    if (y > 1e-12) {
      plotLo_ = std::min(plotLo_, y);
      plotHi_ = std::max(plotHi_, y);
    }
  if (plotHi_ > 0)
    yAxis_->setRange(std::pow(10, std::floor(std::log10(plotLo_))), std::pow(10, std::ceil(std::log10(plotHi_))));
  const QString where = m.stage == SolverStage::BasinHop
                            ? tr("basin hop (constraints relaxed on purpose, taken up again before it ends), step %1")
                        : m.stage == SolverStage::Newton ? tr("Newton step %1")
                                                         : tr("iteration %1");
  status_->setText(tr("%1: edge error %2%, shear +%3°, mean deviation %4 %5")
                       .arg(where.arg(m.stage == SolverStage::Iterations ? m.iteration : stepNumber))
                       .arg(100 * m.maxEdgeError, 0, 'g', 3)
                       .arg(m.maxShearViolationDeg, 0, 'g', 3)
                       .arg(m.meanDeviation, 0, 'g', 3)
                       .arg(lengthUnit()));
}

void SolverPanel::run() {
  if (isRunning() || net_->currentIndex() < 0) return;
  OptimizeRequest req = optimizeRequestFrom(doc_->settings(), net_->currentIndex());
  req.problem.fairnessWeight = fairness_->value();
  req.problem.shearLimit = shear_->value() * kPi / 180;
  req.solver.maxIterations = iterations_->value();
  req.solver.edgeTolerance = tolerance_->value();
  req.solver.threads = threads_->value();
  req.solver.timeLimitSeconds = timeLimit_->value();
  req.solver.polish = polish_->isChecked();
  req.backend = backend().toStdString();
  // Only the chosen backend's own options: the others' values stay in the panel.
  for (const BackendOption& o : SolverRegistry::global().get(req.backend)->capabilities().options)
    req.solver.backendOptions[o.key] = backendOption(o.key);
  for (QXYSeries* s : std::initializer_list<QXYSeries*>{edgeSeries_, shearSeries_, deviationSeries_, hopSeries_}) s->clear();
  plotLo_ = 1e300;
  plotHi_ = 0;
  plotLastIteration_ = 0;
  // The worker gets a copy of the design (the guide is shared, immutable).
  auto state = std::make_shared<DocumentState>(doc_->state());
  outcome_ = std::make_shared<OptimizeOutcome>();
  crossings_ = std::make_shared<std::vector<std::pair<int, int>>>();
  runningNet_ = req.net;
  runButton_->setEnabled(false);
  stopButton_->setEnabled(true);
  emit message(tr("Optimizing net %1 with %2…").arg(net_->currentText(), backend_->currentText()));
  QPointer<SolverPanel> self(this);
  auto outcome = outcome_;
  auto crossings = crossings_;
  job_.start([state, req, self, outcome, crossings](const std::atomic<bool>& stop) {
      int lastIteration = 0;  // the iterations' last: the Newton steps count from it
      *outcome = runOptimization(*state, req, [&](const SolverMetrics& m, const std::vector<Vec3>& x) {
        // Every few iterations, hand the metrics (and now and then the
        // positions) to the UI thread; never block on it.
        // The Newton stage's steps come a few a second: each one is shown.
        const bool step = m.stage != SolverStage::Iterations;
        if (!step) lastIteration = m.iteration;
        const int stepNumber = step ? m.iteration - lastIteration : 0;
        if (step || m.iteration % 2 == 0 || m.iteration < 10) {
          const bool redraw = step || m.iteration % 10 == 0;
          std::vector<Vec3> positions = redraw ? x : std::vector<Vec3>{};
          QMetaObject::invokeMethod(
              qApp,
              [self, m, stepNumber, positions, net = req.net] {
                if (!self) return;
                self->addPoint(m, stepNumber);
                if (!positions.empty()) self->scene_->showNetPreview(net, positions);
              },
              Qt::QueuedConnection);
        }
        return !stop.load();
      });
      *crossings = findSelfIntersections(outcome->net);
  });
}

void SolverPanel::stop() { job_.requestStop(); }

void SolverPanel::finished() {
  stopButton_->setEnabled(false);
  runButton_->setEnabled(net_->count() > 0);
  if (!job_.error().isEmpty()) {
    scene_->rebuildNet(runningNet_);  // drop the preview
    lastMessage_ = job_.error();
    status_->setText(lastMessage_);
    emit failed(lastMessage_);
    return;
  }
  const SolveResult& r = outcome_->result;
  if (r.history.empty()) return;
  // The kept result, measured exactly, ends the plot: after the Newton
  // steps, whose points count on from the iterations' last.
  SolverMetrics kept = r.history.back();
  kept.iteration = std::max(kept.iteration, plotLastIteration_);
  addPoint(kept);
  applyOptimization(*doc_, runningNet_, *outcome_);  // redraws the net from the document
  // Fig. 15: where the optimized net passes through itself, mark the cells.
  const auto& crossings = *crossings_;
  std::vector<std::pair<Vec3, int>> marks;
  for (int c : selfIntersectingCells(crossings)) {
    Vec3 centre = Vec3::Zero();
    for (int v : outcome_->net.cell(c).v) centre += 0.25 * outcome_->net.position(v);
    marks.push_back({centre, 1});
  }
  lastSelfIntersections_ = static_cast<int>(crossings.size());
  // And where the result is least stationary (its KKT residual's largest
  // unbalanced forces), once that is more than rounding: where an engineer
  // looks first for what holds the optimum back (a pin, a cut, a contact).
  lastUnbalancedMarks_ = 0;
  if (outcome_->stationarity.located())
    for (int v : outcome_->stationarity.mostUnbalanced) {
      marks.push_back({outcome_->net.position(v), DesignScene::kUnbalancedMarker});
      ++lastUnbalancedMarks_;
    }
  scene_->setStopMarkers(marks);
  const SolverMetrics& m = r.history.back();
  lastMessage_ = tr("Optimized with %1 in %2 iterations (%3, %4 s): edge error %5%, shear +%6°, mean deviation %7 %8")
                     .arg(QString::fromStdString(r.backend))
                     .arg(r.iterations)
                     .arg(QString::fromStdString(r.stopReason))
                     .arg(r.solveSeconds, 0, 'g', 3)
                     .arg(100 * m.maxEdgeError, 0, 'g', 3)
                     .arg(m.maxShearViolationDeg, 0, 'g', 3)
                     .arg(m.meanDeviation, 0, 'g', 3)
                     .arg(lengthUnit());
  lastMessage_ += tr("; %n self-intersection(s)", nullptr, lastSelfIntersections_);
  if (outcome_->stationarity.measured)
    lastMessage_ += QStringLiteral("; ") + QString::fromStdString(stationarityText(outcome_->stationarity));
  // Feasible or told: a result outside the constraint tolerances is kept (it
  // is undoable) but marked, here in red and in History's entry.
  const bool feasible = outcome_->feasible();
  if (!feasible)
    lastMessage_ = tr("INFEASIBLE (%1). ").arg(QString::fromStdString(outcome_->infeasibility())) + lastMessage_;
  status_->setStyleSheet(feasible ? QString() : QStringLiteral("color: #b00020; font-weight: bold;"));
  status_->setText(lastMessage_);
  emit message(lastMessage_);
}

}  // namespace wm::ui
