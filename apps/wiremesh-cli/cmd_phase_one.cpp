// wiremesh-cli: curve and integrate (§3.3, §4.1), and run (recipes).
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

#include "core/error.h"
#include "document/commands.h"
#include "document/project_file.h"
#include "operations/design_tools.h"
#include "operations/operation.h"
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
  const int given = args.has("--plane") + args.has("--geodesic") + args.has("--polyline");
  if (given != 1) usage("curve: give exactly one of --plane, --geodesic or --polyline");
  // The options as the curve operation's fields (operations/operation.h).
  auto array = [](const std::vector<double>& v, size_t from, size_t count) {
    QJsonArray out;
    for (size_t k = from; k < from + count; ++k) out.append(v[k]);
    return out;
  };
  QJsonObject fields;
  if (args.has("--plane")) {
    const auto v = numbers(args, "--plane", 6, "curve");
    QJsonObject plane{{"origin", array(v, 0, 3)}, {"normal", array(v, 3, 3)}};
    if (args.has("--near")) plane["near"] = array(numbers(args, "--near", 3, "curve"), 0, 3);
    fields["plane"] = plane;
  } else if (args.has("--geodesic")) {
    const auto v = numbers(args, "--geodesic", 7, "curve");
    fields["geodesic"] = QJsonObject{{"start", array(v, 0, 3)}, {"direction", array(v, 3, 3)}, {"length", v[6]}};
  } else {
    const auto v = numbers(args, "--polyline", 0, "curve");
    if (v.size() < 6 || v.size() % 3) usage("curve: --polyline expects at least two points (x y z each)");
    QJsonArray points;
    for (size_t k = 0; k < v.size(); k += 3) points.append(array(v, k, 3));
    fields["polyline"] = QJsonObject{{"points", points}, {"closed", args.has("--closed")}};
  }
  if (args.has("--angles")) {
    const auto v = numbers(args, "--angles", 0, "curve");
    fields["anglesDeg"] = array(v, 0, v.size());
  }
  if (args.has("--name")) fields["name"] = QString::fromStdString(args.get("--name"));
  Document doc;
  openProject(doc, QString::fromStdString(args.positional[0]));
  const Operation& curve = *findOperation("curve");
  withOperationFields("curve", curve, {}, doc, fields, out, [&](const OperationContext& call) { curve.run(call); });
  saveDocument(doc, QString::fromStdString(outPath));
  out << "wrote " << outPath << "\n";
  return 0;
}

