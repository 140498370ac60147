#include "ui/reactions.h"

#include "model/net_edits.h"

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

namespace {
bool validNet(const Document& doc, int net) { return net >= 0 && net < static_cast<int>(doc.nets().size()); }
}  // namespace

NetEditOutcome reflectReaction(Document& doc, int net, const std::optional<ParamRect>& selection, bool relaxed) {
  if (!validNet(doc, net)) return {false, QObject::tr("There is no net to extend.")};
  const ChebyshevNet& n = doc.nets()[net].net;
  std::vector<std::array<int, 2>> targets;
  const std::vector<std::array<int, 2>> ring = boundarySlots(n);
  if (selection)
    for (const auto& s : ring)
      if (s[0] >= selection->i0 && s[0] < selection->i1 && s[1] >= selection->j0 && s[1] < selection->j1) targets.push_back(s);
  if (targets.empty()) targets = ring;
  ReflectionOptions o;
  o.variant = relaxed ? ReflectionVariant::Relaxed : ReflectionVariant::Strict;
  o.shearLimit = doc.settings().shearLimit;
  const ReflectionResult r = reflectInDocument(doc, net, targets, o);
  QString msg = QObject::tr("Reflection (%1): %2 cell(s) made").arg(relaxed ? QObject::tr("relaxed") : QObject::tr("strict")).arg(r.made);
  if (!r.refused.empty()) msg += QObject::tr("; %1 refused, e.g. %2").arg(r.refused.size()).arg(QString::fromStdString(r.refused.front()));
  return {r.made > 0, msg};
}

NetEditOutcome cutReaction(Document& doc, int net, const std::optional<ParamRect>& selection) {
  if (!validNet(doc, net)) return {false, QObject::tr("There is no net to cut.")};
  if (!selection || selection->width() < 1 || selection->height() < 1)
    return {false, QObject::tr("Select the cells to cut first (drag in the parameter-domain view).")};
  std::vector<std::array<int, 2>> cells;
  for (int i = selection->i0; i < selection->i1; ++i)
    for (int j = selection->j0; j < selection->j1; ++j) cells.push_back({i, j});
  const int n = cutCellsInDocument(doc, net, cells);
  return {n > 0, QObject::tr("Cut %1 cell(s); %2 cell(s) in parametric overlaps")
                     .arg(n)
                     .arg(overlappingCells(doc.nets()[net].net).size())};
}

NetEditOutcome subdivideReaction(Document& doc, int net) {
  if (!validNet(doc, net)) return {false, QObject::tr("There is no net to subdivide.")};
  subdivideInDocument(doc, net);
  return {true, QObject::tr("Subdivided: ℓ = %1, %2 live cells").arg(doc.nets()[net].net.edgeLength()).arg(doc.nets()[net].net.liveCellCount())};
}

}  // namespace wm::ui
