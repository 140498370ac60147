#pragma once
// §4.2.4 solved to its stationary point: a second-order stage after ADMM.
//
// ADMM converges linearly, and its objective's tail is slow: on a 20k-vertex
// bull net it stopped 1.5% above the local optimum after 5,000 iterations.
// From ADMM's feasible point the constrained optimum is near; second-order
// steps take it there (the bull: +0.91% after 14 steps, docs/performance.md).
//
// Active-set SQP by a large penalty: with the rows R every edge
// (c = ‖xi − xj‖ − ℓ) and every corner held at γmax (h = ℓ(|cos θ| − sin γmax)),
//
//   (H + ρJᵀJ + κI) Δx = −(∇f + Σ_R (λ + ρc)∇c),   λ ← λ + ρ(c + JΔx),
//
// H the fairness term's exact 2·w_fair·FᵀF, the closeness term's Gauss–Newton
// 2W·∂D/∂x (D = x − P(x), the guide's normal projector on a face; the model
// Ceres' reference uses) and the wires' curvature λ(I − uuᵀ)/‖d‖ where they
// pull. ρ = 10⁶ × H's scale makes Δx meet the linearized constraints to
// ‖H‖/ρ. Two second-order corrections on the same factor bring a step back
// onto the curved constraints; the exact ℓ1 merit f + ν·Σ|c| decides, with
// a Levenberg–Marquardt κ that grows on failure. Corners pushed past γmax
// join R, corners whose λ turns negative leave it; a corner in R is the
// inequality h ≤ 0, linearized as h⁺ + JΔx = 0 (h⁺ = max(h, 0)), so one
// still inside γmax keeps its shear rather than being pulled out onto it.
// Where a trial crosses wires the guard says where, and those vertices are
// held (ρ on their move) while the step is taken again. The 3n × 3n system is
// factored by CHOLMOD's supernodal Cholesky, its pattern analysed once.
//
// Every step is checked for wires crossing that the start did not cross and
// shortened until it does not (the refinement ends when none is short
// enough); the result replaces x only when it meets the tolerances and
// lowers the objective: a refinement never makes a result worse.
//
// The exact steps end in the basin they start in, and ADMM's is not always
// the best one near: on the camel's 18k net 3% above where the Ceres
// reference goes by its penalty continuation. So a basin hop may follow
// (RefinementSettings::penaltyLevels): from the exact steps' end the
// constraints are made soft, f + μ(Σc² + Σh⁺²), minimized by Levenberg–
// Marquardt with μ tightened ×10 a level until they hold, then exact steps
// again (and the constraint polish if those end just outside the
// tolerances); the hop's result is kept when it is feasible, crossing-free
// and lower still (the camel: +3.0% → +0.5% above its reference; the
// blade's 15k net 29% lower).

#include <functional>
#include <string>
#include <vector>

#include "solvers/backend/solver_backend.h"

