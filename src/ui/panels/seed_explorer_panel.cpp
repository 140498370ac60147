#include "ui/panels/seed_explorer_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <map>
#include <thread>

#include "core/format.h"
#include "ui/panels/form_grid.h"
#include "ui/app/operation_control.h"

namespace wm::ui {

SeedExplorerPanel::SeedExplorerPanel(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* form = new FormGrid;
  tool_ = new QComboBox(this);
  tool_->setObjectName("sweepTool");
  tool_->addItem(tr("Cauchy"), "cauchy");
  tool_->addItem(tr("Zig-zag"), "zigzag");
  tool_->setToolTip(tr("Cauchy: two plane sections crossing at the seed; zig-zag: one loop through it"));
  form->addRow(tr("Tool"), tool_);
  auto* grid = new QHBoxLayout;
  nx_ = new QSpinBox(this);
  ny_ = new QSpinBox(this);
  for (QSpinBox* s : {nx_, ny_}) {
    s->setRange(1, 200);
    s->setValue(6);
    grid->addWidget(s);
  }
  nx_->setObjectName("sweepGridX");
  ny_->setObjectName("sweepGridY");
  from_ = new QComboBox(this);
  from_->setObjectName("sweepFrom");
  for (const char* f : {"+z", "-z", "+x", "-x", "+y", "-y"}) from_->addItem(tr("from %1").arg(f), f);
  from_->setToolTip(tr("The grid covers the guide as seen from this side: each seed is where a ray from there meets it"));
  form->addRow(tr("Seed grid"), grid);
  form->addRow(tr("Seen"), from_);
  auto* angles = new QHBoxLayout;
  angleFrom_ = new QDoubleSpinBox(this);
  angleTo_ = new QDoubleSpinBox(this);
  for (QDoubleSpinBox* a : {angleFrom_, angleTo_}) {
    a->setRange(-360, 360);
    a->setSuffix("°");
    angles->addWidget(a);
  }
  angleTo_->setValue(90);
  angleCount_ = new QSpinBox(this);
  angleCount_->setRange(1, 360);
  angleCount_->setValue(4);
  angleCount_->setToolTip(tr("How many start angles, evenly from the first to the last"));
  form->addRow(tr("Start angle"), angles);
  form->addRow(tr("Angles"), angleCount_);
  optimize_ = new QSpinBox(this);
  optimize_->setRange(0, 10000);
  optimize_->setSpecialValueText(tr("integrate only"));
  optimize_->setSuffix(tr(" iterations"));
  form->addRow(tr("Optimize each"), optimize_);

  run_ = new QPushButton(tr("Explore seeds"), this);
  run_->setObjectName("sweepRun");
  stop_ = new QPushButton(tr("Stop"), this);
  stop_->setEnabled(false);
  use_ = new QPushButton(tr("Use this seed"), this);
  use_->setObjectName("sweepUse");
  use_->setEnabled(false);
  auto* buttons = new QGridLayout;  // two rows: the dock is narrow
  buttons->addWidget(run_, 0, 0);
  buttons->addWidget(stop_, 0, 1);
  buttons->addWidget(use_, 1, 0, 1, 2);
  progress_ = new QProgressBar(this);
  progress_->hide();
  summary_ = new QLabel(tr("Sweeps the seed and the start angle: each sample is a net; the table lists them by the area they cover within γmax."), this);
  summary_->setWordWrap(true);
  table_ = new QTableWidget(0, 7, this);
  table_->setObjectName("sweepTable");
  table_->setHorizontalHeaderLabels({tr("sample"), tr("angle"), tr("cells"), tr("covered"), tr("target"), tr("peak γ"), tr("sheet")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setMinimumHeight(160);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(progress_);
  layout->addWidget(summary_);
  layout->addWidget(table_, 1);

  connect(run_, &QPushButton::clicked, this, &SeedExplorerPanel::run);
  connect(stop_, &QPushButton::clicked, this, &SeedExplorerPanel::stop);
  connect(use_, &QPushButton::clicked, this, [this] { useSelected(); });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this] { useSelected(); });
  connect(&job_, &BackgroundJob::finished, this, &SeedExplorerPanel::finished);
  // Samples of another guide mean nothing on this one.
  connect(doc_, &Document::guideChanged, this, [this] {
    plan_.reset();
    samples_.clear();
    table_->setRowCount(0);
    use_->setEnabled(false);
  });
  auto* tick = new QTimer(this);
  tick->setInterval(200);
  connect(tick, &QTimer::timeout, this, [this] {
    if (job_.isRunning() && done_) progress_->setValue(done_->load());
  });
  tick->start();
}

SeedExplorerPanel::~SeedExplorerPanel() {
  job_.requestStop();
  job_.wait();
}

void SeedExplorerPanel::setGrid(int nx, int ny) {
  nx_->setValue(nx);
  ny_->setValue(ny);
}

void SeedExplorerPanel::setAngles(double from, double to, int count) {
  angleFrom_->setValue(from);
  angleTo_->setValue(to);
  angleCount_->setValue(count);
}

void SeedExplorerPanel::say(const QString& text) {
  lastMessage_ = text;
  emit message(text);
}

void SeedExplorerPanel::run() {
  if (job_.isRunning()) return;
  if (!doc_->guide()) {
    say(tr("There is no guide to explore."));
    return;
  }
  // The plan from the design as it is now; the seeds and the nets are made
  // in the background.
  auto plan = std::make_shared<SweepPlan>();
  plan->design = sweepBase(doc_->state());  // not a copy of every net on this thread
  plan->method = tool_->currentData().toString() == "zigzag" ? IntegrationMethod::ZigZag : IntegrationMethod::Cauchy;
  const int count = angleCount_->value();
  for (int k = 0; k < count; ++k)
    plan->anglesDeg.push_back(count == 1 ? angleFrom_->value() : angleFrom_->value() + (angleTo_->value() - angleFrom_->value()) * k / (count - 1));
  plan->optimizeIterations = optimize_->value();
  running_ = plan;
  result_ = std::make_shared<std::vector<SweepSample>>();
  done_ = std::make_shared<std::atomic<int>>(0);
  const int nx = nx_->value(), ny = ny_->value();
  const std::string from = from_->currentData().toString().toStdString();
  progress_->setRange(0, nx * ny * count);
  progress_->setValue(0);
  progress_->show();
  run_->setEnabled(false);
  stop_->setEnabled(true);
  say(tr("Exploring %1 seeds × %2 angles…").arg(nx * ny).arg(count));
  job_.start([plan, out = result_, done = done_, nx, ny, from](const std::atomic<bool>& stop) {
    plan->seeds = sweepGridSeeds(plan->design.guide, nx, ny, from);
    // One worker fewer than the cores: the UI thread keeps one.
    const int threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
    *out = runSweep(*plan, 1, 1, threads, [&](int n, int) {
      done->store(n);
      return !stop.load();
    });
  });
}

void SeedExplorerPanel::stop() { job_.requestStop(); }

void SeedExplorerPanel::finished() {
  progress_->hide();
  run_->setEnabled(true);
  stop_->setEnabled(false);
  if (!job_.error().isEmpty()) {
    say(job_.error().contains("stopped") ? tr("Seed exploration stopped; the earlier result stays.") : job_.error());
    return;
  }
  plan_ = running_;
  samples_ = *result_;
  fillTable();
  use_->setEnabled(bestSample(samples_) >= 0);
  if (mapSink_) mapSink_(seedShares(samples_));
  const int best = bestSample(samples_);
  if (best < 0) {
    say(tr("No sample made a net; try a finer ℓ or other seeds."));
    return;
  }
  const SweepSample& b = samples_[best];
  summary_->setText(tr("%1 samples. Best: sample %2 at %3, angle %4°, covers %5 within γmax (%6% of the guide).")
                        .arg(samples_.size())
                        .arg(b.index)
                        .arg(QString::fromStdString(pointText(b.seed)))
                        .arg(b.angleDeg, 0, 'g', 4)
                        .arg(b.coveredArea, 0, 'g', 5)
                        .arg(100 * b.targetFraction, 0, 'f', 1));
  say(summary_->text());
}

void SeedExplorerPanel::fillTable() {
  std::vector<int> order(samples_.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return samples_[a].coveredArea > samples_[b].coveredArea; });
  table_->setRowCount(static_cast<int>(order.size()));
  for (int r = 0; r < static_cast<int>(order.size()); ++r) {
    const SweepSample& s = samples_[order[r]];
    const QStringList cells{QString::number(s.index),
                            QString::number(s.angleDeg, 'g', 4) + "°",
                            QString::number(s.liveCells),
                            s.status == "ok" ? QString::number(s.coveredArea, 'g', 5) : QString::fromStdString(s.status),
                            QString::number(100 * s.targetFraction, 'f', 1) + "%",
                            QString::number(s.peakShearDeg, 'f', 1) + "°",
                            QString::number(s.sheetWidth, 'g', 4) + " × " + QString::number(s.sheetHeight, 'g', 4)};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setData(Qt::UserRole, s.index);
      table_->setItem(r, c, item);
    }
  }
  if (!order.empty()) table_->selectRow(0);
}

