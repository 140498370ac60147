#pragma once
// AnalysisPanel: realizability at a glance (§3.1, §5, Fig. 10) — the
// curvature budget with a budget bar and a curvature colour map on the
// guide, the Hazzidakis check of a parameter rectangle with its verdict, and
// the shear and deviation histograms. It recomputes off the UI thread a
// moment after every edit or optimization (analysis/curvature_budget.h,
// hazzidakis.h, distributions.h).

#include <QWidget>

#include <memory>
#include <optional>
#include <string>

#include "analysis/design_analysis.h"
#include "ui/models/background_job.h"

class QBoxLayout;
class QCheckBox;
class QChartView;
class QLabel;
class QProgressBar;
class QResizeEvent;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace wm::ui {

class DesignScene;
class NetChoice;

class AnalysisPanel : public QWidget {
  Q_OBJECT
 public:
  AnalysisPanel(Document* doc, DesignScene* scene, QWidget* parent = nullptr);
  ~AnalysisPanel() override;

  bool isBusy() const;
  const AnalysisResult* result() const { return result_ ? &*result_ : nullptr; }
  int resultNet() const { return resultNet_; }  // the net the result describes (−1: none)
  void setRectangle(const ParamRect& r);
  ParamRect rectangle() const;
  int netIndex() const;  // the net the dock shows (−1: none)
  void setCurvatureColouring(bool on);
  int histogramCount(int which) const;  // 0 shear, 1 deviation: the vertices plotted
  // Whether the two histograms are stacked (a narrow dock) rather than side
  // by side: each keeps at least kChartWidth pixels, or its title and axis
  // labels would be elided.
  bool chartsStacked() const;
  // Analyses that took the net-wide parts from the last one (a rectangle
  // changed, nothing else); read it while no analysis runs.
  int reusedNetAnalyses() const { return netCache_->reused; }
  static constexpr int kChartWidth = 320;

 public slots:
  void refresh();       // recompute now (or as soon as the running one ends)
  void wholeNet();      // the rectangle: the net's parameter bounding box
  void scanAroundCorner();  // the largest realizable rectangle around (i0, j0)

 protected:
  void resizeEvent(QResizeEvent* event) override;  // stacks the histograms in a narrow dock

 signals:
  void message(const QString& text);
  void netIndexChanged(int net);
  // The rectangle the Hazzidakis check judges (spin boxes, Whole net, the
  // scan): the parameter-domain dock draws it.
  void rectangleChanged(const wm::ParamRect& r);

 private:
  void schedule();
  void finished();
  void show(const AnalysisResult& r);
  void arrangeCharts();

  Document* doc_;
  DesignScene* scene_;
  NetChoice* net_;
  QSpinBox *i0_, *j0_, *i1_, *j1_;
  QCheckBox* colourMap_;
  QLabel* budgetText_;
  QProgressBar* budgetBar_;
  QTableWidget* hazzidakis_;
  QLabel* verdict_;
  QLabel* table1_;
  QLabel* crossings_;             // self-intersections: count and first place
  QPushButton* markCrossings_;    // marks them in 3D
  QLabel* optimality_;            // the net's KKT residual (stationarity.h) and where it is largest
  QPushButton* markUnbalanced_;   // marks those vertices in 3D
  QBoxLayout* charts_;
  QChartView* shearChart_;
  QChartView* deviationChart_;
  QTimer* debounce_;
  // The net-wide parts of the last analysis (design_analysis.h): a change of
  // the rectangle alone reuses them. Used by one job at a time.
  std::shared_ptr<NetAnalysisCache> netCache_ = std::make_shared<NetAnalysisCache>();
  BackgroundJob job_;
  std::shared_ptr<AnalysisResult> pending_;  // what the running job writes
  bool again_ = false;
  std::optional<AnalysisResult> result_;
  int resultNet_ = -1, runningNet_ = -1;
};

}  // namespace wm::ui
