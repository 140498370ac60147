#include "document/project_file.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QUndoStack>

#include <cmath>

#include "core/atomic_file.h"
#include "core/format.h"
#include "core/error.h"
#include "io/json_reader.h"
#include "io/mesh_io.h"

namespace wm {
namespace {

// ---------- writing ----------

QJsonArray doublesToJson(const std::vector<double>& v) {
  QJsonArray a;
  for (double x : v) a.append(x);
  return a;
}

QJsonArray pointsToJson(const std::vector<Vec3>& pts) {
  QJsonArray a;
  for (const Vec3& p : pts) {
    a.append(p.x());
    a.append(p.y());
    a.append(p.z());
  }
  return a;
}

const char* topologyName(NetTopology t) { return t == NetTopology::Cylinder ? "cylinder" : "disk"; }

QJsonObject netToJson(const NetLayer& layer) {
  const ChebyshevNet& net = layer.net;
  QJsonObject o;
  o["name"] = QString::fromStdString(layer.name);
  o["visible"] = layer.visible;
  o["edgeLength"] = net.edgeLength();
  o["topology"] = topologyName(net.topology());
  o["period"] = QJsonArray{net.period()[0], net.period()[1]};
  QJsonArray pos, params, cells;
  for (const NetVertex& v : net.vertices()) {
    pos.append(v.position.x());
    pos.append(v.position.y());
    pos.append(v.position.z());
    params.append(v.i);
    params.append(v.j);
  }
  for (const NetCell& c : net.cells()) {
    for (int k : c.v) cells.append(k);
    cells.append(c.i);
    cells.append(c.j);
    cells.append(c.live ? 1 : 0);
  }
  o["positions"] = pos;
  o["params"] = params;
  o["cells"] = cells;
  // The optimizer's record, only where there is one (older readers ignore it).
  if (!layer.guardHeld.empty()) {
    QJsonArray held;
    for (int v : layer.guardHeld) held.append(v);
    o["guardHeld"] = held;
  }
  return o;
}

void checkFinite(const DocumentState& s) {
  auto bad = [](const std::string& what) {
    throw WireMeshError(ErrorKind::Validation, "cannot save: " + what + " has a NaN or infinite coordinate");
  };
  for (const NetLayer& n : s.nets)
    for (const NetVertex& v : n.net.vertices())
      if (!isFinite(v.position)) bad("net '" + n.name + "'");
  for (const CurveLayer& c : s.curves)
    for (const Vec3& p : c.curve.points)
      if (!isFinite(p)) bad("curve '" + c.name + "'");
}

// ---------- reading ----------

std::vector<Vec3> toPoints(const std::vector<double>& flat) {
  std::vector<Vec3> pts(flat.size() / 3);
  for (size_t k = 0; k < pts.size(); ++k) pts[k] = Vec3(flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]);
  return pts;
}

std::shared_ptr<GuideSurface> readGuide(const JsonReader& r, const QJsonObject& g, const QString& projectDir,
                                        GuideSource* source) {
  const QString where = "guide";
  std::shared_ptr<GuideSurface> guide;
  const QString sourceName = r.string(g, where, "source");
  source->exampleName = r.string(g, where, "example").toStdString();
  if (g.contains("embedded")) {
    const QJsonObject e = r.object(g, where, "embedded");
    TriangleSoup soup;
    soup.vertices = toPoints(r.doubles(r.array(e, "guide.embedded", "vertices"), "guide.embedded.vertices", 3));
    const std::vector<int> f = r.ints(r.array(e, "guide.embedded", "faces"), "guide.embedded.faces", 3);
    for (size_t k = 0; k < f.size(); k += 3) soup.faces.push_back({f[k], f[k + 1], f[k + 2]});
    const std::string name = (r.file() + ": embedded guide").toStdString();
    const size_t nv = soup.vertices.size(), nf = soup.faces.size();
    guide = std::make_shared<GuideSurface>(GuideSurface::fromSoup(std::move(soup), name));
    // The project stores a validated guide; if validation changed it the file was edited by hand.
    if (static_cast<size_t>(guide->vertexCount()) != nv || static_cast<size_t>(guide->faceCount()) != nf)
      r.fail("guide.embedded", "the embedded mesh has degenerate, duplicate or unused elements");
    if (!sourceName.isEmpty()) guide->setSourceName(sourceName.toStdString());
    source->embed = true;
    source->filePath = sourceName.startsWith("example:") ? std::string() : sourceName.toStdString();
  } else if (g.contains("path")) {
    const QString rel = r.string(g, where, "path");
    const QString abs = QDir::cleanPath(QDir(projectDir).absoluteFilePath(rel));  // "/a/b/../c" would show in reports
    if (!QFileInfo::exists(abs))
      throw WireMeshError(ErrorKind::Io, (r.file() + ": the guide mesh '" + rel + "' (looked for " + abs +
                                          ") does not exist; restore it next to the project")
                                             .toStdString());
    // A project may come from anyone: its path must name a mesh file (a FIFO or
    // /dev/zero would be hashed forever), and the answer to a wrong hash says
    // only that it differs, not the hash of whatever file the path named.
    const QFileInfo target(abs);
    if (!target.isFile())  // follows a link to what it names
      throw WireMeshError(ErrorKind::Io, (r.file() + ": the guide mesh '" + rel + "' is not a regular file").toStdString());
    if (!isSupportedMeshFile(abs.toStdString()))
      throw WireMeshError(ErrorKind::Parse,
                          (r.file() + ": the guide mesh '" + rel + "' is not a mesh file (.obj, .off, .ply, .stl)").toStdString());
    if (static_cast<unsigned long long>(target.size()) > kMaxMeshFileBytes)
      throw WireMeshError(ErrorKind::Io, (r.file() + ": the guide mesh '" + rel + "' is larger than a guide may be").toStdString());
    const QString expected = r.string(g, where, "sha256");
    if (expected.isEmpty()) r.fail(where, "a referenced guide needs its 'sha256'");
    if (fileSha256(abs) != expected.toStdString())
      throw WireMeshError(ErrorKind::Mismatch, (r.file() + ": the guide mesh '" + rel +
                                                "' has changed since the project was saved (its SHA-256 differs from the "
                                                "one recorded); restore the original or import the new mesh as the guide")
                                                   .toStdString());
    guide = std::make_shared<GuideSurface>(readGuideFile(abs.toStdString()));
    // The import's scale (a unit conversion) is applied again to the file's
    // coordinates, so the design sees what it saw when it was saved.
    const double scale = r.numberOr(g, where, "scale", 1.0);
    if (!(scale > 0)) r.fail(where + ".scale", "must be a positive number");
    if (scale != 1.0) *guide = scaledGuide(*guide, scale);
    source->embed = false;
    source->filePath = abs.toStdString();
    source->scale = scale;
  } else {
    r.fail(where, "needs either 'embedded' geometry or a 'path'");
  }
  const QString unit = r.string(g, where, "unit", "mm");
  const auto parsed = parseLengthUnit(unit.toStdString());
  if (!parsed) r.fail(where + ".unit", "unknown unit '" + unit + "' (use " + QString::fromStdString(knownUnitsText()) + ")");
  guide->setUnit(*parsed);
  return guide;
}

// §4.2.4 painted W, stored only where painted; one per guide vertex.
GuideWeights readWeights(const JsonReader& r, const QJsonObject& g, const QString& where, const GuideSurface& guide) {
  if (g.contains("weights")) {
    std::vector<double> w = r.doubles(r.array(g, where, "weights"), "guide.weights");
    if (static_cast<int>(w.size()) != guide.vertexCount())
      r.fail("guide.weights", QStringLiteral("expected %1 weights (one per guide vertex), got %2")
                                  .arg(guide.vertexCount())
                                  .arg(w.size()));
    for (double x : w)
      if (x < 0) r.fail("guide.weights", "weights must be non-negative");
    return GuideWeights(std::move(w), guide.vertexCount());
  }
  return {};
}

NetLayer readNet(const JsonReader& r, const QJsonObject& o, const QString& where) {
  const QString topo = r.string(o, where, "topology", "disk");
  if (topo != "disk" && topo != "cylinder") r.fail(where + ".topology", "expected \"disk\" or \"cylinder\"");
  const double ell = r.number(o, where, "edgeLength");
  ChebyshevNet::Period period{0, 0};
  if (o.contains("period")) {
    const std::vector<int> pv = r.ints(r.array(o, where, "period"), where + ".period");
    if (pv.size() != 2) r.fail(where + ".period", "expected two integers");
    period = {pv[0], pv[1]};
  }
  if (!(ell > 0)) r.fail(where + ".edgeLength", "must be positive");
  if (topo == "cylinder" && (period[0] < 0 || period[1] < 0 || period[0] + period[1] == 0))
    r.fail(where + ".period", "a cylinder needs a non-zero, non-negative period");
  NetLayer layer{r.string(o, where, "name", "net").toStdString(),
                 ChebyshevNet(ell, topo == "cylinder" ? NetTopology::Cylinder : NetTopology::Disk, period),
                 r.boolean(o, where, "visible", true)};
  const std::vector<Vec3> pos = toPoints(r.doubles(r.array(o, where, "positions"), where + ".positions", 3));
  const std::vector<int> params = r.ints(r.array(o, where, "params"), where + ".params", 2);
  if (params.size() != 2 * pos.size())
    r.fail(where + ".params", QStringLiteral("expected %1 integers (i, j per vertex), got %2")
                                  .arg(2 * pos.size())
                                  .arg(params.size()));
  for (size_t k = 0; k < pos.size(); ++k) layer.net.addVertex(pos[k], params[2 * k], params[2 * k + 1]);
  const std::vector<int> cells = r.ints(r.array(o, where, "cells"), where + ".cells", 7);
  for (size_t k = 0; k < cells.size(); k += 7) {
    try {
      layer.net.addCell({cells[k], cells[k + 1], cells[k + 2], cells[k + 3]}, cells[k + 4], cells[k + 5],
                        cells[k + 6] != 0);
    } catch (const WireMeshError& e) {
      r.fail(QStringLiteral("%1.cells[%2]").arg(where).arg(k / 7), QString::fromStdString(e.what()));
    }
  }
  if (o.contains("guardHeld")) {
    layer.guardHeld = r.ints(r.array(o, where, "guardHeld"), where + ".guardHeld");
    for (int v : layer.guardHeld)
      if (v < 0 || v >= layer.net.vertexCount())
        r.fail(where + ".guardHeld", QStringLiteral("vertex %1 is not one of the net's %2").arg(v).arg(layer.net.vertexCount()));
  }
  return layer;
}

CurveLayer readCurve(const JsonReader& r, const QJsonObject& o, const QString& where) {
  CurveLayer layer;
  layer.name = r.string(o, where, "name", "curve").toStdString();
  layer.visible = r.boolean(o, where, "visible", true);
  const QString kind = r.string(o, where, "kind", "polyline");
  if (!curveKindFromName(kind.toStdString(), &layer.curve.kind))
    r.fail(where + ".kind", "unknown curve kind '" + kind + "'");
  layer.curve.closed = r.boolean(o, where, "closed", false);
  layer.curve.points = toPoints(r.doubles(r.array(o, where, "points"), where + ".points", 3));
  layer.curve.angles = r.doubles(r.array(o, where, "angles", true), where + ".angles");
  return layer;
}

}  // namespace

