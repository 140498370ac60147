#include "cli_commands.h"

#include "cmd_operations.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <climits>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

#include "analysis/curvature.h"
#include "analysis/curvature_budget.h"
#include "analysis/design_analysis.h"
#include "analysis/distributions.h"
#include "analysis/hazzidakis.h"
#include "analysis/solver_comparison.h"
#include "io/mesh_io.h"
#include "spatial/self_intersections.h"
#ifdef WM_HAVE_PLOTS
#include "report/analysis_report.h"
#include "report/comparison_plots.h"
#include "report/flattened_net.h"
#endif
#include "core/error.h"
#include "design/example_guides.h"
#include "design/net_edits.h"
#include "document/commands.h"
#include "document/project_file.h"
#include "operations/design_tools.h"
#include "operations/document_actions.h"
#include "operations/recipe.h"
#include "solvers/net_metrics.h"
#include "solvers/optimize_net.h"

#include <unistd.h>

namespace wm::cli {
namespace {

[[noreturn]] void usage(const std::string& msg) { throw WireMeshError(ErrorKind::Usage, msg); }

// A tiny argument parser: positional arguments, "--flag" and "--key value".
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  std::vector<std::string> flags;

  bool has(const std::string& f) const {
    return std::find(flags.begin(), flags.end(), f) != flags.end() || options.count(f);
  }
  std::string get(const std::string& key, const std::string& dflt = {}) const {
    auto it = options.find(key);
    return it == options.end() ? dflt : it->second;
  }
};

Args parse(const std::vector<std::string>& a, const std::string& cmd, const std::vector<std::string>& valued,
           const std::vector<std::string>& boolean) {
  Args out;
  for (size_t k = 0; k < a.size(); ++k) {
    const std::string& s = a[k];
    if (s.size() > 1 && s[0] == '-') {
      if (std::find(valued.begin(), valued.end(), s) != valued.end()) {
        if (k + 1 >= a.size()) usage(cmd + ": option " + s + " needs a value");
        out.options[s] = a[++k];
      } else if (std::find(boolean.begin(), boolean.end(), s) != boolean.end()) {
        out.flags.push_back(s);
      } else {
        usage(cmd + ": unknown option '" + s + "' (see wiremesh-cli " + cmd + " --help)");
      }
    } else {
      out.positional.push_back(s);
    }
  }
  return out;
}

bool wantsHelp(const std::vector<std::string>& a) {
  return std::find(a.begin(), a.end(), "--help") != a.end() || std::find(a.begin(), a.end(), "-h") != a.end();
}

std::string fmt(double x, int prec = 6) {
  std::ostringstream s;
  s << std::setprecision(prec) << x;
  return s.str();
}

bool isProjectFile(const std::string& path) {
  return QFileInfo(QString::fromStdString(path)).suffix().toLower() == "wmd";
}

std::vector<double> numbers(const Args& args, const std::string& opt, size_t count, const std::string& cmd);
std::vector<int> integers(const Args& args, const std::string& opt, size_t count, const std::string& cmd);

// ---------------------------------------------------------------- info
QJsonObject guideInfo(const GuideSurface& g) {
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
  o["paintedWeights"] = g.hasPaintedWeights();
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
  o["edgeLength"] = layer.net.edgeLength();
  o["vertices"] = layer.net.vertexCount();
  o["cells"] = layer.net.cellCount();
  o["liveCells"] = m.liveCells;
  o["wireEdges"] = m.wireEdges;
  o["maxEdgeError"] = m.maxEdgeError;
  o["maxAbsShearDeg"] = m.maxAbsShear * 180 / kPi;
  o["maxShearViolationDeg"] = m.maxShearViolation * 180 / kPi;
  return o;
}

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
    if (s.guide) result["guide"] = guideInfo(*s.guide);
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
    out << "settings:            ℓ = " << fmt(result["edgeLength"].toDouble()) << ", γmax = "
        << fmt(result["shearLimitDeg"].toDouble()) << "°\n"
        << "curves:              " << result["curves"].toInt() << "\n";
    for (const QJsonValue& v : result["nets"].toArray()) {
      const QJsonObject n = v.toObject();
      out << "net '" << n["name"].toString().toStdString() << "' (" << n["topology"].toString().toStdString()
          << "): " << n["vertices"].toInt() << " vertices, " << n["liveCells"].toInt() << "/" << n["cells"].toInt()
          << " live cells, ℓ = " << fmt(n["edgeLength"].toDouble()) << ", max edge error "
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
           "                        [--edge-length L] [--shear-limit DEG]\n\n"
           "Creates a project with a guide surface. A guide file is referenced by relative\n"
           "path and SHA-256 unless --embed copies its geometry into the project.\nExamples:\n";
    for (const auto& e : exampleGuides()) out << "  " << std::left << std::setw(8) << e.name << e.description << "\n";
    return 0;
  }
  const Args args =
      parse(a, "new", {"--guide", "--example", "-o", "--output", "--edge-length", "--shear-limit"}, {"--embed"});
  if (!args.positional.empty()) usage("new: unexpected argument '" + args.positional[0] + "'");
  const std::string outPath = args.get("-o", args.get("--output"));
  if (outPath.empty()) usage("new: missing -o project.wmd");
  if (args.has("--guide") == args.has("--example")) usage("new: give exactly one of --guide FILE or --example NAME");
  Document doc;
  if (args.has("--example")) {
    newDocumentWithExample(doc, args.get("--example"));
  } else {
    std::vector<std::string> warnings;
    importGuide(doc, args.get("--guide"), &warnings, args.has("--embed"));
    for (const auto& w : warnings) err << w << "\n";
  }
  DesignSettings s = doc.settings();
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
    QSaveFile f(QString::fromStdString(infoPath));
    const std::string text = report.str();
    if (!f.open(QIODevice::WriteOnly) || f.write(text.data(), static_cast<qint64>(text.size())) < 0 || !f.commit())
      throw WireMeshError(ErrorKind::Io, infoPath + ": cannot be written");
    out << text;
  }
  (void)err;
  const std::string abs = QDir(QString::fromStdString(dir)).absolutePath().toStdString();
  out << "\ndemo output written to " << abs << ":\n  " << meshPath << "\n  " << projectPath << "\n  " << infoPath
      << "\n";
  return 0;
}

// ---------------------------------------------------------------- curve
std::vector<double> numbers(const Args& args, const std::string& opt, size_t count, const std::string& cmd) {
  std::vector<double> v;
  std::istringstream in(args.get(opt));
  std::string tok;
  while (in >> tok) {
    try {
      size_t used = 0;
      v.push_back(std::stod(tok, &used));
      if (used != tok.size()) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      usage(cmd + ": " + opt + " expects numbers, got '" + tok + "'");
    }
  }
  if (count && v.size() != count) usage(cmd + ": " + opt + " expects " + std::to_string(count) + " numbers");
  return v;
}

