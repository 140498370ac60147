#pragma once
// SeedExplorerPanel: "Seed explorer" — sweeps the seed point over a grid on
// the guide and the start orientation over a range of angles (operations/
// seed_sweep.h) off the UI thread, lists the samples by the area their net
// covers within γmax, hands the map to the 3D view, and turns the chosen
// sample into curves and a net with one undo step (wiremesh-cli sweep, pick).

#include <QWidget>

#include <functional>
#include <memory>
#include <vector>

#include "operations/seed_sweep.h"
#include "ui/models/background_job.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace wm::ui {

class SeedExplorerPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SeedExplorerPanel(Document* doc, QWidget* parent = nullptr);
  ~SeedExplorerPanel() override;

  void run();
  void stop();
  bool isRunning() const { return job_.isRunning(); }
  const std::vector<SweepSample>& samples() const { return samples_; }
  // Adds the selected sample (the best when none is selected) to the design:
  // its net is made again off the UI thread (integration, and optimization
  // when "Optimize each" is set), then pushed as one undo step and used()
  // emitted. False when nothing was started (the message says why).
  bool useSelected();
  bool isUsing() const { return useJob_.isRunning(); }
  const QString& lastMessage() const { return lastMessage_; }
  void setGrid(int nx, int ny);
  void setAngles(double from, double to, int count);
  // Where the map goes (the 3D view): each seed with the best share of the
  // target any of its angles reached, 0…1.
  using MapSink = std::function<void(const std::vector<std::pair<Vec3, double>>&)>;
  void setMapSink(MapSink sink) { mapSink_ = std::move(sink); }

 signals:
  void message(const QString& text);
  void used(int net);

 private:
  void finished();
  void say(const QString& text);
  void fillTable();

  Document* doc_;
  QComboBox* tool_;
  QComboBox* from_;
  QSpinBox *nx_, *ny_, *angleCount_, *optimize_;
  QDoubleSpinBox *angleFrom_, *angleTo_;
  QPushButton *run_, *stop_, *use_;
  QProgressBar* progress_;
  QTableWidget* table_;
  QLabel* summary_;
  BackgroundJob job_;
  BackgroundJob useJob_;  // "Use this seed"
  std::shared_ptr<SweepPlan> plan_, running_;
  std::shared_ptr<std::vector<SweepSample>> result_;
  std::shared_ptr<std::atomic<int>> done_;
  std::vector<SweepSample> samples_;
  MapSink mapSink_;
  QString lastMessage_;
};

}  // namespace wm::ui
