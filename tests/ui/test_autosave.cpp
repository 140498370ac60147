// The autosave (ui/models/autosave.h): a copy of the design written off the
// UI thread, removed once the design is saved or discarded, and never
// announced for a file that is no longer there.

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include <QFile>

#include "document/commands.h"
#include "document/document.h"
#include "ui/models/autosave.h"

using namespace wm;
using namespace wm::ui;

namespace {
// One edit on the undo stack: the design is modified.
void edit(Document& doc, double fairnessWeight) {
  DesignSettings s = doc.settings();
  s.fairnessWeight = fairnessWeight;
  doc.push(new SetSettingsCommand(&doc, s));
}
}  // namespace

class TestAutosave : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  // An edit, then an autosave: the copy is written and announced once. A
  // second edit's copy, discarded right after its write started: the
  // discard waits for the write and removes the copy, and the write's
  // completion, delivered afterwards, announces nothing — there is no copy.
  void aCopyIsAnnouncedOnlyWhileItExists() {
    Document doc;
    Autosave autosave(&doc, nullptr, 3600 * 1000);
    QSignalSpy written(&autosave, &Autosave::written);
    edit(doc, 0.25);
    autosave.saveNow();
    QTRY_COMPARE(written.count(), 1);
    QVERIFY(QFile::exists(autosave.path()));
    QCOMPARE(autosave.writes(), 1);

    edit(doc, 0.3);
    autosave.saveNow();
    QVERIFY(autosave.isWriting());
    autosave.discard();
    QVERIFY(!QFile::exists(autosave.path()));
    QTest::qWait(200);  // the job's finished() is delivered
    QCOMPARE(written.count(), 1);
    QCOMPARE(autosave.writes(), 1);
    QVERIFY(!autosave.isWriting());
  }
};

QTEST_GUILESS_MAIN(TestAutosave)
#include "test_autosave.moc"
