#pragma once
// "Optimize" as a document operation (§4.2.4): run the ADMM solver on one of
// the design's nets and replace it through one undoable ReplaceNetCommand.
// The run itself is a pure function of the design, so the GUI runs it in a
// worker thread; a failed or cancelled run leaves the document unchanged.

#include <memory>

#include "model/document.h"
#include "model/recipe.h"
#include "solvers/admm_solver.h"

namespace wm {

class GuideDistanceField;

struct OptimizeRequest {
  int net = 0;
  WireMeshProblemSettings problem;  // w_fair, W scale, γmax, pins
  AdmmSettings solver;
  int fieldResolution = 128;        // distance grid cells along the longest axis
};

// The settings a design implies (w_fair, γmax, iteration budget).
OptimizeRequest optimizeRequestFrom(const DesignSettings& s, int net = 0);

// The guide's distance grid, cached per guide and resolution.
std::shared_ptr<const GuideDistanceField> distanceFieldFor(const std::shared_ptr<GuideSurface>& guide, int resolution);

struct OptimizeOutcome {
  ChebyshevNet net;        // the optimized net (same topology)
  AdmmResult result;
};

// Throws WireMeshError: Usage (no guide, no such net, bad settings), Numerical (diverged).
OptimizeOutcome runOptimization(const DocumentState& state, const OptimizeRequest& request,
                                const IterationCallback& callback = {});
void applyOptimization(Document& doc, int net, const OptimizeOutcome& outcome);

// The recipe operation {"op": "optimize", "net": 0, "iterations": 500, "wfair": 0.1,
// "shearLimitDeg": 45, "anderson": true, "edgeTolerance": 1e-3}.
void addOptimizeRecipeOperation(RecipeOperations& ops);

}  // namespace wm
