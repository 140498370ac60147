#pragma once
// ComparePanel: "Compare backends" — runs the chosen solver backends on the
// identical problem off the UI thread (analysis/solver_comparison.h), shows
// the table and the convergence plots, writes the report files, and keeps
// either result through one undoable command.

#include <QWidget>

#include <atomic>
#include <functional>
#include <memory>

#include "analysis/solver_comparison.h"
#include "ui/models/background_job.h"

class QComboBox;
class QDoubleSpinBox;
class QHBoxLayout;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QChartView;

namespace wm::ui {

class NetChoice;

class ComparePanel : public QWidget {
  Q_OBJECT
 public:
  explicit ComparePanel(Document* doc, QWidget* parent = nullptr);
  ~ComparePanel() override;

  bool isRunning() const;
  void setIterations(int n);
  void setBackends(const QStringList& names);  // which are ticked
  const SolverComparison* comparison() const { return comparison_.get(); }
  const QString& lastMessage() const { return lastMessage_; }
  QTableWidget* table() const { return table_; }
  // Where "Export report" writes (tests set it; by default a folder dialog).
  void setFolderChooser(std::function<QString()> chooser) { chooseFolder_ = std::move(chooser); }

 public slots:
  void run();
  void stop();
  // Replaces the net by backend `name`'s result (one undo step). False when
  // there is no such result or the net changed since the comparison ran.
  bool keep(const QString& name);
  bool exportReport();

 signals:
  void message(const QString& text);
  void failed(const QString& text);

 private:
  void finished();
  void showPlot();

  Document* doc_;
  NetChoice* net_;
  QListWidget* backends_;
  QSpinBox* iterations_;
  QDoubleSpinBox* timeLimit_;
  QPushButton* runButton_;
  QPushButton* stopButton_;
  QPushButton* exportButton_;
  QLabel* status_;
  QTableWidget* table_;
  QLabel* distances_;
  QComboBox* metric_;
  QComboBox* axis_;
  QChartView* chartView_;
  QHBoxLayout* keepButtons_;
  BackgroundJob job_;
  std::shared_ptr<SolverComparison> pending_;
  std::shared_ptr<SolverComparison> comparison_;
  ChebyshevNet startNet_;  // the net the comparison started from
  std::function<QString()> chooseFolder_;
  QString lastMessage_;
};

}  // namespace wm::ui