std::string fileSha256(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    throw WireMeshError(ErrorKind::Io, (path + ": cannot be read (" + f.errorString() + ")").toStdString());
  QCryptographicHash h(QCryptographicHash::Sha256);
  h.addData(&f);
  return h.result().toHex().toStdString();
}

QJsonObject projectToJson(const DocumentState& s, const QString& projectDir) {
  QJsonObject root;
  root["format"] = kProjectFormatName;
  root["version"] = kProjectFormatVersion;
  if (s.guide) {
    const GuideSurface& g = *s.guide;
    QJsonObject go;
    go["unit"] = QString::fromStdString(g.unit());
    go["source"] = QString::fromStdString(g.sourceName());
    go["visible"] = s.guideVisible;
    if (!s.guideSource.exampleName.empty()) go["example"] = QString::fromStdString(s.guideSource.exampleName);
    if (s.weights.isPainted()) go["weights"] = doublesToJson(s.weights.values(g.vertexCount()));
    if (s.guideSource.embed || s.guideSource.filePath.empty()) {
      const TriangleSoup soup = g.toSoup();
      QJsonObject e;
      e["vertices"] = pointsToJson(soup.vertices);
      QJsonArray faces;
      for (const auto& t : soup.faces)
        for (int c : t) faces.append(c);
      e["faces"] = faces;
      go["embedded"] = e;
    } else {
      const QString abs = QString::fromStdString(s.guideSource.filePath);
      go["path"] = QDir(projectDir).relativeFilePath(abs);
      go["sha256"] = QString::fromStdString(fileSha256(abs));
      if (s.guideSource.scale != 1.0) go["scale"] = s.guideSource.scale;
    }
    root["guide"] = go;
  }
  QJsonObject so;
  so["edgeLength"] = s.settings.edgeLength;
  so["shearLimit"] = s.settings.shearLimit;
  so["respectShearLimit"] = s.settings.respectShearLimit;
  so["fairnessWeight"] = s.settings.fairnessWeight;
  so["iterations"] = s.settings.iterations;
  so["relaxFraction"] = s.settings.relaxFraction;
  root["settings"] = so;
  QJsonArray curves;
  for (const CurveLayer& c : s.curves) {
    QJsonObject co;
    co["name"] = QString::fromStdString(c.name);
    co["kind"] = curveKindName(c.curve.kind);
    co["closed"] = c.curve.closed;
    co["visible"] = c.visible;
    co["points"] = pointsToJson(c.curve.points);
    if (!c.curve.angles.empty()) co["angles"] = doublesToJson(c.curve.angles);
    curves.append(co);
  }
  root["curves"] = curves;
  QJsonArray nets;
  for (const NetLayer& n : s.nets) nets.append(netToJson(n));
  root["nets"] = nets;
  return root;
}

