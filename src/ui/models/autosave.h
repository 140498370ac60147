#pragma once
// Autosave and crash recovery. While the design has unsaved changes, a copy
// of it is written every few minutes — and right after an edit when the last
// copy is older than a minute, so a long optimization is kept as soon as it
// ends — to this session's file in the autosave folder, off the UI thread and
// atomically (saveProject → core/atomic_file.h). A clean exit, a save or a
// discard removes it. A file left by a session that is no longer running is
// what a crash left: the workbench offers to restore it on start.

#include <QDateTime>
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <vector>

#include "ui/models/background_job.h"

class QTimer;

namespace wm {
class Document;
}

namespace wm::ui {

class Autosave : public QObject {
  Q_OBJECT
 public:
  // `intervalMs` ≤ 0: the default, 3 minutes ($WIREMESH_AUTOSAVE_SECONDS overrides it).
  explicit Autosave(Document* doc, QObject* parent = nullptr, int intervalMs = 0);
  ~Autosave() override;

  // <AppLocalDataLocation>/autosave: $XDG_DATA_HOME/… on Linux.
  static QString directory();
  // This session's autosave file.
  QString path() const;

  // Writes the copy now if the design changed since the last one.
  void saveNow();
  // Removes this session's copy (after a save, a discard, a clean exit).
  void discard();
  bool isWriting() const { return job_.isRunning(); }
  int writes() const { return writes_; }

  // What crashed sessions left behind, newest first.
  struct Leftover {
    QString autosave;   // the design's copy (.wmd)
    QString project;    // the project it was a copy of (empty: never saved)
    QDateTime written;
  };
  static std::vector<Leftover> leftovers(const QString& dir = directory());
  // Loads a leftover into `doc` (modified, named after its project) and
  // removes it. Returns an error message, empty on success.
  static QString restore(Document& doc, const Leftover& leftover);
  static void remove(const Leftover& leftover);

 signals:
  void written(const QString& path);

 private:
  void changed();
  Document* doc_;
  QTimer* timer_;
  BackgroundJob job_;
  QElapsedTimer sinceLast_;
  int savedIndex_ = -1;  // the undo index of the last copy
  int writes_ = 0;
  bool pending_ = false;
};

}  // namespace wm::ui
