#include "ui/panels/compare_panel.h"
#include "ui/panels/form_grid.h"
#include "ui/panels/net_choice.h"

#include <QApplication>

#include <chrono>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPointer>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>

#include "core/error.h"
#include "document/commands.h"
#include "report/comparison_plots.h"

namespace wm::ui {

ComparePanel::ComparePanel(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new FormGrid();
  net_ = new NetChoice(doc_, this);
  backends_ = new QListWidget(this);
  backends_->setObjectName("compareBackends");
  backends_->setMaximumHeight(70);
  const SolverRegistry& registry = SolverRegistry::global();
  for (const std::string& name : registry.names()) {
    auto* item = new QListWidgetItem(QString::fromStdString(registry.get(name)->title()), backends_);
    item->setData(Qt::UserRole, QString::fromStdString(name));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Checked);
    item->setToolTip(QString::fromStdString(registry.get(name)->version()));
  }
  iterations_ = new QSpinBox(this);
  iterations_->setRange(1, 1000000);
  iterations_->setValue(500);
  timeLimit_ = new QDoubleSpinBox(this);
  timeLimit_->setRange(0, 1e6);
  timeLimit_->setSuffix(tr(" s per backend"));
  timeLimit_->setSpecialValueText(tr("none"));
  form->addRow(tr("Net"), net_);
  form->addRow(tr("Backends"), backends_);
  form->addRow(tr("Iterations"), iterations_);
  form->addRow(tr("Time limit"), timeLimit_);
  layout->addLayout(form);
  auto* buttons = new QHBoxLayout();
  runButton_ = new QPushButton(tr("Compare"), this);
  runButton_->setObjectName("compareRunButton");
  stopButton_ = new QPushButton(tr("Stop"), this);
  stopButton_->setEnabled(false);
  exportButton_ = new QPushButton(tr("Export report…"), this);
  exportButton_->setEnabled(false);
  buttons->addWidget(runButton_);
  buttons->addWidget(stopButton_);
  buttons->addWidget(exportButton_);
  layout->addLayout(buttons);
  status_ = new QLabel(tr("Runs every ticked backend on the same problem: same net, guide, distance grid, weights and start."),
                       this);
  status_->setWordWrap(true);
  status_->setObjectName("compareStatus");
  layout->addWidget(status_);
  table_ = new QTableWidget(0, 12, this);
  table_->setObjectName("compareTable");
  table_->setHorizontalHeaderLabels({tr("backend"), tr("fairness"), tr("closeness"), tr("edge err %"), tr("shear +°"),
                                     tr("mean dev"), tr("max dev"), tr("time s"), tr("iterations"), tr("peak MiB"),
                                     tr("to 1%/1° (s)"), tr("unbalanced %")});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setMinimumHeight(90);
  layout->addWidget(table_);
  distances_ = new QLabel(this);
  distances_->setWordWrap(true);
  layout->addWidget(distances_);
  keepButtons_ = new QHBoxLayout();
  layout->addLayout(keepButtons_);
  auto* plotRow = new QHBoxLayout();
  metric_ = new QComboBox(this);
  metric_->addItems({tr("max edge error"), tr("shear violation"), tr("mean deviation"), tr("objective")});
  axis_ = new QComboBox(this);
  axis_->addItems({tr("against iteration"), tr("against wall time")});
  plotRow->addWidget(metric_);
  plotRow->addWidget(axis_);
  layout->addLayout(plotRow);
  chartView_ = new QChartView(this);
  chartView_->setMinimumHeight(220);
  chartView_->setRenderHint(QPainter::Antialiasing);
  layout->addWidget(chartView_, 1);

  connect(runButton_, &QPushButton::clicked, this, &ComparePanel::run);
  connect(stopButton_, &QPushButton::clicked, this, &ComparePanel::stop);
  connect(exportButton_, &QPushButton::clicked, this, &ComparePanel::exportReport);
  connect(metric_, &QComboBox::currentIndexChanged, this, &ComparePanel::showPlot);
  connect(axis_, &QComboBox::currentIndexChanged, this, &ComparePanel::showPlot);
  connect(&job_, &BackgroundJob::finished, this, &ComparePanel::finished);
  connect(net_, &NetChoice::refreshed, this, [this] { runButton_->setEnabled(net_->count() > 0 && !isRunning()); });
  runButton_->setEnabled(net_->count() > 0);
}