DocumentState projectFromJson(const QJsonObject& root, const QString& fileName, const QString& projectDir) {
  JsonReader r(fileName);
  if (root.value("format").toString() != kProjectFormatName)
    r.fail({}, QStringLiteral("not a WireMesh project (the 'format' field is not \"%1\")").arg(kProjectFormatName));
  const int version = r.integer(root, {}, "version");
  if (version > kProjectFormatVersion)
    throw WireMeshError(ErrorKind::Version,
                        (fileName + QStringLiteral(": written by a newer WireMesh Workbench (project format "
                                                   "version %1; this build reads up to version %2)")
                                        .arg(version)
                                        .arg(kProjectFormatVersion))
                            .toStdString());
  if (version < 1) r.fail("version", "must be at least 1");

  DocumentState s;
  if (root.contains("guide")) {
    const QJsonObject g = r.object(root, {}, "guide");
    s.guide = readGuide(r, g, projectDir, &s.guideSource);
    s.weights = readWeights(r, g, "guide", *s.guide);
    s.guideVisible = r.boolean(g, "guide", "visible", true);
  }
  if (root.contains("settings")) {
    const QJsonObject so = r.object(root, {}, "settings");
    DesignSettings d;
    d.edgeLength = r.numberOr(so, "settings", "edgeLength", d.edgeLength);
    d.shearLimit = r.numberOr(so, "settings", "shearLimit", d.shearLimit);
    d.respectShearLimit = r.boolean(so, "settings", "respectShearLimit", d.respectShearLimit);
    d.fairnessWeight = r.numberOr(so, "settings", "fairnessWeight", d.fairnessWeight);
    d.iterations = so.contains("iterations") ? r.integer(so, "settings", "iterations") : d.iterations;
    d.relaxFraction = r.numberOr(so, "settings", "relaxFraction", d.relaxFraction);
    try {
      d.validate();
    } catch (const WireMeshError& e) {
      r.fail("settings", QString::fromStdString(e.what()));
    }
    s.settings = d;
  }
  const QJsonArray curves = r.array(root, {}, "curves", true);
  for (qsizetype k = 0; k < curves.size(); ++k) {
    const QString where = QStringLiteral("curves[%1]").arg(k);
    if (!curves[k].isObject()) r.fail(where, "expected an object");
    s.curves.push_back(readCurve(r, curves[k].toObject(), where));
  }
  const QJsonArray nets = r.array(root, {}, "nets", true);
  for (qsizetype k = 0; k < nets.size(); ++k) {
    const QString where = QStringLiteral("nets[%1]").arg(k);
    if (!nets[k].isObject()) r.fail(where, "expected an object");
    s.nets.push_back(readNet(r, nets[k].toObject(), where));
    // A design lies at its guide: a vertex far beyond it (1e308) is damage,
    // and would overflow the spatial hashes every tool builds on it.
    if (s.guide)
      for (int v = 0; v < s.nets.back().net.vertexCount(); ++v)
        if (!s.guide->boundingBox().near(s.nets.back().net.position(v), kFarFromGuide))
          throw WireMeshError(ErrorKind::Validation,
                              (r.file() + ": " + where).toStdString() + ": vertex " + std::to_string(v) + " at " +
                                  pointText(s.nets.back().net.position(v)) + " lies more than " +
                                  numberText(kFarFromGuide) + " guide diagonals (" +
                                  numberText(s.guide->boundingBox().diagonal()) + ") from the guide: the project is damaged");
  }
  return s;
}