// Whole numbers within ±10⁹ (a cast of anything larger to int is undefined).
std::vector<int> integers(const Args& args, const std::string& opt, size_t count, const std::string& cmd) {
  std::vector<int> out;
  for (double x : numbers(args, opt, count, cmd)) {
    if (!(std::abs(x) <= 1e9) || x != std::floor(x))
      usage(cmd + ": " + opt + " expects whole numbers (at most 10^9 in size), got " + fmt(x));
    out.push_back(static_cast<int>(x));
  }
  return out;
}

int cmdCurve(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli curve project.wmd -o out.wmd [--name N] [--angles \"DEG ...\"]\n"
           "         (--plane \"OX OY OZ NX NY NZ\" [--near \"X Y Z\"]\n"
           "          | --geodesic \"SX SY SZ DX DY DZ LENGTH\"\n"
           "          | --polyline \"X Y Z X Y Z ...\" [--closed])\n\n"
           "Draws a curve on the guide (paper 4.1): a plane section (the component nearest\n"
           "--near, default the plane's origin), a geodesic, or picked points projected onto\n"
           "the guide. --angles gives diagonal data for the zig-zag tool (one angle per\n"
           "segment, or one for all).\n";
    return 0;
  }
  const Args args = parse(a, "curve", {"-o", "--output", "--name", "--plane", "--near", "--geodesic", "--polyline", "--angles"},
                          {"--closed"});
  if (args.positional.size() != 1) usage("curve: expects one project file");
  const std::string outPath = args.get("-o", args.get("--output"));
  if (outPath.empty()) usage("curve: missing -o out.wmd");
  Document doc;
  openProject(doc, QString::fromStdString(args.positional[0]));
  CurveRequest req;
  const int given = args.has("--plane") + args.has("--geodesic") + args.has("--polyline");
  if (given != 1) usage("curve: give exactly one of --plane, --geodesic or --polyline");
  if (args.has("--plane")) {
    const auto v = numbers(args, "--plane", 6, "curve");
    req.kind = CurveRequest::Kind::PlaneSection;
    req.origin = Vec3(v[0], v[1], v[2]);
    req.normal = Vec3(v[3], v[4], v[5]);
    req.near = req.origin;
    if (args.has("--near")) {
      const auto n = numbers(args, "--near", 3, "curve");
      req.near = Vec3(n[0], n[1], n[2]);
    }
  } else if (args.has("--geodesic")) {
    const auto v = numbers(args, "--geodesic", 7, "curve");
    req.kind = CurveRequest::Kind::Geodesic;
    req.origin = Vec3(v[0], v[1], v[2]);
    req.direction = Vec3(v[3], v[4], v[5]);
    req.length = v[6];
  } else {
    const auto v = numbers(args, "--polyline", 0, "curve");
    if (v.size() < 6 || v.size() % 3) usage("curve: --polyline expects at least two points (x y z each)");
    req.kind = CurveRequest::Kind::Polyline;
    for (size_t k = 0; k < v.size(); k += 3) req.points.emplace_back(v[k], v[k + 1], v[k + 2]);
    req.closed = args.has("--closed");
  }
  if (args.has("--angles"))
    for (double d : numbers(args, "--angles", 0, "curve")) req.angles.push_back(d * kPi / 180);
  const auto ctx = guideContext(doc.state().guide);
  GuideCurve c = buildCurve(*ctx->queries, req, doc.settings().edgeLength);
  const std::string name = args.get("--name", "curve " + std::to_string(doc.curves().size() + 1));
  out << "curve '" << name << "' (" << curveKindName(c.kind) << "): " << c.points.size() << " points, length "
      << fmt(c.length()) << (c.closed ? ", closed" : "") << "\n";
  addCurve(doc, std::move(c), name);
  saveDocument(doc, QString::fromStdString(outPath));
  out << "wrote " << outPath << "\n";
  return 0;
}

// ---------------------------------------------------------------- integrate
int cmdIntegrate(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli integrate project.wmd -o out.wmd\n"
           "         (--cauchy A B | --zigzag C | --translation A B)   curve indices, from 0\n"
           "         [--edge-length L] [--angle DEG] [--no-shear-limit] [--max-extent N] [--name N]\n\n"
           "Phase I integration (paper 3.3): an interpolating net from two crossing curves\n"
           "(Cauchy) or a diagonal curve with angles (zig-zag; a closed loop gives a\n"
           "cylinder), or planar rhombi (translation surface). Prints the cells made and\n"
           "why each front stopped.\n";
    return 0;
  }
  const Args args = parse(a, "integrate",
                          {"-o", "--output", "--cauchy", "--zigzag", "--translation", "--edge-length", "--angle",
                           "--max-extent", "--name"},
                          {"--no-shear-limit"});
  if (args.positional.empty()) usage("integrate: expects a project file");
  const std::string outPath = args.get("-o", args.get("--output"));
  if (outPath.empty()) usage("integrate: missing -o out.wmd");
  Document doc;
  openProject(doc, QString::fromStdString(args.positional[0]));
  IntegrationRequest req;
  req.options = integrationOptionsFrom(doc.settings());
  auto index = [&](const std::string& s) {
    try {
      size_t used = 0;
      const int v = std::stoi(s, &used);
      if (used != s.size()) throw std::invalid_argument(s);
      return v;
    } catch (const std::exception&) {
      usage("integrate: curve index expected, got '" + s + "'");
    }
  };
  // --cauchy and --translation take two indices: the second arrives as a positional.
  const int methods = args.has("--cauchy") + args.has("--zigzag") + args.has("--translation");
  if (methods != 1) usage("integrate: give exactly one of --cauchy A B, --zigzag C, --translation A B");
  if (args.has("--zigzag")) {
    req.method = IntegrationMethod::ZigZag;
    req.curveA = index(args.get("--zigzag"));
  } else {
    req.method = args.has("--cauchy") ? IntegrationMethod::Cauchy : IntegrationMethod::Translation;
    if (args.positional.size() != 2) usage("integrate: --cauchy and --translation take two curve indices");
    req.curveA = index(args.get(args.has("--cauchy") ? "--cauchy" : "--translation"));
    req.curveB = index(args.positional[1]);
  }
  if (args.has("--edge-length")) req.options.edgeLength = numbers(args, "--edge-length", 1, "integrate")[0];
  if (args.has("--angle")) req.options.angle = numbers(args, "--angle", 1, "integrate")[0] * kPi / 180;
  if (args.has("--max-extent")) req.options.maxExtent = integers(args, "--max-extent", 1, "integrate")[0];
  if (args.has("--no-shear-limit")) req.options.respectShearLimit = false;
  const auto ctx = req.method == IntegrationMethod::Translation ? nullptr : guideContext(doc.state().guide);
  const IntegrationResult res = runIntegration(doc.state(), ctx.get(), req);
  const std::string name = args.get("--name", "net " + std::to_string(doc.nets().size() + 1));
  out << res.summary() << "\n";
  for (const auto& n : res.notes) out << "note: " << n << "\n";
  addIntegratedNet(doc, res, name);
  saveDocument(doc, QString::fromStdString(outPath));
  out << "wrote " << outPath << " (net '" << name << "')\n";
  return 0;
}

