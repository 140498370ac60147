#include "solvers/optimize_net.h"

#include <mutex>
#include <ostream>

#include "model/commands.h"
#include "model/design_tools.h"
#include "model/distance_field.h"
#include "model/error.h"

namespace wm {

OptimizeRequest optimizeRequestFrom(const DesignSettings& s, int net) {
  OptimizeRequest r;
  r.net = net;
  r.problem.fairnessWeight = s.fairnessWeight;
  r.problem.shearLimit = s.shearLimit;
  r.solver.maxIterations = s.iterations;
  return r;
}

std::shared_ptr<const GuideDistanceField> distanceFieldFor(const std::shared_ptr<GuideSurface>& guide, int resolution) {
  static std::mutex mutex;
  static std::weak_ptr<GuideSurface> cachedGuide;
  static std::shared_ptr<const GuideDistanceField> cachedField;
  static int cachedResolution = 0;
  std::lock_guard<std::mutex> lock(mutex);
  if (cachedField && cachedGuide.lock() == guide && cachedResolution == resolution) return cachedField;
  cachedField = std::make_shared<GuideDistanceField>(*guide, DistanceFieldOptions{resolution, 0.2});
  cachedGuide = guide;
  cachedResolution = resolution;
  return cachedField;
}

PreparedProblem prepareProblem(const DocumentState& state, const OptimizeRequest& req) {
  if (!state.guide) throw WireMeshError(ErrorKind::Usage, "optimize: there is no guide surface");
  if (req.net < 0 || req.net >= static_cast<int>(state.nets.size()))
    throw WireMeshError(ErrorKind::Usage, "optimize: there is no net " + std::to_string(req.net) + " (the design has " +
                                              std::to_string(state.nets.size()) + ")");
  auto ctx = guideContext(state);
  auto field = distanceFieldFor(state.guide, req.fieldResolution);
  const ChebyshevNet& net = state.nets[req.net].net;
  PreparedProblem out;
  out.keepAlive = std::make_shared<std::pair<decltype(ctx), decltype(field)>>(ctx, field);
  out.problem.net = &net;
  out.problem.guide = state.guide.get();
  out.problem.field = field.get();
  out.problem.bvh = &ctx->queries->bvh();
  out.problem.settings = req.problem;
  out.problem.build();
  out.start.reserve(net.vertexCount());
  for (const NetVertex& v : net.vertices()) out.start.push_back(v.position);
  return out;
}

OptimizeOutcome runOptimization(const DocumentState& state, const OptimizeRequest& req, const IterationCallback& callback,
                                const SolverRegistry* registry) {
  const auto backend = (registry ? *registry : SolverRegistry::global()).get(req.backend);
  const PreparedProblem prepared = prepareProblem(state, req);
  OptimizeOutcome out{state.nets[req.net].net, backend->solve(prepared.problem, prepared.start, req.solver, callback)};
  for (int v = 0; v < out.net.vertexCount(); ++v) out.net.setPosition(v, out.result.positions[v]);
  return out;
}

void applyOptimization(Document& doc, int net, const OptimizeOutcome& outcome) {
  const SolverMetrics& m = outcome.result.history.empty() ? SolverMetrics{} : outcome.result.history.back();
  doc.push(new ReplaceNetCommand(&doc, net, outcome.net,
                                 QStringLiteral("Optimize (%1, %2 iterations, edge error %3%)")
                                     .arg(QString::fromStdString(outcome.result.backend))
                                     .arg(outcome.result.iterations)
                                     .arg(100 * m.maxEdgeError, 0, 'g', 3)));
}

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
    const OptimizeOutcome out = runOptimization(c.doc.state(), req);
    applyOptimization(c.doc, req.net, out);
    const SolverMetrics& m = out.result.history.back();
    c.log << "optimize net " << req.net << " (" << req.backend << "): " << out.result.iterations << " iterations (" << out.result.stopReason
          << "), max edge error " << 100 * m.maxEdgeError << "%, shear violation " << m.maxShearViolationDeg
          << "°, mean deviation " << m.meanDeviation << "\n";
  };
}

}  // namespace wm
