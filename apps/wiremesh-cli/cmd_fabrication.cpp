// wiremesh-cli: sheets (the net on a roll of wire mesh) and sweep (the seed explorer).
#include "cli_support.h"

#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <iomanip>
#include <ostream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/format.h"
#include "core/length_unit.h"
#include "document/project_file.h"
#include "fabrication/roll_layout.h"
#include "operations/seed_sweep.h"
#ifdef WM_HAVE_PLOTS
#include "report/flattened_net.h"
#include "report/net_picture.h"
#endif

namespace wm::cli {

namespace {

QJsonObject layoutJson(const RollLayout& l, LengthUnit unit) {
  QJsonArray sheets, seams;
  for (const RollSheet& s : l.sheets)
    sheets.append(QJsonObject{{"cells", static_cast<int>(s.cells.size())},
                              {"box", QJsonArray{s.box[0], s.box[1], s.box[2], s.box[3]}},
                              {"across", s.across},
                              {"along", s.along},
                              {"x", s.x},
                              {"y", s.y},
                              {"turned", s.turned}});
  for (const RollSeam& m : l.seams) {
    QJsonObject seam{{"sheets", QJsonArray{m.sheetA + 1, m.sheetB + 1}},
                     {"along", m.direction == 0 ? "i" : "j"},
                     {"line", m.line},
                     {"from", m.from},
                     {"to", m.to},
                     {"length", m.length}};
    if (m.closing()) seam["closesTo"] = QJsonArray{m.closesTo[0], m.closesTo[1]};
    seams.append(seam);
  }
  return QJsonObject{{"unit", unitSymbol(unit)},
                     {"rollWidth", l.roll.width},
                     {"wires", wireOrientationName(l.roll.wires)},
                     {"gap", l.roll.gap},
                     {"fitsWhole", l.fitsWhole},
                     {"sheets", sheets},
                     {"seams", seams},
                     {"seamLength", l.seamLength()},
                     {"rollLengthUsed", l.lengthUsed},
                     {"materialArea", l.materialArea},
                     {"netArea", l.netArea},
                     {"waste", l.waste},
                     {"wasteFraction", l.wasteFraction()}};
}

}  // namespace

int cmdSheets(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli sheets project.wmd --roll-width W [--bias] [--gap G] [--net K] [--save-material]\n"
           "                          [-o layout.svg|layout.pdf] [--json]\n\n"
           "Wire mesh comes on rolls of a fixed width. Says whether the flattened net fits\n"
           "across the roll (the wires straight along its edges, or --bias at 45 degrees);\n"
           "if not, cuts it along wires into sheets that do (never through a cell), lists\n"
           "each sheet and each seam between two sheets (the wire line and its run; for a\n"
           "cylinder also where the flattened net closes on itself), lays\n"
           "the sheets on the roll for the shortest length and reports the roll used, the\n"
           "material and the waste. W and G are lengths in the guide's unit, or with their\n"
           "own (\"1.2m\", \"48in\"). -o draws the sheets on the net and on the roll.\n"
           "--save-material also cuts a net that fits when sheets use less roll (seams\n"
           "for material: a cross-shaped net wastes most of its bounding box).\n";
    return 0;
  }
  const Args args = parse(a, "sheets", {"--roll-width", "--gap", "--net", "-o", "--output"}, {"--bias", "--json", "--save-material"});
  if (args.positional.size() != 1) usage("sheets: expects one project file");
  if (!args.has("--roll-width")) usage("sheets: missing --roll-width W");
  const DocumentState s = loadProject(QString::fromStdString(args.positional[0]));
  const int net = netOption(args, s, "sheets");
  const LengthUnit unit = s.guide ? s.guide->lengthUnit() : LengthUnit::Millimetre;
  RollSpec roll;
  roll.width = parseLengthIn(args.get("--roll-width"), unit, "sheets: --roll-width");
  if (args.has("--gap")) roll.gap = parseLengthIn(args.get("--gap"), unit, "sheets: --gap");
  roll.wires = args.has("--bias") ? WireOrientation::Bias : WireOrientation::Straight;
  roll.splitToSave = args.has("--save-material");
  const ChebyshevNet& n = s.nets[net].net;
  const RollLayout l = planRollLayout(n, roll);
  const std::string outPath = args.get("-o", args.get("--output"));
  if (!outPath.empty()) {
#ifdef WM_HAVE_PLOTS
    ui::writeRollLayout(n, l, unit, QString::fromStdString(outPath), QString::fromStdString(s.nets[net].name));
#else
    usage("sheets: this build has no drawing support (WM_BUILD_GUI=OFF)");
#endif
  }
  if (args.has("--json")) {
    out << QJsonDocument(layoutJson(l, unit)).toJson().toStdString();
    return 0;
  }
  const char* u = unitSymbol(unit);
  out << "roll " << fmt(roll.width, 6) << " " << u << " wide, wires " << wireOrientationName(roll.wires)
      << (roll.gap > 0 ? ", " + fmt(roll.gap, 4) + " " + u + " between sheets" : std::string()) << "\n";
  if (l.fitsWhole && l.sheets.size() == 1)
    out << "the net fits across the roll as one sheet\n";
  else if (l.fitsWhole)
    out << "the net fits across the roll whole, but " << l.sheets.size() << " sheets cut along wires use less roll\n";
  else
    out << "the net does not fit across the roll: cut along wires into " << l.sheets.size() << " sheets\n";
  out << "\n sheet  cells   across × along (" << u << ")        on the roll at (across, along)\n";
  for (size_t k = 0; k < l.sheets.size(); ++k) {
    const RollSheet& sh = l.sheets[k];
    out << std::setw(6) << k + 1 << std::setw(7) << sh.cells.size() << "   " << std::setw(10) << fmt(sh.across, 6) << " × "
        << std::setw(10) << fmt(sh.along, 6) << "   (" << fmt(sh.x, 6) << ", " << fmt(sh.y, 6) << ")" << (sh.turned ? " turned 90°" : "")
        << "\n";
  }
  if (!l.seams.empty()) {
    out << "\nseams (join the sheets along these wire runs):\n";
    for (const RollSeam& m : l.seams) {
      out << "  " << (m.sheetA == m.sheetB ? "sheet " + std::to_string(m.sheetA + 1)
                                           : "sheets " + std::to_string(m.sheetA + 1) + "–" + std::to_string(m.sheetB + 1))
          << ": along " << (m.direction == 0 ? "i" : "j") << " on the line " << (m.direction == 0 ? "j = " : "i = ") << m.line
          << ", cells " << m.from << "…" << m.to << ", " << fmt(m.length, 6) << " " << u;
      // The cylinder cut open (§3.3, Fig. 7): this run is the same wire as
      // the one a period on, where the pattern's other edge lies.
      if (m.closing()) {
        const int acrossShift = m.closesTo[m.direction == 0 ? 1 : 0], alongShift = m.closesTo[m.direction];
        out << ", closing the cylinder: joins the run (" << m.closesTo[0] << ", " << m.closesTo[1] << ") on, "
            << (m.direction == 0 ? "j = " : "i = ") << m.line + acrossShift << ", cells " << m.from + alongShift << "…"
            << m.to + alongShift;
      }
      out << "\n";
    }
    out << "  total seam length " << fmt(l.seamLength(), 6) << " " << u << "\n";
  }
  out << "\nroll used: " << fmt(l.lengthUsed, 6) << " " << u << " (at least " << fmt(l.netArea / roll.width, 6) << " for the net's area)\n"
      << "material: " << fmt(l.materialArea, 6) << " " << u << "², net " << fmt(l.netArea, 6) << " " << u << "², waste "
      << fmt(l.waste, 6) << " " << u << "² (" << fmt(100 * l.wasteFraction(), 3) << "%)\n";
  if (!outPath.empty()) out << "wrote " << outPath << "\n";
  return 0;
}

}  // namespace wm::cli

