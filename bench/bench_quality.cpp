// bench_quality: is the optimizer's result good, not only fast (§4.2.4)?
// Per case and backend: time, iterations, edge error, shear violation, exact
// mean/max deviation, objective, self-intersections, and the objective's gap
// to a reference optimum. The reference: the Ceres backend run to its
// convergence from the ADMM result (tolerances 10× tighter than the default,
// continuation on λ until they hold), or Ceres from the start, or ADMM's own
// result: the admissible point of least objective that we know of from that
// start (feasible, and no self-intersections the start had not); one
// outside the reference tolerances compared made exact (madeExact:
// projected onto the constraints, then Newton's exact steps), so that no
// candidate gains by using the tolerances' slack. ADMM's row is the default run
// (`wiremesh-cli optimize` with a large budget: the stopping rule decides).
//
// Cases: the Phase II starts of data/recipes (the recipe up to its first
// optimize), and Cauchy nets on ../shared/meshes at fine ℓ (the bull, the
// open mushroom, the fandisk's creases, the camel's long descent, the open
// blade's fairness plateau, the horizons relief's two sheets), and zig-zag
// cylinder nets (the vase example, whose start until session 28 had a
// seam no rhombus closed, sheared to 82° there; with --large the camel's at
// 88k vertices, and at 22k both directly and by §4.2.5's loop — integrated
// at 2ℓ, optimized, subdivided — beside the bull's 55k net, the femur
// scaled to millimetres (genus 2, 36k, its start overlapping itself) and
// the 230k sphere).
//
//   build/release/bin/bench_quality [--meshes DIR] [--large] [--budget N] [--only TEXT] [--reference-budget N]
//                                   [--ceres-up-to V]   (no Ceres rows above V vertices; default 100000)
//                                   [--time-limit S]    (ADMM stops after S seconds)
//                                   [--objective-tolerance T] (ADMM's stopping rule; default 1e-3)
//                                   [--admm-only]       (no Ceres rows)
//                                   [--set KEY=VALUE]   (an ADMM backend option, e.g. coarseToFine=0)
//                                   [--to-target]       (then a table of when the default run first met the
//                                                        targets: the run made again, stopped there; with
//                                                        Ceres rows also Ceres to the same targets, with no
//                                                        iteration budget, for up to 10× ADMM's time)
//                                   [--fresh]           (with --to-target: ADMM's time to the targets also in a
//                                                        fresh process, as a one-shot `wiremesh-cli optimize`
//                                                        pays it: this program run again on the case alone)

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "core/resident_memory.h"
#include "document/document.h"
#include "operations/recipe.h"
#include "solvers/backend/newton_refinement.h"
#include "solvers/backend/optimize_net.h"
#include "solvers/admm/wire_separation.h"
#include "spatial/self_intersections.h"
#include "standard_problem.h"

using namespace wm;

namespace {

struct Case {
  std::string name;
  QJsonObject recipe;
  QString base;  // where relative paths resolve
  std::function<DocumentState()> state;  // instead of a recipe: the state itself
};

QJsonObject readJson(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) throw std::runtime_error("cannot read " + path.toStdString());
  return QJsonDocument::fromJson(f.readAll()).object();
}

// A shipped recipe cut before its first optimize: the start the optimizer
// is handed in the design loop.
Case recipeStart(const QString& dataDir, const QString& file) {
  QJsonObject r = readJson(dataDir + "/recipes/" + file);
  QJsonArray kept;
  for (const auto& op : r["operations"].toArray()) {
    if (op.toObject()["op"].toString() == "optimize") break;
    kept.append(op);
  }
  r["operations"] = kept;
  r.remove("output");
  return {file.toStdString() + " (Phase II start)", r, dataDir + "/recipes", {}};
}

// A Cauchy net on a mesh: two plane sections through `near`, ℓ given.
// The Cauchy data: two plane sections through `origin` (by default the
// planes y = 0 and x = 0), each the loop nearest `near`.
Case meshNet(const QString& meshes, const QString& mesh, const QJsonArray& near, double ell, const std::string& label,
             const QJsonArray& origin = QJsonArray{0, 0, 0}, const QJsonArray& normalA = QJsonArray{0, 1, 0},
             const QJsonArray& normalB = QJsonArray{1, 0, 0}) {
  auto plane = [&](const char* name, QJsonArray normal) {
    return QJsonObject{{"op", "curve"},
                       {"name", name},
                       {"plane", QJsonObject{{"origin", origin}, {"normal", normal}, {"near", near}}}};
  };
  QJsonArray ops{QJsonObject{{"op", "open-guide"}, {"path", meshes + "/" + mesh}},
                 QJsonObject{{"op", "settings"}, {"edgeLength", ell}, {"shearLimitDeg", 45}},
                 plane("a", normalA), plane("b", normalB),
                 QJsonObject{{"op", "integrate"}, {"method", "cauchy"}, {"curves", QJsonArray{"a", "b"}}, {"name", "net"}}};
  return {label, QJsonObject{{"format", "wiremesh-recipe"}, {"version", 1}, {"operations", ops}}, meshes, {}};
}

