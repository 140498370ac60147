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

#include "analysis/analysis_json.h"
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
#include "fabrication/fe_export.h"
#include "fabrication/pattern_dxf.h"
#include "io/net_export.h"

#include <unistd.h>

namespace wm::cli {

namespace {

// ---------------------------------------------------------------- analyze
std::string radDeg(double rad) { return fmt(rad, 5) + " rad (" + fmt(rad * 180 / kPi, 4) + "°)"; }

}  // namespace

int cmdAnalyze(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli analyze project.wmd [--net K] [--rect \"I0 J0 I1 J1\"] [--scan \"I J\"]\n"
           "         [--box \"X0 Y0 Z0 X1 Y1 Z1\"] [--json]\n\n"
           "Realizability analysis (paper 3.1, 5). The curvature budget: the guide's total\n"
           "Gaussian curvature (sum of angle defects; positive, negative, absolute) over the whole\n"
           "guide and under the net; the curvature the net covers (Gauss-Bonnet of its boundary\n"
           "wires) beside the paper's vertex-defect K of Table 1; against 2*pi (Hazzidakis) and\n"
           "4*gamma_max (within the shear limit), the bounds of one axis-aligned rectangle, and\n"
           "against the bound of the net's own parameter domain: C*gamma_max for a domain with C\n"
           "corners (4 for a rectangle; a staircase or zig-zag rim has more, a whole band round\n"
           "an (n, 0) cylinder none).\n"
           "--rect checks Hazzidakis' formula on the cells I0 <= i < I1, J0 <= j < J1: the corner\n"
           "angles and 2*pi - sum(alpha) of the dual rectangle Eq. 2 measures, the block's own\n"
           "curvature and area, the guide's curvature under each, the exact discrete identity's\n"
           "skew term and residual, and the verdict about the block in words. Without --rect the\n"
           "net's whole parameter rectangle is checked when all its cells are live, else the\n"
           "largest live rectangle around its seed cell.\n"
           "--scan finds the largest rectangle around cell (I, J) within the shear budget;\n"
           "--box adds the guide's totals over the vertices inside a box.\n"
           "Also: the distributions, self-intersections (cell pairs and places), parametric\n"
           "overlaps, the Table 1 row, and the net's optimality: the KKT residual of the problem\n"
           "optimize would solve with the design's settings (the force no wire tension, corner at\n"
           "gamma_max or wire contact balances; near 0 at an optimum, high for a Phase I net) and\n"
           "where it is largest. --json writes the analysis schema (docs/analysis.md),\n"
           "the same as the report's analysis.json.\n";
    return 0;
  }
  const Args args = parse(a, "analyze", {"--net", "--rect", "--scan", "--box"}, {"--json"});
  if (args.positional.size() != 1) usage("analyze: expects one project file");
  const DocumentState s = loadProject(QString::fromStdString(args.positional[0]));
  const std::string unit = s.guide ? s.guide->unit() : std::string("mm");  // every length printed is in it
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
  AnalysisExtras extras;
  if (args.has("--box")) {  // the guide vertices inside it
    const auto v = numbers(args, "--box", 6, "analyze");
    BoundingBox box;
    box.extend(Vec3(v[0], v[1], v[2]));
    box.extend(Vec3(v[3], v[4], v[5]));
    extras.region.resize(s.guide->vertexCount());
    for (int k = 0; k < s.guide->vertexCount(); ++k) {
      const Vec3 p = s.guide->position(k);
      extras.region[k] = (p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all();
    }
  }
  if (args.has("--scan")) {
    const auto v = integers(args, "--scan", 2, "analyze");
    extras.scanFrom = std::make_pair(v[0], v[1]);
  }
  std::optional<ParamRect> rect;
  if (args.has("--rect")) {
    const auto v = integers(args, "--rect", 4, "analyze");
    rect = ParamRect{v[0], v[1], v[2], v[3]};
  } else if (net) {
    rect = defaultCheckRectangle(*net);
  }
  AnalysisResult r = analyzeDesign(s, net ? netIndex : -1, rect, extras);
  if (!r.hazzidakis && net) {
    // An explicit rectangle that cannot be checked is the user's error; the
    // default one (the whole net) is only a note.
    if (args.has("--rect")) throw WireMeshError(ErrorKind::Usage, "analyze: --rect: " + r.hazzidakisError);
    r.hazzidakisError = "no rectangle of live cells to check (" + r.hazzidakisError + "); give --rect";
  }
  if (args.has("--json")) {
    const QJsonObject json = analysisJson(r, analysisMeta(s, net ? netIndex : -1, args.positional[0], WM_VERSION));
    out << QJsonDocument(json).toJson(QJsonDocument::Indented).toStdString();
    return 0;
  }
  const CurvatureBudget& b = r.budget;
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
    out << "  the net covers:   K = " << radDeg(b.net->covered) << " (Gauss–Bonnet of its boundary wires, "
        << b.net->boundaryVertices << " boundary vertices)\n"
        << "  vertex defects:   K = " << radDeg(b.net->total) << " (Table 1's K, " << b.net->interiorVertices
        << " interior vertices; not a curvature estimate: the skew cells' deficit " << fmt(b.net->cellDeficit, 5) << " is outside it)\n";
  out << "  budgets:          of one axis-aligned rectangle: 2π (Hazzidakis) " << fmt(100 * b.fractionOfHazzidakis, 3)
      << "% used; 4γmax = " << radDeg(b.shearBudget) << ", " << fmt(100 * b.fractionOfShearBudget, 3)
      << (b.covered ? "% used (by the guide under the net)\n" : "% used (by the whole guide)\n");
  // §3.1: those bind a rectangle; the net's own domain is bound by its corners.
  if (b.domainCorners) {
    out << "  the net's domain: ";
    if (b.domainIsRectangle)
      out << "one axis-aligned rectangle, so 4γmax is its bound";
    else if (*b.domainCorners == 0)
      out << "a whole band round an axis-periodic cylinder (no corners): Hazzidakis leaves it ∫K = 0";
    else
      out << *b.domainCorners << " corners, not one axis-aligned rectangle: it can cover |∫K| ≤ " << *b.domainCorners
          << "·γmax = " << radDeg(b.domainShearBound) << " within the shear limit, < " << *b.domainCorners
          << "·π/2 at all";
    if (b.fractionOfDomainBound)
      out << "; " << fmt(100 * *b.fractionOfDomainBound, 3) << "% used" << (b.overDomainBound() ? " (over)" : "");
    out << "\n";
  }
  if (r.hazzidakis) {
    const HazzidakisCheck& h = *r.hazzidakis;
    out << "Hazzidakis check, cells [" << h.rect.i0 << ", " << h.rect.i1 << ") × [" << h.rect.j0 << ", " << h.rect.j1
        << ")\n  corner angles:    " << fmt(h.cornerAngles[0] * 180 / kPi, 5) << "°, " << fmt(h.cornerAngles[1] * 180 / kPi, 5)
        << "°, " << fmt(h.cornerAngles[2] * 180 / kPi, 5) << "°, " << fmt(h.cornerAngles[3] * 180 / kPi, 5) << "°\n"
        << "  selected block:   " << h.rect.width() * h.rect.height() << " cells, area " << fmt(h.blockArea, 5) << "; the net covers "
        << radDeg(h.blockNetCurvature);
    if (h.guideCurvatureCells) out << "; the guide under it " << radDeg(*h.guideCurvatureCells);
    out << "\n  dual rectangle:   between the corner cells' centres (what Eq. 2 measures), area " << fmt(h.dualArea, 5)
        << "; 2π − Σα = " << radDeg(h.hazzidakis);
    if (h.guideCurvatureDual) out << "; the guide under it " << radDeg(*h.guideCurvatureDual);
    out << "\n  identity:         Σ K_v " << fmt(h.netCurvature, 6) << " = 2π − Σα + skew term " << fmt(h.skewTerm, 4)
        << " (residual " << fmt(h.identityResidual, 2) << ")\n"
        << "  verdict:          " << h.verdict << "\n";
  } else if (!r.hazzidakisError.empty() && net) {
    out << "Hazzidakis check: " << r.hazzidakisError << "\n";
  }
  if (r.distributions) {
    const NetDistributions& dist = *r.distributions;
    auto line = [&](const char* what, const Histogram& hh, const char* unit) {
      out << "  " << what << "mean " << fmt(hh.mean, 4) << unit << ", median " << fmt(hh.percentiles[0], 4) << unit << ", 95% "
          << fmt(hh.percentiles[2], 4) << unit << ", 99% " << fmt(hh.percentiles[3], 4) << unit << ", max " << fmt(hh.max, 4)
          << unit << " (" << hh.total << " vertices)\n";
    };
    out << "distributions\n";
    line("shear |γ|:        ", dist.shear, "°");
    line("deviation:        ", dist.deviationHistogram, "");
    out << "  constraints:      max edge error " << fmt(100 * dist.maxEdgeError, 3) << "% (mean " << fmt(100 * dist.meanEdgeError, 3)
        << "%), " << dist.cornersOverLimit << " of " << dist.corners << " corners beyond γmax (by up to "
        << fmt(dist.maxShearViolationDeg, 3) << "°)\n";
    out << "overlaps:           " << r.parametricOverlapCells
        << " live cells share their (i, j) with another (parametric overlap; cut either side)\n";
    const SelfIntersectionReport& si = *r.selfIntersections;
    out << "self-intersections: " << si.pairs.size() << " crossing cell pairs (" << si.cells << " cells)";
    constexpr size_t kListed = 10;
    for (size_t k = 0; k < std::min(si.pairs.size(), kListed); ++k) {
      const auto& ij = si.ij[k];
      const Vec3& at = si.locations[k];
      out << (k == 0 ? "; " : ", ") << "(" << ij[0] << ", " << ij[1] << ")×(" << ij[2] << ", " << ij[3] << ") at ("
          << fmt(at.x(), 4) << " " << fmt(at.y(), 4) << " " << fmt(at.z(), 4) << ")";
    }
    if (si.pairs.size() > kListed) out << ", … (--json lists all)";
    out << "\n";
    out << "optimality:         "
        << (r.stationarity ? stationarityText(*r.stationarity) + " (as optimize would pose the problem)" : "not measured: " + r.stationarityError)
        << "\n";
    const Table1Row& row = *r.table1;
    out << "Table 1:            N = " << row.vertices << ", K = " << fmt(row.curvature, 4) << ", γmax = " << fmt(row.shearLimitDeg, 3)
        << "°, ℓ = " << fmt(row.edgeLength, 4) << " " << unit << ", " << row.cells << " cells, sheet " << fmt(row.sheetWidth, 5)
        << " × " << fmt(row.sheetHeight, 5) << " " << unit << "\n";
  }
  if (r.scanAsked)
    out << "largest rectangle within the shear budget: "
        << (r.scanned ? "[" + std::to_string(r.scanned->i0) + ", " + std::to_string(r.scanned->i1) + ") × [" +
                            std::to_string(r.scanned->j0) + ", " + std::to_string(r.scanned->j1) + ")"
                      : std::string("none (the cell is missing or already over budget)"))
        << "\n";
  return 0;
}

// ---------------------------------------------------------------- report
int cmdReport(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli report project.wmd -o DIR [--net K] [--rect \"I0 J0 I1 J1\"]\n\n"
           "Writes the realizability report into DIR with no display needed: the plots\n"
           "(curvature budget, shear and deviation histograms) as PNG and SVG; report.pdf, a\n"
           "document with the design's metadata, the tables, a picture of the net on the guide,\n"
           "the flattened pattern and the plots; a self-contained report.html; and the data as\n"
           "CSV and analysis.json (the schema of analyze --json).\n"
           "The Hazzidakis check covers --rect, or the net's whole parameter rectangle (the\n"
           "largest live rectangle around its seed when the net is not a full rectangle).\n";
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
    rect = defaultCheckRectangle(s.nets[net].net);
  }
  const AnalysisResult result = analyzeDesign(s, s.nets.empty() ? -1 : net, rect);
#ifdef WM_HAVE_PLOTS
  const int analysed = s.nets.empty() ? -1 : net;
  const QStringList files = ui::writeAnalysisReport(result, analysisMeta(s, analysed, args.positional[0], WM_VERSION), s, analysed,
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
    out << "usage: wiremesh-cli export project.wmd -o pattern.svg|pattern.pdf|pattern.dxf [--net K] [--shear]\n"
           "       wiremesh-cli export project.wmd -o net.vtu|net.vtp|net.inp [--net K]\n"
           "       wiremesh-cli export project.wmd -o net.obj|net.ply|net.vtk [--net K]\n\n"
           "With .obj, .ply or .vtk: the 3D net as wires (line segments between its live\n"
           "vertices) for CAD or ParaView; PLY and VTK carry each vertex's mean shear in\n"
           "degrees and its (i, j), and each wire's direction.\n\n"
           "Writes the flattened net (the wire mesh before it is sheared onto the guide: a square\n"
           "grid of pitch l) at true scale in the guide's unit: the sheet's outline and size,\n"
           "the live cells, cut cells dashed, and the wires, ready to cut. Cells in a parametric\n"
           "overlap are crossed in red and counted. --shear shades each live cell by its mean\n"
           "shear against the design's gamma_max (blue none, yellow at the limit, red beyond).\n\n"
           "With .vtu, .vtp or .inp: the net for FE and ParaView, one quad shell element per\n"
           "live cell with its two wire directions, shear (degrees) and distance from the\n"
           "guide; per node shear, deviation, edge error and W. .vtp also writes the guide\n"
           "with its W as STEM-guide.vtp; .inp is an Abaqus include (*NODE, *ELEMENT S4,\n"
           "ELSET=NET, ORIENTATION=WIRES from a per-element *DISTRIBUTION).\n\n"
           "With .dxf: the same pattern for a cutting table or CAD, in the guide's unit\n"
           "($INSUNITS), on layers SHEET, LIVE_CELLS (the cut path), WIRES (one line per\n"
           "straight run), CUT_CELLS, OVERLAPS and LABELS.\n";
    return 0;
  }
  const Args args = parse(a, "export", {"-o", "--output", "--net"}, {"--shear"});
  if (args.positional.size() != 1) usage("export: expects one project file");
  const std::string outPath = args.get("-o", args.get("--output"));
  if (outPath.empty()) usage("export: missing -o pattern.svg|pattern.pdf|pattern.dxf|net.obj|net.ply|net.vtk|net.vtu|net.vtp|net.inp");
  const DocumentState s = loadProject(QString::fromStdString(args.positional[0]));
  const int net = netOption(args, s, "export");
  if (QFileInfo(QString::fromStdString(outPath)).suffix().toLower() == "dxf") {
    const LengthUnit unit = s.guide ? s.guide->lengthUnit() : LengthUnit::Millimetre;
    const PatternDxfInfo info = writePatternDxf(s.nets[net].net, unit, outPath, s.nets[net].name);
    out << "wrote " << outPath << ": sheet " << fmt(info.sheetWidth, 6) << " × " << fmt(info.sheetHeight, 6) << " "
        << unitSymbol(unit) << " ($INSUNITS " << dxfInsUnits(unit) << "), " << info.liveCells << " live cells, "
        << info.outlineLoops << " cut loop(s), " << info.wireRuns << " wire runs";
    if (info.closingSides > 0)
      out << "; a cylinder cut open: " << info.closingSides << " wires to join where it closes (layer CLOSING_SEAM)";
    out << "\n";
    if (info.overlappingCells > 0)
      out << "warning: " << info.overlappingCells
          << " cells overlap in the parameter domain (layer OVERLAPS); cut one side away before cutting the sheet\n";
    return 0;
  }
  if (isFeExportFile(outPath)) {
    const LengthUnit unit = s.guide ? s.guide->lengthUnit() : LengthUnit::Millimetre;
    const auto ctx = s.guide ? guideContext(s.guide) : nullptr;
    const FeExportInfo info = writeFeFile(s.nets[net].net, s.guide.get(), ctx ? &ctx->queries->bvh() : nullptr, s.weights, unit, outPath);
    for (const std::string& f : info.files)
      out << "wrote " << f << (f == outPath ? ": " + std::to_string(info.nodes) + " nodes, " + std::to_string(info.elements) +
                                                  " quad elements with wire directions, shear and deviation (" + unitSymbol(unit) + ")"
                                            : std::string(": the guide with its W"))
          << "\n";
    return 0;
  }
  if (isNetExportFile(outPath)) {
    const NetExportInfo info = writeNetFile(s.nets[net].net, outPath);
    out << "wrote " << outPath << ": " << info.vertices << " vertices, " << info.wires << " wires (edge length "
        << fmt(s.nets[net].net.edgeLength(), 6) << ")\n";
    return 0;
  }
#ifdef WM_HAVE_PLOTS
  ui::FlattenedNetOptions options;
  options.caption = QString::fromStdString(s.nets[net].name);
  if (args.has("--shear")) options.shadeShear = s.settings.shearLimit;
  if (s.guide) options.unit = s.guide->lengthUnit();
  const ui::FlattenedNetInfo info = ui::writeFlattenedNet(s.nets[net].net, QString::fromStdString(outPath), options);
  out << "wrote " << outPath << ": sheet " << fmt(info.sheetWidth, 6) << " × " << fmt(info.sheetHeight, 6) << " "
      << unitSymbol(info.unit) << ", "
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
