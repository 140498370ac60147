#include "solvers/admm/coarse_to_fine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "solvers/problem/net_coarsening.h"

namespace wm {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Level {
  CoarseNet coarse;               // of the next finer level's net
  WireMeshProblem problem;        // on coarse.net
  std::vector<Vec3> start;        // the design's start at this level's vertices
};

std::string percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g%%", 100 * v);
  return buf;
}

// The largest relative edge error of x on p's net: its edges only, without
// the closest points measure() finds (every run of a large net asks this).
double maxEdgeError(const WireMeshProblem& p, const std::vector<Vec3>& x) {
  double worst = 0;
  for (const auto& e : p.edges) worst = std::max(worst, std::abs((x[e[0]] - x[e[1]]).norm() / p.edgeLength - 1));
  return worst;
}

std::string degrees(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g°", v);
  return buf;
}

// The coarse level's result carried to the finer net and back to the
// guide. An interpolated vertex lies off a curved guide by up to the
// chord's sagitta; it is put where its coarse vertices are, relative to the
// guide: at P(x) plus their interpolated offset x_c − P(x_c). (Projecting
// it onto the guide outright tore the net where a coarse wire stood off the
// guide — pinned ends leaving it too long — 282% edge error in a test.)
std::vector<Vec3> carryUp(const WireMeshProblem& finer, const CoarseNet& coarse, const std::vector<Vec3>& finerStart,
                          const std::vector<Vec3>& coarseResult) {
  std::vector<char> keep(finer.isPinned.begin(), finer.isPinned.end()), filled;
  std::vector<Vec3> x = prolongPositions(coarse, finerStart, coarseResult, keep, &filled);
  std::vector<Vec3> coarseOffset(coarseResult.size());
  for (size_t c = 0; c < coarseResult.size(); ++c)
    coarseOffset[c] = coarseResult[c] - finer.projection.project(coarseResult[c]).point;
  std::vector<char> isCoarse(x.size(), 0);
  for (int f : coarse.fineOf) isCoarse[f] = 1;
  std::vector<Vec3> offset(x.size(), Vec3::Zero());
  for (size_t f = 0; f < x.size(); ++f)
    for (int k = coarse.linearOffsets[f]; k < coarse.linearOffsets[f + 1]; ++k)
      offset[f] += coarse.linearTaps[k].second * coarseOffset[coarse.linearTaps[k].first];
  // Strip vertices take their interpolated neighbours' offset.
  for (size_t f = 0; f < x.size(); ++f) {
    if (!filled[f]) continue;
    int count = 0;
    for (int g : coarse.wireSteps[f])
      if (g >= 0 && !filled[g]) offset[f] += offset[g], ++count;
    if (count > 0) offset[f] /= count;
  }
  auto backToGuide = [&](int v) { x[v] = finer.projection.project(x[v]).point + offset[v]; };
  for (int v : finer.vertexOf)
    if (!isCoarse[v] && !keep[v]) backToGuide(v);
  // The strips beside the blocks continue their wires, whose spacing
  // changes there: on the 230k sphere their edges were the warm start's
  // worst (0.14–0.26%), and the fine run spent 500 iterations at 0.12%
  // on them. A few sweeps of edge projections (position-based, strip
  // vertices only, then back to the guide) put them nearer ℓ.
  std::vector<int> stripEdges;
  for (size_t e = 0; e < finer.edges.size(); ++e)
    if (filled[finer.edges[e][0]] || filled[finer.edges[e][1]]) stripEdges.push_back(static_cast<int>(e));
  const double ell = finer.edgeLength;
  for (int sweep = 0; sweep < 20 && !stripEdges.empty(); ++sweep) {
    for (int e : stripEdges) {
      const int a = finer.edges[e][0], b = finer.edges[e][1];
      const bool ma = filled[a] && !keep[a], mb = filled[b] && !keep[b];
      if (!ma && !mb) continue;
      const Vec3 d = x[b] - x[a];
      const double len = d.norm();
      if (!(len > 0)) continue;
      const Vec3 corr = (len - ell) / len * d;
      if (ma && mb) x[a] += 0.5 * corr, x[b] -= 0.5 * corr;
      else if (ma) x[a] += corr;
      else x[b] -= corr;
    }
    for (size_t v = 0; v < x.size(); ++v)
      if (filled[v] && !keep[v] && finer.variableOf[v] >= 0) backToGuide(static_cast<int>(v));
  }
  return x;
}

}  // namespace