// ---------------------------------------------------------------- optimize
// The registry with its plugins; problems with plugins are reported once.
const SolverRegistry& solverRegistry(std::ostream& err) {
  static bool reported = false;
  const SolverRegistry& r = SolverRegistry::global();
  if (!reported)
    for (const std::string& p : r.pluginProblems()) err << "wiremesh-cli: warning: " << p << "\n";
  reported = true;
  return r;
}

// "key=value,key=value" into backend options.
void parseBackendOptions(const std::string& text, const std::string& cmd, SolverOptions* o) {
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) usage(cmd + ": --set expects KEY=VALUE[,KEY=VALUE...], got '" + item + "'");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v)) usage(cmd + ": --set " + key + ": '" + value + "' is not a number");
    o->backendOptions[key] = v;
  }
}

// ---------------------------------------------------------------- backends
int cmdBackends(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli backends [--json]\n\n"
           "Lists the solver backends (built in and loaded from plugins), their versions,\n"
           "capabilities and options, and every plugin that did not load, with the reason.\n"
           "Plugins are looked for in $WIREMESH_PLUGIN_PATH (colon-separated) if set, else\n"
           "in <bin>/../lib/wiremesh/plugins.\n";
    return 0;
  }
  const Args args = parse(a, "backends", {}, {"--json"});
  const SolverRegistry& r = solverRegistry(err);
  QJsonArray list;
  for (const std::string& name : r.names()) {
    const auto b = r.get(name);
    const BackendCapabilities c = b->capabilities();
    QJsonObject o{{"name", QString::fromStdString(name)},
                  {"title", QString::fromStdString(b->title())},
                  {"version", QString::fromStdString(b->version())},
                  {"hardPins", c.hardPins},
                  {"shearLimit", c.shearLimitIsInequality ? "inequality" : "penalty"},
                  {"edgeLength", c.edgeLengthIsConstraint ? "constraint" : "penalty"},
                  {"multiThreaded", c.multiThreaded},
                  {"timeLimit", c.timeLimit}};
    QJsonArray opts;
    for (const BackendOption& bo : c.options)
      opts.append(QJsonObject{{"key", QString::fromStdString(bo.key)},
                              {"label", QString::fromStdString(bo.label)},
                              {"default", bo.defaultValue},
                              {"help", QString::fromStdString(bo.help)}});
    o["options"] = opts;
    list.append(o);
  }
  QJsonArray plugins;
  for (const PluginReport& p : r.pluginReports())
    plugins.append(QJsonObject{{"file", QString::fromStdString(p.file)},
                               {"loaded", p.loaded},
                               {"backend", QString::fromStdString(p.backend)},
                               {"reason", QString::fromStdString(p.reason)}});
  // How the solvers' threads run here (solvers/openmp_wait_policy.h).
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  const QJsonObject threading{{"cores", effectiveThreads(0)}, {"waitPolicy", policy ? policy : "default"}};
  if (args.has("--json")) {
    out << QJsonDocument(QJsonObject{{"backends", list}, {"plugins", plugins}, {"threading", threading}}).toJson().toStdString();
    return 0;
  }
  out << "threads: " << threading["cores"].toInt() << " cores, OpenMP wait policy "
      << threading["waitPolicy"].toString().toStdString() << "\n";
  for (const auto& v : list) {
    const QJsonObject o = v.toObject();
    out << o["name"].toString().toStdString() << "  " << o["title"].toString().toStdString() << ", version "
        << o["version"].toString().toStdString() << "\n    edge length as " << o["edgeLength"].toString().toStdString()
        << ", shear limit as " << o["shearLimit"].toString().toStdString() << (o["hardPins"].toBool() ? ", hard pins" : "")
        << (o["multiThreaded"].toBool() ? ", multi-threaded" : "") << "\n";
    for (const auto& ov : o["options"].toArray()) {
      const QJsonObject op = ov.toObject();
      out << "    --set " << op["key"].toString().toStdString() << "=" << fmt(op["default"].toDouble()) << "  "
          << op["label"].toString().toStdString() << ": " << op["help"].toString().toStdString() << "\n";
    }
  }
  for (const PluginReport& p : r.pluginReports())
    out << (p.loaded ? "plugin loaded: " : "plugin not loaded: ") << p.file
        << (p.loaded ? " (" + p.backend + ")" : ": " + p.reason) << "\n";
  return 0;
}

