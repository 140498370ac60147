// wiremesh-cli: backends, optimize and compare (§4.2.4).
#include "cli_support.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <climits>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

#include "analysis/hazzidakis.h"
#include "analysis/solver_comparison.h"
#include "spatial/self_intersections.h"
#ifdef WM_HAVE_PLOTS
#include "report/comparison_plots.h"
#endif
#include "core/atomic_file.h"
#include "core/error.h"
#include "document/project_file.h"
#include "operations/operation.h"
#include "solvers/backend/optimize_net.h"

#include <unistd.h>

namespace wm::cli {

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
  // How the solvers' threads run here (solvers/backend/openmp_wait_policy.h).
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

// The optimize operation's request from a subcommand's options: they are its
// fields (operations/operation.h), checked, ranged and read by its
// declaration as a recipe's are. `optimize` and `compare` share it.
static OptimizeRequest optimizeRequestFromOptions(const Args& args, Document& doc, const std::string& cmd, std::ostream& out) {
  const Operation& optimize = *findOperation("optimize");
  static const std::vector<OptionField> options = {{"--net", "net"},
                                                   {"--iterations", "iterations"},
                                                   {"--wfair", "wfair"},
                                                   {"--shear-limit", "shearLimitDeg"},
                                                   {"--tolerance", "edgeTolerance"},
                                                   {"--shear-tolerance", "shearToleranceDeg"},
                                                   {"--threads", "threads"},
                                                   {"--penalty", "penalty"},
                                                   {"--clearance", "clearance"},
                                                   {"--time-limit", "timeLimit"},
                                                   {"--backend", "backend"},
                                                   {"--no-anderson", "anderson", false},
                                                   {"--no-polish", "polish", false},
                                                   {"--accept-infeasible", "acceptInfeasible", true}};
  QJsonObject fields = operationFields(args, optimize, options);
  if (args.has("--set")) {
    SolverOptions set;
    parseBackendOptions(args.get("--set"), cmd, &set);
    QJsonObject byKey;
    for (const auto& [key, value] : set.backendOptions) byKey[QString::fromStdString(key)] = value;
    fields["options"] = byKey;
  }
  OptimizeRequest req;
  withOperationFields(cmd, optimize, options, doc, fields, out, [&](const OperationContext& call) { req = optimizeRequestOf(call); });
  return req;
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
           "after N iterations, or after S seconds. --log writes one CSV row per iteration\n"
           "and per Newton step (the last column names the stage).\n"
           "--penalty sets the ADMM penalty mu (default 10 x the closeness + fairness weights;\n"
           "larger meets the constraints in fewer iterations and approaches the guide more\n"
           "slowly). --set passes backend options by key (see wiremesh-cli backends).\n"
           "It stops early only when converged: feasible and the objective no longer\n"
           "decreasing (docs/solvers.md); or, on nets of 2000 vertices or more that the\n"
           "Newton steps refine, when after 1000 iterations it crawls (the objective falling\n"
           "by less than 0.1% in each of three 50-iteration windows running) and hands\n"
           "over to them (--set newtonHandOver=P for another percentage, 0: never).\n"
           "A result outside the tolerances is still written,\n"
           "but the command says what failed by how much and exits with code 10 unless\n"
           "--accept-infeasible is given. A result a few percent outside them is first\n"
           "polished onto the constraints by Gauss-Newton projection (--no-polish: not).\n"
           "ADMM keeps the wires of cells that share no vertex C x l apart (default 0.1;\n"
           "0: off), so a start free of self-intersections ends free of them; the ones\n"
           "the start had are left to the design (analyze lists them).\n"
           "ADMM's iterations end with Newton steps towards the stationary point (nets\n"
           "whose factor CHOLMOD predicts at 10^8 entries or less: --set newtonMaxFactor=M\n"
           "in millions, an 88,000-vertex net needs 56; and at most 150,000 vertices:\n"
           "--set newtonMaxVertices=N; the stop reason says when a net was not refined;\n"
           "for a larger net, the net optimized at 2 x l and subdivided (apply subdivide)\n"
           "can reach as low in a fraction of the time: docs/performance.md, session 27)\n"
           "until ten steps gain less than\n"
           "0.1%, for at most twice the iterations' time or a minute, whichever is longer\n"
           "(within --time-limit);\n"
           "kept only when feasible, lower and free of new self-intersections\n"
           "(--set newton=0: not). From their end a basin hop follows: the constraints\n"
           "made soft and tightened 10x a level until they hold (up to 6 levels), then\n"
           "Newton steps again, for as long again; kept only when lower still, as above\n"
           "(--set newtonContinuation=0: no hop).\n"
           "On nets under 2000 vertices started as nets, a converged run is followed by a\n"
           "plain (unaccelerated) one from the same start, and the lower feasible end is kept:\n"
           "the path decides which local optimum the run ends in (--set twoPaths=0: one).\n"
           "A start that is not a net (edge error over 1%) of 4000 variables or more is\n"
           "first solved on coarse levels of the net (every other vertex, 2 x l), and the\n"
           "run starts from their result (--set coarseToFine=0: never, 2: every start).\n"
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
  const OptimizeRequest req = optimizeRequestFromOptions(args, doc, "optimize", out);
  const SolverRegistry& registry = solverRegistry(err);
  for (const std::string& o : optionsNotHonoured(*registry.get(req.backend), req.solver))
    err << "wiremesh-cli: note: the " << req.backend << " backend does not use '" << o << "'\n";
  const bool terminal = isatty(fileno(stdout));
  const int total = std::max(1, req.solver.maxIterations);
  int lastIteration = 0;  // the iterations' last, from which the Newton steps count
  const OptimizeOutcome res = runOptimization(doc.state(), req, [&](const SolverMetrics& m, const std::vector<Vec3>&) {
    if (!terminal) return true;
    const auto constraints = [&] {
      return "  edge " + fmt(100 * m.maxEdgeError, 3) + "%  shear +" + fmt(m.maxShearViolationDeg, 3) + "°";
    };
    if (m.stage == SolverStage::Iterations) {
      lastIteration = m.iteration;
      if (m.iteration % 5 == 0 || m.iteration == total) {
        // The bar is full once the budget is (a coarse level's count may
        // run on): never more than its width.
        const int width = 30, filled = std::clamp(width * m.iteration / total, 0, width);
        out << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << m.iteration << "/" << total
            << constraints() << "    " << std::flush;
      }
    } else {
      // The Newton stage comes after the budget; the hop's constraints are
      // soft on purpose, so its edge error says why it rises.
      out << "\r" << (m.stage == SolverStage::BasinHop ? "basin hop (constraints relaxed), step " : "Newton step ")
          << m.iteration - lastIteration << constraints() << "        " << std::flush;
    }
    return true;
  }, &registry);
  if (terminal) out << "\n";
  if (args.has("--log")) {
    std::ostringstream csv;
    csv << "iteration,seconds,max_edge_error,mean_edge_error,max_shear_violation_deg,mean_deviation,max_deviation,"
           "exact_deviation,fairness,closeness,primal_residual,dual_residual,stage\n";
    csv.precision(10);
    for (const SolverMetrics& m : res.result.history)
      csv << m.iteration << "," << m.seconds << "," << m.maxEdgeError << "," << m.meanEdgeError << ","
          << m.maxShearViolationDeg << "," << m.meanDeviation << "," << m.maxDeviation << "," << (m.exactDeviation ? 1 : 0)
          << "," << m.fairness << "," << m.closeness << "," << m.primalResidual << "," << m.dualResidual << ","
          << stageName(m.stage) << "\n";
    const std::string text = csv.str();
    writeFileAtomically(args.get("--log"), text);
  }
  const size_t crossingsBefore = findSelfIntersections(doc.nets()[req.net].net).size();
  const size_t crossingsAfter = findSelfIntersections(res.net).size();
  applyOptimization(doc, req.net, res);
  saveDocument(doc, QString::fromStdString(outPath));
  const SolverMetrics& m = res.result.history.back();
  out << "optimized net " << req.net << " (" << req.backend << "): " << res.result.iterations << " iterations in " << fmt(res.result.solveSeconds, 3)
      << " s (" << res.result.stopReason << "); max edge error " << fmt(100 * m.maxEdgeError, 3) << "%, shear violation "
      << fmt(m.maxShearViolationDeg, 3) << "°, deviation mean " << fmt(m.meanDeviation, 4) << " max "
      << fmt(m.maxDeviation, 4) << " " << (doc.guide() ? doc.guide()->unit() : std::string("mm")) << ", objective " << fmt(m.objective(), 6) << "; " << crossingsAfter << " self-intersections (" << crossingsBefore << " at the start); wrote "
      << outPath << "\n";
  if (res.stationarity.measured) out << "  stationarity: " << stationarityText(res.stationarity) << "\n";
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
  req.base = optimizeRequestFromOptions(args, doc, "compare", out);
  std::stringstream names(args.get("--solvers", "admm,ceres"));
  for (std::string n; std::getline(names, n, ',');)
    if (!n.empty()) req.backends.push_back(n);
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

}  // namespace wm::cli
