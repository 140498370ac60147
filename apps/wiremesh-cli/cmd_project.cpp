// wiremesh-cli: info, new, convert and demo (the guide and the project).
#include "cli_support.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <climits>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

#include "analysis/curvature.h"
#include "core/guide_mesh.h"
#include "io/mesh_io.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "design/example_guides.h"
#include "document/commands.h"
#include "document/project_file.h"
#include "operations/design_tools.h"
#include "operations/document_actions.h"
#include "solvers/problem/net_metrics.h"

#include <unistd.h>

namespace wm::cli {

namespace {

// ---------------------------------------------------------------- info
QJsonObject guideInfo(const GuideSurface& g, const GuideWeights& weights = {}) {
  const VertexCurvature k = vertexCurvature(g);
  const CurvatureTotals t = curvatureTotals(g, k);
  const BoundingBox& b = g.boundingBox();
  QJsonObject o;
  o["source"] = QString::fromStdString(g.sourceName());
  o["unit"] = QString::fromStdString(g.unit());
  o["vertices"] = g.vertexCount();
  o["faces"] = g.faceCount();
  o["edges"] = static_cast<int>(g.mesh().n_edges());
  o["boundaryLoops"] = g.boundaryLoopCount();
  o["components"] = g.componentCount();
  o["eulerCharacteristic"] = t.eulerCharacteristic;
  o["bboxMin"] = QJsonArray{b.min.x(), b.min.y(), b.min.z()};
  o["bboxMax"] = QJsonArray{b.max.x(), b.max.y(), b.max.z()};
  o["bboxDiagonal"] = b.diagonal();
  o["totalGaussianCurvature"] = t.total;
  o["positiveCurvature"] = t.positive;
  o["negativeCurvature"] = t.negative;
  o["absoluteCurvature"] = t.absolute;
  o["boundaryTurning"] = t.boundaryTurning;
  // Discrete Gauss–Bonnet: Σ K + Σ κ = 2πχ exactly for any triangle mesh.
  o["gaussBonnetResidual"] = t.total + t.boundaryTurning - 2 * kPi * t.eulerCharacteristic;
  o["paintedWeights"] = weights.isPainted();
  return o;
}

void printGuideInfo(const QJsonObject& o, std::ostream& out) {
  auto arr = [](const QJsonValue& v) {
    const QJsonArray a = v.toArray();
    return "(" + fmt(a[0].toDouble()) + ", " + fmt(a[1].toDouble()) + ", " + fmt(a[2].toDouble()) + ")";
  };
  const std::string unit = o["unit"].toString().toStdString();
  out << "guide:               " << o["source"].toString().toStdString() << "\n"
      << "vertices:            " << o["vertices"].toInt() << "\n"
      << "faces:               " << o["faces"].toInt() << "\n"
      << "edges:               " << o["edges"].toInt() << "\n"
      << "boundary loops:      " << o["boundaryLoops"].toInt() << "\n"
      << "pieces:              " << o["components"].toInt()
      << (o["components"].toInt() > 1 ? " (not connected: χ and the loops add up over them)" : "") << "\n"
      << "Euler characteristic: " << o["eulerCharacteristic"].toInt() << "\n"
      << "bounding box:        " << arr(o["bboxMin"]) << " – " << arr(o["bboxMax"]) << " " << unit
      << " (diagonal " << fmt(o["bboxDiagonal"].toDouble()) << " " << unit << ")\n"
      << "total Gaussian curvature (Σ angle defects): " << fmt(o["totalGaussianCurvature"].toDouble(), 10)
      << " rad = " << fmt(o["totalGaussianCurvature"].toDouble() / kPi, 6) << " π\n"
      << "  positive:          " << fmt(o["positiveCurvature"].toDouble()) << " rad\n"
      << "  negative:          " << fmt(o["negativeCurvature"].toDouble()) << " rad\n"
      << "  absolute:          " << fmt(o["absoluteCurvature"].toDouble()) << " rad\n"
      << "boundary geodesic turning: " << fmt(o["boundaryTurning"].toDouble()) << " rad\n"
      << "Gauss–Bonnet residual (ΣK + Σκ − 2πχ): " << fmt(o["gaussBonnetResidual"].toDouble(), 3) << "\n";
}

QJsonObject netInfo(const NetLayer& layer, double shearLimit) {
  const NetMetrics m = computeNetMetrics(layer.net, shearLimit);
  QJsonObject o;
  o["name"] = QString::fromStdString(layer.name);
  o["topology"] = layer.net.topology() == NetTopology::Cylinder ? "cylinder" : "disk";
  // What cuts made of it: the parameter domain's kind alone calls a net
  // with a hole cut in it a disk.
  const NetShape shape = netShape(layer.net);
  o["shape"] = QString::fromStdString(netShapeText(layer.net));
  o["pieces"] = shape.pieces;
  o["boundaryLoops"] = shape.boundaryLoops;
  o["eulerCharacteristic"] = shape.eulerCharacteristic;
  o["edgeLength"] = layer.net.edgeLength();
  o["vertices"] = layer.net.vertexCount();
  o["liveVertices"] = layer.net.liveVertexCount();  // of live cells: what the wires and the optimizer use
  o["cells"] = layer.net.cellCount();
  o["liveCells"] = m.liveCells;
  o["wireEdges"] = m.wireEdges;
  o["maxEdgeError"] = m.maxEdgeError;
  o["maxAbsShearDeg"] = m.maxAbsShear * 180 / kPi;
  o["maxShearViolationDeg"] = m.maxShearViolation * 180 / kPi;
  return o;
}

}  // namespace

int cmdInfo(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli info <mesh.obj|.off|.ply|.stl|project.wmd> [--json]\n"
           "                         [--box \"X0 Y0 Z0 X1 Y1 Z1\"]\n\n"
           "Prints vertices, faces, bounding box, boundary loops and the total Gaussian\n"
           "curvature (sum of angle defects: positive, negative, absolute) of a guide mesh;\n"
           "--box adds the same totals over the guide vertices inside a box. For a project\n"
           "also its nets.\n";
    return 0;
  }
  const Args args = parse(a, "info", {"--box"}, {"--json"});
  if (args.positional.size() != 1) usage("info: expects exactly one mesh or project file");
  const std::string path = args.positional[0];
  QJsonObject result;
  std::vector<std::string> warnings;
  std::shared_ptr<GuideSurface> guide;  // read once, used for the totals and --box
  if (isProjectFile(path)) {
    const DocumentState s = loadProject(QString::fromStdString(path));
    guide = s.guide;
    result["project"] = QString::fromStdString(path);
    if (s.guide) result["guide"] = guideInfo(*s.guide, s.weights);
    QJsonArray nets;
    for (const NetLayer& n : s.nets) nets.append(netInfo(n, s.settings.shearLimit));
    result["nets"] = nets;
    result["curves"] = static_cast<int>(s.curves.size());
    result["edgeLength"] = s.settings.edgeLength;
    result["shearLimitDeg"] = s.settings.shearLimit * 180 / kPi;
  } else {
    guide = std::make_shared<GuideSurface>(readGuideFile(path, &warnings));
    result["guide"] = guideInfo(*guide);
  }
  if (args.has("--box")) {
    const auto v = numbers(args, "--box", 6, "info");
    const GuideSurface* g = guide.get();
    if (!g) usage("info: --box needs a guide");
    BoundingBox box;
    box.extend(Vec3(v[0], v[1], v[2]));
    box.extend(Vec3(v[3], v[4], v[5]));
    std::vector<char> mask(g->vertexCount(), 0);
    int inside = 0;
    for (int k = 0; k < g->vertexCount(); ++k) {
      const Vec3 p = g->position(k);
      mask[k] = (p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all();
      inside += mask[k];
    }
    const CurvatureTotals t = curvatureTotals(*g, vertexCurvature(*g), mask);
    QJsonObject region;
    region["vertices"] = inside;
    region["totalGaussianCurvature"] = t.total;
    region["positiveCurvature"] = t.positive;
    region["negativeCurvature"] = t.negative;
    region["absoluteCurvature"] = t.absolute;
    result["region"] = region;
  }
  QJsonArray w;
  for (const auto& s : warnings) w.append(QString::fromStdString(s));
  result["warnings"] = w;

  if (args.has("--json")) {
    out << QJsonDocument(result).toJson(QJsonDocument::Indented).toStdString();
    return 0;
  }
  for (const auto& s : warnings) out << s << "\n";
  if (result.contains("project")) out << "project:             " << path << "\n";
  if (result.contains("guide")) printGuideInfo(result["guide"].toObject(), out);
  if (result.contains("region")) {
    const QJsonObject r = result["region"].toObject();
    out << "region (box): " << r["vertices"].toInt() << " vertices, total curvature "
        << fmt(r["totalGaussianCurvature"].toDouble()) << " rad (positive " << fmt(r["positiveCurvature"].toDouble())
        << ", negative " << fmt(r["negativeCurvature"].toDouble()) << ", absolute "
        << fmt(r["absoluteCurvature"].toDouble()) << ")\n";
  }
  if (result.contains("nets")) {
    const std::string u = " " + result["guide"].toObject()["unit"].toString("mm").toStdString();
    // The settings are what the next integration uses; each net keeps the ℓ
    // it was made with (listed below), so the two may differ.
    out << "settings (new nets): ℓ = " << fmt(result["edgeLength"].toDouble()) << u << ", γmax = "
        << fmt(result["shearLimitDeg"].toDouble()) << "°\n"
        << "curves:              " << result["curves"].toInt() << "\n";
    for (const QJsonValue& v : result["nets"].toArray()) {
      const QJsonObject n = v.toObject();
      out << "net '" << n["name"].toString().toStdString() << "' (" << n["shape"].toString().toStdString()
          << "): " << netVertexCountText(n["liveVertices"].toInt(), n["vertices"].toInt()) << ", "
          << n["liveCells"].toInt() << "/" << n["cells"].toInt()
          << " live cells, ℓ = " << fmt(n["edgeLength"].toDouble()) << u << ", max edge error "
          << fmt(100 * n["maxEdgeError"].toDouble(), 3) << "%, max |γ| " << fmt(n["maxAbsShearDeg"].toDouble(), 4)
          << "°, over γmax by " << fmt(n["maxShearViolationDeg"].toDouble(), 3) << "°\n";
    }
  }
  return 0;
}

// ---------------------------------------------------------------- new
int cmdNew(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli new (--guide FILE | --example NAME) -o project.wmd [--embed]\n"
           "                        [--unit U] [--scale S] [--to U] [--edge-length L] [--shear-limit DEG]\n\n"
           "Creates a project with a guide surface. A guide file is referenced by relative\n"
           "path and SHA-256 unless --embed copies its geometry into the project.\n\n"
           "Units (mm, cm, m, in): the guide's numbers are in the unit its file declares\n"
           "(\"# unit: m\" in OBJ/OFF, \"comment unit m\" in PLY, UNITS=m in an STL header),\n"
           "else in --unit, else taken as mm (with a note). --scale multiplies every\n"
           "coordinate; --to converts to another unit (--unit m --to mm: x 1000). The\n"
           "design's l, deviations and exported sizes are in the guide's unit. Without\n"
           "--edge-length, l is about the guide's diagonal / 60 (and the note says so).\nExamples:\n";
    for (const auto& e : exampleGuides()) out << "  " << std::left << std::setw(8) << e.name << e.description << "\n";
    return 0;
  }
  const Args args =
      parse(a, "new", {"--guide", "--example", "-o", "--output", "--edge-length", "--shear-limit", "--unit", "--scale", "--to"},
            {"--embed"});
  if (!args.positional.empty()) usage("new: unexpected argument '" + args.positional[0] + "'");
  const std::string outPath = args.get("-o", args.get("--output"));
  if (outPath.empty()) usage("new: missing -o project.wmd");
  if (args.has("--guide") == args.has("--example")) usage("new: give exactly one of --guide FILE or --example NAME");
  Document doc;
  GuideImportOptions options;
  if (args.has("--unit")) options.unit = lengthUnitOrThrow(args.get("--unit"), "new: --unit");
  if (args.has("--to")) options.convertTo = lengthUnitOrThrow(args.get("--to"), "new: --to");
  if (args.has("--scale")) options.scale = numbers(args, "--scale", 1, "new")[0];
  if (!(options.scale > 0)) usage("new: --scale must be a positive number");
  DesignSettings s;
  if (args.has("--example")) {
    if (options.unit || options.convertTo || args.has("--scale"))
      usage("new: --unit, --scale and --to apply to a --guide file (the examples are in mm)");
    newDocumentWithExample(doc, args.get("--example"));
    s = doc.settings();
  } else {
    std::vector<std::string> warnings;
    importGuide(doc, args.get("--guide"), &warnings, args.has("--embed"), nullptr, options);
    for (const auto& w : warnings) err << w << "\n";
    s = doc.settings();
    // A new design: ℓ from the guide's size, whatever the default was.
    const GuideSurface& g = *doc.guide();
    s.edgeLength = suggestedEdgeLength(g);
    if (!args.has("--edge-length"))
      out << "note: ℓ = " << lengthText(s.edgeLength, g.lengthUnit()) << ", about the diagonal ("
          << lengthText(g.boundingBox().diagonal(), g.lengthUnit()) << ") / 60; set --edge-length to change it\n";
  }
  if (args.has("--edge-length")) s.edgeLength = numbers(args, "--edge-length", 1, "new")[0];
  if (args.has("--shear-limit")) s.shearLimit = numbers(args, "--shear-limit", 1, "new")[0] * kPi / 180;
  if (!(s == doc.settings())) doc.push(new SetSettingsCommand(&doc, s));
  saveDocument(doc, QString::fromStdString(outPath));
  out << "wrote " << outPath << "\n";
  return 0;
}