// ---------------------------------------------------------------- optimize
int cmdOptimize(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli optimize project.wmd -o out.wmd [--net K] [--backend NAME] [--iterations N]\n"
           "         [--wfair W] [--shear-limit DEG] [--tolerance E] [--shear-tolerance DEG]\n"
           "         [--time-limit S] [--penalty MU]\n"
           "         [--no-anderson] [--set KEY=VALUE,...] [--threads T] [--log convergence.csv]\n"
           "         [--accept-infeasible] [--no-polish] [--clearance C]\n\n"
           "Global optimization (paper 4.2.4), by default with the built-in ADMM solver and\n"
           "Anderson acceleration (--backend ceres: the Ceres reference; wiremesh-cli backends\n"
           "lists what is there). Keeps edges at length l and shear within the limit while\n"
           "pulling the net to the guide (painted weights W) and keeping wires fair. Stops when\n"
           "the edge error is below E (default 1e-3) and the shear violation below DEG (default\n"
           "0.1 degrees; both also decide what counts as feasible and what the polish aims at),\n"
           "after N iterations, or after S seconds. --log writes one CSV row per iteration.\n"
           "--penalty sets the ADMM penalty mu (default 10 x the closeness + fairness weights;\n"
           "larger meets the constraints in fewer iterations and approaches the guide more\n"
           "slowly). --set passes backend options by key (see wiremesh-cli backends).\n"
           "It stops early only when converged: feasible and the objective no longer\n"
           "decreasing (docs/solvers.md). A result outside the tolerances is still written,\n"
           "but the command says what failed by how much and exits with code 10 unless\n"
           "--accept-infeasible is given. A result a few percent outside them is first\n"
           "polished onto the constraints by Gauss-Newton projection (--no-polish: not).\n"
           "ADMM keeps the wires of cells that share no vertex C x l apart (default 0.1;\n"
           "0: off), so a start free of self-intersections ends free of them; the ones\n"
           "the start had are left to the design (analyze lists them).\n"
           "--iterations 0 measures the start.\n";
    return 0;
  }
  const Args args = parse(a, "optimize",
                          {"-o", "--output", "--net", "--iterations", "--wfair", "--shear-limit", "--tolerance", "--threads",
                           "--log", "--penalty", "--backend", "--time-limit", "--set", "--clearance", "--shear-tolerance"},
                          {"--no-anderson", "--accept-infeasible", "--no-polish"});
  if (args.positional.size() != 1) usage("optimize: expects one project file");
  const std::string outPath = args.get("-o", args.get("--output"));
  if (outPath.empty()) usage("optimize: missing -o out.wmd");
  Document doc;
  openProject(doc, QString::fromStdString(args.positional[0]));
  OptimizeRequest req = optimizeRequestFrom(doc.settings());
  if (args.has("--net")) req.net = integers(args, "--net", 1, "optimize")[0];
  if (args.has("--iterations")) req.solver.maxIterations = integers(args, "--iterations", 1, "optimize")[0];
  if (args.has("--wfair")) req.problem.fairnessWeight = numbers(args, "--wfair", 1, "optimize")[0];
  if (args.has("--shear-limit")) req.problem.shearLimit = numbers(args, "--shear-limit", 1, "optimize")[0] * kPi / 180;
  if (args.has("--tolerance")) req.solver.edgeTolerance = numbers(args, "--tolerance", 1, "optimize")[0];
  if (args.has("--shear-tolerance")) req.solver.shearToleranceDeg = numbers(args, "--shear-tolerance", 1, "optimize")[0];
  if (args.has("--threads")) req.solver.threads = integers(args, "--threads", 1, "optimize")[0];
  if (args.has("--penalty")) req.solver.backendOptions["penalty"] = numbers(args, "--penalty", 1, "optimize")[0];
  if (args.has("--no-anderson")) req.solver.backendOptions["anderson"] = 0;
  if (args.has("--no-polish")) req.solver.polish = false;
  if (args.has("--clearance")) req.solver.backendOptions["clearance"] = numbers(args, "--clearance", 1, "optimize")[0];
  if (args.has("--time-limit")) req.solver.timeLimitSeconds = numbers(args, "--time-limit", 1, "optimize")[0];
  if (args.has("--set")) parseBackendOptions(args.get("--set"), "optimize", &req.solver);
  req.backend = args.get("--backend", "admm");
  const SolverRegistry& registry = solverRegistry(err);
  for (const std::string& o : optionsNotHonoured(*registry.get(req.backend), req.solver))
    err << "wiremesh-cli: note: the " << req.backend << " backend does not use '" << o << "'\n";
  const bool terminal = isatty(fileno(stdout));
  const int total = std::max(1, req.solver.maxIterations);
  const OptimizeOutcome res = runOptimization(doc.state(), req, [&](const SolverMetrics& m, const std::vector<Vec3>&) {
    if (terminal && (m.iteration % 5 == 0 || m.iteration == total)) {
      const int width = 30, filled = width * m.iteration / total;
      out << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << m.iteration << "/" << total
          << "  edge " << fmt(100 * m.maxEdgeError, 3) << "%  shear +" << fmt(m.maxShearViolationDeg, 3) << "°" << std::flush;
    }
    return true;
  }, &registry);
  if (terminal) out << "\n";
  if (args.has("--log")) {
    std::ostringstream csv;
    csv << "iteration,seconds,max_edge_error,mean_edge_error,max_shear_violation_deg,mean_deviation,max_deviation,"
           "exact_deviation,fairness,closeness,primal_residual,dual_residual\n";
    csv.precision(10);
    for (const SolverMetrics& m : res.result.history)
      csv << m.iteration << "," << m.seconds << "," << m.maxEdgeError << "," << m.meanEdgeError << ","
          << m.maxShearViolationDeg << "," << m.meanDeviation << "," << m.maxDeviation << "," << (m.exactDeviation ? 1 : 0)
          << "," << m.fairness << "," << m.closeness << "," << m.primalResidual << "," << m.dualResidual << "\n";
    const std::string text = csv.str();
    QSaveFile f(QString::fromStdString(args.get("--log")));
    if (!f.open(QIODevice::WriteOnly) || f.write(text.data(), static_cast<qint64>(text.size())) < 0 || !f.commit())
      throw WireMeshError(ErrorKind::Io, args.get("--log") + ": cannot be written");
  }
  const size_t crossingsBefore = findSelfIntersections(doc.nets()[req.net].net).size();
  const size_t crossingsAfter = findSelfIntersections(res.net).size();
  applyOptimization(doc, req.net, res);
  saveDocument(doc, QString::fromStdString(outPath));
  const SolverMetrics& m = res.result.history.back();
  out << "optimized net " << req.net << " (" << req.backend << "): " << res.result.iterations << " iterations in " << fmt(res.result.solveSeconds, 3)
      << " s (" << res.result.stopReason << "); max edge error " << fmt(100 * m.maxEdgeError, 3) << "%, shear violation "
      << fmt(m.maxShearViolationDeg, 3) << "°, deviation mean " << fmt(m.meanDeviation, 4) << " max "
      << fmt(m.maxDeviation, 4) << ", objective " << fmt(m.objective(), 6) << "; " << crossingsAfter << " self-intersections (" << crossingsBefore << " at the start); wrote "
      << outPath << "\n";
  if (!res.result.details.empty()) {
    out << "  " << req.backend << ":";
    for (size_t k = 0; k < res.result.details.size(); ++k)
      out << (k ? "," : "") << " " << res.result.details[k].first << " " << fmt(res.result.details[k].second, 4);
    out << "\n";
  }
  // A backend that keeps wires apart says how many crossings are its own:
  // outside the sheets that overlapped at the start, which slide over each
  // other and so cross in other cell pairs than before.
  double own = -1;
  for (const auto& [key, value] : res.result.details)
    if (key == kNewCrossingsDetail) own = value;
  if (own > 0 || (own < 0 && crossingsAfter > crossingsBefore))
    err << "wiremesh-cli: warning: the optimized net passes through itself in "
        << (own > 0 ? static_cast<size_t>(own) : crossingsAfter - crossingsBefore)
        << " more cell pairs than the start (wiremesh-cli analyze lists where)\n";
  else if (own == 0 && crossingsAfter > crossingsBefore)
    out << "  " << crossingsAfter - crossingsBefore << " more crossing cell pairs than the start, all between sheets that "
        << "overlapped at the start (cut the overlap to remove them)\n";
  if (!res.feasible()) {
    err << "wiremesh-cli: " << (args.has("--accept-infeasible") ? "warning" : "error") << ": the result is infeasible: "
        << res.infeasibility() << " (after " << res.result.iterations << " iterations, " << res.result.stopReason << ")\n";
    if (!args.has("--accept-infeasible")) return static_cast<int>(ErrorKind::Infeasible);
  }
  return 0;
}