bool SeedExplorerPanel::useSelected() {
  if (!plan_ || samples_.empty()) {
    say(tr("Explore the seeds first."));
    return false;
  }
  if (useJob_.isRunning()) {
    say(tr("Still making the last seed's net."));
    return false;
  }
  int index = -1;
  if (QTableWidgetItem* item = table_->currentItem()) index = item->data(Qt::UserRole).toInt();
  if (index < 0) {
    const int best = bestSample(samples_);
    if (best < 0) return false;
    index = samples_[best].index;
  }
  // The sample's net is integrated (and optimized) again: off the UI thread.
  auto plan = plan_;
  auto sample = std::make_shared<DocumentState>();
  use_->setEnabled(false);
  say(tr("Making the net of sample %1…").arg(index));
  useJob_.start([plan, sample, index](const std::atomic<bool>&) { *sample = sampleDesign(*plan, index); });
  disconnect(&useJob_, nullptr, this, nullptr);
  connect(&useJob_, &BackgroundJob::finished, this, [this, plan, sample, index] {
    use_->setEnabled(bestSample(samples_) >= 0);
    if (!useJob_.error().isEmpty()) {
      say(useJob_.error());
      return;
    }
    try {
      const int net = addSweepSample(*doc_, *plan, index, std::move(*sample));
      say(tr("Added the curves and the net of sample %1.").arg(index));
      emit used(net);
    } catch (const std::exception& e) {
      say(QString::fromStdString(e.what()));
    }
  });
  return true;
}

}  // namespace wm::ui
