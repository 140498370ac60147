#pragma once
// SolverPanel: the global optimizer in the workbench (§4.2.4). Parameters,
// Run and Stop, the backend in use; the run is off the UI thread, the net
// redraws every few iterations, a live convergence plot (edge error, shear
// violation, deviation against iteration, log scale). Stop keeps the best
// iterate so far; the result enters the document as one "Optimize" command.

#include <QFutureWatcher>
#include <QWidget>

#include <atomic>
#include <memory>

#include "solvers/optimize_net.h"

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QCheckBox;
class QPushButton;
class QLabel;
class QChart;
class QLineSeries;
class QLogValueAxis;
class QValueAxis;
class QChartView;

namespace wm::ui {

class DesignScene;

class SolverPanel : public QWidget {
  Q_OBJECT
 public:
  SolverPanel(Document* doc, DesignScene* scene, QWidget* parent = nullptr);
  ~SolverPanel() override;

  bool isRunning() const;
  void setIterations(int n);
  const QString& lastMessage() const { return lastMessage_; }
  int plottedPoints() const;
  int lastSelfIntersections() const { return lastSelfIntersections_; }

 public slots:
  void run();
  void stop();

 signals:
  void message(const QString& text);
  void failed(const QString& text);

 private:
  void refreshNets();
  void addPoint(const SolverMetrics& m);
  void finished();

  Document* doc_;
  DesignScene* scene_;
  QComboBox* net_;
  QLabel* backend_;
  QDoubleSpinBox* fairness_;
  QDoubleSpinBox* shear_;
  QSpinBox* iterations_;
  QDoubleSpinBox* tolerance_;
  QCheckBox* anderson_;
  QSpinBox* threads_;
  QPushButton* runButton_;
  QPushButton* stopButton_;
  QLabel* status_;
  QChartView* chartView_;
  QLineSeries* edgeSeries_;
  QLineSeries* shearSeries_;
  QLineSeries* deviationSeries_;
  QValueAxis* xAxis_;
  QLogValueAxis* yAxis_;
  QFutureWatcher<void> watcher_;
  std::shared_ptr<std::atomic<bool>> stopFlag_;
  std::shared_ptr<OptimizeOutcome> outcome_;
  std::shared_ptr<QString> error_;
  int runningNet_ = -1;
  int lastSelfIntersections_ = 0;
  double plotLo_ = 1e300, plotHi_ = 0;  // range of the plotted values (log axis)
  QString lastMessage_;
};

}  // namespace wm::ui