// A zig-zag net (§3.3, one plane section with a constant diagonal angle)
// on the guide `guideOp` opens: a cylindrical net around it, closed by the tool.
Case zigZagNet(const QJsonObject& guideOp, const QJsonArray& origin, const QJsonArray& normal, const QJsonArray& near,
               double angleDeg, double ell, const std::string& label) {
  QJsonArray ops{guideOp,
                 QJsonObject{{"op", "settings"}, {"edgeLength", ell}, {"shearLimitDeg", 45}},
                 QJsonObject{{"op", "curve"},
                             {"name", "a"},
                             {"plane", QJsonObject{{"origin", origin}, {"normal", normal}, {"near", near}}}},
                 QJsonObject{{"op", "integrate"}, {"method", "zigzag"}, {"curve", "a"}, {"angleDeg", angleDeg}, {"name", "net"}}};
  return {label, QJsonObject{{"format", "wiremesh-recipe"}, {"version", 1}, {"operations", ops}}, QString(), {}};
}

// The standard problem (bench/standard_problem.h): an n × n grid lifted onto
// the unit sphere, not a Chebyshev net, so every backend has work to do.
Case sphere(int n) {
  Case c;
  c.name = "standard sphere, N = " + std::to_string(n);
  c.state = [n] {
    DocumentState s;
    s.guide = std::make_shared<GuideSurface>(bench::unitSphereGuide());
    NetLayer layer;
    layer.name = "grid";
    layer.net = bench::sphereGridNet(n);
    s.settings.edgeLength = layer.net.edgeLength();
    s.settings.fairnessWeight = 0.1;
    s.nets.push_back(std::move(layer));
    return s;
  };
  return c;
}

struct Row {
  double seconds = 0;
  int iterations = 0;
  std::string stop;
  SolverMetrics m;
  size_t crossings = 0;
  int newCrossings = 0;  // neither the start's pairs nor inside its overlaps
  Stationarity stationarity;  // the KKT residual (stationarity.h)
  ChebyshevNet net{1.0};      // the result, for its polish
};

OptimizeRequest requestFor(const DocumentState& state, const std::string& backend, const SolverOptions& o) {
  OptimizeRequest req;
  req.net = 0;
  req.problem.fairnessWeight = state.settings.fairnessWeight;
  req.problem.shearLimit = state.settings.shearLimit;
  req.backend = backend;
  req.solver = o;
  return req;
}

OptimizeOutcome optimize(const DocumentState& state, const std::string& backend, const SolverOptions& o) {
  return runOptimization(state, requestFor(state, backend, o));
}

// When the default run first holds a result that meets issue 12's targets:
// feasible, within 1% of the reference objective, max deviation within the
// reference's + 0.05ℓ, no new crossings. The run is made again with a
// callback that stops it there (a Stop keeps the best admissible iterate, so
// that is what the user would have had at that moment). Every reported
// iterate is measured again on the fine net, exactly: the coarse levels
// report their own nets' metrics.
struct TargetTime {
  double seconds = -1;  // wall time from the request, setup included; −1: never reached
  int iteration = 0;
  SolverStage stage = SolverStage::Iterations;
};

TargetTime timeToTarget(const DocumentState& state, const std::string& backend, const SolverOptions& o, double refObjective,
                        double refMaxDeviation, const WireSeparation& startOverlaps) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const OptimizeRequest req = requestFor(state, backend, o);
  const PreparedProblem prepared = prepareProblem(state, req);
  double checking = 0;  // in the checks that failed
  const ChebyshevNet& net = *prepared.problem.net;
  const double ell = net.edgeLength();
  TargetTime t;
  auto meets = [&](const SolverMetrics& m) {
    return isFeasible(m, o) && m.objective() <= 1.01 * refObjective && m.maxDeviation <= refMaxDeviation + 0.05 * ell;
  };
  const IterationCallback stopAtTarget = [&](const SolverMetrics& shown, const std::vector<Vec3>& x) {
    // The coarse levels report their own metrics with the design's start.
    if (!meets(shown) || x == prepared.start) return true;
    // The check is the bench's, not the run's: its time (an exact measure
    // and a self-intersection test, 18 ms at 15k) is not counted.
    const auto tCheck = Clock::now();
    const SolverMetrics m = measure(prepared.problem, x, nullptr, effectiveThreads(o.threads));
    const bool met = meets(m) && startOverlaps.newCrossings(findSelfIntersections(net, x)) == 0;
    if (!met) {
      checking += std::chrono::duration<double>(Clock::now() - tCheck).count();
      return true;
    }
    t.seconds = std::chrono::duration<double>(tCheck - t0).count() - checking;
    t.iteration = shown.iteration;
    t.stage = shown.stage;
    return false;
  };
  runOptimization(state, req, stopAtTarget);
  return t;
}