// ---------------------------------------------------------------- integrate
int cmdIntegrate(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli integrate project.wmd -o out.wmd\n"
           "         (--cauchy A B | --zigzag C | --translation A B)   curve indices, from 0\n"
           "         [--edge-length L] [--angle DEG] [--no-shear-limit] [--max-extent N] [--max-cells N] [--name N]\n"
           "         [--at \"X Y Z\"]\n\n"
           "Phase I integration (paper 3.3): an interpolating net from two crossing curves\n"
           "(Cauchy) or a diagonal curve with angles (zig-zag; a closed loop gives a\n"
           "cylinder), or planar rhombi (translation surface). Prints the cells made and\n"
           "why each front stopped. Data that could make more than --max-cells cells (default\n"
           "1000000, estimated from the curves and l before integrating) is refused with the\n"
           "estimate and an l that keeps under it.\n"
           "Two curves that cross more than once (plane sections of a closed guide cross\n"
           "twice) start the net at the first crossing along curve A, or with --at at the\n"
           "crossing nearest X Y Z; the output lists every crossing.\n";
    return 0;
  }
  const Args args = parse(a, "integrate",
                          {"-o", "--output", "--cauchy", "--zigzag", "--translation", "--edge-length", "--angle",
                           "--max-extent", "--max-cells", "--name", "--at"},
                          {"--no-shear-limit"});
  if (args.positional.empty()) usage("integrate: expects a project file");
  const std::string outPath = args.get("-o", args.get("--output"));
  if (outPath.empty()) usage("integrate: missing -o out.wmd");
  Document doc;
  openProject(doc, QString::fromStdString(args.positional[0]));
  // Curves by index here, by name in the integrate operation.
  auto curveName = [&](const std::string& s) {
    size_t used = 0;
    int k = -1;
    try {
      k = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || s.empty()) usage("integrate: curve index expected, got '" + s + "'");
    if (k < 0 || k >= static_cast<int>(doc.curves().size()))
      usage("integrate: there is no curve " + s + " (the project has " + std::to_string(doc.curves().size()) + ")");
    return QString::fromStdString(doc.curves()[k].name);
  };
  // --cauchy and --translation take two indices: the second arrives as a positional.
  const int methods = args.has("--cauchy") + args.has("--zigzag") + args.has("--translation");
  if (methods != 1) usage("integrate: give exactly one of --cauchy A B, --zigzag C, --translation A B");
  QJsonObject fields;
  if (args.has("--zigzag")) {
    fields["method"] = "zigzag";
    fields["curve"] = curveName(args.get("--zigzag"));
  } else {
    const char* method = args.has("--cauchy") ? "cauchy" : "translation";
    if (args.positional.size() != 2) usage("integrate: --cauchy and --translation take two curve indices");
    fields["method"] = method;
    fields["curves"] = QJsonArray{curveName(args.get(std::string("--") + method)), curveName(args.positional[1])};
  }
  if (args.has("--at")) {
    const auto at = numbers(args, "--at", 3, "integrate");
    fields["at"] = QJsonArray{at[0], at[1], at[2]};
  }
  const Operation& integrate = *findOperation("integrate");
  const std::vector<OptionField> options = {{"--edge-length", "edgeLength"},
                                            {"--angle", "angleDeg"},
                                            {"--max-extent", "maxExtent"},
                                            {"--max-cells", "maxCells"},
                                            {"--name", "name"},
                                            {"--no-shear-limit", "respectShearLimit", false}};
  withOperationFields("integrate", integrate, options, doc, operationFields(args, integrate, options, fields), out,
                      [&](const OperationContext& call) { integrate.run(call); });
  saveDocument(doc, QString::fromStdString(outPath));
  out << "wrote " << outPath << " (net '" << doc.nets().back().name << "')\n";
  return 0;
}


// ---------------------------------------------------------------- run
int cmdRun(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli run recipe.json [--on design.wmd] [-o out.wmd] [--force]\n\n"
           "Replays a design recipe (see data/recipes/ and src/operations/recipe.h) through the document\n"
           "commands the GUI uses and saves the project (to -o, or to the recipe's \"output\").\n"
           "--on starts from a saved project, so the Phase II operations (cut, reflect, translate,\n"
           "subdivide, paint, optimize) apply to an existing design.\n"
           "A recipe may come from someone else, so what it writes itself (its \"output\" and\n"
           "\"save\" paths) must be projects (.wmd) inside its own folder, and it replaces only\n"
           "WireMesh projects there; --force lets it replace other files, -o saves anywhere.\n";
    return 0;
  }
  const Args args = parse(a, "run", {"-o", "--output", "--on"}, {"--force"});
  if (args.positional.size() != 1) usage("run: expects one recipe file");
  Document doc;
  if (args.has("--on")) {
    openProject(doc, QString::fromStdString(args.get("--on")));
    out << "opened " << args.get("--on") << ": " << doc.nets().size() << " net(s), " << doc.curves().size() << " curve(s)\n";
  }
  RecipeOptions options;
  options.output = QString::fromStdString(args.get("-o", args.get("--output")));
  options.overwriteAnything = args.has("--force");
  const QString saved = runRecipeFile(doc, QString::fromStdString(args.positional[0]), out, options);
  if (saved.isEmpty()) out << "(the recipe saved nothing: add an \"output\" or a \"save\" operation, or -o)\n";
  return 0;
}

}  // namespace wm::cli