namespace wm {

// What decides whether a net is refined is the size of its factor
// (RefinementSettings::maxFactorEntries), which CHOLMOD's analysis predicts
// before any factorization. Beyond this many variable vertices (by default;
// RefinementSettings::maxVariables) the stage is skipped without building
// its system at all: the 230k sphere's factor would hold 1.95·10⁸ entries
// (1.5 GB, 15 s a factorization), and building its system and analysis
// (some 200 MB, estimated from the pattern's blocks) on top of ADMM's 961 MiB
// would lift the run over the 1 GiB the 230k target allows.
inline constexpr int kMaxRefinementVariables = 150000;

// The time the ADMM backend gives the stage at least (beyond twice its
// iterations' time), unless the run's own time limit says less.
inline constexpr double kMinRefinementSeconds = 60;

// The steps per window of the stage's stopping rule (RefinementSettings::windowTolerance).
inline constexpr int kProgressWindow = 10;

struct RefinementSettings {
  int maxSteps = 200;
  double penaltyScale = 1e6;    // ρ = this × the scale of H (2W + 12 w_fair)
  double stepTolerance = 1e-6;  // stop when no vertex moves more than this × ℓ …
  // … or two steps in a row lower the objective by less than this, relative
  // (or one, a hundredth of the stage's best step: the standard sphere's
  // steps after the first gain 4–5·10⁻⁶, its net turning on the faceted
  // sphere) …
  double objectiveTolerance = 1e-5;
  // … or the last kProgressWindow steps together lowered it by less than
  // this, relative (neither of these two while the objective is above the
  // stage's start, where its result would not be kept). The stage's rate
  // on real nets is linear and uneven (0.01–0.3% a step, in bursts), so
  // neither one step's gain nor an extrapolation of the gains tells its
  // end: the camel's 18k net gains 0.05% a step for 110 steps, with steps
  // of 0.02% among them.
  double windowTolerance = 1e-3;
  // The window rule ends the stage only where the KKT residual
  // (stationarity.h; the vertices held for a refused crossing counted as
  // pinned) is at most this, or stopped falling by a tenth between two of
  // its checks; 0: the window alone (session 22's rule).
  double stationarityTolerance = 0.01;
  // The basin hop after the exact steps: a penalty continuation from their
  // end, f + μ(Σc² + Σh⁺²) with μ from firstPenalty × H's scale, × penaltyGrowth
  // a level, each level at most levelSteps steps, up to penaltyLevels levels
  // (fewer once its point is within the tolerances), then exact steps
  // again; kept when lower. 0: no hop.
  int penaltyLevels = 0;
  double firstPenalty = 3, penaltyGrowth = 10;
  int levelSteps = 40;
  double timeLimitSeconds = 0;  // the exact steps' limit; 0: none
  double hopSeconds = 0;        // the hop's; 0: as timeLimitSeconds
  double totalSeconds = 0;      // both together (the run's time limit); 0: none
  int threads = 0;
  // The largest factor the stage makes, in entries (8 bytes each) as
  // CHOLMOD's analysis predicts them: measured on 2 cores, a 22k-vertex
  // cylinder net on the camel holds 1.1·10⁷ (0.26 s a factorization), the
  // 88k one 5.6·10⁷ (1.6 s; the process then peaks at 1.5 GB). A larger one
  // is not made: the stage is skipped and the report says why.
  double maxFactorEntries = 1e8;
  // More variable vertices than this and the stage is skipped before its
  // system is built (kMaxRefinementVariables). A user who has the memory and
  // the time raises both limits: on the camel's 176,740-vertex zig-zag net
  // the stage went 4.7% below ADMM's rule in 26 minutes at 3.1 GB
  // (docs/performance.md, session 27).
  int maxVariables = kMaxRefinementVariables;
  // Called after every step taken (its count, Newton or BasinHop, the
  // positions); returning false stops the stage there (the Optimizer dock's
  // Stop, progress).
  std::function<bool(int step, SolverStage stage, const std::vector<Vec3>& y)> proceed;
};

struct RefinementReport {
  bool attempted = false;
  bool accepted = false;  // x was replaced
  int steps = 0;          // steps taken
  int stationarityChecks = 0;  // KKT residuals measured for the window rule
  int factorizations = 0; // of the Newton system (a rejected step costs one more)
  int continuationSteps = 0;  // steps of the penalty continuation
  double continuationObjective = 0;  // f where the continuation handed over
  bool hopAccepted = false;   // the basin hop's result was kept
  bool polished = false;      // its end was polished onto the constraints (constraint_polish.h)
  double hopObjective = 0;    // where the hop ended (its start when not kept)
  // Where the exact steps ended, before the hop (their start when they were
  // not kept), and the hop's own time: what the hop gained, and for how long.
  double exactObjective = 0, hopSeconds = 0;
  std::string hopStop;        // how the hop's steps ended, or why it was not kept
  double objectiveBefore = 0, objectiveAfter = 0;
  double seconds = 0, factorSeconds = 0;
  bool stoppedAtCrossing = false;  // it ended because every step it tried would cross wires
  int heldVertices = 0;   // held where trials crossed wires (with their neighbours)
  // The net vertices where the guard refused a trial in the steps that made
  // the kept result (the hop's when its result is kept), with their
  // neighbours: those the exact steps held, and those where the
  // continuation's trials were shortened. The guard's "no new crossings" is
  // a constraint with no row, so the KKT residual takes them as pinned too
  // (optimize_net.h).
  std::vector<int> heldNetVertices;
  std::string stop;       // why the steps ended: "converged", "step limit", "time limit", …
  std::string rejected;   // why the result was not kept ("infeasible", "higher objective", …)
  // Why a net near enough to its constraints was not refined at all (its
  // size); empty when the stage ran or the start was too far off for it.
  std::string skipped;
};

// What a guard says of a trial's positions: whether they cross wires that
// must not cross, and where — the net vertices of the offending cells or
// contacts (empty when it cannot say). ADMM passes its separation's test,
// which lets the start's overlapping sheets slide, and also refuses wires
// brought closer than its clearance δ.
struct GuardVerdict {
  bool refused = false;
  std::vector<int> vertices;
};
using CrossingGuard = std::function<GuardVerdict(const std::vector<Vec3>&)>;

// The verdict on crossing cell pairs a trial made: refused if there are any,
// at their cells' corners.
GuardVerdict refusalAtCells(const ChebyshevNet& net, const std::vector<std::pair<int, int>>& newPairs);

// The relative decrease of the objective over the stage's last
// kProgressWindow steps (infinite before there are that many), from each
// step's relative gain.
double windowDecrease(const std::vector<double>& gains);

// Whether the stage's last step (each step's relative gain in `gains`, not
// empty) lowered the objective by a negligible amount — at most
// `tolerance` (RefinementSettings::objectiveTolerance) — twice in a row, or
// once after the stage's gains fell a hundredfold. A step that raised the
// objective (restoring the constraints) is no sign of the end.
bool stepsStalled(const std::vector<double>& gains, double tolerance);

// Whether the constraint violation the steps leave (violation / tolerance,
// one per step) has stopped falling: the last kProgressWindow steps lowered
// it by less than a tenth. The stage's rule asks for a tenth of the
// tolerances so its result is not left on their edge; where a corner stays
// beyond γmax by half the tolerance (the femur's 34k net: 0.05°, held by the
// vertices around a refused crossing), the steps go on moving the net to no
// gain until their limit (140 steps, 185 s there). With the objective flat
// too (a window of steps gaining under objectiveTolerance together), the
// stage ends there, within the tolerances.
bool violationStalled(const std::vector<double>& violations);

// Refines x (one position per net vertex) towards the constrained optimum of
// `problem`; x is replaced only by a feasible, better, crossing-free result.
// Without a guard, a result is crossing-free when it has no self-intersecting
// cell pair that x had not.
RefinementReport refineToStationaryPoint(const WireMeshProblem& problem, std::vector<Vec3>& x,
                                         const SolverOptions& options, const RefinementSettings& settings = {},
                                         const CrossingGuard& crossesItself = {});

// Why the stage would be skipped on x for its size (settings.maxVariables,
// or the factor CHOLMOD's analysis predicts over settings.maxFactorEntries),
// or empty when it would run. It builds the stage's system pattern and
// analyses it, so it costs what the stage's setup does (0.1 s at 20k
// vertices). ADMM asks it before handing a crawl over: a hand-over to a
// stage that is then skipped would end the run on its crawl.
std::string refinementSkipReason(const WireMeshProblem& problem, const std::vector<Vec3>& x,
                                 const SolverOptions& options, const RefinementSettings& settings = {});

}  // namespace wm
