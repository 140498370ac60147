#pragma once
// BackgroundJob: long work off the UI thread (the GUI never freezes), as the
// Optimizer, Compare and Phase I docks run it. The work gets a stop flag it
// polls (Stop); an exception it throws becomes error(), never crosses into
// the UI thread; finished() comes on the UI thread. The work writes its
// result into state the caller captured (a shared_ptr), which the caller
// reads in its finished() handler. The destructor stops and waits, so a dock
// closed mid-run leaves no thread writing into freed memory.

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>

namespace wm::ui {

class BackgroundJob : public QObject {
  Q_OBJECT
 public:
  using Work = std::function<void(const std::atomic<bool>& stopRequested)>;

  explicit BackgroundJob(QObject* parent = nullptr);
  ~BackgroundJob() override;

  // Starts `work` on the thread pool; ignored while a job runs.
  void start(Work work);
  void requestStop();
  // Blocks until the work has returned (its finished() is still to come
  // through the event loop).
  void wait() { watcher_.waitForFinished(); }
  // From start() until finished() has been emitted: the work's own end comes
  // first, on its thread, and a job started in between would replace the
  // future whose finished() was on its way, losing that result.
  bool isRunning() const { return busy_; }
  // After finished(): the message of what the work threw, empty if nothing.
  const QString& error() const { return error_; }

 signals:
  void finished();

 private:
  QFutureWatcher<void> watcher_;
  std::shared_ptr<std::atomic<bool>> stop_;
  std::shared_ptr<QString> thrown_;
  QString error_;
  bool busy_ = false;
};

}  // namespace wm::ui