ComparePanel::~ComparePanel() = default;  // the job stops and waits

bool ComparePanel::isRunning() const { return job_.isRunning(); }
void ComparePanel::setIterations(int n) { iterations_->setValue(n); }

void ComparePanel::setBackends(const QStringList& names) {
  for (int k = 0; k < backends_->count(); ++k) {
    QListWidgetItem* item = backends_->item(k);
    item->setCheckState(names.contains(item->data(Qt::UserRole).toString()) ? Qt::Checked : Qt::Unchecked);
  }
}


void ComparePanel::run() {
  if (isRunning() || net_->currentIndex() < 0) return;
  ComparisonRequest req;
  req.base = optimizeRequestFrom(doc_->settings(), net_->currentIndex());
  req.base.solver.maxIterations = iterations_->value();
  req.base.solver.timeLimitSeconds = timeLimit_->value();
  for (int k = 0; k < backends_->count(); ++k)
    if (backends_->item(k)->checkState() == Qt::Checked)
      req.backends.push_back(backends_->item(k)->data(Qt::UserRole).toString().toStdString());
  if (req.backends.empty()) {
    status_->setText(tr("Tick at least one backend."));
    return;
  }
  auto state = std::make_shared<DocumentState>(doc_->state());
  startNet_ = doc_->nets()[req.base.net].net;
  pending_ = std::make_shared<SolverComparison>();
  runButton_->setEnabled(false);
  stopButton_->setEnabled(true);
  status_->setText(tr("Comparing…"));
  QPointer<ComparePanel> self(this);
  auto pending = pending_;
  job_.start([state, req, self, pending](const std::atomic<bool>& stop) {
      // Progress by the clock, not by iteration counts: a Ceres iteration can
      // take seconds, ADMM's a millisecond.
      auto last = std::chrono::steady_clock::now() - std::chrono::seconds(1);
      std::string lastBackend;
      *pending = compareBackends(*state, req, SolverRegistry::global(), [&](const std::string& b, const SolverMetrics& m) {
        const auto now = std::chrono::steady_clock::now();
        if (b != lastBackend || now - last > std::chrono::milliseconds(200)) {
          last = now;
          lastBackend = b;
          QMetaObject::invokeMethod(
              qApp,
              [self, b, m] {
                if (self)
                  self->status_->setText(tr("%1: iteration %2, edge error %3%")
                                             .arg(QString::fromStdString(b))
                                             .arg(m.iteration)
                                             .arg(100 * m.maxEdgeError, 0, 'g', 3));
              },
              Qt::QueuedConnection);
        }
        return !stop.load();
      });
  });
}

void ComparePanel::stop() { job_.requestStop(); }

