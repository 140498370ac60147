#pragma once
// Reactions: the work behind each File-menu action, as free functions a test
// can call without a window (ParaView's pqReaction pattern). The QAction
// handlers in MainWindow only pick a path and call these.
//
// Opening is split in two so the GUI never freezes: readFileForOpening()
// parses and validates in a worker thread and touches no document;
// applyLoadedFile() runs on the UI thread and changes the document only
// through its commands (or reset, for a project).

#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

#include "design/net_edits.h"
#include "design/net_selection.h"
#include "core/progress.h"
#include "document/document.h"
#include "operations/document_actions.h"

namespace wm::ui {

struct LoadedFile {
  enum class Kind { Project, Guide };
  QString path;
  Kind kind = Kind::Guide;
  std::shared_ptr<DocumentState> project;
  std::shared_ptr<GuideSurface> guide;
  QStringList warnings;
  QString error;  // non-empty when reading failed; nothing is applied then
  bool cancelled = false;  // the user stopped the read (error says so)
  bool ok() const { return error.isEmpty(); }
};

bool isProjectPath(const QString& path);
bool isMeshPath(const QString& path);

// Thread-safe: reads a project (.wmd) or a mesh (.obj .off .ply .stl).
// `progress` sees a mesh's read advance and cancels it by returning false.
LoadedFile readFileForOpening(const QString& path, const ProgressCallback& progress = {});

// UI thread: a project replaces the document (undo cleared); a mesh becomes
// the guide through an undoable SetGuideCommand, its unit and scale from
// `options` (operations/document_actions.h). Returns a status message.
QString applyLoadedFile(Document& doc, LoadedFile& file, const GuideImportOptions& options = {});

// Runs `f`, an operation that reports failure by throwing; returns its
// message, or an empty string when it succeeded.
template <class F>
QString errorText(F&& f) {
  try {
    f();
    return {};
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
}

// Each returns an empty string on success or the error message (the document
// and the files on disk are unchanged on failure).
QString saveProjectReaction(Document& doc, const QString& path);
QString exportGuideReaction(const Document& doc, const QString& path);
QString newFromExampleReaction(Document& doc, const QString& exampleName);
QString useExampleGuideReaction(Document& doc, const QString& exampleName);

// Phase II tools on net `net` and the shared selection (§4.2.1, §4.2.2,
// §4.2.4, §4.2.5). Each is one undo step; the result is a status message.
// Reflect fills the selected empty slots next to the net, or the whole
// boundary ring when the selection holds none; relaxed goes up to
// γmax·(1 + the settings' relaxFraction).
struct NetEditOutcome {
  NetEditOutcome(bool changed_ = false, QString message_ = {}, std::vector<Vec3> refusedAt_ = {})
      : changed(changed_), message(std::move(message_)), refusedAt(std::move(refusedAt_)) {}
  // The tool did not run because the user has yet to choose what it acts on
  // (cells, a boundary run, a profile curve): the message says what; the
  // window shows it as a dialog, not only in the status bar.
  static NetEditOutcome needs(QString what) {
    NetEditOutcome o(false, std::move(what));
    o.needsInput = true;
    return o;
  }
  bool changed = false;
  bool needsInput = false;
  QString message;
  // Where a strict or relaxed tool refused a cell (the centre of the slot's
  // existing corners), so the views can show the user where (§4.2.1).
  std::vector<Vec3> refusedAt;
};
NetEditOutcome reflectReaction(Document& doc, int net, const NetSelection& selection, bool relaxed);
NetEditOutcome cutReaction(Document& doc, int net, const NetSelection& selection);
NetEditOutcome subdivideReaction(Document& doc, int net);
// The translational surface tool from `run` along curve `profile`; rows 0:
// as far as the profile goes.
NetEditOutcome translateReaction(Document& doc, int net, const std::optional<BoundaryRun>& run, int profile, int rows,
                                 bool relaxed);
// W = 1 everywhere again (one undo step).
NetEditOutcome resetWeightsReaction(Document& doc);

}  // namespace wm::ui