// A candidate for the reference that uses the tolerances' slack, made
// exact: projected onto the constraints (the product's Gauss–Newton polish,
// edge error 10⁻⁶, shear 0.0005° beyond γmax), then the Newton stage's exact
// steps from there (no basin hop): the stationary point at exact constraints
// in the candidate's basin. Why: a penalty method ends with its constraints
// a little off, within a result's tolerances but using them, and the slack
// buys objective no exact point has: Ceres' default run on the 15k sphere
// ends 0.049% off on its edges at 0.000103042, 0.62% below ADMM's exact
// 0.000103683, and made exact it is 0.000103671. The projection alone would
// be unfair the other way: it moves the net by the least distance, not to
// the best exact point (0.000108047 there, +4.2%). Issue 12's reference is
// "Ceres run to convergence from the ADMM result, then polished". Empty when
// it does not get there. The steps have no wire contacts, as Ceres has none.
struct ExactPoint {
  SolverMetrics m;
  ChebyshevNet net{1.0};
};
std::optional<ExactPoint> madeExact(const DocumentState& state, const ChebyshevNet& net) {
  DocumentState s = state;
  s.nets[0].net = net;
  SolverOptions o;
  o.maxIterations = 0;
  o.edgeTolerance = 1e-6;
  o.shearToleranceDeg = 5e-4;
  const OptimizeOutcome polished = optimize(s, "admm", o);
  if (!isFeasible(polished.result.history.back(), o)) return std::nullopt;
  s.nets[0].net = polished.net;
  PreparedProblem p = prepareProblem(s, requestFor(s, "admm", SolverOptions{}));
  std::vector<Vec3> x = p.start;
  RefinementSettings rs;
  rs.timeLimitSeconds = 120;
  refineToStationaryPoint(p.problem, x, SolverOptions{}, rs);
  ExactPoint e;
  e.m = measure(p.problem, x, nullptr, effectiveThreads(0));
  if (!isFeasible(e.m, SolverOptions{})) return std::nullopt;
  e.net = polished.net;
  for (int v = 0; v < e.net.vertexCount(); ++v) e.net.setPosition(v, x[v]);
  return e;
}

// `start` knows the start's crossings and overlaps (sheets closer than the
// clearance): the same count of new crossings as ADMM's own guard.
Row rowOf(const OptimizeOutcome& out, const WireSeparation& start) {
  Row r;
  r.net = out.net;
  r.seconds = out.result.setupSeconds + out.result.solveSeconds;
  r.iterations = out.result.iterations;
  r.stop = out.result.stopReason;
  r.m = out.result.history.back();
  const auto pairs = findSelfIntersections(out.net);
  r.crossings = pairs.size();
  r.newCrossings = start.newCrossings(pairs);
  r.stationarity = out.stationarity;
  return r;
}

}  // namespace

