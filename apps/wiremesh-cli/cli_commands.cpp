#include "cli_commands.h"

#include <ostream>

#include "cli_support.h"
#include "cmd_operations.h"
#include "core/error.h"

namespace wm::cli {
namespace {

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
         "  export   the flattened net at true scale (SVG, PDF, DXF), the 3D net (OBJ, PLY, VTK), FE meshes (VTU, VTP, INP)\n"
         "  sweep    the seed explorer: seeds x start angles, what each net covers; shards, merge, pick\n"
         "  sheets   the net on a roll of given width: fits, or sheets cut along wires, seams, roll used and waste\n"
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
  if (cmd == "sheets") return cmdSheets(rest, out);
  if (cmd == "sweep") return cmdSweep(rest, out);
  usage("unknown command '" + cmd + "' (try wiremesh-cli --help)");
}

}  // namespace wm::cli
