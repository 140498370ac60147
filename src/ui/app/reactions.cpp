#include "ui/app/reactions.h"

#include "design/net_edits.h"

#include <QFileInfo>

#include "core/error.h"
#include "design/weight_brush.h"
#include "document/commands.h"
#include "document/project_file.h"
#include "io/mesh_io.h"
#include "operations/document_actions.h"
#include "operations/net_operations.h"

#include <map>

namespace wm::ui {

bool isProjectPath(const QString& path) { return QFileInfo(path).suffix().compare("wmd", Qt::CaseInsensitive) == 0; }
bool isMeshPath(const QString& path) { return isSupportedMeshFile(path.toStdString()); }

LoadedFile readFileForOpening(const QString& path, const ProgressCallback& progress) {
  LoadedFile f;
  f.path = path;
  try {
    if (isProjectPath(path)) {
      f.kind = LoadedFile::Kind::Project;
      f.project = std::make_shared<DocumentState>(loadProject(path));
    } else if (isMeshPath(path)) {
      f.kind = LoadedFile::Kind::Guide;
      std::vector<std::string> warnings;
      f.guide = std::make_shared<GuideSurface>(readGuideFile(path.toStdString(), &warnings, progress));
      for (const auto& w : warnings) f.warnings << QString::fromStdString(w);
    } else {
      f.error = path + QObject::tr(": not a project (.wmd) or a mesh (.obj, .off, .ply, .stl)");
    }
  } catch (const WireMeshError& e) {
    f.error = QString::fromStdString(e.what());
    f.cancelled = e.kind() == ErrorKind::Cancelled;
  } catch (const std::exception& e) {
    f.error = QString::fromStdString(e.what());
  }
  return f;
}

QString applyLoadedFile(Document& doc, LoadedFile& file, const GuideImportOptions& options) {
  if (!file.ok()) return file.error;
  if (file.kind == LoadedFile::Kind::Project) {
    doc.reset(std::move(*file.project));
    doc.setFilePath(QFileInfo(file.path).absoluteFilePath());
    return QObject::tr("Opened %1").arg(file.path);
  }
  GuideSource source;
  source.filePath = QFileInfo(file.path).absoluteFilePath().toStdString();
  source.embed = false;
  std::string fitted;  // the import and, if it needs one, an ℓ that fits: one undo step
  std::vector<std::string> notes;
  try {
    file.guide = applyImportOptions(file.guide, options, &source, &notes);  // the loader's own guide: no copy
    setImportedGuide(doc, file.guide, source, &fitted);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());  // what was pushed stays one undo step
  }
  QString msg = QObject::tr("Imported guide %1 (%2 vertices, %3 faces)")
                    .arg(file.path)
                    .arg(file.guide->vertexCount())
                    .arg(file.guide->faceCount());
  msg += QObject::tr(", in %1").arg(QString::fromStdString(file.guide->unit()));
  for (const std::string& n : notes) msg += "; " + QString::fromStdString(n);
  if (!fitted.empty()) msg += "; " + QString::fromStdString(fitted);
  return msg;
}


QString saveProjectReaction(Document& doc, const QString& path) {
  return errorText([&] { saveDocument(doc, path); });
}

QString exportGuideReaction(const Document& doc, const QString& path) {
  if (!doc.guide()) return QObject::tr("There is no guide surface to export.");
  return errorText([&] { writeGuideFile(*doc.guide(), path.toStdString()); });
}

QString newFromExampleReaction(Document& doc, const QString& exampleName) {
  return errorText([&] { newDocumentWithExample(doc, exampleName.toStdString()); });
}

QString useExampleGuideReaction(Document& doc, const QString& exampleName) {
  return errorText([&] { useExampleGuide(doc, exampleName.toStdString()); });
}

namespace {
bool validNet(const Document& doc, int net) { return net >= 0 && net < static_cast<int>(doc.nets().size()); }

// The centre of the existing corners of each slot (nothing for a slot with none).
std::vector<Vec3> slotCentres(const ChebyshevNet& net, const std::vector<std::array<int, 2>>& targets) {
  std::map<std::array<int, 2>, Vec3> at;
  const std::vector<char> live = net.liveVertexMask();
  for (int v = 0; v < net.vertexCount(); ++v)
    if (live[v]) at[net.canonicalParams(net.vertex(v).i, net.vertex(v).j)] = net.position(v);
  std::vector<Vec3> out;
  for (const auto& s : targets) {
    Vec3 sum = Vec3::Zero();
    int n = 0;
    for (const auto& d : {std::array<int, 2>{0, 0}, {1, 0}, {1, 1}, {0, 1}})
      if (auto it = at.find(net.canonicalParams(s[0] + d[0], s[1] + d[1])); it != at.end()) sum += it->second, ++n;
    if (n > 0) out.push_back(sum / n);
  }
  return out;
}
}  // namespace

