#pragma once
// First-order optimality of a result (§4.2.4's problem): how far positions x
// are from a stationary point of the constrained problem, whatever backend
// made them. At a KKT point the objective's force −∇f(x) on the free
// vertices is balanced by the wires' tensions and the reactions of the
// corners held at γmax:
//
//   ∇f(x) + Jᵀλ = 0,   λ_e of any sign (edges), λ_a ≥ 0 (corners at γmax),
//                      λ_k ≥ 0 (wire contacts held at the clearance δ)
//
// The multipliers that balance it best are the least-squares ones,
// min_λ ‖∇f + Jᵀλ‖ (JJᵀλ = −J∇f, with the corners whose λ_a comes out
// negative released and the rest solved again). What is left, the
// unbalanced force, relative to ‖∇f‖ is the residual: 0 at a stationary
// point, 1 where no constraint force helps (a vertex free to move
// downhill). A "converged" stop says the steps no longer matter; this says
// whether the point is one the theory calls an optimum's candidate.
//
// ∇f is the objective's gradient as every backend models it: fairness
// exactly, closeness 2W(x − P(x)) with W read at the foot (the painted
// weight's own variation along the guide is not differentiated, as in the
// solvers). Pinned vertices are not variables: forces on them are
// reactions, not residual.

#include <string>
#include <vector>

#include "solvers/problem/constraint_rows.h"
#include "solvers/problem/wire_mesh_problem.h"

namespace wm {

struct Stationarity {
  double objectiveForce = 0;   // ‖∇f‖ over the free vertices' coordinates
  double unbalancedForce = 0;  // ‖∇f + Jᵀλ‖ with the least-squares multipliers
  int heldCorners = 0;         // corners at γmax (within the band) whose reaction is ≥ 0
  int releasedCorners = 0;     // corners at γmax whose least-squares reaction was < 0 (they pull outward: not held)
  int heldContacts = 0;        // wire contacts at the clearance whose reaction pushes the wires apart
  int releasedContacts = 0;    // contacts near it whose least-squares reaction would pull them together
  double maxTension = 0;       // max |λ_e|, for scale
  // Where the result is least balanced: the net vertex with the largest
  // unbalanced force (−1 when none), and that force's norm.
  int worstVertex = -1;
  int worstI = 0, worstJ = 0;  // its net parameters (i, j)
  double worstForce = 0;
  // The share of the squared unbalanced force on the 1% most unbalanced
  // vertices (at least one): near 1 when it is local, near 0.01 when spread.
  double topPercentShare = 0;
  // The most unbalanced net vertices, the largest first: up to 20, those
  // with at least a tenth of the largest force (what the 3D view marks).
  std::vector<int> mostUnbalanced;
  // Forces at rounding level: 10⁻¹² of what moving every vertex by ℓ would
  // cost, (2W + 12w_fair)·ℓ·√(3n). An exact optimum's ∇f is noise of that
  // size, and noise over noise would read as any percentage.
  double negligibleForce = 0;
  bool measured = false;       // set by measureStationarity (a run may not have been measured)
  // The same residual with the vertices where the backend's crossing guard
  // refused a step (SolveResult::guardHeldVertices) taken as pinned,
  // measured where there are any (guardHeld > 0): what is left once that
  // guard's reaction, a constraint with no row, is counted. The bull's 20k
  // net: 2.86% → 1.9% (its wire i = 1 is held off crossing the net's far
  // end, docs/solvers.md); the cap 9.5% → 3.5%, the facade 0.89% → 0.82%.
  int guardHeld = 0;
  double guardPinnedRelative = 0;
  // unbalancedForce / objectiveForce; 0 when there is no force to balance.
  double relative() const { return objectiveForce > negligibleForce ? unbalancedForce / objectiveForce : 0; }
  // Whether the residual is more than rounding (over 0.1%) and has a place:
  // then the text names it and the views mark mostUnbalanced.
  bool located() const { return measured && relative() > 1e-3 && worstVertex >= 0; }
};

// Corners whose shear is within `bandDeg` of γmax, or beyond it, count as
// held at the limit: runOptimization passes the shear tolerance (0.1° by
// default), the margin within which a result counts as at γmax anyway. The
// Newton stage holds a corner that came within 0.02° of γmax at the shear it
// has (docs/solvers.md), so a band narrower than the tolerance would call
// its reaction unbalanced: on the vase's 16k net 0.75% at 0.02°, 2.6·10⁻¹¹
// at 0.1°.
//
// The multipliers' system JJᵀ (one row per edge and held corner) is factored
// by CHOLMOD: 0.14 s at 18k vertices, 2.1 s at 230k (the sphere; the
// solver's memory is freed by then, the run's peak does not rise).
// Throws WireMeshError(Usage) when x does not hold one position per net
// vertex, (Numerical) when a position is not finite or the system cannot be
// solved. Callers that only report it (runOptimization, compareBackends, the
// Newton stage's window rule) catch that: a diagnostic never fails a run.
// `fixed` (one flag per variable, optional) counts more variables as pinned:
// the Newton stage's vertices held where a step would cross wires.
// `contacts` (optional): the clearance constraints h = δ − d ≤ 0 near
// binding (WireSeparation::contactRows), for a backend that holds wires
// apart: inequality rows like the corners, released where their reaction
// would pull. Without them the cap's Phase II result read 17.8%
// unbalanced: the contacts' push, not a point short of its optimum.
Stationarity measureStationarity(const WireMeshProblem& p, const std::vector<Vec3>& x, double bandDeg = 0.1,
                                 const std::vector<char>* fixed = nullptr,
                                 const std::vector<ConstraintRow>* contacts = nullptr);

// measureStationarity, or an unmeasured Stationarity where it throws
// Numerical: for callers that only report it.
Stationarity stationarityOrNot(const WireMeshProblem& p, const std::vector<Vec3>& x, double bandDeg,
                               const std::vector<char>* fixed = nullptr,
                               const std::vector<ConstraintRow>* contacts = nullptr);

// For the CLI, the Optimizer dock and comparisons: "unbalanced force 0.58%
// of the objective's (KKT residual; 99 corners held at γmax, 12 wire
// contacts at the clearance); largest at net vertex (12, 40), 97% of it on
// the 1% most unbalanced vertices" (where, once over 0.1%), then "; 0.04%
// with the 22 vertices where the crossing guard refused a step taken as
// pinned" where it refused some, or "not measured".
std::string stationarityText(const Stationarity& s);

// The percentage alone, for tables: "0.58", or "n/a" when not measured.
std::string stationarityPercent(const Stationarity& s);

}  // namespace wm