// ---------------------------------------------------------------- analyze
QJsonObject totalsJson(const CurvatureTotals& t) {
  return {{"total", t.total}, {"positive", t.positive}, {"negative", t.negative}, {"absolute", t.absolute}};
}

std::string radDeg(double rad) { return fmt(rad, 5) + " rad (" + fmt(rad * 180 / kPi, 4) + "°)"; }

int cmdAnalyze(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli analyze project.wmd [--net K] [--rect \"I0 J0 I1 J1\"] [--scan \"I J\"]\n"
           "         [--box \"X0 Y0 Z0 X1 Y1 Z1\"] [--json]\n\n"
           "Realizability analysis (paper 3.1, 5). The curvature budget: the guide's total\n"
           "Gaussian curvature (sum of angle defects; positive, negative, absolute) over the whole\n"
           "guide and under the net, the net's own K (sum of its vertex angle defects, as Table 1\n"
           "reports), against 2*pi (Hazzidakis) and 4*gamma_max (within the shear limit).\n"
           "--rect checks Hazzidakis' formula on the cells I0 <= i < I1, J0 <= j < J1: the corner\n"
           "angles, 2*pi - sum(alpha), the net's curvature and the exact discrete identity's skew\n"
           "term and residual, the guide's curvature under it, and the verdict in words. Without\n"
           "--rect the net's whole parameter rectangle is checked when all its cells are live.\n"
           "--scan finds the largest rectangle around cell (I, J) within the shear budget;\n"
           "--box adds the guide's totals over the vertices inside a box.\n";
    return 0;
  }
  const Args args = parse(a, "analyze", {"--net", "--rect", "--scan", "--box"}, {"--json"});
  if (args.positional.size() != 1) usage("analyze: expects one project file");
  const DocumentState s = loadProject(QString::fromStdString(args.positional[0]));
  if (!s.guide) usage("analyze: " + args.positional[0] + " has no guide surface");
  const int netIndex = args.has("--net") ? integers(args, "--net", 1, "analyze")[0] : 0;
  const ChebyshevNet* net = nullptr;
  if (!s.nets.empty()) {
    if (netIndex < 0 || netIndex >= static_cast<int>(s.nets.size()))
      usage("analyze: there is no net " + std::to_string(netIndex) + " (the design has " + std::to_string(s.nets.size()) + ")");
    net = &s.nets[netIndex].net;
  } else if (args.has("--rect") || args.has("--scan")) {
    usage("analyze: the design has no net for --rect or --scan");
  }
  const double gammaMax = s.settings.shearLimit;
  std::vector<char> region;  // --box: the guide vertices inside it
  if (args.has("--box")) {
    const auto v = numbers(args, "--box", 6, "analyze");
    BoundingBox box;
    box.extend(Vec3(v[0], v[1], v[2]));
    box.extend(Vec3(v[3], v[4], v[5]));
    region.resize(s.guide->vertexCount());
    for (int k = 0; k < s.guide->vertexCount(); ++k) {
      const Vec3 p = s.guide->position(k);
      region[k] = (p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all();
    }
  }
  const CurvatureBudget b = curvatureBudget(*s.guide, net, gammaMax, region);
  QJsonObject result{{"project", QString::fromStdString(args.positional[0])}, {"shearLimitDeg", gammaMax * 180 / kPi}};
  QJsonObject budget{{"guide", totalsJson(b.guide)},
                     {"hazzidakisBudget", b.hazzidakisBudget},
                     {"shearBudget", b.shearBudget},
                     {"fractionOfHazzidakis", b.fractionOfHazzidakis},
                     {"fractionOfShearBudget", b.fractionOfShearBudget}};
  if (b.covered) budget["underTheNet"] = totalsJson(*b.covered);
  if (b.region) budget["region"] = totalsJson(*b.region);
  if (b.net)
    budget["net"] = QJsonObject{{"total", b.net->total},
                                {"positive", b.net->positive},
                                {"negative", b.net->negative},
                                {"interiorVertices", b.net->interiorVertices},
                                {"cellDeficit", b.net->cellDeficit}};
  result["curvatureBudget"] = budget;
  std::optional<HazzidakisCheck> h;
  std::string hazzidakisNote;
  if (net) {
    ParamRect r;
    if (args.has("--rect")) {
      const auto v = integers(args, "--rect", 4, "analyze");
      r = {v[0], v[1], v[2], v[3]};
      h = checkHazzidakis(*net, r, gammaMax, s.guide.get());
    } else if (const auto bounds = liveCellBounds(*net)) {
      r = *bounds;
      try {
        h = checkHazzidakis(*net, r, gammaMax, s.guide.get());
      } catch (const WireMeshError& e) {
        hazzidakisNote = std::string("the net's parameter rectangle is not complete (") + e.what() + "); give --rect";
      }
    }
  }
  if (h) {
    QJsonArray corners;
    for (double c : h->cornerAngles) corners.append(c * 180 / kPi);
    QJsonObject o{{"rect", QJsonArray{h->rect.i0, h->rect.j0, h->rect.i1, h->rect.j1}},
                  {"cornerAnglesDeg", corners},
                  {"hazzidakis", h->hazzidakis},
                  {"netCurvature", h->netCurvature},
                  {"skewTerm", h->skewTerm},
                  {"identityResidual", h->identityResidual},
                  {"realizable", h->realizable},
                  {"realizableWithinShearLimit", h->realizableWithinShearLimit},
                  {"verdict", QString::fromStdString(h->verdict)}};
    if (h->guideCurvatureDual) {
      o["guideCurvatureDual"] = *h->guideCurvatureDual;
      o["guideCurvatureCells"] = *h->guideCurvatureCells;
      o["guideResidual"] = h->guideResidual;
    }
    result["hazzidakis"] = o;
  } else if (!hazzidakisNote.empty()) {
    result["hazzidakisNote"] = QString::fromStdString(hazzidakisNote);
  }
  std::optional<NetDistributions> dist;
  std::optional<Table1Row> row;
  if (net) {
    const auto ctx = guideContext(s.guide);
    dist = netDistributions(*net, gammaMax, &ctx->queries->bvh());
    row = table1Row(*net, gammaMax);
    auto histogramJson = [](const Histogram& h) {
      QJsonArray counts, pct;
      for (int c : h.counts) counts.append(c);
      for (double p : h.percentiles) pct.append(p);
      return QJsonObject{{"lo", h.lo}, {"hi", h.hi}, {"counts", counts}, {"total", h.total}, {"mean", h.mean},
                         {"min", h.min}, {"max", h.max}, {"percentiles50_90_95_99", pct}};
    };
    result["distributions"] = QJsonObject{{"shearDeg", histogramJson(dist->shear)},
                                          {"deviation", histogramJson(dist->deviationHistogram)},
                                          {"maxEdgeError", dist->maxEdgeError},
                                          {"meanEdgeError", dist->meanEdgeError},
                                          {"cornersOverLimit", dist->cornersOverLimit},
                                          {"corners", dist->corners},
                                          {"maxShearViolationDeg", dist->maxShearViolationDeg}};
    result["parametricOverlapCells"] = static_cast<int>(overlappingCells(*net).size());
    // §4.2.4 Fig. 15: where the net passes through itself, by cell pair and place.
    const auto crossings = findSelfIntersections(*net);
    QJsonArray crossingList;
    for (const auto& pr : crossings) {
      const Vec3 at = crossingLocation(*net, pr);
      const NetCell &ca = net->cell(pr.first), &cb = net->cell(pr.second);
      crossingList.append(QJsonObject{{"cells", QJsonArray{pr.first, pr.second}},
                                      {"ij", QJsonArray{QJsonArray{ca.i, ca.j}, QJsonArray{cb.i, cb.j}}},
                                      {"at", QJsonArray{at.x(), at.y(), at.z()}}});
    }
    result["selfIntersections"] = QJsonObject{{"pairs", static_cast<int>(crossings.size())},
                                              {"cells", static_cast<int>(selfIntersectingCells(crossings).size())},
                                              {"list", crossingList}};
    result["table1"] = QJsonObject{{"vertices", row->vertices},   {"K", row->curvature},
                                   {"shearLimitDeg", row->shearLimitDeg}, {"edgeLength", row->edgeLength},
                                   {"cells", row->cells},          {"sheetWidth", row->sheetWidth},
                                   {"sheetHeight", row->sheetHeight}};
  }
  std::optional<ParamRect> scanned;
  if (args.has("--scan")) {
    const auto v = integers(args, "--scan", 2, "analyze");
    scanned = largestRealizableRectangle(*net, v[0], v[1], gammaMax);
    result["scan"] = scanned ? QJsonValue(QJsonArray{scanned->i0, scanned->j0, scanned->i1, scanned->j1}) : QJsonValue();
  }
  if (args.has("--json")) {
    out << QJsonDocument(result).toJson(QJsonDocument::Indented).toStdString();
    return 0;
  }
  out << "curvature budget (γmax = " << fmt(gammaMax * 180 / kPi, 4) << "°)\n"
      << "  guide:            K = " << radDeg(b.guide.total) << "; positive " << fmt(b.guide.positive, 5) << ", negative "
      << fmt(b.guide.negative, 5) << ", absolute " << fmt(b.guide.absolute, 5) << "\n";
  if (b.covered)
    out << "  under the net:    K = " << radDeg(b.covered->total) << "; positive " << fmt(b.covered->positive, 5)
        << ", negative " << fmt(b.covered->negative, 5) << ", absolute " << fmt(b.covered->absolute, 5) << "\n";
  if (b.region)
    out << "  in the box:       K = " << radDeg(b.region->total) << "; positive " << fmt(b.region->positive, 5) << ", negative "
        << fmt(b.region->negative, 5) << ", absolute " << fmt(b.region->absolute, 5) << "\n";
  if (b.net)
    out << "  the net's own K:  " << radDeg(b.net->total) << " (vertex angle defects, " << b.net->interiorVertices
        << " interior vertices); the cells' angle deficit " << fmt(b.net->cellDeficit, 5) << " (curvature held in skew cells)\n";
  out << "  budgets:          2π (Hazzidakis) " << fmt(100 * b.fractionOfHazzidakis, 3) << "% used; 4γmax = "
      << radDeg(b.shearBudget) << ", " << fmt(100 * b.fractionOfShearBudget, 3) << "% used\n";
  if (h) {
    out << "Hazzidakis check, cells [" << h->rect.i0 << ", " << h->rect.i1 << ") × [" << h->rect.j0 << ", " << h->rect.j1
        << ")\n  corner angles:    " << fmt(h->cornerAngles[0] * 180 / kPi, 5) << "°, " << fmt(h->cornerAngles[1] * 180 / kPi, 5)
        << "°, " << fmt(h->cornerAngles[2] * 180 / kPi, 5) << "°, " << fmt(h->cornerAngles[3] * 180 / kPi, 5) << "°\n"
        << "  2π − Σα:          " << radDeg(h->hazzidakis) << "\n"
        << "  net Σ K_v:        " << radDeg(h->netCurvature) << " = 2π − Σα + skew term " << fmt(h->skewTerm, 4)
        << " (identity residual " << fmt(h->identityResidual, 2) << ")\n";
    if (h->guideCurvatureDual)
      out << "  guide under it:   " << radDeg(*h->guideCurvatureDual) << " (dual rectangle; all its cells: "
          << fmt(*h->guideCurvatureCells, 5) << "), residual against 2π − Σα " << fmt(h->guideResidual, 3) << "\n";
    out << "  verdict:          " << h->verdict << "\n";
  } else if (!hazzidakisNote.empty()) {
    out << "Hazzidakis check: " << hazzidakisNote << "\n";
  }
  if (dist) {
    auto line = [&](const char* what, const Histogram& hh, const char* unit) {
      out << "  " << what << "mean " << fmt(hh.mean, 4) << unit << ", median " << fmt(hh.percentiles[0], 4) << unit << ", 95% "
          << fmt(hh.percentiles[2], 4) << unit << ", 99% " << fmt(hh.percentiles[3], 4) << unit << ", max " << fmt(hh.max, 4)
          << unit << " (" << hh.total << " vertices)\n";
    };
    out << "distributions\n";
    line("shear |γ|:        ", dist->shear, "°");
    line("deviation:        ", dist->deviationHistogram, "");
    out << "  constraints:      max edge error " << fmt(100 * dist->maxEdgeError, 3) << "% (mean " << fmt(100 * dist->meanEdgeError, 3)
        << "%), " << dist->cornersOverLimit << " of " << dist->corners << " corners beyond γmax (by up to "
        << fmt(dist->maxShearViolationDeg, 3) << "°)\n";
    out << "overlaps:           " << result["parametricOverlapCells"].toInt()
        << " live cells share their (i, j) with another (parametric overlap; cut either side)\n";
    const QJsonObject si = result["selfIntersections"].toObject();
    const QJsonArray siList = si["list"].toArray();
    out << "self-intersections: " << si["pairs"].toInt() << " crossing cell pairs (" << si["cells"].toInt() << " cells)";
    constexpr int kListed = 10;
    for (qsizetype k = 0; k < std::min<qsizetype>(siList.size(), kListed); ++k) {
      const QJsonObject c = siList[k].toObject();
      const QJsonArray ij = c["ij"].toArray(), at = c["at"].toArray();
      out << (k == 0 ? "; " : ", ") << "(" << ij[0].toArray()[0].toInt() << ", " << ij[0].toArray()[1].toInt() << ")×("
          << ij[1].toArray()[0].toInt() << ", " << ij[1].toArray()[1].toInt() << ") at (" << fmt(at[0].toDouble(), 4) << " "
          << fmt(at[1].toDouble(), 4) << " " << fmt(at[2].toDouble(), 4) << ")";
    }
    if (siList.size() > kListed) out << ", … (--json lists all)";
    out << "\n";
    out << "Table 1:            N = " << row->vertices << ", K = " << fmt(row->curvature, 4) << ", γmax = " << fmt(row->shearLimitDeg, 3)
        << "°, ℓ = " << fmt(row->edgeLength, 4) << ", " << row->cells << " cells, sheet " << fmt(row->sheetWidth, 5) << " × "
        << fmt(row->sheetHeight, 5) << "\n";
  }
  if (args.has("--scan"))
    out << "largest rectangle within the shear budget: "
        << (scanned ? "[" + std::to_string(scanned->i0) + ", " + std::to_string(scanned->i1) + ") × [" +
                          std::to_string(scanned->j0) + ", " + std::to_string(scanned->j1) + ")"
                    : std::string("none (the cell is missing or already over budget)"))
        << "\n";
  return 0;
}

// ---------------------------------------------------------------- report
int cmdReport(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli report project.wmd -o DIR [--net K] [--rect \"I0 J0 I1 J1\"]\n\n"
           "Writes the realizability report into DIR with no display needed: the plots\n"
           "(curvature budget, shear and deviation histograms) as PNG and SVG and all of them\n"
           "in report.pdf, a self-contained report.html, and the data as CSV and analysis.json.\n"
           "The Hazzidakis check covers --rect, or the net's whole parameter rectangle.\n";
    return 0;
  }
  const Args args = parse(a, "report", {"-o", "--output", "--net", "--rect"}, {});
  if (args.positional.size() != 1) usage("report: expects one project file");
  const std::string dir = args.get("-o", args.get("--output"));
  if (dir.empty()) usage("report: missing -o DIR");
  const QString path = QString::fromStdString(args.positional[0]);
  const DocumentState s = loadProject(path);
  const int net = args.has("--net") ? integers(args, "--net", 1, "report")[0] : 0;
  if (!s.nets.empty() && (net < 0 || net >= static_cast<int>(s.nets.size())))
    usage("report: there is no net " + std::to_string(net) + " (the design has " + std::to_string(s.nets.size()) + ")");
  std::optional<ParamRect> rect;
  if (args.has("--rect")) {
    const auto v = integers(args, "--rect", 4, "report");
    rect = ParamRect{v[0], v[1], v[2], v[3]};
  } else if (!s.nets.empty()) {
    rect = liveCellBounds(s.nets[net].net);
  }
  const AnalysisResult result = analyzeDesign(s, s.nets.empty() ? -1 : net, rect);
#ifdef WM_HAVE_PLOTS
  const QStringList files = ui::writeAnalysisReport(
      result, {QFileInfo(path).fileName(), s.nets.empty() ? QString() : QString::fromStdString(s.nets[net].name)},
      QString::fromStdString(dir));
  out << "wrote " << files.size() << " files to " << dir << " (open " << dir << "/report.html)\n";
  if (!result.hazzidakisError.empty()) out << "note: Hazzidakis check: " << result.hazzidakisError << "\n";
  return 0;
#else
  (void)result;
  usage("report: this build has no plots (WM_BUILD_GUI=OFF)");
#endif
}

// ---------------------------------------------------------------- export
int cmdExport(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli export project.wmd -o pattern.svg|pattern.pdf [--net K] [--shear]\n\n"
           "Writes the flattened net (the wire mesh before it is sheared onto the guide: a square\n"
           "grid of pitch l) at true scale, 1 model unit = 1 mm: the sheet's outline and size,\n"
           "the live cells, cut cells dashed, and the wires, ready to cut. Cells in a parametric\n"
           "overlap are crossed in red and counted. --shear shades each live cell by its mean\n"
           "shear against the design's gamma_max (blue none, yellow at the limit, red beyond).\n";
    return 0;
  }
  const Args args = parse(a, "export", {"-o", "--output", "--net"}, {"--shear"});
  if (args.positional.size() != 1) usage("export: expects one project file");
  const std::string outPath = args.get("-o", args.get("--output"));
  if (outPath.empty()) usage("export: missing -o pattern.svg|pattern.pdf");
  const DocumentState s = loadProject(QString::fromStdString(args.positional[0]));
  const int net = args.has("--net") ? integers(args, "--net", 1, "export")[0] : 0;
  if (net < 0 || net >= static_cast<int>(s.nets.size()))
    usage("export: there is no net " + std::to_string(net) + " (the design has " + std::to_string(s.nets.size()) + ")");
#ifdef WM_HAVE_PLOTS
  ui::FlattenedNetOptions options;
  options.caption = QString::fromStdString(s.nets[net].name);
  if (args.has("--shear")) options.shadeShear = s.settings.shearLimit;
  const ui::FlattenedNetInfo info = ui::writeFlattenedNet(s.nets[net].net, QString::fromStdString(outPath), options);
  out << "wrote " << outPath << ": sheet " << fmt(info.sheetWidth, 6) << " × " << fmt(info.sheetHeight, 6) << " mm, "
      << info.liveCells << " live cells, " << info.cutCells << " cut, " << info.wires << " wires\n";
  if (info.overlappingCells > 0)
    out << "warning: " << info.overlappingCells
        << " cells overlap in the parameter domain (crossed in the pattern); cut one side away before cutting the sheet\n";
  return 0;
#else
  usage("export: this build has no drawing support (WM_BUILD_GUI=OFF)");
#endif
}

