#include "ui/models/background_job.h"

#include <QtConcurrent/QtConcurrentRun>

#include <exception>

namespace wm::ui {

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcher<void>::finished, this, [this] {
    error_ = thrown_ ? *thrown_ : QString();
    busy_ = false;  // before the signal: a handler may start the next job
    emit finished();
  });
}

BackgroundJob::~BackgroundJob() {
  requestStop();
  watcher_.waitForFinished();
}

void BackgroundJob::start(Work work) {
  if (isRunning()) return;
  busy_ = true;
  stop_ = std::make_shared<std::atomic<bool>>(false);
  thrown_ = std::make_shared<QString>();
  error_.clear();
  auto stop = stop_;
  auto thrown = thrown_;
  watcher_.setFuture(QtConcurrent::run([work = std::move(work), stop, thrown] {
    try {
      work(*stop);
    } catch (const std::exception& e) {
      *thrown = QString::fromStdString(e.what());
    } catch (...) {
      *thrown = QStringLiteral("an unexpected error");
    }
  }));
}

void BackgroundJob::requestStop() {
  if (stop_) *stop_ = true;
}

}  // namespace wm::ui
