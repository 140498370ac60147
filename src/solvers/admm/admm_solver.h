#pragma once
// AdmmSolver: the local–global augmented-Lagrangian solver of §4.2.4
// (Bouaziz et al. 2012, Deng et al. 2013), with Anderson acceleration of the
// ADMM fixed-point iteration (Zhang, Peng, Ouyang, Deng 2019) and a safeguard
// that falls back to the plain step when the combined residual grows.
//
// Each constraint c (edge or corner) has an auxiliary z_c in its feasible set
// and a scaled dual u_c. One iteration:
//   local:  z_c ← Proj_c(A_c x + u_c)               (closed form)
//   dual:   u_c ← u_c + A_c x − z_c                   (same pass)
//           p_i ← P(x_i), W_i ← W(p_i)                (exact closest points)
//   global: (2w_fair·L + 2W̄ + μ·AᵀA) x = 2W p + 2(W̄ − W) x_k + μ·Aᵀ(z − u)
//                                        + 2w_fair·(L − FᵀF) x_k
//           (one 3-column solve; L majorizes FᵀF, see fairnessInMatrix; W̄
//           is W at the start, so the painted weight follows the feet
//           without refactoring: at a fixed point the step is exact)
// The matrix is constant for a topology, weights and penalty μ, so it is
// factored once (sparse Cholesky) and kept across runs.
//
// The run stops at a stationary point, not merely a feasible one:
// constraints within tolerance, and the objective's remaining decrease,
// extrapolated from its geometric decay over two windows of iterations, below
// a fraction of it (docs/solvers.md, "Stopping").

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/progress.h"
#include "solvers/admm/anderson.h"
#include "solvers/linear/dissected_cholesky.h"
#include "solvers/backend/newton_refinement.h"
#include "solvers/backend/solver_backend.h"

namespace wm {

struct ConstraintLayout;  // admm_solver.cpp: A's rows and the gathers through them

// Nets with fewer variable vertices never hand a crawl over to the Newton
// stage (AdmmSettings::newtonHandOver): their iterations cost little, and
// their path decides the basin (the facade's 204 vertices crawl for
// thousands of iterations on the way to its best point).
inline constexpr int kHandOverVertices = 2000;
// … and no run hands over before this many iterations.
inline constexpr int kHandOverIterations = 1000;

// Whether a run crawls (AdmmSettings::newtonHandOver): the objective per
// iteration, `objectives`, fell by at least 0 and less than rate × f (f the
// last objective, at least `floor`) over each of the last three windows of
// `window` iterations.
bool objectiveCrawls(const std::vector<double>& objectives, int window, double rate, double floor);

// The backend interface's options (budget, tolerances, threads, time limit,
// SolverOptions) and ADMM's own, read from its backend options by key in
// `from` (the keys and ranges AdmmBackend declares and validates).
struct AdmmSettings : SolverOptions {
  double dualTolerance = 3e-3;        // converged also needs the mean relative dual residual over the window ≤ this
  double penalty = 0;                 // μ; ≤ 0: 10 × (closeness weight + w_fair)
  bool anderson = true;
  int andersonMemory = 5;
  // false (default): the fairness term is linearized in the global step
  // (its Hessian majorized by a Laplacian on the wire edges), which keeps the
  // factor's fill that of the wire graph; true: w_fair·FᵀF in the matrix, as in the paper. Both
  // have the same fixed points.
  bool fairnessInMatrix = false;
  // Wires of cells that share no vertex keep this clearance (× ℓ) after
  // every global step (solvers/admm/wire_separation.h), and the iterate kept is
  // one with no self-intersection the start did not have; 0: neither.
  double clearance = 0.1;
  // After the iterations, a Newton stage to the stationary point
  // (solvers/backend/newton_refinement.h); its result is kept only when it is
  // feasible, lower and crosses no wires.
  bool newton = true;
  int newtonContinuation = 6;  // the basin hop's levels (RefinementSettings::penaltyLevels)
  double newtonMaxFactorEntries = RefinementSettings{}.maxFactorEntries;  // larger factors are not made
  int newtonMaxVertices = RefinementSettings{}.maxVariables;              // larger nets are not refined
  // A feasible run whose objective falls by less than this fraction of
  // itself in each of three windows of 50 iterations running hands over to
  // the Newton stage (on nets it refines, of kHandOverVertices or more); 0: never.
  double newtonHandOver = 1e-3;
  // The start is a coarse level's solution carried to this net (solvers/admm/
  // coarse_to_fine.h): near the optimum, so a feasible run also stops when a
  // window of iterations no longer lowers the objective.
  bool warmStart = false;