NetEditOutcome reflectReaction(Document& doc, int net, const NetSelection& selection, bool relaxed) {
  if (!validNet(doc, net)) return {false, QObject::tr("There is no net to extend.")};
  const ChebyshevNet& n = doc.nets()[net].net;
  std::vector<std::array<int, 2>> targets;
  const std::vector<std::array<int, 2>> ring = boundarySlots(n);
  for (const auto& s : ring)
    if (selection.cells.count(s)) targets.push_back(s);
  if (targets.empty()) targets = ring;
  ReflectionOptions o;
  o.variant = relaxed ? ReflectionVariant::Relaxed : ReflectionVariant::Strict;
  o.shearLimit = doc.settings().shearLimit;
  o.relaxFraction = doc.settings().relaxFraction;
  const ReflectionResult r = reflectInDocument(doc, net, targets, o);
  QString msg = QObject::tr("Reflection (%1): %2 cell(s) made").arg(relaxed ? QObject::tr("relaxed") : QObject::tr("strict")).arg(r.made);
  if (!r.refused.empty()) msg += QObject::tr("; %1 refused (marked), e.g. %2").arg(r.refused.size()).arg(QString::fromStdString(r.refused.front()));
  // Slots refused for being "already a cell" are not worth a marker.
  std::vector<std::array<int, 2>> marked;
  for (size_t k = 0; k < r.refused.size(); ++k)
    if (r.refused[k].find("already a cell") == std::string::npos) marked.push_back(r.refusedCells[k]);
  return {r.made > 0, msg, slotCentres(doc.nets()[net].net, marked)};
}

NetEditOutcome cutReaction(Document& doc, int net, const NetSelection& selection) {
  if (!validNet(doc, net)) return {false, QObject::tr("There is no net to cut.")};
  if (selection.cells.empty() && selection.cellIds.empty())
    return NetEditOutcome::needs(QObject::tr("Select the cells to cut first (click them in the 3D view in Select mode, or drag "
                                             "in the parameter-domain view)."));
  const NetSelection s = selection.restrictedTo(doc.nets()[net].net);
  const int n = cutCellsInDocument(doc, net, s.cellList(), {s.cellIds.begin(), s.cellIds.end()});
  return {n > 0, QObject::tr("Cut %1 cell(s); %2 cell(s) in parametric overlaps")
                     .arg(n)
                     .arg(overlappingCells(doc.nets()[net].net).size())};
}

NetEditOutcome subdivideReaction(Document& doc, int net) {
  if (!validNet(doc, net)) return {false, QObject::tr("There is no net to subdivide.")};
  subdivideInDocument(doc, net);
  return {true, QObject::tr("Subdivided: ℓ = %1, %2 live cells").arg(doc.nets()[net].net.edgeLength()).arg(doc.nets()[net].net.liveCellCount())};
}

NetEditOutcome translateReaction(Document& doc, int net, const std::optional<BoundaryRun>& run, int profile, int rows,
                                 bool relaxed) {
  if (!validNet(doc, net)) return {false, QObject::tr("There is no net to extend.")};
  if (!run) return NetEditOutcome::needs(QObject::tr("Select the boundary run to extend first (Shift+click a boundary wire)."));
  if (profile < 0 || profile >= static_cast<int>(doc.curves().size()))
    return NetEditOutcome::needs(QObject::tr("Select the profile curve first (draw one on the guide with the Phase I tools)."));
  TranslationOptions o;
  o.limits.variant = relaxed ? ReflectionVariant::Relaxed : ReflectionVariant::Strict;
  o.limits.shearLimit = doc.settings().shearLimit;
  o.limits.relaxFraction = doc.settings().relaxFraction;
  o.maxRows = rows;
  TranslationResult r;
  const QString err = errorText([&] { r = translateInDocument(doc, net, *run, profile, o); });
  if (!err.isEmpty()) return {false, err};
  QString msg = QObject::tr("Translational surface (%1): %2 cell(s) in up to %3 row(s) along '%4'")
                    .arg(relaxed ? QObject::tr("relaxed") : QObject::tr("strict"))
                    .arg(r.made)
                    .arg(r.rows)
                    .arg(QString::fromStdString(doc.curves()[profile].name));
  if (!r.refused.empty())
    msg += QObject::tr("; %1 column(s) stopped (marked), e.g. %2").arg(r.refused.size()).arg(QString::fromStdString(r.refused.front()));
  if (r.profileGap > 0.5 * doc.nets()[net].net.edgeLength())
    msg += QObject::tr("; the profile passes %1 from the run").arg(r.profileGap, 0, 'g', 3);
  return {r.made > 0, msg, slotCentres(doc.nets()[net].net, r.refusedCells)};
}

NetEditOutcome resetWeightsReaction(Document& doc) {
  if (!doc.guide()) return {false, QObject::tr("There is no guide surface.")};
  std::map<int, double> ones;
  for (int v = 0; v < doc.guide()->vertexCount(); ++v)
    if (doc.weights().at(v) != 1.0) ones[v] = 1.0;
  if (ones.empty()) return {false, QObject::tr("The weights are uniform already (W = 1).")};
  auto* command = new PaintWeightsCommand(&doc, newStrokeId(), ones);
  command->setText(QObject::tr("Reset weights"));
  doc.push(command);
  return {true, QObject::tr("Weights reset to W = 1 on %1 guide vertices").arg(ones.size())};
}

}  // namespace wm::ui
