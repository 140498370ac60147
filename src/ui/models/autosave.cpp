#include "ui/models/autosave.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <memory>

#include <cerrno>
#include <signal.h>

#include "core/atomic_file.h"
#include "document/project_file.h"

namespace wm::ui {
namespace {

constexpr int kDefaultIntervalMs = 3 * 60 * 1000;
constexpr qint64 kAfterEditMs = 60 * 1000;  // an edit this long after the last copy is copied at once

QString sessionStem(qint64 pid) { return QString("session-%1").arg(pid); }

bool processRunning(qint64 pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

QString sidecarOf(const QString& autosave) { return autosave.left(autosave.size() - 4) + ".json"; }

}  // namespace

Autosave::Autosave(Document* doc, QObject* parent, int intervalMs) : QObject(parent), doc_(doc), timer_(new QTimer(this)) {
  if (intervalMs <= 0) {
    bool ok = false;
    const int seconds = qEnvironmentVariableIntValue("WIREMESH_AUTOSAVE_SECONDS", &ok);
    intervalMs = ok && seconds > 0 ? seconds * 1000 : kDefaultIntervalMs;
  }
  timer_->setInterval(intervalMs);
  connect(timer_, &QTimer::timeout, this, &Autosave::saveNow);
  timer_->start();
  sinceLast_.start();
  connect(doc_->undoStack(), &QUndoStack::indexChanged, this, &Autosave::changed);
  connect(doc_->undoStack(), &QUndoStack::cleanChanged, this, [this](bool clean) {
    if (clean) discard();  // saved (or undone back to the saved state): no copy needed
  });
  connect(&job_, &BackgroundJob::finished, this, [this] {
    // A discard between the write's end and this delivery removed the copy:
    // nothing to announce.
    if (job_.error().isEmpty() && QFile::exists(path())) {
      ++writes_;
      emit written(path());
    }
    if (pending_) {
      pending_ = false;
      saveNow();
    }
  });
}

Autosave::~Autosave() { job_.wait(); }

QString Autosave::directory() {
  return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/autosave";
}

QString Autosave::path() const { return directory() + "/" + sessionStem(QCoreApplication::applicationPid()) + ".wmd"; }

void Autosave::changed() {
  if (sinceLast_.elapsed() >= std::min<qint64>(kAfterEditMs, timer_->interval())) saveNow();
}

void Autosave::saveNow() {
  if (!doc_->isModified() || doc_->undoStack()->index() == savedIndex_) return;
  if (job_.isRunning()) {
    pending_ = true;
    return;
  }
  savedIndex_ = doc_->undoStack()->index();
  sinceLast_.restart();
  // A copy of the state (shared guide, copied nets) goes to the worker; the
  // UI goes on editing.
  auto state = std::make_shared<DocumentState>(doc_->state());
  const QString file = path(), project = doc_->filePath();
  job_.start([state, file, project](const std::atomic<bool>&) {
    QDir().mkpath(QFileInfo(file).absolutePath());
    saveProject(*state, file);
    const QJsonObject meta{{"project", project}, {"written", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
                           {"pid", QCoreApplication::applicationPid()}};
    const QByteArray bytes = QJsonDocument(meta).toJson();
    writeFileAtomically(sidecarOf(file).toStdString(), std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())));
  });
}

void Autosave::discard() {
  job_.wait();
  pending_ = false;
  savedIndex_ = -1;
  QFile::remove(path());
  QFile::remove(sidecarOf(path()));
}

std::vector<Autosave::Leftover> Autosave::leftovers(const QString& folder) {
  std::vector<Leftover> out;
  const QDir dir(folder);
  for (const QFileInfo& f : dir.entryInfoList({"session-*.wmd"}, QDir::Files)) {
    const qint64 pid = f.completeBaseName().mid(QString("session-").size()).toLongLong();
    if (pid == QCoreApplication::applicationPid() || processRunning(pid)) continue;  // a live session's own
    Leftover l;
    l.autosave = f.absoluteFilePath();
    l.written = f.lastModified();
    QFile meta(sidecarOf(l.autosave));
    if (meta.open(QIODevice::ReadOnly)) l.project = QJsonDocument::fromJson(meta.readAll()).object()["project"].toString();
    out.push_back(l);
  }
  std::sort(out.begin(), out.end(), [](const Leftover& a, const Leftover& b) { return a.written > b.written; });
  return out;
}

QString Autosave::restore(Document& doc, const Leftover& l) {
  try {
    DocumentState s = loadProject(l.autosave);
    doc.reset(std::move(s));
    doc.setFilePath(l.project);
    doc.undoStack()->resetClean();  // restored work is unsaved work
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  remove(l);
  return {};
}

void Autosave::remove(const Leftover& l) {
  QFile::remove(l.autosave);
  QFile::remove(sidecarOf(l.autosave));
}

}  // namespace wm::ui