void saveProject(const DocumentState& state, const QString& path) {
  checkFinite(state);
  const QString dir = QFileInfo(path).absolutePath();
  const QByteArray bytes = QJsonDocument(projectToJson(state, dir)).toJson(QJsonDocument::Compact);
  // The old project survives any failure, and a kill leaves no partial file.
  writeFileAtomically(path.toStdString(), std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())));
}

DocumentState loadProject(const QString& path) {
  QFile file(path);
  if (!file.exists()) throw WireMeshError(ErrorKind::Io, (path + ": no such file").toStdString());
  if (!file.open(QIODevice::ReadOnly))
    throw WireMeshError(ErrorKind::Io, (path + ": cannot be read (" + file.errorString() + ")").toStdString());
  const QByteArray bytes = file.readAll();
  if (bytes.trimmed().isEmpty()) throw WireMeshError(ErrorKind::Parse, (path + ": file is empty").toStdString());
  QJsonParseError err;
  const QJsonDocument json = QJsonDocument::fromJson(bytes, &err);
  if (err.error != QJsonParseError::NoError)
    throw WireMeshError(ErrorKind::Parse, (path + QStringLiteral(": not valid JSON (%1 at byte %2)")
                                                      .arg(err.errorString())
                                                      .arg(err.offset))
                                              .toStdString());
  if (!json.isObject())
    throw WireMeshError(ErrorKind::Parse, (path + ": not a WireMesh project (top level is not an object)").toStdString());
  return projectFromJson(json.object(), path, QFileInfo(path).absolutePath());
}

void openProject(Document& doc, const QString& path) {
  DocumentState s = loadProject(path);  // throws before the document is touched
  doc.reset(std::move(s));
  doc.setFilePath(QFileInfo(path).absoluteFilePath());
}

void saveDocument(Document& doc, const QString& path) {
  saveProject(doc.state(), path);
  doc.undoStack()->setClean();
  doc.setFilePath(QFileInfo(path).absoluteFilePath());
}

}  // namespace wm
