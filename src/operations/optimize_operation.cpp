#include "operations/optimize_operation.h"

#include <ostream>

#include "core/error.h"
#include "solvers/optimize_net.h"

namespace wm {

void addOptimizeRecipeOperation(RecipeOperations& ops) {
  ops["optimize"] = [](const RecipeContext& c) {
    OptimizeRequest req = optimizeRequestFrom(c.doc.settings());
    if (c.op.contains("net")) req.net = c.r.integer(c.op, c.where, "net");
    if (c.op.contains("iterations")) req.solver.maxIterations = c.r.integer(c.op, c.where, "iterations");
    req.problem.fairnessWeight = c.r.numberOr(c.op, c.where, "wfair", req.problem.fairnessWeight);
    if (c.op.contains("shearLimitDeg")) req.problem.shearLimit = c.r.number(c.op, c.where, "shearLimitDeg") * kPi / 180;
    if (c.op.contains("backend")) req.backend = c.r.string(c.op, c.where, "backend").toStdString();
    req.solver.backendOptions["anderson"] = c.r.boolean(c.op, c.where, "anderson", true) ? 1 : 0;
    req.solver.edgeTolerance = c.r.numberOr(c.op, c.where, "edgeTolerance", req.solver.edgeTolerance);
    if (c.op.contains("timeLimit")) req.solver.timeLimitSeconds = c.r.number(c.op, c.where, "timeLimit");
    const bool acceptInfeasible = c.r.boolean(c.op, c.where, "acceptInfeasible", false);
    req.solver.polish = c.r.boolean(c.op, c.where, "polish", true);
    if (c.op.contains("clearance")) req.solver.backendOptions["clearance"] = c.r.number(c.op, c.where, "clearance");
    const OptimizeOutcome out = runOptimization(c.doc.state(), req);
    // Feasible or told (§4.2.4's constraints are the product): a recipe stops
    // on a result outside the tolerances unless it says it accepts one.
    if (!out.feasible() && !acceptInfeasible)
      throw WireMeshError(ErrorKind::Infeasible, c.where.toStdString() + ": optimize ended infeasible after " +
                                                     std::to_string(out.result.iterations) + " iterations (" +
                                                     out.result.stopReason + "): " + out.infeasibility() +
                                                     "; raise \"iterations\" or set \"acceptInfeasible\": true");
    applyOptimization(c.doc, req.net, out);
    const SolverMetrics& m = out.result.history.back();
    c.log << "optimize net " << req.net << " (" << req.backend << "): " << out.result.iterations << " iterations (" << out.result.stopReason
          << "), max edge error " << 100 * m.maxEdgeError << "%, shear violation " << m.maxShearViolationDeg
          << "°, mean deviation " << m.meanDeviation << (out.feasible() ? "" : " — INFEASIBLE, accepted") << "\n";
  };
}

}  // namespace wm
