#pragma once
// "Optimize" as a document operation (§4.2.4): run a solver backend (ADMM by
// default) on one of the design's nets and replace it through one undoable
// ReplaceNetCommand.
// The run itself is a pure function of the design, so the GUI runs it in a
// worker thread; a failed or cancelled run leaves the document unchanged.

#include <memory>

#include "document/document.h"
#include "solvers/backend/solver_backend.h"
#include "solvers/backend/stationarity.h"

namespace wm {

struct OptimizeRequest {
  int net = 0;
  WireMeshProblemSettings problem;  // w_fair, W scale, γmax, pins
  std::string backend = "admm";     // a name in the SolverRegistry
  SolverOptions solver;
};

// The settings a design implies (w_fair, γmax, iteration budget).
OptimizeRequest optimizeRequestFrom(const DesignSettings& s, int net = 0);

struct OptimizeOutcome {
  ChebyshevNet net;        // the optimized net (same topology)
  SolveResult result;
  SolverOptions options;   // what it ran with (its tolerances judge feasibility)
  // How near the kept result is to a KKT point (stationarity.h), measured
  // for every backend alike once it has run; not for a cancelled run
  // (`stationarity.measured` says).
  Stationarity stationarity;
  // Whether the kept result meets the constraint tolerances, and if not what
  // failed by how much (for the CLI's exit code 10, recipes and History).
  bool feasible() const;
  std::string infeasibility() const;
};

// The problem a request poses on a design, with what it points into kept
// alive: the same problem for every backend (the comparison relies on it).
struct PreparedProblem {
  std::shared_ptr<const void> keepAlive;  // the guide context (its BVH)
  WireMeshProblem problem;
  std::vector<Vec3> start;
};
// Throws WireMeshError(Usage): no guide, no such net.
PreparedProblem prepareProblem(const DocumentState& state, const OptimizeRequest& request);

// The KKT residual of a backend's result on the problem (stationarity.h),
// corners within the shear tolerance counting as at γmax. Where the backend
// holds wires apart (its "clearance" option, × ℓ, above 0: ADMM's 0.1 by
// default) its contacts within 5% of δ are inequality rows too: the
// Newton stage refuses a step that brings one nearer than that, and ADMM
// pushes them to δ. Where the backend held vertices against crossings
// (`guardHeld`, SolveResult::guardHeldVertices) it is measured again with
// them pinned (Stationarity::guardPinnedRelative). An unmeasurable result
// (Numerical) is returned unmeasured.
Stationarity resultStationarity(const SolverBackend& backend, const PreparedProblem& prepared,
                                const std::vector<Vec3>& positions, const SolverOptions& options,
                                const std::vector<int>& guardHeld = {});

// The KKT residual of a design's net as it is, against the problem
// "optimize" with the design's settings would solve (the default backend's
// clearance included): whether a saved net is an optimum's candidate, for
// the analysis. Contacts closer than 0.9δ count as the design's overlaps.
// Where the net is still an optimization's result (its layer's guardHeld),
// the residual with those vertices pinned is measured too, as the run's.
// `crossings` (optional): the net's self-intersecting cell pairs, when the
// caller has found them already (the analysis has).
// Throws WireMeshError(Usage): no guide, no such net.
Stationarity savedNetStationarity(const DocumentState& state, int net,
                                  const std::vector<std::pair<int, int>>* crossings = nullptr);

// Throws WireMeshError: Usage (no guide, no such net, bad settings), Numerical (diverged).
// The backend is looked up in `registry` (the global one when null).
OptimizeOutcome runOptimization(const DocumentState& state, const OptimizeRequest& request,
                                const IterationCallback& callback = {}, const SolverRegistry* registry = nullptr);
void applyOptimization(Document& doc, int net, const OptimizeOutcome& outcome);

}  // namespace wm