// ---------------------------------------------------------------- compare
int cmdCompare(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli compare project.wmd --report DIR [--solvers admm,ceres] [--net K]\n"
           "         [--iterations N] [--time-limit S] [--tolerance E] [--wfair W] [--shear-limit DEG]\n"
           "         [--threads T] [--set KEY=VALUE,...]\n\n"
           "Runs every chosen solver backend on the identical problem (same net, guide, distance\n"
           "grid, weights and start) and writes into DIR: summary.txt/.csv (final objective\n"
           "terms, max edge error, max shear violation, mean and max deviation, wall time,\n"
           "iterations, peak memory, time to edge error < 1% and shear violation < 1 degree),\n"
           "distances.csv (largest and mean vertex distance between the results), history.csv\n"
           "and comparison.json (every iteration), and convergence plots against iteration and\n"
           "wall time (convergence_by_*.png/.svg, log scale). No display is needed.\n";
    return 0;
  }
  const Args args = parse(a, "compare",
                          {"--report", "--solvers", "--net", "--iterations", "--time-limit", "--tolerance", "--wfair",
                           "--shear-limit", "--threads", "--set"},
                          {});
  if (args.positional.size() != 1) usage("compare: expects one project file");
  const std::string dir = args.get("--report");
  if (dir.empty()) usage("compare: missing --report DIR");
  Document doc;
  openProject(doc, QString::fromStdString(args.positional[0]));
  ComparisonRequest req;
  req.base = optimizeRequestFrom(doc.settings());
  std::stringstream names(args.get("--solvers", "admm,ceres"));
  for (std::string n; std::getline(names, n, ',');)
    if (!n.empty()) req.backends.push_back(n);
  if (args.has("--net")) req.base.net = integers(args, "--net", 1, "compare")[0];
  if (args.has("--iterations")) req.base.solver.maxIterations = integers(args, "--iterations", 1, "compare")[0];
  if (args.has("--time-limit")) req.base.solver.timeLimitSeconds = numbers(args, "--time-limit", 1, "compare")[0];
  if (args.has("--tolerance")) req.base.solver.edgeTolerance = numbers(args, "--tolerance", 1, "compare")[0];
  if (args.has("--wfair")) req.base.problem.fairnessWeight = numbers(args, "--wfair", 1, "compare")[0];
  if (args.has("--shear-limit")) req.base.problem.shearLimit = numbers(args, "--shear-limit", 1, "compare")[0] * kPi / 180;
  if (args.has("--threads")) req.base.solver.threads = integers(args, "--threads", 1, "compare")[0];
  if (args.has("--set")) parseBackendOptions(args.get("--set"), "compare", &req.base.solver);
  const bool terminal = isatty(fileno(stdout));
  const SolverComparison c = compareBackends(doc.state(), req, solverRegistry(err), [&](const std::string& b, const SolverMetrics& m) {
    if (terminal && m.iteration % 10 == 0)
      out << "\r" << b << ": iteration " << m.iteration << "  edge " << fmt(100 * m.maxEdgeError, 3) << "%    " << std::flush;
    return true;
  });
  if (terminal) out << "\r" << std::string(60, ' ') << "\r";
  const QString qdir = QString::fromStdString(dir);
  writeComparisonData(c, qdir);
  out << comparisonTable(c);
