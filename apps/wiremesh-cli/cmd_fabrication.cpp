// wiremesh-cli: sheets (the net on a roll of wire mesh).
#include "cli_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <iomanip>
#include <ostream>

#include "core/error.h"
#include "core/length_unit.h"
#include "document/project_file.h"
#include "fabrication/roll_layout.h"
#ifdef WM_HAVE_PLOTS
#include "report/flattened_net.h"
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
  for (const RollSeam& m : l.seams)
    seams.append(QJsonObject{{"sheets", QJsonArray{m.sheetA + 1, m.sheetB + 1}},
                             {"along", m.direction == 0 ? "i" : "j"},
                             {"line", m.line},
                             {"from", m.from},
                             {"to", m.to},
                             {"length", m.length}});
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
    out << "usage: wiremesh-cli sheets project.wmd --roll-width W [--bias] [--gap G] [--net K]\n"
           "                          [-o layout.svg|layout.pdf] [--json]\n\n"
           "Wire mesh comes on rolls of a fixed width. Says whether the flattened net fits\n"
           "across the roll (the wires straight along its edges, or --bias at 45 degrees);\n"
           "if not, cuts it along wires into sheets that do (never through a cell), lists\n"
           "each sheet and each seam between two sheets (the wire line and its run), lays\n"
           "the sheets on the roll for the shortest length and reports the roll used, the\n"
           "material and the waste. W and G are lengths in the guide's unit, or with their\n"
           "own (\"1.2m\", \"48in\"). -o draws the sheets on the net and on the roll.\n";
    return 0;
  }
  const Args args = parse(a, "sheets", {"--roll-width", "--gap", "--net", "-o", "--output"}, {"--bias", "--json"});
  if (args.positional.size() != 1) usage("sheets: expects one project file");
  if (!args.has("--roll-width")) usage("sheets: missing --roll-width W");
  const DocumentState s = loadProject(QString::fromStdString(args.positional[0]));
  const int net = netOption(args, s, "sheets");
  const LengthUnit unit = s.guide ? s.guide->lengthUnit() : LengthUnit::Millimetre;
  RollSpec roll;
  roll.width = parseLengthIn(args.get("--roll-width"), unit, "sheets: --roll-width");
  if (args.has("--gap")) roll.gap = parseLengthIn(args.get("--gap"), unit, "sheets: --gap");
  roll.wires = args.has("--bias") ? WireOrientation::Bias : WireOrientation::Straight;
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
  if (l.fitsWhole)
    out << "the net fits across the roll as one sheet\n";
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
    for (const RollSeam& m : l.seams)
      out << "  sheets " << m.sheetA + 1 << "–" << m.sheetB + 1 << ": along " << (m.direction == 0 ? "i" : "j") << " on the line "
          << (m.direction == 0 ? "j = " : "i = ") << m.line << ", cells " << m.from << "…" << m.to << ", " << fmt(m.length, 6) << " " << u
          << "\n";
    out << "  total seam length " << fmt(l.seamLength(), 6) << " " << u << "\n";
  }
  out << "\nroll used: " << fmt(l.lengthUsed, 6) << " " << u << " (at least " << fmt(l.netArea / roll.width, 6) << " for the net's area)\n"
      << "material: " << fmt(l.materialArea, 6) << " " << u << "², net " << fmt(l.netArea, 6) << " " << u << "², waste "
      << fmt(l.waste, 6) << " " << u << "² (" << fmt(100 * l.wasteFraction(), 3) << "%)\n";
  if (!outPath.empty()) out << "wrote " << outPath << "\n";
  return 0;
}

}  // namespace wm::cli