void ComparePanel::finished() {
  stopButton_->setEnabled(false);
  runButton_->setEnabled(net_->count() > 0);
  if (!job_.error().isEmpty()) {
    lastMessage_ = job_.error();
    status_->setText(lastMessage_);
    emit failed(lastMessage_);
    return;
  }
  comparison_ = pending_;
  const SolverComparison& c = *comparison_;

  table_->setRowCount(static_cast<int>(c.runs.size()));
  for (int row = 0; row < static_cast<int>(c.runs.size()); ++row) {
    const BackendRun& r = c.runs[row];
    const SolverMetrics& m = r.result.history.empty() ? SolverMetrics{} : r.result.history.back();
    const QStringList cells = {QString::fromStdString(r.backend), QString::number(m.fairness, 'g', 5),
                               QString::number(m.closeness, 'g', 5), QString::number(100 * m.maxEdgeError, 'g', 3),
                               QString::number(m.maxShearViolationDeg, 'g', 3), QString::number(m.meanDeviation, 'g', 4),
                               QString::number(m.maxDeviation, 'g', 4), QString::number(r.result.solveSeconds, 'g', 3),
                               QString::number(r.result.iterations), QString::number(r.peakMemoryMiB, 'g', 4),
                               r.toleranceIteration < 0 ? tr("never") : QString::number(r.toleranceSeconds, 'g', 3),
                               QString::fromStdString(stationarityPercent(r.stationarity))};
    for (int col = 0; col < cells.size(); ++col) table_->setItem(row, col, new QTableWidgetItem(cells[col]));
    if (r.stopped) table_->item(row, 0)->setText(QString::fromStdString(r.backend) + tr(" (stopped)"));
    table_->item(row, 0)->setToolTip(QString::fromStdString(r.title + ", " + r.version + "; " + r.result.stopReason));
  }
  QStringList dist;
  for (const ResultDistance& d : c.distances)
    dist << tr("%1 − %2: max %3 (%4% of ℓ), mean %5")
                .arg(QString::fromStdString(d.a), QString::fromStdString(d.b))
                .arg(d.maxDistance, 0, 'g', 3)
                .arg(100 * d.maxDistance / c.edgeLength, 0, 'g', 3)
                .arg(d.meanDistance, 0, 'g', 3);
  for (const BackendRun& r : c.runs)
    for (const std::string& n : r.notHonoured) dist << tr("%1 does not use '%2'").arg(QString::fromStdString(r.backend), QString::fromStdString(n));
  distances_->setText(dist.join("\n"));
  while (QLayoutItem* item = keepButtons_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  for (const BackendRun& r : c.runs) {
    auto* b = new QPushButton(tr("Keep %1 result").arg(QString::fromStdString(r.backend)), this);
    b->setObjectName(QString::fromStdString("keep_" + r.backend));
    connect(b, &QPushButton::clicked, this, [this, name = QString::fromStdString(r.backend)] { keep(name); });
    keepButtons_->addWidget(b);
  }
  exportButton_->setEnabled(true);
  showPlot();
  lastMessage_ = tr("Compared %n backend(s) on net %1", nullptr, static_cast<int>(c.runs.size())).arg(net_->itemText(c.net));
  // Stopping is not an error: what finished stays, the stopped run is marked.
  if (c.cancelled)
    lastMessage_ = tr("Stopped during %1; %2 finished run(s) kept, the stopped one shown where it got")
                       .arg(c.runs.empty() ? QString("?") : QString::fromStdString(c.runs.back().backend))
                       .arg(c.runs.size() - 1);
  status_->setText(lastMessage_);
  emit message(lastMessage_);
}

void ComparePanel::showPlot() {
  if (!comparison_) return;
  const auto metric = static_cast<ConvergenceMetric>(metric_->currentIndex());
  const auto axis = axis_->currentIndex() == 0 ? ConvergenceAxis::Iteration : ConvergenceAxis::WallTime;
  QChart* old = chartView_->chart();
  chartView_->setChart(makeConvergenceChart(*comparison_, metric, axis));
  delete old;
}

bool ComparePanel::keep(const QString& name) {
  if (!comparison_) return false;
  const int net = comparison_->net;
  if (net >= static_cast<int>(doc_->nets().size()) || !(doc_->nets()[net].net == startNet_)) {
    lastMessage_ = tr("The net changed since the comparison ran; compare again before keeping a result.");
    status_->setText(lastMessage_);
    emit failed(lastMessage_);
    return false;
  }
  for (const BackendRun& r : comparison_->runs)
    if (QString::fromStdString(r.backend) == name) {
      doc_->push(new ReplaceNetCommand(doc_, net, r.net, tr("Keep %1 result (%2 iterations)").arg(name).arg(r.result.iterations)));
      startNet_ = r.net;
      lastMessage_ = tr("Kept the %1 result").arg(name);
      emit message(lastMessage_);
      return true;
    }
  return false;
}

bool ComparePanel::exportReport() {
  if (!comparison_) return false;
  const QString dir = chooseFolder_ ? chooseFolder_() : QFileDialog::getExistingDirectory(this, tr("Export comparison report"));
  if (dir.isEmpty()) return false;
  try {
    writeComparisonData(*comparison_, dir);
    const QStringList plots = writeComparisonPlots(*comparison_, dir);
    lastMessage_ = tr("Wrote the comparison report (table, data, %1 plots) to %2").arg(plots.size()).arg(dir);
    emit message(lastMessage_);
    return true;
  } catch (const std::exception& e) {
    lastMessage_ = QString::fromStdString(e.what());
    emit failed(lastMessage_);
    return false;
  }
}

}  // namespace wm::ui