#ifdef WM_HAVE_PLOTS
  const QStringList plots = ui::writeComparisonPlots(c, qdir);
  out << "wrote " << dir << ": summary.txt, summary.csv, distances.csv, history.csv, comparison.json and " << plots.size()
      << " plots\n";
#else
  out << "wrote " << dir << ": summary.txt, summary.csv, distances.csv, history.csv, comparison.json (this build has no plots: WM_BUILD_GUI=OFF)\n";
#endif
  return 0;
}

// ---------------------------------------------------------------- run
int cmdRun(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli run recipe.json [--on design.wmd] [-o out.wmd]\n\n"
           "Replays a design recipe (see data/recipes/ and src/operations/recipe.h) through the document\n"
           "commands the GUI uses and saves the project (to -o, or to the recipe's \"output\").\n"
           "--on starts from a saved project, so the Phase II operations (cut, reflect, translate,\n"
           "subdivide, paint, optimize) apply to an existing design.\n";
    return 0;
  }
  const Args args = parse(a, "run", {"-o", "--output", "--on"}, {});
  if (args.positional.size() != 1) usage("run: expects one recipe file");
  Document doc;
  if (args.has("--on")) {
    openProject(doc, QString::fromStdString(args.get("--on")));
    out << "opened " << args.get("--on") << ": " << doc.nets().size() << " net(s), " << doc.curves().size() << " curve(s)\n";
  }
  const QString saved = runRecipeFile(doc, QString::fromStdString(args.positional[0]), out,
                                      QString::fromStdString(args.get("-o", args.get("--output"))));
  if (saved.isEmpty()) out << "(the recipe saved nothing: add an \"output\" or a \"save\" operation, or -o)\n";
  return 0;
}

