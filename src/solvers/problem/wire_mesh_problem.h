#pragma once
// The global optimization problem of §4.2.4, shared by every solver backend:
//
//   min_x  w_fair·F_fair(x) + F_close(x)
//   s.t.   ‖xi − xj‖ = ℓ                    for every wire edge (i, j)
//          |π/2 − ∠(xi − xj, xk − xj)| ≤ γmax for every corner (i, j, k) of a live cell
//
//   F_fair  = Σ ‖xi − 2xj + xk‖² over consecutive triples along each wire
//   F_close = Σ W(P(xi))·‖xi − P(xi)‖², P the projection onto the guide,
//             W the painted weights interpolated at P(xi).
//
// Variables are the vertices of live cells; pinned vertices stay fixed.

#include <array>
#include <vector>

#include "core/chebyshev_net.h"
#include "core/guide_weights.h"
#include "solvers/problem/guide_projection.h"

namespace wm {

class GuideSurface;
class GuideBvh;

struct WireMeshProblemSettings {
  double fairnessWeight = 0.1;   // w_fair
  double closenessWeight = 1.0;  // scales W (W = this × painted weight)
  double shearLimit = kPi / 4;   // γmax (radians)
  std::vector<int> pinned;       // net vertex indices held fixed (hard pins)
};

struct WireMeshProblem {
  const ChebyshevNet* net = nullptr;
  const GuideSurface* guide = nullptr;        // face normals
  GuideWeights weights;                       // §4.2.4 painted W on the guide's vertices (a shared value)
  const GuideBvh* bvh = nullptr;              // the guide's BVH: P(x), exact (required)
  WireMeshProblemSettings settings;

  // Derived, built by build(): the net's size and ℓ, the variables and the
  // index sets E, A, F. A backend reads these flat arrays and `projection`
  // only (a plugin must not call into `net`, `guide` or `bvh`, whose layouts
  // its own copy of the libraries may not share).
  int vertexCount = 0;                        // net vertices (start and result hold one position each)
  double edgeLength = 0;                      // ℓ
  std::vector<int> variableOf;                // net vertex → variable (−1: not a variable)
  std::vector<int> vertexOf;                  // variable → net vertex
  std::vector<char> isPinned;                 // per net vertex
  std::vector<std::array<int, 2>> edges;      // E: wire edges (net vertex indices)
  std::vector<std::array<int, 3>> corners;    // A: (i, j, k), j the corner vertex
  std::vector<std::array<int, 3>> triples;    // F: consecutive (i, j, k) along a wire
  // P(x) and W(P(x)) for every backend and every reported deviation: the
  // exact closest point on the guide (solvers/problem/guide_projection.h); W copied
  // per face from `weights` when the problem is built.
  GuideProjection projection;

  // Throws WireMeshError(Usage) for an empty net, no guide BVH, a net vertex
  // that is not finite, settings out of range or inconsistent input.
  void build();
};

// Which part of a run a measurement comes from. In the basin hop the
// constraints are soft on purpose (edge errors of a few percent) and taken
// up again before it ends; the convergence plot and the CLI say so.
enum class SolverStage { Iterations, Newton, BasinHop };

// "iterations", "newton", "basin hop": the stage's name in logs and reports.
inline const char* stageName(SolverStage s) {
  return s == SolverStage::BasinHop ? "basin hop" : s == SolverStage::Newton ? "newton" : "iterations";
}

// Per-iteration (cheap) and reporting-interval (exact) measurements.
struct SolverMetrics {
  SolverStage stage = SolverStage::Iterations;
  int iteration = 0;
  double seconds = 0;
  double maxEdgeError = 0, meanEdgeError = 0;  // relative to ℓ
  double maxShearViolationDeg = 0;             // max(|γ| − γmax, 0) in degrees
  double meanDeviation = 0, maxDeviation = 0;  // exact distance to the guide (model units)
  bool exactDeviation = true;                  // always: P(x) is exact (kept for the CSV log's column)
  double fairness = 0, closeness = 0;          // objective terms (fairness already × w_fair)
  double objective() const { return fairness + closeness; }
  double primalResidual = 0, dualResidual = 0;  // relative (ADMM; 0 for other backends)
  double penalty = 0;                           // ADMM's μ at this iteration (0 for other backends)
};

// Constraint and objective measurements of positions x (one per net vertex),
// with exact closest points. `feet` (one per net vertex) is a cache: a foot
// of the same position is reused, another one's face warm-starts the query,
// and the feet of x are stored; `threads` ≤ 0 means OpenMP's default.
// `candidates` (one per net vertex, with `feet`) lets a query test only the
// faces near where the vertex was (GuideProjection::projectCached): the same
// exact feet, found without a search while a vertex stays within
// kFootCandidateReach × ℓ of where they were gathered.
inline constexpr double kFootCandidateReach = 0.25;
SolverMetrics measure(const WireMeshProblem& p, const std::vector<Vec3>& x, std::vector<GuideFoot>* feet = nullptr,
                      int threads = 0, std::vector<FootCandidates>* candidates = nullptr);

}  // namespace wm
