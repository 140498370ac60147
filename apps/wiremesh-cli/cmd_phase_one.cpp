// wiremesh-cli: curve and integrate (§3.3, §4.1), and run (recipes).
#include "cli_support.h"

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

#include "core/error.h"
#include "document/commands.h"
#include "document/project_file.h"
#include "operations/design_tools.h"
#include "operations/recipe.h"

#include <unistd.h>

namespace wm::cli {

// ---------------------------------------------------------------- curve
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

}  // namespace wm::cli
