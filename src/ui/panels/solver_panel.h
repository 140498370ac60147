#pragma once
// SolverPanel: the global optimizer in the workbench (§4.2.4). Parameters,
// Run and Stop, the backend (any registered SolverBackend: switching keeps the
// parameters both understand, offers the new backend's own options, and says
// which settings it cannot honour); the run is off the UI thread, the net
// redraws every few iterations, a live convergence plot (edge error, shear
// violation, deviation against iteration, log scale). Stop keeps the best
// iterate so far; the result enters the document as one "Optimize" command.

#include <QWidget>

#include <atomic>
#include <map>
#include <memory>

#include "solvers/backend/optimize_net.h"
#include "ui/models/background_job.h"

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QCheckBox;
class QPushButton;
class QLabel;
class QChart;
class QLineSeries;
class QScatterSeries;
class QLogValueAxis;
class QValueAxis;
class QChartView;

namespace wm::ui {

class FormGrid;
class NetChoice;

class DesignScene;

class SolverPanel : public QWidget {
  Q_OBJECT
 public:
  SolverPanel(Document* doc, DesignScene* scene, QWidget* parent = nullptr);
  ~SolverPanel() override;

  bool isRunning() const;
  void setIterations(int n);
  // The backend the next run uses (a registry name), and choosing one.
  QString backend() const;
  bool setBackend(const QString& name);
  const QString& backendNote() const { return backendNote_; }
  // A backend option's value (its default when never set).
  double backendOption(const std::string& key) const;
  void setBackendOption(const std::string& key, double value);
  const QString& lastMessage() const { return lastMessage_; }
  int plottedPoints() const;
  int plottedHopPoints() const;  // of them, the basin hop's (marked)
  bool plotGoesForward() const;   // no point left of the one before (the kept result ends the plot)
  int lastSelfIntersections() const { return lastSelfIntersections_; }
  // The last result's most unbalanced vertices marked in 3D (stationarity.h).
  int lastUnbalancedMarks() const { return lastUnbalancedMarks_; }

 public slots:
  void run();
  void stop();

 signals:
  void message(const QString& text);
  void failed(const QString& text);

 private:
  QString lengthUnit() const;  // the guide's unit symbol, for lengths in messages
  void rebuildBackendOptions();
  // `stepNumber`: a Newton or hop step's count from the iterations' end.
  void addPoint(const SolverMetrics& m, int stepNumber = 0);
  void finished();

  Document* doc_;
  DesignScene* scene_;
  NetChoice* net_;
  QComboBox* backend_;
  QLabel* backendInfo_;
  QWidget* optionsBox_;
  FormGrid* optionsForm_;
  QDoubleSpinBox* timeLimit_;
  std::map<std::string, double> optionValues_;  // by key, kept across switches
  QString previousBackend_, backendNote_;
  QDoubleSpinBox* fairness_;
  QDoubleSpinBox* shear_;
  QSpinBox* iterations_;
  QDoubleSpinBox* tolerance_;
  QSpinBox* threads_;
  QCheckBox* polish_;
  QPushButton* runButton_;
  QPushButton* stopButton_;
  QLabel* status_;
  QChartView* chartView_;
  QLineSeries* edgeSeries_;
  QLineSeries* shearSeries_;
  QLineSeries* deviationSeries_;
  QScatterSeries* hopSeries_;
  QValueAxis* xAxis_;
  QLogValueAxis* yAxis_;
  BackgroundJob job_;
  std::shared_ptr<OptimizeOutcome> outcome_;
  // The result's self-intersections, found on the worker (at 230k vertices
  // the test takes about half a second: not for the UI thread).
  std::shared_ptr<std::vector<std::pair<int, int>>> crossings_;
  int runningNet_ = -1;
  int lastSelfIntersections_ = 0;
  int lastUnbalancedMarks_ = 0;
  double plotLo_ = 1e300, plotHi_ = 0;  // range of the plotted values (log axis)
  int plotLastIteration_ = 0;           // the x axis' end: the Newton steps count on past the iterations
  QString lastMessage_;
};

}  // namespace wm::ui