namespace {

std::vector<Vec3> climb(const WireMeshProblem& p, const std::vector<Vec3>& start, const AdmmSettings& s,
                        const CoarseToFineSettings& cs, const IterationCallback& callback, CoarseToFineReport* report) {
  const auto t0 = Clock::now();
  CoarseToFineReport local;
  CoarseToFineReport& rep = report ? *report : local;
  rep = CoarseToFineReport{};
  auto skip = [&](std::string why) {
    rep.skipped = std::move(why);
    rep.seconds = since(t0);
    return start;
  };
  if (s.maxIterations == 0) return skip("no iterations requested");
  if (static_cast<int>(p.vertexOf.size()) < 2 * cs.minLevelVariables)
    return skip("fewer than " + std::to_string(2 * cs.minLevelVariables) + " variables");
  // Whether the start is a net needs its edges only.
  const double startEdgeError = maxEdgeError(p, start);
  if (cs.startEdgeError > 0 && startEdgeError <= cs.startEdgeError)
    return skip("the start is a net already (edge error " + percent(startEdgeError) + ")");

  // The levels, finest first: each the coarse level of the one before.
  std::vector<std::unique_ptr<Level>> levels;
  const WireMeshProblem* finer = &p;
  const std::vector<Vec3>* finerStart = &start;
  while (static_cast<int>(finer->vertexOf.size()) >= cs.minLevelVariables) {
    std::optional<CoarseNet> coarse = coarsenNet(*finer->net, 16);
    if (!coarse) break;
    // A pin the coarse level has no vertex for would be lost there, and
    // the level's solution would pull its neighbours away from it (a test
    // start came back 284% off); the climb starts from the level above.
    std::vector<char> onCoarse(finer->net->vertexCount(), 0);
    for (int f : coarse->fineOf) onCoarse[f] = 1;
    bool pinsKept = true;
    for (int v = 0; v < finer->net->vertexCount() && pinsKept; ++v) pinsKept = !finer->isPinned[v] || onCoarse[v];
    if (!pinsKept) break;
    auto level = std::make_unique<Level>();
    level->coarse = std::move(*coarse);
    WireMeshProblem& q = level->problem;
    q.net = &level->coarse.net;
    q.guide = finer->guide;
    q.bvh = finer->bvh;
    q.weights = finer->weights;
    q.settings = finer->settings;
    // The same objective on a quarter of the vertices: each stands for
    // four, so closeness ×4; the second differences span 2ℓ, so the
    // fairness sum is ~16× per triple over a quarter of them: w_fair / 4.
    q.settings.closenessWeight = 4 * finer->settings.closenessWeight;
    q.settings.fairnessWeight = finer->settings.fairnessWeight / 4;
    q.settings.pinned.clear();
    const int nc = level->coarse.net.vertexCount();
    level->start.resize(nc);
    for (int c = 0; c < nc; ++c) {
      const int f = level->coarse.fineOf[c];
      level->start[c] = (*finerStart)[f];
      if (finer->isPinned[f]) q.settings.pinned.push_back(c);
    }
    q.build();
    finer = &level->problem;
    finerStart = &level->start;
    levels.push_back(std::move(level));
  }
  if (levels.empty())
    return skip("the net has no coarse level (a cylinder, a parametric overlap, too few 2 × 2 blocks, or pins off every other vertex)");

  // Coarsest first; each level's result is the next one's start.
  int iterationsSoFar = 0;
  std::vector<Vec3> x = levels.back()->start;
  for (int k = static_cast<int>(levels.size()) - 1; k >= 0; --k) {
    const Level& level = *levels[k];
    AdmmSettings ls = s;
    ls.warmStart = k + 1 < static_cast<int>(levels.size());
    // The Newton stage on the middle warm levels: it takes each to its
    // stationary point, so the next starts near its own (on the 230k sphere
    // the fine run then took 119–133 iterations instead of 595: 30–34 s
    // instead of 93 s). On small levels it costs more than it saves (the
    // 15k sphere: 4.1 s with it on the 3721-vertex level, 2.3 s without);
    // on the 57,600-vertex level of the 230k sphere it took 12 s and 20 MiB
    // of the 1 GiB peak for nothing (30.3 s without it, objective 0.5%
    // lower). The coarsest level's ADMM converges on its own.
    const int levelVariables = static_cast<int>(level.problem.vertexOf.size());
    ls.newton = s.newton && ls.warmStart && levelVariables >= cs.minNewtonVariables && levelVariables <= cs.maxNewtonVariables;
    // No basin hop on a level: it would double the stage's time for a
    // start; the fine run's own stage and hop choose the basin.
    ls.newtonContinuation = 0;
    ls.maxIterations = std::min(s.maxIterations, cs.maxLevelIterations);
    if (!ls.warmStart) ls.dualTolerance = std::max(s.dualTolerance, cs.coarsestDualTolerance);
    // Below a few thousand variables an iteration is shorter than waking a
    // second thread (solvers/admm/admm_backend.cpp).
    if (level.problem.vertexOf.size() < 2000) ls.threads = 1;
    if (s.timeLimitSeconds > 0) {
      const double left = s.timeLimitSeconds - since(t0);
      if (left <= 0) return skip("the time limit ran out in the coarse levels");
      ls.timeLimitSeconds = left;
    }
    IterationCallback levelCallback;
    if (callback)
      levelCallback = [&](const SolverMetrics& m, const std::vector<Vec3>&) {
        SolverMetrics shown = m;
        shown.iteration += iterationsSoFar;
        shown.seconds = since(t0);
        if (callback(shown, start)) return true;
        rep.cancelled = true;
        return false;
      };
    AdmmSolver solver(level.problem, ls);
    const AdmmResult r = solver.solve(x, levelCallback, ls.warmStart ? &level.start : nullptr);
    iterationsSoFar += r.iterations;
    rep.levels.push_back({level.coarse.net.vertexCount(), r.iterations, r.setupSeconds + r.solveSeconds, r.stopReason});
    if (rep.cancelled) return skip("cancelled");
    const SolverMetrics& m = r.history.back();
    if (m.maxEdgeError > s.edgeTolerance || m.maxShearViolationDeg > s.shearToleranceDeg)
      return skip("the level of " + std::to_string(level.coarse.net.vertexCount()) + " vertices ended infeasible (edge error " +
                  percent(m.maxEdgeError) + ", shear " + degrees(m.maxShearViolationDeg) + " over)");
    const WireMeshProblem& up = k > 0 ? levels[k - 1]->problem : p;
    const std::vector<Vec3>& upStart = k > 0 ? levels[k - 1]->start : start;
    x = carryUp(up, level.coarse, upStart, r.positions);
    // A carried start that is no net ends the climb at once, not after the
    // finer levels have spent their budgets mending it: on the femur's
    // subdivided 130k net every carry was 23–27% off (along the side of its
    // ten-cell arm), the four levels took 32.7 s, and the fine run then
    // started from the design's start anyway. Healthy climbs carry within
    // 0.2% (the 15k and 230k spheres). The edges alone say it (cheap); the
    // final check below also reads the shear.
    const double carriedEdgeError = maxEdgeError(up, x);
    if (carriedEdgeError > cs.maxWarmEdgeError)
      return skip("the start carried from the level of " + std::to_string(level.coarse.net.vertexCount()) +
                  " vertices is off (edge error " + percent(carriedEdgeError) + ")");
  }
  const SolverMetrics mw = measure(p, x, nullptr, s.threads);
  if (mw.maxEdgeError > cs.maxWarmEdgeError || mw.maxShearViolationDeg > cs.maxWarmShearDeg)
    return skip("the start carried from the coarse levels is off (edge error " + percent(mw.maxEdgeError) + ", shear " +
                degrees(mw.maxShearViolationDeg) + " over)");
  rep.used = true;
  rep.seconds = since(t0);
  return x;
}

}  // namespace

std::vector<Vec3> coarseToFineStart(const WireMeshProblem& p, const std::vector<Vec3>& start, const AdmmSettings& s,
                                    const CoarseToFineSettings& cs, const IterationCallback& callback,
                                    CoarseToFineReport* report) {
  std::vector<Vec3> x = climb(p, start, s, cs, callback, report);
#ifdef __GLIBC__
  // The levels' solvers are gone, but glibc keeps what they freed (their
  // megabyte blocks raise its mmap threshold, so later ones come from the
  // heap): at 230k the fine run then peaked 42 MiB higher. Give it back on
  // large nets. On small ones keep it: the fine run reuses it, where fresh
  // pages cost ~8 µs each to fault in on a virtual machine (the 15k sphere's
  // fine set-up faulted 14.4k pages with the trim, 8.3k without: 160 → 113 ms).
  constexpr size_t kTrimVariables = 50000;
  if (p.vertexOf.size() >= kTrimVariables) malloc_trim(0);
#endif
  return x;
}

}  // namespace wm