// ---------------------------------------------------------------- sweep
namespace wm::cli {

namespace {

std::string readText(const std::string& path) {
  QFile f(QString::fromStdString(path));
  if (!f.exists()) throw WireMeshError(ErrorKind::Io, path + ": no such file");
  if (!f.open(QIODevice::ReadOnly)) throw WireMeshError(ErrorKind::Io, path + ": cannot be read");
  return f.readAll().toStdString();
}

void printBest(const std::vector<SweepSample>& samples, std::ostream& out) {
  int ok = 0;
  for (const SweepSample& s : samples) ok += s.status == "ok";
  out << samples.size() << " samples, " << ok << " made a net\n";
  const int best = bestSample(samples);
  if (best < 0) return;
  const SweepSample& b = samples[best];
  out << "best: sample " << b.index << " at " << pointText(b.seed) << ", angle " << fmt(b.angleDeg, 4) << "°: covers "
      << fmt(b.coveredArea, 6) << " within γmax (" << fmt(100 * b.targetFraction, 4) << "% of the target), " << b.liveCells
      << " cells, peak shear " << fmt(b.peakShearDeg, 4) << "°, sheet " << fmt(b.sheetWidth, 5) << " × " << fmt(b.sheetHeight, 5)
      << "\n";
}

}  // namespace

int cmdSweep(const std::vector<std::string>& a, std::ostream& out) {
  if (wantsHelp(a)) {
    out << "usage: wiremesh-cli sweep plan.json -o results.csv [--shard K/N] [--threads T] [--map map.png]\n"
           "       wiremesh-cli sweep merge part.csv... -o results.csv\n"
           "       wiremesh-cli sweep pick plan.json (--sample K | --best results.csv) -o design.wmd\n\n"
           "The seed explorer: for every seed point and start angle of the plan, draws the\n"
           "start curves (Cauchy: two plane sections through the seed; zig-zag: a loop),\n"
           "integrates a net (and optimizes it with \"optimize\": N) and records the area it\n"
           "covers within gamma_max, the share of the target region, peak and mean shear and\n"
           "the sheet size, one CSV row per sample. It runs on all cores (--threads).\n"
           "--map draws the seeds on the guide coloured by the share they cover.\n"
           "--shard K/N runs the K-th of N independent parts (sample k is in part k mod N\n"
           "+ 1); 'sweep merge' joins the parts into the rows a single run writes, so a\n"
           "sweep runs as a Slurm job array or under GNU parallel unchanged\n"
           "(docs/fabrication.md). 'sweep pick' turns a sample, or the best one of a result,\n"
           "into a design: the start curves and the net.\n\n"
           "plan.json: {\"project\": \"design.wmd\" (or \"guide\": \"mesh.off\", \"unit\": \"mm\"),\n"
           "  \"tool\": \"cauchy\"|\"zigzag\", \"seeds\": {\"grid\": [NX, NY], \"from\": \"+z\"} or\n"
           "  {\"points\": [[x, y, z], ...]}, \"angles\": {\"from\": 0, \"to\": 90, \"count\": 4} or\n"
           "  [deg, ...], \"crossingDeg\": 90, \"axis\": [0, 0, 1], \"edgeLength\": L,\n"
           "  \"shearLimitDeg\": 45, \"optimize\": 0, \"target\": [x0, y0, z0, x1, y1, z1]}\n";
    return 0;
  }
  if (!a.empty() && a[0] == "merge") {
    const Args args = parse(std::vector<std::string>(a.begin() + 1, a.end()), "sweep merge", {"-o", "--output"}, {});
    const std::string outPath = args.get("-o", args.get("--output"));
    if (outPath.empty() || args.positional.empty()) usage("sweep merge: expects part.csv... -o results.csv");
    std::vector<std::vector<SweepSample>> parts;
    for (const std::string& p : args.positional) parts.push_back(parseSweepCsv(readText(p), p));
    const std::vector<SweepSample> all = mergeSweeps(parts);
    writeFileAtomically(outPath, sweepCsv(all));
    out << "wrote " << outPath << ": " << all.size() << " samples from " << parts.size() << " parts\n";
    printBest(all, out);
    return 0;
  }
  if (!a.empty() && a[0] == "pick") {
    const Args args = parse(std::vector<std::string>(a.begin() + 1, a.end()), "sweep pick", {"-o", "--output", "--sample", "--best"}, {});
    const std::string outPath = args.get("-o", args.get("--output"));
    if (outPath.empty() || args.positional.size() != 1) usage("sweep pick: expects plan.json (--sample K | --best results.csv) -o design.wmd");
    if (args.has("--sample") == args.has("--best")) usage("sweep pick: give exactly one of --sample K or --best results.csv");
    const SweepPlan plan = readSweepPlan(QString::fromStdString(args.positional[0]));
    int index = 0;
    if (args.has("--sample")) {
      index = integers(args, "--sample", 1, "sweep pick")[0];
    } else {
      const std::vector<SweepSample> rows = parseSweepCsv(readText(args.get("--best")), args.get("--best"));
      const int best = bestSample(rows);
      if (best < 0) throw WireMeshError(ErrorKind::Validation, args.get("--best") + ": no sample made a net");
      index = rows[best].index;
    }
    Document doc;
    doc.reset(plan.design);
    useSweepSample(doc, plan, index);
    saveDocument(doc, QString::fromStdString(outPath));
    out << "wrote " << outPath << ": sample " << index << ", net of " << doc.nets().back().net.liveCellCount() << " cells\n";
    return 0;
  }
  const Args args = parse(a, "sweep", {"-o", "--output", "--shard", "--threads", "--map"}, {});
  if (args.positional.size() != 1) usage("sweep: expects one plan.json");
  const std::string outPath = args.get("-o", args.get("--output"));
  if (outPath.empty()) usage("sweep: missing -o results.csv");
  int shard = 1, shards = 1;
  if (args.has("--shard")) {
    const std::string s = args.get("--shard");
    const size_t slash = s.find('/');
    try {
      if (slash == std::string::npos) throw std::invalid_argument("no slash");
      size_t used = 0;
      shard = std::stoi(s.substr(0, slash), &used);
      if (used != slash) throw std::invalid_argument("K");
      shards = std::stoi(s.substr(slash + 1), &used);
      if (used != s.size() - slash - 1) throw std::invalid_argument("N");
    } catch (const std::exception&) {
      usage("sweep: --shard expects K/N (e.g. 2/8), not '" + s + "'");
    }
  }
  const int threads = args.has("--threads") ? integers(args, "--threads", 1, "sweep")[0] : 0;
  if (threads < 0 || threads > 1024) usage("sweep: --threads expects 0 (all cores) … 1024");
  const SweepPlan plan = readSweepPlan(QString::fromStdString(args.positional[0]));
  QElapsedTimer clock;
  clock.start();
  const std::vector<SweepSample> rows = runSweep(plan, shard, shards, threads);
  const double seconds = clock.elapsed() / 1000.0;
  writeFileAtomically(outPath, sweepCsv(rows));
  out << "wrote " << outPath << ": shard " << shard << "/" << shards << " of " << plan.sampleCount() << " samples in "
      << fmt(seconds, 3) << " s (" << fmt(rows.size() / std::max(seconds, 1e-9), 3) << " samples/s)\n";
  printBest(rows, out);
  if (args.has("--map")) {
#ifdef WM_HAVE_PLOTS
    const QString map = QString::fromStdString(args.get("--map"));
    if (!ui::renderSeedMap(*plan.design.guide, rows, QSize(1600, 1200)).save(map))
      throw WireMeshError(ErrorKind::Io, args.get("--map") + ": the map cannot be written (use .png or .jpg)");
    out << "wrote " << args.get("--map") << "\n";
#else
    usage("sweep: this build has no drawing support for --map (WM_BUILD_GUI=OFF)");
#endif
  }
  return 0;
}

}  // namespace wm::cli
