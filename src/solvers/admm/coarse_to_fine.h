#pragma once
// The global optimizer from the coarse levels up (§4.2.4 at scale).
//
// A start far from a Chebyshev net (a lifted grid, a scan's parametrization)
// is first crumpled by ADMM into a net, and on a fine net that takes long:
// the standard sphere at 230k vertices was still 0.12% / 0.12° outside the
// tolerances after 240 s, its corners folded through themselves (883
// crossing pairs). Its slow modes are the net's long ones, which the coarse
// levels (solvers/problem/net_coarsening.h: every other vertex, ℓ → 2ℓ) have
// a half, a quarter, … as many cells long. So the coarsest level is solved
// from the start's own vertices; each level's result is carried to the next
// finer one (four-point interpolation, then onto the guide: §4.2.5's
// subdivision of the coarse optimum) and solved from there; the finest
// level's start is the result.
//
// A Phase I or II net is not helped: it is a net already, and a coarse level
// of it is not (on the bull the chords of two edges are up to 21% short of
// 2ℓ at sharp bends, and the start carried back was 75% off), so such starts
// are left alone unless asked (docs/solvers.md, "Coarse-to-fine").

#include <string>
#include <vector>

#include "solvers/admm/admm_solver.h"

namespace wm {

struct CoarseLevelReport {
  int vertices = 0;
  int iterations = 0;
  double seconds = 0;
  std::string stop;
};

struct CoarseToFineReport {
  std::vector<CoarseLevelReport> levels;  // coarsest first
  bool used = false;                      // the start returned is the coarse levels'
  bool cancelled = false;                 // the callback stopped a level
  std::string skipped;                    // why not used (empty when used)
  double seconds = 0;
};

struct CoarseToFineSettings {
  // Coarse levels are made while a level has at least this many variables;
  // a net smaller than twice that has none.
  int minLevelVariables = 2000;
  // Used for starts whose max edge error is above this (not a net); 0:
  // every start.
  double startEdgeError = 0.01;
  // The coarsest level's stopping rule asks the mean relative dual residual
  // to fall below this (or the run's own tolerance, if looser): its result
  // is only the next level's start, which that level's run settles. On the
  // 15k sphere the run's 0.003 held the 961-vertex level for 362 iterations
  // where 0.03 ends it at 218, 0.7% higher; the next level ends 0.14% higher
  // and the fine run meets the targets at the same iteration (0.46 → 0.34 s).
  double coarsestDualTolerance = 0.03;
  // A level may take at most this many iterations; one that ends infeasible
  // ends the climb (the design's start is used).
  int maxLevelIterations = 3000;
  // The warm levels of this many variables end with the Newton stage (when
  // the run has it).
  int minNewtonVariables = 8000;
  int maxNewtonVariables = 30000;
  // The start carried to the finest net is used only within these; a start
  // carried to any level more than maxWarmEdgeError off ends the climb there.
  double maxWarmEdgeError = 0.02, maxWarmShearDeg = 2.0;
};

// The start for `problem`'s net: the coarse levels' solution carried up, or
// `start` itself (report->skipped says why). `s` are the run's settings (the
// levels run them with the Newton stage off); `callback` sees each level's
// iterations with the fine start as positions (its false cancels);
// `timeLimitSeconds` > 0 bounds the levels' time.
std::vector<Vec3> coarseToFineStart(const WireMeshProblem& problem, const std::vector<Vec3>& start,
                                    const AdmmSettings& s, const CoarseToFineSettings& cs,
                                    const IterationCallback& callback, CoarseToFineReport* report);

}  // namespace wm
