// wiremesh-cli: analyze, report and export (§3.1, §5).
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
#include "analysis/curvature_budget.h"
#include "analysis/design_analysis.h"
#include "analysis/distributions.h"
#include "analysis/hazzidakis.h"
#include "spatial/guide_cache.h"
#include "spatial/self_intersections.h"
#ifdef WM_HAVE_PLOTS
#include "report/analysis_report.h"
#include "report/flattened_net.h"
#endif
#include "core/error.h"
#include "design/net_edits.h"
#include "document/project_file.h"

#include <unistd.h>

namespace wm::cli {

namespace {

// ---------------------------------------------------------------- analyze
QJsonObject totalsJson(const CurvatureTotals& t) {
  return {{"total", t.total}, {"positive", t.positive}, {"negative", t.negative}, {"absolute", t.absolute}};
}

std::string radDeg(double rad) { return fmt(rad, 5) + " rad (" + fmt(rad * 180 / kPi, 4) + "°)"; }

}  // namespace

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

}  // namespace wm::cli