void printHelp(std::ostream& out) {
  out << "usage: wiremesh-cli <command> [options]   (wiremesh-cli <command> --help for details)\n\n"
         "commands:\n"
         "  info     mesh or project statistics, total Gaussian curvature\n"
         "  new      create a project from a guide mesh or a built-in example\n"
         "  convert  convert a mesh between OBJ, OFF, PLY and STL\n"
         "  curve    draw a curve on the guide (plane section, geodesic, polyline)\n"
         "  integrate  Phase I integration: Cauchy, zig-zag or translation surface\n"
         "  optimize global optimization of a net (ADMM, Anderson-accelerated, or a plugin backend)\n"
         "  backends list the solver backends and plugins\n"
         "  compare  run several solver backends on one problem; report table, data and plots\n"
         "  analyze  realizability: curvature budget, Hazzidakis check, largest realizable rectangle\n"
         "  report   the realizability report: PNG/SVG/PDF plots, HTML, CSV and JSON\n"
         "  export   the flattened net at true scale as SVG or PDF, ready to cut\n"
         "  run      replay a design recipe (JSON) and save the project\n"
         "  operations  every design operation a recipe or apply runs, with its fields\n"
         "  apply    run one design operation on a project (the recipe's operations from the command line)\n"
         "  demo     headless demo: example design, project and report into a folder\n\n"
         "exit codes: 0 ok, 1 unexpected, 2 usage, 3 I/O, 4 parse, 5 invalid content,\n"
         "            6 newer file version, 7 guide changed since saved, 8 numerical failure,\n"
         "            9 cancelled, 10 optimized but infeasible\n";
}

}  // namespace

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printHelp(out);
    return args.empty() ? static_cast<int>(ErrorKind::Usage) : 0;
  }
  if (args[0] == "--version") {
    out << "wiremesh-cli " << WM_VERSION << "\n";
    return 0;
  }
  const std::string cmd = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (cmd == "info") return cmdInfo(rest, out);
  if (cmd == "new") return cmdNew(rest, out, err);
  if (cmd == "convert") return cmdConvert(rest, out, err);
  if (cmd == "demo") return cmdDemo(rest, out, err);
  if (cmd == "curve") return cmdCurve(rest, out);
  if (cmd == "integrate") return cmdIntegrate(rest, out);
  if (cmd == "run") return cmdRun(rest, out);
  if (cmd == "operations") return cmdOperations(rest, out);
  if (cmd == "apply") return cmdApply(rest, out);
  if (cmd == "optimize") return cmdOptimize(rest, out, err);
  if (cmd == "backends") return cmdBackends(rest, out, err);
  if (cmd == "compare") return cmdCompare(rest, out, err);
  if (cmd == "analyze") return cmdAnalyze(rest, out);
  if (cmd == "report") return cmdReport(rest, out);
  if (cmd == "export") return cmdExport(rest, out);
  usage("unknown command '" + cmd + "' (try wiremesh-cli --help)");
}

}  // namespace wm::cli
