#include "solvers/admm/admm_backend.h"

#include "solvers/admm/admm_solver.h"
#include "solvers/admm/coarse_to_fine.h"

#include <chrono>
#include <future>
#include <memory>

namespace wm {
namespace {

constexpr size_t kSmallProblemVariables = 2000;
// Coarse levels are made while a level has this many variables, so a net of
// twice as many has at least one (the 15k sphere: 3721 and 961 vertices).
constexpr int kCoarseLevelVariables = 2000;

// §4.2.4's problem is not convex, and which basin ADMM ends in depends on its
// path: on the cap's 679-vertex Phase II start the plain iteration ends 5.9%
// below the accelerated one (1396.54 against 1484.59, both feasible and free
// of crossings), on the facade's 0.04% above it (docs/solvers.md, Anderson).
// Where a run costs seconds — a small net started as a net, whose first,
// accelerated run converged — the plain path runs too, within what is left of
// the iteration budget and the time limit, and the lower admissible end is
// kept (a two-start). A Stop during it keeps the first path's result.
constexpr size_t kTwoPathVertices = kSmallProblemVariables;

struct TwoPaths {
  bool ran = false, keptPlain = false;
  double accelerated = 0, plain = 0;  // the two ends' objectives
};

TwoPaths lowerOfTwoPaths(const WireMeshProblem& problem, const std::vector<Vec3>& start, const SolverOptions& o,
                         const AdmmSettings& s, bool warmStarted, const IterationCallback& callback, AdmmResult& r) {
  TwoPaths t;
  const bool converged = r.stopReason.rfind("converged", 0) == 0 && r.refinement.stop != "stopped";
  const int budgetLeft = s.maxIterations - r.iterations;
  const double timeLeft = s.timeLimitSeconds > 0 ? s.timeLimitSeconds - r.solveSeconds : 1;
  const bool small = problem.vertexOf.size() < kTwoPathVertices;
  if (o.option("twoPaths", 1) == 0 || !s.anderson || warmStarted || !small || !converged || budgetLeft <= 0 || timeLeft <= 0 ||
      r.history.empty())
    return t;
  AdmmSettings plain = s;
  plain.anderson = false;
  plain.maxIterations = budgetLeft;
  if (s.timeLimitSeconds > 0) plain.timeLimitSeconds = timeLeft;
  // The plot goes on from the first path's iterations and time.
  const int offset = r.history.back().iteration;
  const double tOffset = r.solveSeconds;
  bool stopped = false;
  const IterationCallback shifted = [&](const SolverMetrics& m, const std::vector<Vec3>& x) {
    if (!callback) return true;
    SolverMetrics shown = m;
    shown.iteration += offset;
    shown.seconds += tOffset;
    stopped = stopped || !callback(shown, x);
    return !stopped;
  };
  AdmmResult q = AdmmSolver(problem, plain).solve(start, shifted);
  t.ran = true;
  t.accelerated = r.history.back().objective();
  t.plain = q.history.empty() ? 0 : q.history.back().objective();
  const auto admissible = [&](const AdmmResult& a) {
    return !a.history.empty() && isFeasible(a.history.back(), o) && a.newCrossings == 0;
  };
  t.keptPlain = !stopped && admissible(q) && (!admissible(r) || t.plain < t.accelerated);
  // The history holds both paths; its last entry measures the kept result
  // (the plain path's last already does).
  const SolverMetrics firstEnd = r.history.back();
  std::vector<SolverMetrics> history = std::move(r.history);
  for (SolverMetrics m : q.history) {
    m.iteration += offset;
    m.seconds += tOffset;
    history.push_back(m);
  }
  if (!t.keptPlain) {
    SolverMetrics end = firstEnd;
    end.stage = history.back().stage;
    end.iteration = history.back().iteration;
    end.seconds = history.back().seconds;
    history.back() = end;
  }
  const int iterations = r.iterations + q.iterations;
  const double seconds = tOffset + q.solveSeconds;
  if (t.keptPlain) {
    q.stopReason += ", the lower of two paths (plain ADMM)";
    r = std::move(q);
  } else {
    r.stopReason += stopped ? ", then stopped during a second, plain path (the first path's result kept)"
                            : ", the lower of two paths (accelerated)";
  }
  r.history = std::move(history);
  r.iterations = iterations;
  r.solveSeconds = seconds;
  return t;
}

class AdmmBackend final : public SolverBackend {
 public:
  std::string name() const override { return "admm"; }
  std::string title() const override { return "ADMM projection solver"; }
  std::string version() const override { return "2.0"; }
  BackendCapabilities capabilities() const override {
    BackendCapabilities c;
    c.hardPins = true;
    c.shearLimitIsInequality = true;
    c.edgeLengthIsConstraint = true;
    c.multiThreaded = true;
    c.timeLimit = true;
    c.options = {
        {"anderson", "Anderson acceleration", 1, 0, 1, true, "accelerate the fixed-point iteration (Zhang et al. 2019)"},
        {"andersonMemory", "Anderson memory", 5, 1, 8, false, "how many past steps the extrapolation uses", true},
        {"penalty", "Penalty μ", 0, 0, 1e6, false, "ADMM penalty; 0: 10 × (closeness weight + w_fair)"},
        {"dualTolerance", "Dual residual tolerance", 3e-3, 1e-8, 1, false,
         "converged needs the mean relative dual residual ‖z − z_prev‖/‖u‖ of the last 50 iterations below this"},
        {"fairnessInMatrix", "Fairness in the matrix", 0, 0, 1, true,
         "the paper's global step (w_fair·FᵀF factored) instead of the linearized one"},
        {"clearance", "Wire clearance (× ℓ)", 0.1, 0, 1, false,
         "wires of cells that share no vertex stay this far apart, so the run makes no self-intersection; 0: off"},
        {"newton", "Newton refinement", 1, 0, 1, true,
         "after the iterations, SQP (Newton) steps to the stationary point, kept when feasible, lower and free of new crossings"},
        {"newtonContinuation", "Basin hop: penalty levels", 6, 0, 8, false,
         "after the Newton steps, a basin hop: up to this many levels of penalty continuation (the constraints made soft, "
         "then tightened ×10 a level) and Newton steps again, kept when lower; 0: no hop", true},
        {"newtonMaxFactor", "Newton: largest factor (10⁶ entries)", RefinementSettings{}.maxFactorEntries / 1e6, 0, 1e4, false,
         "the Newton steps and the basin hop are skipped (and the stop reason says so) where CHOLMOD's analysis predicts "
         "a larger factor: 8 bytes an entry, about 56 for an 88k-vertex net"},
        {"newtonMaxVertices", "Newton: most vertices", static_cast<double>(kMaxRefinementVariables), 0, 1e7, false,
         "the Newton steps and the basin hop are skipped (and the stop reason says so) on nets with more variable "
         "vertices, before their system is built; raise it with newtonMaxFactor where memory and time allow", true},
        {"newtonHandOver", "Newton: hand over a crawl (% per 50 iterations)", 100 * AdmmSettings{}.newtonHandOver, 0, 10,
         false,
         "after 1000 iterations, a feasible run whose objective falls by less than this percentage of itself in each "
         "of three 50-iteration windows running stops and hands over to the Newton steps (nets of 2000 vertices or "
         "more that they refine); 0: never"},
        {"twoPaths", "Two paths on small nets", 1, 0, 1, true,
         "on nets under 2000 vertices started as nets, also run plain ADMM after a converged accelerated run and keep "
         "the lower admissible end (the path decides the basin)"},
        {"coarseToFine", "Coarse-to-fine start", 1, 0, 2, false,
         "solve coarse levels of the net (every other vertex, 2ℓ) first and start from their result: 0 never, "
         "1 when the start is not a net (edge error over 1%) and has 4000 variables or more, 2 for every start of that size",
         true},
    };
    return c;
  }
  SolveResult solve(const WireMeshProblem& problem, const std::vector<Vec3>& start, const SolverOptions& o,
                    const IterationCallback& callback) const override {
    const auto tCall = std::chrono::steady_clock::now();
    AdmmSettings s = AdmmSettings::from(o);
    // "Every core" means one for a small net: below a few thousand variables
    // an iteration is shorter than waking the other threads (passive
    // waiting, solvers/backend/openmp_wait_policy.h): the facade's 204-vertex Phase II
    // start took 3.69 s on 2 threads and 1.67 s on 1.
    s.threads = o.threads > 0 || problem.vertexOf.size() >= kSmallProblemVariables ? effectiveThreads(o.threads) : 1;
    // Coarse levels first where the start is far from a net
    // (solvers/admm/coarse_to_fine.h). The fine level's matrix does not
    // depend on them: it is assembled and factored on another thread while
    // they run, on the core the coarsest level leaves idle (it runs on one:
    // 0.33 s on the 15k sphere, whose fine factorization takes 0.1 s; at
    // 230k the factorization takes 3 s of the levels' 9).
    const int coarseMode = static_cast<int>(o.option("coarseToFine", 1));
    CoarseToFineReport levels;
    std::vector<Vec3> warm;
    std::unique_ptr<AdmmSolver> fine;
    if (coarseMode > 0 && problem.vertexOf.size() >= 2 * static_cast<size_t>(kCoarseLevelVariables)) {
      std::future<std::unique_ptr<AdmmSolver>> building =
          std::async(std::launch::async, [&problem, s] {
            auto solver = std::make_unique<AdmmSolver>(problem, s);
            solver->prepareIterationMemory();
            return solver;
          });
      CoarseToFineSettings cs;
      cs.minLevelVariables = kCoarseLevelVariables;
      if (coarseMode == 2) cs.startEdgeError = 0;
      try {
        warm = coarseToFineStart(problem, start, s, cs, callback, &levels);
      } catch (...) {
        if (building.valid()) building.wait();
        throw;
      }
      fine = building.get();
    } else {
      fine = std::make_unique<AdmmSolver>(problem, s);
    }
    int levelIterations = 0;
    for (const CoarseLevelReport& l : levels.levels) levelIterations += l.iterations;
    s.warmStart = levels.used;
    if (levels.cancelled) s.maxIterations = 0;
    if (s.timeLimitSeconds > 0 && !levels.levels.empty())
      s.timeLimitSeconds = std::max(1e-3, s.timeLimitSeconds - levels.seconds);
    // The plot goes on from the levels' iterations and time.
    IterationCallback fineCallback = callback;
    if (callback && !levels.levels.empty())
      fineCallback = [&](const SolverMetrics& m, const std::vector<Vec3>& x) {
        SolverMetrics shown = m;
        shown.iteration += levelIterations;
        shown.seconds += levels.seconds;
        return callback(shown, x);
      };
    AdmmSolver& solver = *fine;
    solver.setRunSettings(s);
    AdmmResult r = levels.used ? solver.solve(warm, fineCallback, &start) : solver.solve(start, fineCallback);
    const TwoPaths paths = lowerOfTwoPaths(problem, start, o, s, levels.used, fineCallback, r);
    // Set-up is the rest of the call: the levels, the fine matrix's assembly
    // and factorization where the levels did not hide it, and the solve's
    // own preparation.
    r.setupSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - tCall).count() - r.solveSeconds;
    if (levels.cancelled) r.stopReason = "cancelled (in the coarse levels)";
    else if (levels.used) r.stopReason += " (from the coarse levels)";
    // ADMM's stopping rule alone can hold far above the optimum (an 88k
    // cylinder net on the camel: 12% above where the Newton stage goes), so
    // a run the stage skipped for its size says so, last.
    if (!r.refinement.skipped.empty()) r.stopReason += "; not refined by Newton steps: " + r.refinement.skipped;
    SolveResult out = std::move(r);  // ADMM's statistics go in as details
    out.backend = name();
    if (r.refinement.accepted) out.guardHeldVertices = r.refinement.heldNetVertices;
    out.details = {{"penalty μ", solver.penalty()},
                   {"factorization (s)", r.factorSeconds},
                   {"Anderson steps rejected", static_cast<double>(r.andersonRejected)}};
    // Where the (fine) run's time went, for the report's details and bench_quality --details.
    out.details.emplace_back("setup (s)", r.setupSeconds - levels.seconds);
    out.details.emplace_back("iterations (s)", r.solveSeconds - r.refinement.seconds);
    for (const auto& [what, t] : {std::pair<const char*, double>{"projections and duals", r.tProject},
                                  {"right-hand side", r.tTargets}, {"back-substitution", r.tBacksolve},
                                  {"metrics and their closest points", r.tMeasure}, {"Anderson", r.tAnderson}})
      out.details.emplace_back(std::string("of which ") + what + " (s)", t);
    if (!levels.levels.empty()) {
      out.details.emplace_back("coarse levels", static_cast<double>(levels.levels.size()));
      out.details.emplace_back("coarsest level vertices", levels.levels.front().vertices);
      out.details.emplace_back("coarse level iterations", levelIterations);
      out.details.emplace_back("coarse levels (s)", levels.seconds);
      if (!levels.used && !levels.cancelled) out.details.emplace_back("coarse levels not used: " + levels.skipped, 1);
      if (r.contactsFromWarmStart) out.details.emplace_back("wire contacts from the coarse levels' net", 1);
    }
    if (!r.handOverRefused.empty()) out.details.emplace_back("crawl not handed to Newton (the iterations went on): " + r.handOverRefused, 1);
    if (!r.refinement.skipped.empty()) out.details.emplace_back("Newton stage skipped: " + r.refinement.skipped, 1);
    if (r.refinement.attempted) {
      out.details.emplace_back("Newton steps (" + r.refinement.stop + ")", r.refinement.steps);
      out.details.emplace_back("Newton factorizations", r.refinement.factorizations);
      if (r.refinement.stationarityChecks > 0)
        out.details.emplace_back("Newton KKT checks of the window rule", r.refinement.stationarityChecks);
      if (!r.refinement.hopStop.empty()) {
        out.details.emplace_back("Newton exact steps ended at objective", r.refinement.exactObjective);
        out.details.emplace_back("basin hop (s)", r.refinement.hopSeconds);
        out.details.emplace_back("basin hop: penalty-continuation steps", r.refinement.continuationSteps);
        if (r.refinement.continuationObjective > 0)
          out.details.emplace_back("basin hop: objective after the continuation", r.refinement.continuationObjective);
        out.details.emplace_back(r.refinement.hopAccepted ? "basin hop kept (" + r.refinement.hopStop + "), objective"
                                                          : "basin hop not kept (" + r.refinement.hopStop + "), objective",
                                 r.refinement.hopObjective);
      }
      if (r.refinement.heldVertices > 0)
        out.details.emplace_back("Newton vertices held where a step crossed wires", r.refinement.heldVertices);
      // Of the steps that made the kept result only (the KKT residual takes
      // these as the guard's): the count above is every attempt's.
      if (!out.guardHeldVertices.empty())
        out.details.emplace_back("vertices where the crossing guard refused the kept result's steps",
                                 static_cast<double>(out.guardHeldVertices.size()));
      out.details.emplace_back("Newton (s)", r.refinement.seconds);
      out.details.emplace_back("Newton factorizing (s)", r.refinement.factorSeconds);
      if (r.refinement.accepted)
        out.details.emplace_back("Newton objective change %", 100 * (r.refinement.objectiveAfter / r.refinement.objectiveBefore - 1));
      else
        out.details.emplace_back("Newton result not kept: " + r.refinement.rejected, 1);
    }
    if (paths.ran) {
      out.details.emplace_back("two paths: accelerated objective", paths.accelerated);
      out.details.emplace_back("two paths: plain objective", paths.plain);
      out.details.emplace_back(paths.keptPlain ? "two paths: kept the plain one" : "two paths: kept the accelerated one", 1);
    }
    if (s.clearance > 0) {
      out.details.emplace_back("wire contacts pushed apart", r.separationPushes);
      out.details.emplace_back("kept iterates that crossed the net", r.crossingsRejected);
      out.details.emplace_back(kNewCrossingsDetail, r.newCrossings);
      out.details.emplace_back("contact lists made", r.separationRebuilds);
      out.details.emplace_back("separation (s)", r.tSeparation);
    }
    return out;
  }
};

}  // namespace

std::shared_ptr<const SolverBackend> makeAdmmBackend() { return std::make_shared<AdmmBackend>(); }

}  // namespace wm
