#include "operations/recipe.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

#include <ostream>

#include "design/net_selection.h"
#include "design/weight_brush.h"
#include "document/commands.h"
#include "document/project_file.h"
#include "io/json_reader.h"
#include "operations/design_tools.h"
#include "operations/document_actions.h"
#include "operations/net_operations.h"
#include "operations/optimize_operation.h"
#include "operations/paint_weights.h"

namespace wm {
namespace {

Vec3 vec3(const JsonReader& r, const QJsonObject& o, const QString& where, const char* key) {
  const std::vector<double> v = r.doubles(r.array(o, where, key), JsonReader::join(where, key));
  if (v.size() != 3) r.fail(JsonReader::join(where, key), "expected 3 numbers [x, y, z]");
  return Vec3(v[0], v[1], v[2]);
}

int curveIndex(const JsonReader& r, const Document& doc, const QString& where, const QString& name) {
  for (size_t k = 0; k < doc.curves().size(); ++k)
    if (doc.curves()[k].name == name.toStdString()) return static_cast<int>(k);
  r.fail(where, "no curve named '" + name + "' (define it with a \"curve\" operation first)");
}

// [[i, j], …] → parameter coordinates; `field` names the array in messages.
std::vector<std::array<int, 2>> paramPairs(const JsonReader& r, const QJsonArray& a, const QString& field) {
  std::vector<std::array<int, 2>> out;
  for (int k = 0; k < a.size(); ++k) {
    const QJsonArray c = a[k].toArray();
    if (!a[k].isArray() || c.size() != 2 || !c[0].isDouble() || !c[1].isDouble())
      r.fail(field + QStringLiteral("[%1]").arg(k), "expected [i, j]");
    out.push_back({c[0].toInt(), c[1].toInt()});
  }
  return out;
}

}  // namespace

QString runRecipe(Document& doc, const QJsonObject& root, const QString& recipePath, std::ostream& log,
                  const RecipeOperations& extra) {
  const JsonReader r(recipePath);
  if (root.value("format").toString() != kRecipeFormatName)
    r.fail({}, QStringLiteral("not a recipe (the 'format' field is not \"%1\")").arg(kRecipeFormatName));
  if (r.integer(root, {}, "version") > 1) throw WireMeshError(ErrorKind::Version, (recipePath + ": written for a newer WireMesh Workbench").toStdString());
  const QDir base = QFileInfo(recipePath).absoluteDir();
  // The operations of layers above (a front end's "report") beside the ones
  // this layer defines itself.
  RecipeOperations operations = extra;
  addOptimizeRecipeOperation(operations);
  const QJsonArray ops = r.array(root, {}, "operations");
  QString saved;
  for (qsizetype k = 0; k < ops.size(); ++k) {
    if (!ops[k].isObject()) r.fail(QStringLiteral("operations[%1]").arg(k), "expected an object");
    const QJsonObject o = ops[k].toObject();
    const QString op = r.string(o, QStringLiteral("operations[%1]").arg(k), "op");
    const QString where = QStringLiteral("operations[%1] (%2)").arg(k).arg(op);
    try {
      if (op == "example") {
        newDocumentWithExample(doc, r.string(o, where, "name").toStdString());
        log << "example " << r.string(o, where, "name").toStdString() << "\n";
      } else if (op == "open") {
        // {"op": "open", "path": "design.wmd"}: go on from a saved project (its nets, curves, weights).
        const QString path = QDir::cleanPath(base.absoluteFilePath(r.string(o, where, "path")));
        openProject(doc, path);
        log << "opened " << path.toStdString() << ": " << doc.nets().size() << " net(s), " << doc.curves().size() << " curve(s)\n";
      } else if (op == "open-guide") {
        const QString path = QDir::cleanPath(base.absoluteFilePath(r.string(o, where, "path")));
        std::vector<std::string> warnings;
        importGuide(doc, path.toStdString(), &warnings, r.boolean(o, where, "embed", false));
        for (const auto& w : warnings) log << w << "\n";
        log << "guide " << path.toStdString() << "\n";
      } else if (op == "settings") {
        DesignSettings s = doc.settings();
        s.edgeLength = r.numberOr(o, where, "edgeLength", s.edgeLength);
        if (o.contains("shearLimitDeg")) s.shearLimit = r.number(o, where, "shearLimitDeg") * kPi / 180;
        s.respectShearLimit = r.boolean(o, where, "respectShearLimit", s.respectShearLimit);
        s.fairnessWeight = r.numberOr(o, where, "fairnessWeight", s.fairnessWeight);
        if (o.contains("iterations")) s.iterations = r.integer(o, where, "iterations");
        s.relaxFraction = r.numberOr(o, where, "relaxFraction", s.relaxFraction);
        doc.push(new SetSettingsCommand(&doc, s));
        log << "settings: ℓ = " << s.edgeLength << ", γmax = " << s.shearLimit * 180 / kPi << "°\n";
      } else if (op == "curve") {
        const auto ctx = guideContext(doc.state().guide);
        CurveRequest req;
        if (o.contains("plane")) {
          const QJsonObject p = r.object(o, where, "plane");
          req.kind = CurveRequest::Kind::PlaneSection;
          req.origin = vec3(r, p, where + ".plane", "origin");
          req.normal = vec3(r, p, where + ".plane", "normal");
          req.near = p.contains("near") ? vec3(r, p, where + ".plane", "near") : req.origin;
        } else if (o.contains("geodesic")) {
          const QJsonObject p = r.object(o, where, "geodesic");
          req.kind = CurveRequest::Kind::Geodesic;
          req.origin = vec3(r, p, where + ".geodesic", "start");
          req.direction = vec3(r, p, where + ".geodesic", "direction");
          req.length = r.number(p, where + ".geodesic", "length");
        } else if (o.contains("polyline")) {
          const QJsonObject p = r.object(o, where, "polyline");
          req.kind = CurveRequest::Kind::Polyline;
          const QJsonArray pts = r.array(p, where + ".polyline", "points");
          for (qsizetype m = 0; m < pts.size(); ++m) {
            if (!pts[m].isArray()) r.fail(QStringLiteral("%1.polyline.points[%2]").arg(where).arg(m), "expected [x, y, z]");
            const std::vector<double> v = r.doubles(pts[m].toArray(), QStringLiteral("%1.polyline.points[%2]").arg(where).arg(m));
            if (v.size() != 3) r.fail(QStringLiteral("%1.polyline.points[%2]").arg(where).arg(m), "expected 3 numbers");
            req.points.emplace_back(v[0], v[1], v[2]);
          }
          req.closed = r.boolean(p, where + ".polyline", "closed", false);
        } else {
          r.fail(where, "needs one of 'plane', 'geodesic' or 'polyline'");
        }
        for (double d : r.doubles(r.array(o, where, "anglesDeg", true), where + ".anglesDeg")) req.angles.push_back(d * kPi / 180);
        const std::string name = r.string(o, where, "name", QStringLiteral("curve %1").arg(doc.curves().size() + 1)).toStdString();
        GuideCurve c = buildCurve(*ctx->queries, req, doc.settings().edgeLength);
        log << "curve '" << name << "': " << curveKindName(c.kind) << ", " << c.points.size() << " points, length "
            << c.length() << (c.closed ? ", closed" : "") << "\n";
        addCurve(doc, std::move(c), name);
      } else if (op == "integrate") {
        IntegrationRequest req;
        const QString method = r.string(o, where, "method", "cauchy");
        if (!integrationMethodFromName(method.toStdString(), &req.method))
          r.fail(where + ".method", "expected \"cauchy\", \"zigzag\" or \"translation\", got '" + method + "'");
        if (req.method == IntegrationMethod::ZigZag) {
          req.curveA = curveIndex(r, doc, where + ".curve", r.string(o, where, "curve"));
        } else {
          const QJsonArray cs = r.array(o, where, "curves");
          if (cs.size() != 2 || !cs[0].isString() || !cs[1].isString()) r.fail(where + ".curves", "expected two curve names");
          req.curveA = curveIndex(r, doc, where + ".curves[0]", cs[0].toString());
          req.curveB = curveIndex(r, doc, where + ".curves[1]", cs[1].toString());
        }
        req.options = integrationOptionsFrom(doc.settings());
        req.options.edgeLength = r.numberOr(o, where, "edgeLength", req.options.edgeLength);
        req.options.respectShearLimit = r.boolean(o, where, "respectShearLimit", req.options.respectShearLimit);
        if (o.contains("maxExtent")) req.options.maxExtent = r.integer(o, where, "maxExtent");
        if (o.contains("angleDeg")) req.options.angle = r.number(o, where, "angleDeg") * kPi / 180;
        for (double d : r.doubles(r.array(o, where, "anglesDeg", true), where + ".anglesDeg")) req.options.angles.push_back(d * kPi / 180);
        const auto ctx = req.method == IntegrationMethod::Translation ? nullptr : guideContext(doc.state().guide);
        const IntegrationResult res = runIntegration(doc.state(), ctx.get(), req);
        const std::string name = r.string(o, where, "name", QStringLiteral("net %1").arg(doc.nets().size() + 1)).toStdString();
        addIntegratedNet(doc, res, name);
        log << "integrate (" << method.toStdString() << ") → net '" << name << "': " << res.summary() << "\n";
        for (const auto& note : res.notes) log << "  note: " << note << "\n";
      } else if (op == "cut") {
        // {"op": "cut", "net": 0, "cells": [[i, j], …] | "rect": [i0, j0, i1, j1]} (§4.2.2; the
        // rectangle is [i0, i1) × [j0, j1))
        const int net = o.contains("net") ? r.integer(o, where, "net") : 0;
        std::vector<std::array<int, 2>> ij;
        const std::vector<int> ids = r.ints(r.array(o, where, "cellIndices", true), where + ".cellIndices");
        if (o.contains("rect")) {
          const std::vector<int> b = r.ints(r.array(o, where, "rect"), where + ".rect");
          if (b.size() != 4 || b[2] < b[0] || b[3] < b[1] || double(b[2] - b[0]) * double(b[3] - b[1]) > 1e8)
            r.fail(where + ".rect", "expected [i0, j0, i1, j1] with i0 ≤ i1, j0 ≤ j1 (at most 10^8 cells)");
          ij = NetSelection::rectangle(b[0], b[1], b[2], b[3]).cellList();
        } else if (o.contains("cells") || ids.empty()) {
          ij = paramPairs(r, r.array(o, where, "cells"), where + ".cells");
        }
        const int n = cutCellsInDocument(doc, net, ij, ids);
        log << "cut " << n << " of " << ij.size() + ids.size() << " cells of net " << net << "; " << overlappingCells(doc.nets()[net].net).size()
            << " cells in parametric overlaps\n";
      } else if (op == "reflect") {
        // {"op": "reflect", "net": 0, "cells": [[i, j], …] | "boundary": true,
        //  "variant": "strict" | "relaxed", "relax": 0.1} (§4.2.1)
        const int net = o.contains("net") ? r.integer(o, where, "net") : 0;
        if (net < 0 || net >= static_cast<int>(doc.nets().size())) r.fail(where + ".net", "there is no such net");
        std::vector<std::array<int, 2>> ij;
        if (r.boolean(o, where, "boundary", false)) {
          ij = boundarySlots(doc.nets()[net].net);
        } else {
          ij = paramPairs(r, r.array(o, where, "cells"), where + ".cells");
        }
        ReflectionOptions ro;
        ro.shearLimit = doc.settings().shearLimit;
        const QString variant = r.string(o, where, "variant", "strict");
        if (variant == "relaxed") ro.variant = ReflectionVariant::Relaxed;
        else if (variant != "strict") r.fail(where + ".variant", "expected \"strict\" or \"relaxed\", got '" + variant + "'");
        ro.relaxFraction = r.numberOr(o, where, "relax", doc.settings().relaxFraction);
        const ReflectionResult res = reflectInDocument(doc, net, ij, ro);
        log << "reflect (" << variant.toStdString() << ") net " << net << ": " << res.made << " cells made, " << res.refused.size()
            << " refused\n";
        for (size_t k = 0; k < std::min<size_t>(res.refused.size(), 5); ++k) log << "  refused " << res.refused[k] << "\n";
      } else if (op == "translate") {
        // {"op": "translate", "net": 0, "curve": "profile", "side": "+j" | "edge": [[i, j], [i, j + 1]],
        //  "rows": 5, "variant": "strict" | "relaxed", "relax": 0.1} (§4.2.1)
        const int net = o.contains("net") ? r.integer(o, where, "net") : 0;
        if (net < 0 || net >= static_cast<int>(doc.nets().size())) r.fail(where + ".net", "there is no such net");
        const ChebyshevNet& n = doc.nets()[net].net;
        const int curve = curveIndex(r, doc, where + ".curve", r.string(o, where, "curve"));
        std::optional<BoundaryRun> run;
        if (o.contains("edge")) {
          const std::vector<std::array<int, 2>> ends = paramPairs(r, r.array(o, where, "edge"), where + ".edge");
          if (ends.size() != 2 || std::abs(ends[1][0] - ends[0][0]) + std::abs(ends[1][1] - ends[0][1]) != 1)
            r.fail(where + ".edge", "expected the two ends of one wire edge, [[i, j], [i + 1, j]] or [[i, j], [i, j + 1]]");
          const auto lo = std::min(ends[0], ends[1]);
          const WireDirection d = ends[0][1] == ends[1][1] ? WireDirection::AlongI : WireDirection::AlongJ;
          run = boundaryRunAt(n, d, lo[0], lo[1]);
          if (!run) r.fail(where + ".edge", "that edge is not on the net's boundary");
        } else {
          const QString side = r.string(o, where, "side");
          const std::map<QString, std::pair<WireDirection, int>> sides = {{"+j", {WireDirection::AlongI, 1}},
                                                                          {"-j", {WireDirection::AlongI, -1}},
                                                                          {"+i", {WireDirection::AlongJ, 1}},
                                                                          {"-i", {WireDirection::AlongJ, -1}}};
          const auto it = sides.find(side);
          if (it == sides.end()) r.fail(where + ".side", "expected \"+i\", \"-i\", \"+j\" or \"-j\", got '" + side + "'");
          for (const BoundaryRun& b : boundaryRuns(n))  // longest first
            if (b.direction == it->second.first && b.outward == it->second.second) {
              run = b;
              break;
            }
          if (!run) r.fail(where + ".side", "the net has no boundary on the " + side + " side");
        }
        TranslationOptions to;
        to.limits.shearLimit = doc.settings().shearLimit;
        const QString variant = r.string(o, where, "variant", "strict");
        if (variant == "relaxed") to.limits.variant = ReflectionVariant::Relaxed;
        else if (variant != "strict") r.fail(where + ".variant", "expected \"strict\" or \"relaxed\", got '" + variant + "'");
        to.limits.relaxFraction = r.numberOr(o, where, "relax", doc.settings().relaxFraction);
        if (o.contains("rows")) to.maxRows = r.integer(o, where, "rows");
        const std::string runText = run->describe();
        const TranslationResult res = translateInDocument(doc, net, *run, curve, to);
        log << "translate net " << net << " from " << runText << " along '" << doc.curves()[curve].name << "': " << res.made
            << " cells in up to " << res.rows << " rows, " << res.refused.size() << " columns stopped (the profile gives " << res.profileSamples << " chords)\n";
        for (size_t k = 0; k < std::min<size_t>(res.refused.size(), 5); ++k) log << "  stopped " << res.refused[k] << "\n";
      } else if (op == "paint") {
        // {"op": "paint", "points": [[x, y, z], …], "radius": 10, "strength": 0.5,
        //  "mode": "add" | "subtract" | "smooth", "maxWeight": 100} — one stroke (§4.2.4)
        WeightBrush b;
        b.radius = r.number(o, where, "radius");
        b.strength = r.numberOr(o, where, "strength", b.strength);
        b.maxWeight = r.numberOr(o, where, "maxWeight", b.maxWeight);
        const QString mode = r.string(o, where, "mode", "add");
        if (!brushModeFromName(mode.toStdString(), &b.mode))
          r.fail(where + ".mode", "expected \"add\", \"subtract\" or \"smooth\", got '" + mode + "'");
        const QJsonArray pts = r.array(o, where, "points");
        std::vector<Vec3> points;
        for (qsizetype m = 0; m < pts.size(); ++m) {
          const QString at = QStringLiteral("%1.points[%2]").arg(where).arg(m);
          if (!pts[m].isArray()) r.fail(at, "expected [x, y, z]");
          const std::vector<double> v = r.doubles(pts[m].toArray(), at);
          if (v.size() != 3) r.fail(at, "expected 3 numbers");
          points.emplace_back(v[0], v[1], v[2]);
        }
        const int n = paintStroke(doc, points, b);
        log << "paint (" << mode.toStdString() << ", radius " << b.radius << ", strength " << b.strength << "): " << n
            << " guide vertices changed\n";
      } else if (op == "subdivide") {
        // {"op": "subdivide", "net": 0} (§4.2.5)
        const int net = o.contains("net") ? r.integer(o, where, "net") : 0;
        subdivideInDocument(doc, net);
        log << "subdivide net " << net << ": ℓ = " << doc.nets()[net].net.edgeLength() << ", " << doc.nets()[net].net.liveCellCount()
            << " live cells\n";
      } else if (op == "save") {
        saved = QDir::cleanPath(base.absoluteFilePath(r.string(o, where, "path")));
        saveDocument(doc, saved);
        log << "saved " << saved.toStdString() << "\n";
      } else if (auto it = operations.find(op.toStdString()); it != operations.end()) {
        it->second(RecipeContext{doc, r, o, where, base, log});
      } else {
        std::string known = "example, open, open-guide, settings, curve, integrate, cut, reflect, translate, subdivide, paint, save";
        for (const auto& [name, handler] : operations) known += ", " + name;
        r.fail(where, "unknown operation '" + op + "' (known: " + QString::fromStdString(known) + ")");
      }
    } catch (const WireMeshError& e) {
      const std::string msg = e.what();
      // Errors from the JSON reader already carry the recipe and field; others get the operation.
      if (msg.rfind(recipePath.toStdString(), 0) == 0) throw;
      throw WireMeshError(e.kind(), (recipePath + ": " + where + ": ").toStdString() + msg);
    }
  }
  if (root.contains("output")) {
    saved = QDir::cleanPath(base.absoluteFilePath(r.string(root, {}, "output")));
    saveDocument(doc, saved);
    log << "saved " << saved.toStdString() << "\n";
  }
  return saved;
}

QString runRecipeFile(Document& doc, const QString& path, std::ostream& log, const QString& outputOverride,
                      const RecipeOperations& extra) {
  QFile f(path);
  if (!f.exists()) throw WireMeshError(ErrorKind::Io, (path + ": no such file").toStdString());
  if (!f.open(QIODevice::ReadOnly)) throw WireMeshError(ErrorKind::Io, (path + ": cannot be read").toStdString());
  QJsonParseError err;
  const QJsonDocument json = QJsonDocument::fromJson(f.readAll(), &err);
  if (err.error != QJsonParseError::NoError || !json.isObject())
    throw WireMeshError(ErrorKind::Parse, (path + QStringLiteral(": not a valid JSON recipe (%1 at byte %2)")
                                                      .arg(err.error != QJsonParseError::NoError ? err.errorString() : "top level is not an object")
                                                      .arg(err.offset))
                                              .toStdString());
  QJsonObject root = json.object();
  if (!outputOverride.isEmpty()) root["output"] = QDir(QFileInfo(path).absolutePath()).relativeFilePath(QFileInfo(outputOverride).absoluteFilePath());
  return runRecipe(doc, root, path, log, extra);
}

}  // namespace wm
