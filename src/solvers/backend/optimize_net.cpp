#include "solvers/backend/optimize_net.h"

#include <chrono>
#include <ostream>

#include "core/error.h"
#include "document/commands.h"
#include "solvers/admm/wire_separation.h"
#include "solvers/backend/constraint_polish.h"
#include "spatial/guide_cache.h"
#include "spatial/self_intersections.h"

namespace wm {

OptimizeRequest optimizeRequestFrom(const DesignSettings& s, int net) {
  OptimizeRequest r;
  r.net = net;
  r.problem.fairnessWeight = s.fairnessWeight;
  r.problem.shearLimit = s.shearLimit;
  r.solver.maxIterations = s.iterations;
  return r;
}

PreparedProblem prepareProblem(const DocumentState& state, const OptimizeRequest& req) {
  if (!state.guide) throw WireMeshError(ErrorKind::Usage, "optimize: there is no guide surface");
  if (req.net < 0 || req.net >= static_cast<int>(state.nets.size()))
    throw WireMeshError(ErrorKind::Usage, "optimize: there is no net " + std::to_string(req.net) + " (the design has " +
                                              std::to_string(state.nets.size()) + ")");
  validateSolverOptions(req.solver);
  auto ctx = guideContext(state.guide);
  const ChebyshevNet& net = state.nets[req.net].net;
  PreparedProblem out;
  out.keepAlive = ctx;
  out.problem.net = &net;
  out.problem.guide = state.guide.get();
  out.problem.weights = state.weights;
  out.problem.bvh = &ctx->queries->bvh();
  out.problem.settings = req.problem;
  out.problem.build();
  out.start.reserve(net.vertexCount());
  for (const NetVertex& v : net.vertices()) out.start.push_back(v.position);
  return out;
}

namespace {

// The KKT residual of `positions`, with the contacts within 1.05δ as rows
// where `clearance` (× ℓ) is above 0; contacts closer than `exemptBelow` × δ
// at `start` are the design's overlaps (no rows).
Stationarity stationarityWithContacts(const WireMeshProblem& p, const std::vector<Vec3>& positions, const std::vector<Vec3>& start,
                                      double clearance, double exemptBelow, const SolverOptions& options,
                                      const std::vector<std::pair<int, int>>* startCrossings = nullptr,
                                      const std::vector<int>& guardHeld = {}) {
  std::vector<ConstraintRow> contacts;
  if (clearance > 0 && static_cast<int>(positions.size()) == p.vertexCount && static_cast<int>(start.size()) == p.vertexCount) {
    std::vector<char> movable(p.vertexCount, 0);
    for (int v : p.vertexOf) movable[v] = 1;
    const double delta = clearance * p.edgeLength;
    const WireSeparation separation(*p.net, std::move(movable), exemptBelow * delta, start, effectiveThreads(options.threads),
                                    startCrossings);
    contacts = separation.contactRows(positions, 1.05 * delta);
  }
  const std::vector<ConstraintRow>* rows = contacts.empty() ? nullptr : &contacts;
  Stationarity out = stationarityOrNot(p, positions, options.shearToleranceDeg, nullptr, rows);
  // The guard's held vertices as pinned: the residual that is not its reaction.
  if (!out.measured || guardHeld.empty()) return out;
  std::vector<char> fixed(p.vertexOf.size(), 0);
  int held = 0;
  for (int v : guardHeld) {
    const int k = v >= 0 && v < static_cast<int>(p.variableOf.size()) ? p.variableOf[v] : -1;
    if (k >= 0 && !fixed[k]) fixed[k] = 1, ++held;
  }
  if (held > 0) {
    const Stationarity pinned = stationarityOrNot(p, positions, options.shearToleranceDeg, &fixed, rows);
    if (pinned.measured) {
      out.guardHeld = held;
      out.guardPinnedRelative = pinned.relative();
    }
  }
  return out;
}

double clearanceOf(const SolverBackend& backend, const SolverOptions& options) {
  for (const BackendOption& b : backend.capabilities().options)
    if (b.key == "clearance") return options.option(b.key, b.defaultValue);
  return 0;
}

}  // namespace

Stationarity resultStationarity(const SolverBackend& backend, const PreparedProblem& prepared,
                                const std::vector<Vec3>& positions, const SolverOptions& options,
                                const std::vector<int>& guardHeld) {
  // The start decides which contacts are constraints: those inside its
  // overlaps slide (wire_separation.h).
  return stationarityWithContacts(prepared.problem, positions, prepared.start, clearanceOf(backend, options), 1, options, nullptr,
                                  guardHeld);
}

Stationarity savedNetStationarity(const DocumentState& state, int net, const std::vector<std::pair<int, int>>* crossings) {
  const OptimizeRequest req = optimizeRequestFrom(state.settings, net);
  const PreparedProblem prepared = prepareProblem(state, req);
  const auto backend = SolverRegistry::global().get(req.backend);
  // A result's contacts may sit a little inside δ (the Newton stage allows
  // 5%): only those closer than 0.9δ are taken for the design's overlaps.
  // The vertices the run's crossing guard held, where the net is still the
  // run's result (NetLayer::guardHeld): its residual reads as the run's.
  return stationarityWithContacts(prepared.problem, prepared.start, prepared.start, clearanceOf(*backend, req.solver), 0.9, req.solver,
                                  crossings, state.nets[net].guardHeld);
}

OptimizeOutcome runOptimization(const DocumentState& state, const OptimizeRequest& req, const IterationCallback& callback,
                                const SolverRegistry* registry) {
  const auto backend = (registry ? *registry : SolverRegistry::global()).get(req.backend);
  validateBackendOptions(*backend, req.solver);
  const PreparedProblem prepared = prepareProblem(state, req);
  OptimizeOutcome out{state.nets[req.net].net, backend->solve(prepared.problem, prepared.start, req.solver, callback),
                      req.solver, Stationarity{}};
  // Feasible where a small step makes it so (§4.2.4's constraints are what is
  // fabricated): the polish moves a slightly infeasible result by the least
  // displacement that meets them, for every backend alike.
  // A Stop anywhere in the run (ADMM's iterations, "cancelled"; its coarse
  // levels, "cancelled (in the coarse levels)") keeps the result as it was:
  // no polish, and no residual to wait for (2.7 s at 230k) after a Stop.
  const bool cancelled = wasCancelled(out.result);
  if (req.solver.polish && !cancelled && !out.result.history.empty()) {
    const std::vector<Vec3> unpolished = out.result.positions;
    PolishReport polish = polishConstraints(prepared.problem, out.result.positions, req.solver);
    // The polish moves by less than a few percent of ℓ, but where wires are
    // held δ apart that can be through each other: then it is undone.
    if (polish.attempted && polish.maxMove > 0) {
      const ChebyshevNet& net = *prepared.problem.net;
      if (newSelfIntersections(findSelfIntersections(net, unpolished), findSelfIntersections(net, out.result.positions)) > 0) {
        out.result.positions = unpolished;
        polish.attempted = false;
        out.result.details.emplace_back("constraint polish undone: it crossed wires", 1);
      }
    }
    if (polish.attempted) {
      SolverMetrics m = measure(prepared.problem, out.result.positions, nullptr, effectiveThreads(req.solver.threads));
      const SolverMetrics& last = out.result.history.back();
      m.stage = last.stage;
      m.iteration = last.iteration;
      m.seconds = last.seconds;
      m.primalResidual = last.primalResidual;
      m.dualResidual = last.dualResidual;
      m.penalty = last.penalty;
      out.result.history.back() = m;
      out.result.details.emplace_back("constraint polish steps", polish.steps);
      out.result.details.emplace_back("constraint polish max move / ℓ", polish.maxMove / prepared.problem.net->edgeLength());
      if (polish.feasible) out.result.stopReason += ", then polished";
    }
  }
  // Whether the result is a stationary point, not only where the steps
  // stopped mattering (issue 12's "real convergence"): the same measure for
  // every backend, corners within the shear tolerance counting as at γmax.
  if (!cancelled && !out.result.history.empty()) {
    const auto t = std::chrono::steady_clock::now();
    out.stationarity = resultStationarity(*backend, prepared, out.result.positions, req.solver, out.result.guardHeldVertices);
    out.result.details.emplace_back("stationarity (s)", std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());
  }
  for (int v = 0; v < out.net.vertexCount(); ++v) out.net.setPosition(v, out.result.positions[v]);
  return out;
}

bool OptimizeOutcome::feasible() const { return result.history.empty() || isFeasible(result.history.back(), options); }

std::string OptimizeOutcome::infeasibility() const {
  return result.history.empty() ? std::string() : infeasibilityText(result.history.back(), options);
}

void applyOptimization(Document& doc, int net, const OptimizeOutcome& outcome) {
  const SolverMetrics& m = outcome.result.history.empty() ? SolverMetrics{} : outcome.result.history.back();
  QString text = QStringLiteral("Optimize net %1 with %2: %3 iterations, %4, edge error %5%")
                     .arg(net + 1)
                     .arg(QString::fromStdString(outcome.result.backend))
                     .arg(outcome.result.iterations)
                     .arg(QString::fromStdString(outcome.result.stopReason))
                     .arg(100 * m.maxEdgeError, 0, 'g', 3);
  // The History says how stationary the kept result is, as the dock and the
  // CLI do: an entry read later should not claim more than they did.
  if (outcome.stationarity.measured) {
    text += QStringLiteral(", KKT residual %1%").arg(QString::fromStdString(stationarityPercent(outcome.stationarity)));
    // Where the crossing guard held the net, the part that is not its
    // reaction, as the dock and the CLI say (a 58k mushroom net: 30%, 0.347%).
    if (outcome.stationarity.guardHeld > 0)
      text += QStringLiteral(" (%1% with the crossing guard's %2 %3 pinned)")
                  .arg(100 * outcome.stationarity.guardPinnedRelative, 0, 'g', 3)
                  .arg(outcome.stationarity.guardHeld)
                  .arg(outcome.stationarity.guardHeld == 1 ? QStringLiteral("vertex") : QStringLiteral("vertices"));
  }
  if (!outcome.feasible()) text += QStringLiteral(" — INFEASIBLE (%1)").arg(QString::fromStdString(outcome.infeasibility()));
  doc.push(new ReplaceNetCommand(&doc, net, outcome.net, text, outcome.result.guardHeldVertices));
}

}  // namespace wm