// Nets up to this size also get the long ADMM reference run (the facade
// and the cap: seconds each).
constexpr int kLongAdmmVertices = 2000;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QString meshes = QStringLiteral(WM_SOURCE_DIR "/data/meshes/cgal");  // the CGAL meshes of ../shared/meshes, vendored
  bool large = false;
  int budget = 20000, referenceBudget = 5000;
  std::string only;  // run the cases whose name contains this
  int ceresVertexLimit = 100000;
  double admmTimeLimit = 0;  // --time-limit S: ADMM stops after S seconds (0: the stopping rule alone)
  double objectiveTolerance = SolverOptions{}.objectiveTolerance;  // --objective-tolerance T: ADMM's stopping rule
  bool details = false;  // --details: the ADMM run's details (where its time went) on stderr
  bool toTarget = false;  // --to-target: also the time ADMM's default run takes to meet the targets
  bool fresh = false;     // --fresh: and that time in a fresh process
  // --target OBJECTIVE MAX_DEVIATION (what --fresh runs): only ADMM's time
  // to these targets, on the cases --only names, printed as "target S
  // ITERATION STAGE, page faults N" lines. The child builds the case first
  // (a Cauchy net's integration frees memory the run may reuse), so its time
  // is a one-shot's at best.
  double targetObjective = 0, targetMaxDeviation = 0;
  std::map<std::string, double> admmSet;  // --set key=value: ADMM backend options
  const char* usage =
      "usage: bench_quality [--meshes DIR] [--large] [--only NAME] [--budget N] [--reference-budget N]\n"
      "                     [--ceres-up-to VERTICES] [--admm-only] [--time-limit S] [--objective-tolerance T] [--set KEY=VALUE]... [--details]\n"
      "                     [--to-target] [--fresh]\n";
  // An unknown argument ends the bench here, with what it takes: ignoring it
  // (a mistyped --only, a --help) started a run of half an hour.
  // A number for `option`, or an error naming it (std::stod alone says "stod").
  auto number = [](const std::string& option, const std::string& text) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size()) throw std::runtime_error(option + " wants a number, not '" + text + "'");
    return v;
  };
  auto count = [&](const std::string& option, const std::string& text) {
    const double v = number(option, text);
    if (v != std::floor(v) || v < 0 || v > 1e9) throw std::runtime_error(option + " wants a whole number ≥ 0, not '" + text + "'");
    return static_cast<int>(v);
  };
  try {
    for (int k = 1; k < argc; ++k) {
      const std::string a = argv[k];
      if (a == "--help" || a == "-h") {
        std::fputs(usage, stdout);
        return 0;
      }
      if (a == "--meshes" && k + 1 < argc) meshes = argv[++k];
      else if (a == "--large") large = true;
      else if (a == "--budget" && k + 1 < argc) budget = count(a, argv[++k]);
      else if (a == "--reference-budget" && k + 1 < argc) referenceBudget = count(a, argv[++k]);
      else if (a == "--only" && k + 1 < argc) only = argv[++k];
      else if (a == "--ceres-up-to" && k + 1 < argc) ceresVertexLimit = count(a, argv[++k]);
      else if (a == "--time-limit" && k + 1 < argc) admmTimeLimit = number(a, argv[++k]);
      else if (a == "--objective-tolerance" && k + 1 < argc) objectiveTolerance = number(a, argv[++k]);
      else if (a == "--admm-only") ceresVertexLimit = 0;
      else if (a == "--details") details = true;
      else if (a == "--to-target") toTarget = true;
      else if (a == "--fresh") fresh = true;
      else if (a == "--target" && k + 2 < argc) {
        targetObjective = number(a, argv[++k]);
        targetMaxDeviation = number(a, argv[++k]);
        if (!(targetObjective > 0) || !(targetMaxDeviation >= 0)) throw std::runtime_error("--target wants an objective > 0 and a deviation ≥ 0");
      }
      else if (a == "--set" && k + 1 < argc) {
        const std::string kv = argv[++k];
        const size_t eq = kv.find('=');
        if (eq == std::string::npos) throw std::runtime_error("--set wants key=value, not " + kv);
        admmSet[kv.substr(0, eq)] = number("--set " + kv.substr(0, eq), kv.substr(eq + 1));
      }
      else throw std::runtime_error("unknown argument '" + a + "' (or its value is missing)");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_quality: %s\n%s", e.what(), usage);
    return 2;
  }
  const QString data = QStringLiteral(WM_SOURCE_DIR "/data");
  std::vector<Case> cases = {recipeStart(data, "facade-coarse-to-fine.json"), recipeStart(data, "cap-phase-two.json"),
                             meshNet(meshes, "bull.off", QJsonArray{0, 0, 0.4}, 0.0046, "bull, ℓ = 0.0046"),
                             meshNet(meshes, "mushroom.off", QJsonArray{0, 0, 0.3}, 0.012, "mushroom (open), ℓ = 0.012"),
                             meshNet(meshes, "fandisk.off", QJsonArray{0, 0, 0.6}, 0.008, "fandisk, ℓ = 0.008"),
                             // The camel's flank, its outermost point in x: the sections
                             // along the body and around it cross there at a right angle.
                             meshNet(meshes, "camel.off", QJsonArray{0.15286, 0.16321, -0.10535}, 0.005, "camel, ℓ = 0.005",
                                     QJsonArray{0.15286, 0.16321, -0.10535}, QJsonArray{0, 1, 0}, QJsonArray{0, 0, 1}),
                             // The turbine blade (open, 2 boundary loops, 129 mm): sections along
                             // and across it at mid-span; ADMM stops on a fairness plateau there.
                             meshNet(meshes, "blade.off", QJsonArray{-0.21073, 78.5227, 2.07468}, 0.4, "blade (open), ℓ = 0.4",
                                     QJsonArray{-0.21073, 78.5227, 2.07468}, QJsonArray{1, 0, 0}, QJsonArray{0, 1, 0}),
                             // The horizons relief (open, two separate sheets, a saddle-like
                             // face): the sections z = 0 and x = −0.2 on the front sheet.
                             meshNet(meshes, "horizons.off", QJsonArray{-0.2, 0.05, 0}, 0.008,
                                     "horizons (open, two sheets), ℓ = 0.008", QJsonArray{-0.2, 0, 0}, QJsonArray{0, 0, 1},
                                     QJsonArray{1, 0, 0})};
  // The vase's zig-zag net (a cylinder from a closed diagonal loop).
  cases.push_back(zigZagNet(QJsonObject{{"op", "example"}, {"name", "vase"}}, QJsonArray{0, 0, 60}, QJsonArray{0, 0, 1},
                            QJsonArray{100, 0, 60}, 80, 2, "vase zig-zag (cylinder), ℓ = 2"));
  cases.push_back(sphere(122));
  if (large) {
    cases.push_back(meshNet(meshes, "bull.off", QJsonArray{0, 0, 0.4}, 0.0025, "bull, ℓ = 0.0025"));
    // 88k vertices, over the 60,000 the Newton stage stopped at until
    // session 21: ADMM's rule alone ends 12% above where the stage goes.
    cases.push_back(zigZagNet(QJsonObject{{"op", "open-guide"}, {"path", meshes + "/camel.off"}}, QJsonArray{0, 0, 0},
                              QJsonArray{0, 0, 1}, QJsonArray{0, 0.4, 0}, 80, 0.002, "camel zig-zag (cylinder), ℓ = 0.002"));
    // The same kind of net at 22k, and the §4.2.5 loop to it: integrated at
    // 2ℓ, optimized, subdivided (docs/performance.md, session 27: the loop
    // ended 12% lower per vertex than the direct net's refined result).
    const QJsonObject camel{{"op", "open-guide"}, {"path", meshes + "/camel.off"}};
    cases.push_back(zigZagNet(camel, QJsonArray{0, 0, 0}, QJsonArray{0, 0, 1}, QJsonArray{0, 0.4, 0}, 80, 0.004,
                              "camel zig-zag 22k (cylinder), ℓ = 0.004"));
    Case loop = zigZagNet(camel, QJsonArray{0, 0, 0}, QJsonArray{0, 0, 1}, QJsonArray{0, 0.4, 0}, 80, 0.008,
                          "camel zig-zag 22k via 2ℓ and subdivision, ℓ = 0.004");
    QJsonArray ops = loop.recipe["operations"].toArray();
    ops.append(QJsonObject{{"op", "optimize"}});
    ops.append(QJsonObject{{"op", "subdivide"}});
    loop.recipe["operations"] = ops;
    cases.push_back(loop);
    // A real scan in other units and of genus 2: the femur scaled to a 206 mm
    // diagonal, its Cauchy net at ℓ = 0.5 mm (36,348 vertices), whose start
    // overlaps itself in 509 cell pairs (the sheets of the four quadrants
    // meet round the bone). Started at the curves' other crossing
    // (`integrate --at "-24 10 0"`) the net has 32,838 vertices and its basin
    // hop is pinned by the crossing guard (docs/solvers.md, "Pinned steps").
    Case femur = meshNet(meshes, "femur.off", QJsonArray{-12, 10, 0}, 0.5, "femur in mm (genus 2), ℓ = 0.5 mm",
                         QJsonArray{0, 10, 0}, QJsonArray{0, 1, 0}, QJsonArray{0, 0, 1});
    QJsonArray femurOps = femur.recipe["operations"].toArray();
    femurOps[0] = QJsonObject{{"op", "open-guide"}, {"path", meshes + "/femur.off"}, {"unit", "mm"}, {"scale", 183}};
    femur.recipe["operations"] = femurOps;
    cases.push_back(femur);
    cases.push_back(sphere(480));
  }

  std::vector<std::string> targetLines;     // --to-target: one per case
  std::vector<std::string> referenceLines;  // how each case's reference was made
  std::printf("| case | vertices | backend | s | iterations | stop | edge err %% | shear +° | mean dev / ℓ | max dev / ℓ | objective | unbalanced %% | crossings (start) | new | gap to ref |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Case& c : cases) {
    if (!only.empty() && c.name.find(only) == std::string::npos) continue;
    DocumentState state;
    if (c.state) {
      state = c.state();
    } else {
      Document doc;
      std::ostringstream log;
      try {
        runRecipe(doc, c.recipe, c.base + "/bench.json", log);
      } catch (const std::exception& e) {
        std::printf("| %s | — | — | setup failed: %s |\n", c.name.c_str(), e.what());
        continue;
      }
      state = doc.state();
    }
    const ChebyshevNet& start = state.nets[0].net;
    const double ell = start.edgeLength();
    std::vector<Vec3> startPositions;
    for (const NetVertex& v : start.vertices()) startPositions.push_back(v.position);
    const WireSeparation startOverlaps(start, std::vector<char>(start.vertexCount(), 1), 0.1 * ell, startPositions);
    const size_t startCrossings = startOverlaps.startCrossings().size();
    // Ceres at this size takes hours (about 15 s an iteration at 230k): the
    // ADMM row alone, its gap against its own result's polish.
    const bool ceres = start.vertexCount() <= ceresVertexLimit;
    SolverOptions admmOptions;
    admmOptions.maxIterations = budget;
    admmOptions.timeLimitSeconds = admmTimeLimit;
    admmOptions.objectiveTolerance = objectiveTolerance;
    admmOptions.backendOptions = admmSet;
    if (targetObjective > 0) {  // the child of --fresh: this case's time to the given targets, nothing else
      // Its page faults too: on these virtual machines each costs ~8 µs.
      rusage before{}, after{};
      getrusage(RUSAGE_SELF, &before);
      const TargetTime t = timeToTarget(state, "admm", admmOptions, targetObjective, targetMaxDeviation, startOverlaps);
      getrusage(RUSAGE_SELF, &after);
      std::printf("target %.4f %d %s, page faults %ld\n", t.seconds, t.iteration, stageName(t.stage), after.ru_minflt - before.ru_minflt);
      continue;
    }
    try {
      // ADMM as the user runs it; then its result handed to Ceres.
      // The run's own memory (docs/performance.md): the high-water mark
      // above the resident size before it, the problem's construction
      // included; −1 where the kernel does not let the mark be reset.
      const bool peakReset = resetPeakResident();
      const double residentBefore = residentMiB("VmRSS");
      const OptimizeOutcome admm = optimize(state, "admm", admmOptions);
      std::fprintf(stderr, "%s: the ADMM run's own peak %.0f MiB\n", c.name.c_str(),
                   peakReset ? residentMiB("VmHWM") - residentBefore : -1.0);
      if (details) {
        for (const auto& [key, value] : admm.result.details) std::fprintf(stderr, "  %s: %g\n", key.c_str(), value);
        std::fprintf(stderr, "  optimality: %s\n", stationarityText(admm.stationarity).c_str());
        // The run's path: every 50th iteration's objective and constraints.
        for (size_t k = 49; k < admm.result.history.size(); k += 50) {
          const SolverMetrics& m = admm.result.history[k];
          std::fprintf(stderr, "  iteration %d (%.2f s): objective %.6g, edge error %.4f%%, shear %.4f° over\n", m.iteration,
                       m.seconds, m.objective(), 100 * m.maxEdgeError, m.maxShearViolationDeg);
        }
      }
      DocumentState afterAdmm = state;
      afterAdmm.nets[0].net = admm.net;
      SolverOptions refOptions;
      refOptions.maxIterations = referenceBudget;
      refOptions.edgeTolerance = 1e-4;
      refOptions.shearToleranceDeg = 0.01;
      const Row admmRow = rowOf(admm, startOverlaps);
      const Row ceresCold = ceres ? rowOf(optimize(state, "ceres", SolverOptions{}), startOverlaps) : Row{};
      const Row ref = ceres ? rowOf(optimize(afterAdmm, "ceres", refOptions), startOverlaps) : Row{};
      // Ceres holds no wire contacts, and on the cap its points cross, so
      // the best admissible point it gives is ADMM's own. On small nets a
      // second, contact-aware candidate: ADMM from the start with the
      // stopping rule 100× tighter and 5× the budget.
      const bool longAdmm = ceres && start.vertexCount() <= kLongAdmmVertices;
      SolverOptions longOptions = admmOptions;
      longOptions.maxIterations = 5 * budget;
      longOptions.objectiveTolerance = admmOptions.objectiveTolerance / 100;
      longOptions.stepTolerance = admmOptions.stepTolerance / 100;
      const Row longRow = longAdmm ? rowOf(optimize(state, "admm", longOptions), startOverlaps) : Row{};
      // The reference is the best admissible point known from this start:
      // feasible and without crossings the start did not have (Ceres has no
      // wire contacts and may fold the net through itself to get lower; that
      // net is not a result the product may return). Candidates: Ceres from
      // ADMM's result, Ceres from the start, ADMM's own result and, on small
      // nets, the long ADMM run. When no
      // Ceres point is admissible the gap is marked with the best feasible
      // one's as well.
      // Candidates within the reference tolerances (10× tighter than a
      // result's) compare as they ended; one that uses more of the slack is
      // compared made exact (madeExact), and must still be free of new
      // crossings there. ADMM's own ends exact, and its contacts are kept so.
      const auto feasibleRow = [&](const Row& r) { return isFeasible(r.m, SolverOptions{}); };
      const auto admissible = [&](const Row& r) { return feasibleRow(r) && r.newCrossings == 0; };
      const auto tight = [&](const SolverMetrics& m) { return isFeasible(m, refOptions); };
      struct Compared {
        SolverMetrics m;
        bool exact = false;  // made exact for the comparison
        int newCrossings = 0;
      };
      const auto compared = [&](const Row& r) -> std::optional<Compared> {
        if (tight(r.m)) return Compared{r.m, false, r.newCrossings};
        const auto e = madeExact(state, r.net);
        if (!e) return std::nullopt;
        return Compared{e->m, true, startOverlaps.newCrossings(findSelfIntersections(e->net))};
      };
      const std::optional<Compared> admmCompared = feasibleRow(admmRow) ? compared(admmRow) : std::nullopt;
      const bool admmAdmissible = admmCompared && admmCompared->newCrossings == 0 && admissible(admmRow);
      double refObjective = admmCompared ? admmCompared->m.objective() : admmRow.m.objective();
      double refMaxDeviation = admmCompared ? admmCompared->m.maxDeviation : admmRow.m.maxDeviation;
      std::string refName = "admm";
      bool refExact = admmCompared && admmCompared->exact;
      double refUnpolished = admmRow.m.objective(), refEdgeError = admmRow.m.maxEdgeError;
      double feasibleObjective = 0;
      for (const Row* r : {&ref, &ceresCold, &longRow}) {
        if (!ceres || (r == &longRow && !longAdmm)) break;
        if (!feasibleRow(*r)) continue;
        const std::optional<Compared> k = compared(*r);
        if (!k) continue;
        if (admissible(*r) && k->newCrossings == 0 && (!admmAdmissible || k->m.objective() < refObjective)) {
          refObjective = k->m.objective();
          refMaxDeviation = k->m.maxDeviation;
          refName = r == &ref ? "ceres from admm" : r == &ceresCold ? "ceres from the start" : "admm, rule 100× tighter";
          refExact = k->exact;
          refUnpolished = r->m.objective();
          refEdgeError = r->m.maxEdgeError;
        }
        // A feasible point that crosses itself is no reference, but the gap
        // to it is shown beside.
        if ((!admissible(*r) || k->newCrossings > 0) && (feasibleObjective == 0 || k->m.objective() < feasibleObjective))
          feasibleObjective = k->m.objective();
      }
      char refLine[400];
      if (refExact)
        std::snprintf(refLine, sizeof refLine, "- %s: %s's end made exact, %.6g (it ended at %.6g with edge error %.4f%%)",
                      c.name.c_str(), refName.c_str(), refObjective, refUnpolished, 100 * refEdgeError);
      else
        std::snprintf(refLine, sizeof refLine, "- %s: %s's end, %.6g (edge error %.4f%%)", c.name.c_str(), refName.c_str(),
                      refObjective, 100 * refEdgeError);
      referenceLines.push_back(refLine);
      auto print = [&](const char* backend, const Row& r) {
        char feasibleGap[64] = "";
        if (feasibleObjective > 0 && feasibleObjective < refObjective)
          std::snprintf(feasibleGap, sizeof feasibleGap, " (%+.2f%% to a feasible net that crosses itself)",
                        100 * (r.m.objective() - feasibleObjective) / feasibleObjective);
        std::printf("| %s | %d | %s | %.2f | %d | %s | %.4f | %.4f | %.4f | %.3f | %.6g | %s | %zu (%zu) | %d | %+.2f%%%s |\n",
                    c.name.c_str(), start.vertexCount(), backend, r.seconds, r.iterations, r.stop.c_str(),
                    100 * r.m.maxEdgeError, r.m.maxShearViolationDeg, r.m.meanDeviation / ell, r.m.maxDeviation / ell,
                    r.m.objective(), stationarityPercent(r.stationarity).c_str(), r.crossings, startCrossings, r.newCrossings,
                    100 * (r.m.objective() - refObjective) / refObjective, feasibleGap);
        std::fflush(stdout);
      };
      print("admm", admmRow);
      if (ceres) {
        print("ceres (from the start)", ceresCold);
        print("reference (ceres from admm)", ref);
      }
      if (longAdmm) print("reference (admm, rule 100× tighter)", longRow);
      if (toTarget) {
        const TargetTime t = timeToTarget(state, "admm", admmOptions, refObjective, refMaxDeviation, startOverlaps);
        char ceresText[96] = "—", ceresTargetText[160] = "—", freshText[96] = "", line[640];
        if (fresh) {
          // The same request in a new process: this program again, on this
          // case alone, with the targets just found. Its memory is fresh, as
          // a one-shot `wiremesh-cli optimize`'s is (a page costs ~8 µs to
          // fault in on the machines of docs/performance.md).
          QStringList args = {"--meshes", meshes, "--only", QString::fromStdString(c.name), "--budget", QString::number(budget),
                              "--objective-tolerance", QString::number(objectiveTolerance, 'g', 17), "--target",
                              QString::number(refObjective, 'g', 17), QString::number(refMaxDeviation, 'g', 17)};
          if (large) args << "--large";
          if (admmTimeLimit > 0) args << "--time-limit" << QString::number(admmTimeLimit, 'g', 17);
          for (const auto& [key, value] : admmSet) args << "--set" << QString::fromStdString(key) + "=" + QString::number(value, 'g', 17);
          QProcess child;
          child.start(QCoreApplication::applicationFilePath(), args);
          const bool ran = child.waitForFinished(-1) && child.exitStatus() == QProcess::NormalExit && child.exitCode() == 0;
          const QStringList words = QString::fromUtf8(child.readAllStandardOutput()).split('\n').filter("target ").value(0).split(' ');
          const double s = words.size() >= 2 ? words[1].toDouble() : -1;
          std::snprintf(freshText, sizeof freshText,
                        !ran ? " (fresh process failed)" : s > 0 ? " (fresh process %.2f)" : " (fresh process: not reached)", s);
        }
        if (ceres && t.seconds > 0) {
          std::snprintf(ceresText, sizeof ceresText, "%.2f (%.1f×)", ceresCold.seconds, ceresCold.seconds / t.seconds);
          // Ceres to the same targets, from the start, with no iteration
          // budget and ten times ADMM's time: if it is not there by then,
          // ADMM is at least 10× faster to them.
          SolverOptions co;
          co.maxIterations = 1000000;
          co.timeLimitSeconds = 10 * t.seconds;
          const TargetTime tc = timeToTarget(state, "ceres", co, refObjective, refMaxDeviation, startOverlaps);
          if (tc.seconds > 0)
            std::snprintf(ceresTargetText, sizeof ceresTargetText, "%.2f at iteration %d (%.1f×)", tc.seconds, tc.iteration,
                          tc.seconds / t.seconds);
          else
            std::snprintf(ceresTargetText, sizeof ceresTargetText, "not within %.1f s (≥ 10×)", co.timeLimitSeconds);
        }
        if (t.seconds < 0)
          std::snprintf(line, sizeof line, "| %s | %d | not reached | — | %.2f | %s | %s |", c.name.c_str(), start.vertexCount(),
                        admmRow.seconds, ceresText, ceresTargetText);
        else
          std::snprintf(line, sizeof line, "| %s | %d | %.2f%s | %d (%s) | %.2f | %s | %s |", c.name.c_str(), start.vertexCount(),
                        t.seconds, freshText, t.iteration, stageName(t.stage), admmRow.seconds, ceresText, ceresTargetText);
        targetLines.push_back(line);
      }
    } catch (const std::exception& e) {
      std::printf("| %s | %d | — | failed: %s |\n", c.name.c_str(), start.vertexCount(), e.what());
    }
  }
  std::printf("\nReferences (the admissible candidate of least objective; one outside the reference tolerances, edge "
              "0.01%% and shear 0.01°, compared made exact: projected onto the constraints, then Newton's exact steps):\n\n");
  for (const std::string& l : referenceLines) std::printf("%s\n", l.c_str());
  if (toTarget) {
    // The run goes on after it meets the targets (the Newton stage and the
    // hop look for lower points); this is when a Stop would have kept a
    // result that meets them.
    std::printf("\nTime to the targets (feasible, within 1%% of the reference, max deviation within its + 0.05ℓ, no new "
                "crossings), wall clock from the request:\n\n");
    std::printf("| case | vertices | admm s to target | at iteration (stage) | admm s, whole run | ceres from the start s (÷ admm to "
                "target) | ceres to the targets s, no budget (÷ admm) |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (const std::string& l : targetLines) std::printf("%s\n", l.c_str());
  }
  return 0;
}
