// BackgroundJob: work off the UI thread whose every start ends in exactly one
// finished() on the UI thread, with what it threw as error().

#include <QSignalSpy>
#include <QThread>
#include <QTest>

#include <atomic>
#include <stdexcept>

#include "ui/models/background_job.h"

using namespace wm::ui;

class TestBackgroundJob : public QObject {
  Q_OBJECT
 private slots:
  // Between the work's return and its finished() (still in the event queue)
  // the job is running: a second start there is ignored, so the first
  // result is not lost, and each start that ran gets its finished().
  void aJobRunsUntilItsFinishedIsDelivered() {
    BackgroundJob job;
    QSignalSpy finished(&job, &BackgroundJob::finished);
    std::atomic<int> ran{0};
    job.start([&ran](const std::atomic<bool>&) { ++ran; });
    QVERIFY(job.isRunning());
    job.wait();  // the work is done; its finished() is not delivered yet
    QCOMPARE(ran.load(), 1);
    QVERIFY(job.isRunning());
    job.start([&ran](const std::atomic<bool>&) { ran += 10; });  // ignored
    QTRY_COMPARE(finished.count(), 1);
    QVERIFY(!job.isRunning());
    QCOMPARE(ran.load(), 1);
    job.start([&ran](const std::atomic<bool>&) { ++ran; });
    QTRY_COMPARE(finished.count(), 2);
    QCOMPARE(ran.load(), 2);
  }

  // What the work throws is the error of its finished(), and the next job
  // starts clean; a handler of finished() may start the next job at once.
  void anExceptionBecomesTheErrorAndAHandlerMayStartAgain() {
    BackgroundJob job;
    int handled = 0;
    QStringList errors;
    connect(&job, &BackgroundJob::finished, &job, [&] {
      errors << job.error();
      if (++handled == 1) job.start([](const std::atomic<bool>&) {});
    });
    job.start([](const std::atomic<bool>&) { throw std::runtime_error("the mesh is broken"); });
    QTRY_COMPARE(handled, 2);
    QCOMPARE(errors, QStringList({"the mesh is broken", ""}));
    QVERIFY(!job.isRunning());
  }

  // Stop reaches the work through its flag.
  void stopIsSeenByTheWork() {
    BackgroundJob job;
    QSignalSpy finished(&job, &BackgroundJob::finished);
    std::atomic<bool> sawStop{false};
    job.start([&sawStop](const std::atomic<bool>& stop) {
      while (!stop) QThread::msleep(1);
      sawStop = true;
    });
    job.requestStop();
    QTRY_COMPARE(finished.count(), 1);
    QVERIFY(sawStop);
  }
};

QTEST_GUILESS_MAIN(TestBackgroundJob)
#include "test_background_job.moc"
