#include "ui/reactions.h"

#include <QFileInfo>

#include "model/commands.h"
#include "model/document_actions.h"
#include "model/error.h"
#include "model/mesh_io.h"
#include "model/project_file.h"

namespace wm::ui {

bool isProjectPath(const QString& path) { return QFileInfo(path).suffix().compare("wmd", Qt::CaseInsensitive) == 0; }
bool isMeshPath(const QString& path) { return isSupportedMeshFile(path.toStdString()); }

LoadedFile readFileForOpening(const QString& path) {
  LoadedFile f;
  f.path = path;
  try {
    if (isProjectPath(path)) {
      f.kind = LoadedFile::Kind::Project;
      f.project = std::make_shared<DocumentState>(loadProject(path));
    } else if (isMeshPath(path)) {
      f.kind = LoadedFile::Kind::Guide;
      std::vector<std::string> warnings;
      f.guide = std::make_shared<GuideSurface>(GuideSurface::fromFile(path.toStdString(), &warnings));
      for (const auto& w : warnings) f.warnings << QString::fromStdString(w);
    } else {
      f.error = path + QObject::tr(": not a project (.wmd) or a mesh (.obj, .off, .ply, .stl)");
    }
  } catch (const std::exception& e) {
    f.error = QString::fromStdString(e.what());
  }
  return f;
}

QString applyLoadedFile(Document& doc, LoadedFile& file) {
  if (!file.ok()) return file.error;
  if (file.kind == LoadedFile::Kind::Project) {
    doc.reset(std::move(*file.project));
    doc.setFilePath(QFileInfo(file.path).absoluteFilePath());
    return QObject::tr("Opened %1").arg(file.path);
  }
  GuideSource source;
  source.filePath = QFileInfo(file.path).absoluteFilePath().toStdString();
  source.embed = false;
  doc.push(new SetGuideCommand(&doc, file.guide, source));
  return QObject::tr("Imported guide %1 (%2 vertices, %3 faces)")
      .arg(file.path)
      .arg(file.guide->vertexCount())
      .arg(file.guide->faceCount());
}

namespace {
// Runs an operation that reports failure by throwing; returns its message.
template <class F>
QString errorOf(F&& f) {
  try {
    f();
    return {};
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
}
}  // namespace

QString saveProjectReaction(Document& doc, const QString& path) {
  return errorOf([&] { saveDocument(doc, path); });
}

QString exportGuideReaction(const Document& doc, const QString& path) {
  if (!doc.guide()) return QObject::tr("There is no guide surface to export.");
  return errorOf([&] { doc.guide()->writeFile(path.toStdString()); });
}

QString newFromExampleReaction(Document& doc, const QString& exampleName) {
  return errorOf([&] { newDocumentWithExample(doc, exampleName.toStdString()); });
}

QString useExampleGuideReaction(Document& doc, const QString& exampleName) {
  return errorOf([&] { useExampleGuide(doc, exampleName.toStdString()); });
}

}  // namespace wm::ui