// ---------------------------------------------------------------- convert
int cmdConvert(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli convert IN OUT\n\n"
           "Reads a mesh (.obj .off .ply .stl), validates it, writes it in OUT's format.\n";
    return 0;
  }
  const Args args = parse(a, "convert", {}, {});
  if (args.positional.size() != 2) usage("convert: expects IN and OUT");
  std::vector<std::string> warnings;
  const GuideSurface g = readGuideFile(args.positional[0], &warnings);
  for (const auto& w : warnings) err << w << "\n";
  writeGuideFile(g, args.positional[1]);
  out << "wrote " << args.positional[1] << " (" << g.vertexCount() << " vertices, " << g.faceCount() << " faces)\n";
  return 0;
}

// ---------------------------------------------------------------- demo
int cmdDemo(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli demo [-o DIR] [--example NAME]\n\n"
           "The headless demo: opens an example guide, draws two curves, integrates a\n"
           "Chebyshev net from them (Cauchy tool; zig-zag around the vase) and writes the\n"
           "guide mesh, the project and an info report to DIR (default: wiremesh-demo).\n";
    return 0;
  }
  const Args args = parse(a, "demo", {"-o", "--output", "--example"}, {});
  const std::string dir = args.get("-o", args.get("--output", "wiremesh-demo"));
  const std::string example = args.get("--example", "cap");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw WireMeshError(ErrorKind::Io, dir + ": cannot create the output directory (" + ec.message() + ")");
  Document doc;
  newDocumentWithExample(doc, example);
  // Phase I on the example: two plane sections through the guide's centre
  // (or, on the vase, a horizontal loop for the zig-zag tool).
  {
    const auto ctx = guideContext(doc.state().guide);
    const BoundingBox& box = doc.guide()->boundingBox();
    const Vec3 centre = ctx->queries->closestPoint(box.center() + Vec3(0, 0, box.size().z())).point;
    IntegrationRequest req;
    req.options = integrationOptionsFrom(doc.settings());
    req.options.edgeLength = doc.settings().edgeLength / 2;
    CurveRequest c;
    c.kind = CurveRequest::Kind::PlaneSection;
    if (example == "vase") {
      c.origin = box.center();
      c.normal = Vec3::UnitZ();
      c.near = box.center() + Vec3(box.size().x(), 0, 0);
      addCurve(doc, buildCurve(*ctx->queries, c, req.options.edgeLength), "loop");
      req.method = IntegrationMethod::ZigZag;
      req.curveA = 0;
      req.options.angle = 80 * kPi / 180;
    } else {
      c.origin = centre;
      c.near = centre;
      c.normal = Vec3(1, -1, 0);
      addCurve(doc, buildCurve(*ctx->queries, c, req.options.edgeLength), "curve a");
      c.normal = Vec3(1, 1, 0);
      addCurve(doc, buildCurve(*ctx->queries, c, req.options.edgeLength), "curve b");
      req.method = IntegrationMethod::Cauchy;
    }
    const IntegrationResult res = runIntegration(doc.state(), ctx.get(), req);
    out << "integrated: " << res.summary() << "\n";
    addIntegratedNet(doc, res, "demo net");
  }
  const std::string meshPath = dir + "/" + example + ".obj";
  const std::string projectPath = dir + "/" + example + ".wmd";
  const std::string infoPath = dir + "/" + example + "-info.txt";
  writeGuideFile(*doc.guide(), meshPath);
  saveDocument(doc, QString::fromStdString(projectPath));
  {
    std::ostringstream report;
    cmdInfo({projectPath}, report);
    const std::string text = report.str();
    writeFileAtomically(infoPath, text);
    out << text;
  }
  (void)err;
  const std::string abs = QDir(QString::fromStdString(dir)).absolutePath().toStdString();
  out << "\ndemo output written to " << abs << ":\n  " << meshPath << "\n  " << projectPath << "\n  " << infoPath
      << "\n";
  return 0;
}

}  // namespace wm::cli