  static AdmmSettings from(const SolverOptions& options);
};

// What any backend returns (SolveResult), and where ADMM's time and safeguards went.
struct AdmmResult : SolveResult {
  double factorSeconds = 0;
  int andersonRejected = 0;           // accelerated steps the safeguard discarded
  bool preparedHistoryUsed = false;   // the history prepareIterationMemory() made was the run's
  int separationPushes = 0;           // contacts pushed back to δ, summed over iterations
  int separationRebuilds = 0;         // times the contact list was made anew
  int crossingsRejected = 0;          // kept iterates replaced because they crossed the net through itself
  int newCrossings = 0;               // of the result: crossing pairs neither the start's nor inside its overlaps
  bool contactsFromWarmStart = false; // the contacts held a warm start's sides (the design's start was no net)
  RefinementReport refinement;        // the Newton stage (attempted = false when it did not run)
  // Why a crawl was not handed to the Newton stage (the stage would skip
  // the net: refinementSkipReason), or empty; the iterations went on then.
  std::string handOverRefused;
  // Where the time went (seconds over the whole run), for benchmarks.
  // tProject: the pass over the constraint rows (projections and the dual
  // update, fused); tTargets: the pass over the variables (closest points
  // where a position moved, and the whole right-hand side); tMeasure: the
  // metrics of the state the next step starts from (its closest points).
  double tProject = 0, tTargets = 0, tBacksolve = 0, tMeasure = 0, tAnderson = 0, tSeparation = 0;
};

class AdmmSolver {
 public:
  // `problem` must outlive the solver and be built.
  AdmmSolver(const WireMeshProblem& problem, const AdmmSettings& settings);

  // Runs from `start` (per net vertex). Throws WireMeshError(Numerical) when the
  // iteration produces NaN/Inf or diverges; nothing is changed then.
  // `original` (optional): the positions the design started from when
  // `start` was made from them (the coarse levels' solution carried up,
  // solvers/admm/coarse_to_fine.h). Crossings and overlaps are then theirs,
  // whether the wire contacts run is decided on them, and the result is
  // never worse than they are.
  AdmmResult solve(const std::vector<Vec3>& start, const IterationCallback& callback = {},
                   const std::vector<Vec3>* original = nullptr);

  double penalty() const { return mu_; }

  // The settings the next solve runs with (budget, time limit, tolerances,
  // warm start, threads …), for a solver built before they were known (the
  // fine level's matrix is factored while the coarse levels run,
  // solvers/admm/admm_backend.cpp). What the matrix was made of — the
  // penalty and fairnessInMatrix — must not change (std::logic_error).
  void setRunSettings(const AdmmSettings& settings);

  // Allocates the first solve's Anderson history now, its pages faulted in
  // here rather than in that solve's first iterations. For the fine solver
  // built on another thread while the coarse levels run (admm_backend.cpp),
  // on the core the coarsest level leaves idle: a one-shot run of the 15k
  // sphere otherwise faults its 2.8k pages in on the critical path. Only
  // below kPreparedHistoryVariables variables: beside the levels, the 230k
  // history would raise the run's peak.
  static constexpr int kPreparedHistoryVariables = 50000;
  void prepareIterationMemory();

  // Solves the global system for an n × 3 right-hand side (row-major), in place.
  void solveInPlace(double* rhs) const;
  const Eigen::SparseMatrix<double>& systemMatrix() const { return system_; }

 private:
  void assemble();

  const WireMeshProblem& p_;
  AdmmSettings s_;
  double mu_ = 1;
  int n_ = 0;                                  // variables
  Eigen::SparseMatrix<double> system_;
  std::vector<double> closeW_;                 // per variable: W̄_i (global × painted at the start foot)
  std::vector<GuideFoot> startFeet_;           // per net vertex: the start position's foot
  Eigen::SparseMatrix<double, Eigen::RowMajor> fairMajorizer_;  // 2w·L (linearized fairness)
  std::unique_ptr<DissectedCholesky> factor_;  // of system_ (solvers/linear/dissected_cholesky.h)
  std::shared_ptr<const ConstraintLayout> layout_;
  double factorSeconds_ = 0;
  std::optional<AndersonAcceleration> preparedHistory_;  // prepareIterationMemory(), for the next solve
};

}  // namespace wm
