#include "solvers/backend/newton_refinement.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <unordered_map>

#include "solvers/backend/constraint_polish.h"
#include "solvers/backend/serial_openmp_scope.h"
#include "solvers/backend/stationarity.h"
#include "solvers/problem/constraint_rows.h"
#include "spatial/self_intersections.h"

namespace wm {
namespace {

using Clock = std::chrono::steady_clock;

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// CHOLMOD's supernodal Cholesky with its OpenMP regions on the calling thread
// (serial_openmp_scope.h: its own 4 threads on 2 cores made the mushroom's
// factorizations 2.3× slower). AMD, METIS and CHOLMOD's nested dissection,
// the least fill kept: the analysis runs once and the bull's 20k-vertex
// factorization drops from 0.95 s (AMD alone, CHOLMOD's default here) to
// 0.73 s. An indefinite trial (small κ) is answered by raising κ; CHOLMOD's
// warning on stderr would only alarm the user.
//
// Every variable is a vertex's 3 columns, so CHOLMOD's relaxed amalgamation,
// whose thresholds count columns (supernodes of up to 4, 16, 48 columns
// merged while they add few zeros), is set to count vertices instead: 3×.
// Fewer, larger supernodes mean fewer small BLAS calls, whose overhead and
// not the flops is much of a factorization at these sizes. The factor is
// the same (a few stored zeros more): the bull 20k net's stage ends on the
// same objective with 0.149 s a factorization instead of 0.177, the vase's
// 0.116 s instead of 0.136 (docs/solvers.md).
class SupernodalCholesky {
 public:
  SupernodalCholesky() {
    solver_.cholmod().nmethods = 4;
    solver_.cholmod().print = 0;
    for (size_t& n : solver_.cholmod().nrelax) n *= 3;
  }
  void analyzePattern(const SparseMatrix& a) {
    const SerialOpenMpScope serial;
    solver_.analyzePattern(a);
  }
  void factorize(const SparseMatrix& a) {
    const SerialOpenMpScope serial;
    solver_.factorize(a);
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) {
    const SerialOpenMpScope serial;
    return solver_.solve(b);
  }
  Eigen::ComputationInfo info() const { return solver_.info(); }
  // The factor's nonzeros as the last analysis predicts them.
  double predictedEntries() { return solver_.cholmod().lnz; }

 private:
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> solver_;
};

using Row = ConstraintRow;

// The exact steps start from a net at most this far off the constraints
// (edge error, shear beyond γmax in degrees): farther, their linearization
// does not hold.
constexpr double kExactStepsEdgeError = 0.02, kExactStepsShearDeg = 2;

// A step that moves no vertex more than this × ℓ is pinned: the damping κ
// has grown where trials were refused (wires would cross, or the merit
// rose), and what such steps still change is below anything the tolerances
// or the objective's 0.1% can see. kPinnedSteps of them in a row end a
// level of the continuation, or the exact steps. On the femur's 33k Cauchy
// net (its start overlapping itself) the hop's last level and its exact
// steps moved 10⁻⁵ℓ a step at κ ≈ 10⁴–10⁷ for over 30 s, 0.51% outside the edge
// tolerance throughout, and were cut off by the time limit; the blade's hop
// ends with ten such steps at 10⁻⁵ℓ, its objective unchanged in 7 digits.
constexpr double kPinnedMove = 1e-4;
constexpr int kPinnedSteps = 3;

// The block structure of H + ρJᵀJ on the variables, analysed once: a 3 × 3
// block per pair of variables that share an edge, a fairness triple or a
// cell corner, stored as the lower triangle of a 3n × 3n matrix.
class BlockSystem {
 public:
  // `coupled` per corner: whether its diagonal pair (i, k) is in the
  // pattern (only corners that can become active need it; it is a third of
  // the factor's fill).
  BlockSystem(const WireMeshProblem& p, const std::vector<char>& coupled) : n_(static_cast<int>(p.vertexOf.size())) {
    auto pairOf = [&](int a, int b) {
      const int va = p.variableOf[a], vb = p.variableOf[b];
      if (va < 0 || vb < 0) return -1;
      const long long key = static_cast<long long>(std::max(va, vb)) * n_ + std::min(va, vb);
      const auto [it, fresh] = index_.emplace(key, static_cast<int>(pairs_.size()));
      if (fresh) pairs_.push_back({std::max(va, vb), std::min(va, vb)});
      return it->second;
    };
    for (int v = 0; v < n_; ++v) pairOf(p.vertexOf[v], p.vertexOf[v]);  // the diagonal blocks are pairs 0 … n − 1
    for (const auto& e : p.edges) edgePair_.push_back(pairOf(e[0], e[1]));
    for (const auto& t : p.triples) triplePairs_.push_back({pairOf(t[0], t[1]), pairOf(t[1], t[2]), pairOf(t[0], t[2])});
    for (size_t k = 0; k < p.corners.size(); ++k) {
      const auto& c = p.corners[k];
      cornerPairs_.push_back({pairOf(c[0], c[1]), pairOf(c[1], c[2]), coupled[k] ? pairOf(c[0], c[2]) : -1});
    }
    index_.clear();
    // The pattern, then where each block's entries sit in it.
    std::vector<Eigen::Triplet<double, int>> entries;
    entries.reserve(pairs_.size() * 9);
    for (const auto& [a, b] : pairs_)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          if (a != b || r >= c) entries.emplace_back(3 * a + r, 3 * b + c, 0.0);
    matrix_.resize(3 * n_, 3 * n_);
    matrix_.setFromTriplets(entries.begin(), entries.end());
    matrix_.makeCompressed();
    slots_.assign(pairs_.size() * 9, -1);
    for (size_t k = 0; k < pairs_.size(); ++k) {
      const auto [a, b] = pairs_[k];
      for (int c = 0; c < 3; ++c) {
        const int col = 3 * b + c;
        const int* begin = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col];
        const int* end = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col + 1];
        for (int r = 0; r < 3; ++r) {
          if (a == b && r < c) continue;
          const int* at = std::lower_bound(begin, end, 3 * a + r);
          slots_[9 * k + 3 * r + c] = static_cast<int>(at - matrix_.innerIndexPtr());
        }
      }
    }
    blocks_.assign(pairs_.size(), Eigen::Matrix3d::Zero());
  }

  int edgePair(int e) const { return edgePair_[e]; }
  const std::array<int, 3>& triplePairs(int t) const { return triplePairs_[t]; }
  const std::array<int, 3>& cornerPairs(int c) const { return cornerPairs_[c]; }
  // The pair's variables, the larger first.
  const std::pair<int, int>& pair(int k) const { return pairs_[k]; }

  void clear() { std::fill(blocks_.begin(), blocks_.end(), Eigen::Matrix3d::Zero()); }
  Eigen::Matrix3d& diagonal(int variable) { return blocks_[variable]; }
  // Adds M = ∂²/∂x_a∂x_b to the pair's block (stored as rows of the larger variable).
  void add(int pairIndex, int a, const Eigen::Matrix3d& m) {
    if (pairIndex < 0) return;
    if (pairs_[pairIndex].first == a) blocks_[pairIndex] += m;
    else blocks_[pairIndex] += m.transpose();
  }
  // Writes the blocks into the matrix, `damping` added to the diagonal.
  const SparseMatrix& assemble(double damping) {
    double* values = matrix_.valuePtr();
    for (size_t k = 0; k < pairs_.size(); ++k)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          if (slots_[9 * k + 3 * r + c] >= 0)
            values[slots_[9 * k + 3 * r + c]] = blocks_[k](r, c) + (static_cast<int>(k) < n_ && r == c ? damping : 0);
    return matrix_;
  }
  const SparseMatrix& pattern() const { return matrix_; }

 private:
  int n_;
  std::unordered_map<long long, int> index_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<int> edgePair_;
  std::vector<std::array<int, 3>> triplePairs_, cornerPairs_;
  SparseMatrix matrix_;
  std::vector<int> slots_;
  std::vector<Eigen::Matrix3d> blocks_;
};

}  // namespace

double windowDecrease(const std::vector<double>& gains) {
  const int k = static_cast<int>(gains.size());
  if (k < kProgressWindow) return std::numeric_limits<double>::infinity();
  double kept = 1;  // the objective after the window, relative to before it
  for (int j = k - kProgressWindow; j < k; ++j) kept *= 1 - gains[j];
  return 1 - kept;
}

bool stepsStalled(const std::vector<double>& gains, double tolerance) {
  // Twice: one can be an accident (a step taken again around held
  // vertices). Once after a hundredfold fall: the sphere's 0.38%, then
  // 4·10⁻⁶.
  const auto negligible = [&](double g) { return g >= 0 && g <= tolerance; };
  const int k = static_cast<int>(gains.size());
  if (k == 0 || !negligible(gains[k - 1])) return false;
  const double bestGain = *std::max_element(gains.begin(), gains.end());
  return (k >= 2 && negligible(gains[k - 2])) || gains[k - 1] <= 1e-2 * bestGain;
}

bool violationStalled(const std::vector<double>& violations) {
  const int k = static_cast<int>(violations.size());
  if (k <= kProgressWindow) return false;
  return violations[k - 1] > 0.9 * violations[k - 1 - kProgressWindow];
}

GuardVerdict refusalAtCells(const ChebyshevNet& net, const std::vector<std::pair<int, int>>& newPairs) {
  GuardVerdict v;
  for (const auto& [c1, c2] : newPairs)
    for (int c : {c1, c2})
      for (int q : net.cellCorners(c)) v.vertices.push_back(q);
  v.refused = !newPairs.empty();
  return v;
}

namespace {

// The Newton stage from one start: the iterate y and its feet, the
// multipliers, the active, coupled and held sets, the factor and its damping,
// shared by the basin hop's penalty continuation and the exact steps.
// refineFrom runs it: continuation (when asked), exact steps, then the
// verdict on what they reached.
struct NewtonStage {
  const WireMeshProblem& p;
  const SolverOptions& o;
  const RefinementSettings& s;
  const CrossingGuard& crossesItself;
  RefinementReport& report;
  const Clock::time_point t0;
  const SolverMetrics before;
  const int nv, n, threads;
  const double ell, wFair, wClose, sinLimit;
  const int ne, nc;
  // The multipliers: wire tensions λ_e (also for the constraints' curvature)
  // and λ_a of the corners held at γmax — those at or beyond it, dropped
  // when λ_a < 0 says the corner wants to come back inside.
  std::vector<double> tension, cornerLambda;
  std::vector<char> active;
  const double nearLimit;
  // A large penalty makes (H + ρJᵀJ)Δx = −(g + ρJᵀc) the SQP step: it meets
  // the linearized constraints up to ‖H‖/ρ, and ρ(c + JΔx) are the multipliers.
  const double hScale, rho;
  std::vector<Vec3> y;
  std::vector<GuideFoot> feet;
  // The pattern couples the corners within 5° of γmax; a corner beyond that
  // which becomes active makes it anew.
  std::vector<char> coupled;
  const double coupledLimit;
  std::unique_ptr<BlockSystem> system;
  SupernodalCholesky solver;
  Eigen::VectorXd gradient, step;
  double objective = 0, currentViolation = 0;
  std::vector<std::pair<int, int>> startPairs;
  static constexpr double coef[3] = {1, -2, 1};
  static constexpr int ends[3][2] = {{0, 1}, {1, 2}, {0, 2}};
  // Where a trial would cross wires, its vertices and their neighbours are
  // held (a penalty ρ on their move) and the step is taken again at the same
  // κ, so one contact does not shorten the step everywhere: on the bull 20k
  // net, from step 7 on nearly every first attempt crossed at the rim of the
  // start's overlapping sheets, and κ climbed from 10⁻⁶ to 10⁻² while the
  // steps gained 0.1–0.2% each.
  std::vector<char> held;
  std::vector<std::vector<int>> neighbours;
  std::vector<Row> rows;
  std::vector<double> gains;  // each step's relative decrease of the objective
  std::vector<double> violations;  // and the constraint violation it leaves (violation() of its measure)
  double kappa = 1e-6;        // the Levenberg–Marquardt damping, × H's scale
  double lastKkt = std::numeric_limits<double>::infinity();  // the KKT residual at the window rule's last check

  NewtonStage(const WireMeshProblem& problem, const std::vector<Vec3>& x, const SolverOptions& options,
              const RefinementSettings& settings, const CrossingGuard& guard, RefinementReport& r, Clock::time_point start,
              const SolverMetrics& measured)
      : p(problem), o(options), s(settings), crossesItself(guard), report(r), t0(start), before(measured),
        nv(static_cast<int>(x.size())), n(static_cast<int>(p.vertexOf.size())), threads(effectiveThreads(s.threads)),
        ell(p.net->edgeLength()), wFair(p.settings.fairnessWeight), wClose(p.settings.closenessWeight),
        sinLimit(std::sin(p.settings.shearLimit)), ne(static_cast<int>(p.edges.size())),
        nc(static_cast<int>(p.corners.size())), tension(ne, 0), cornerLambda(nc, 0), active(nc, 0),
        nearLimit(std::sin(std::max(0.0, p.settings.shearLimit - 0.02 * kPi / 180))),
        hScale(std::max(1e-300, 2 * wClose + 12 * wFair)), rho(s.penaltyScale * hScale), y(x), feet(nv),
        coupled(nc, 0), coupledLimit(std::sin(std::max(0.0, p.settings.shearLimit - 5 * kPi / 180))),
        gradient(3 * n), step(3 * n), held(n, 0), neighbours(nv) {
    markViolatedCorners(y);
    coupleNearCorners(y);
    rebuildSystem();
  }

  // The start's objective, crossings and wire neighbours: measured only once
  // the analysis has said the stage's factor fits (on a net it skips they
  // would be seconds spent for nothing).
  void measureStart() {
    objective = objectiveAt(y, feet);
    currentViolation = violation(before);
    if (!crossesItself) startPairs = findSelfIntersections(*p.net, y);
    for (const auto& e : p.edges) {
      neighbours[e[0]].push_back(e[1]);
      neighbours[e[1]].push_back(e[0]);
    }
  }

  // The objective at z (its feet stored).
  double objectiveAt(const std::vector<Vec3>& z, std::vector<GuideFoot>& zFeet) const {
    double fair = 0, close = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(+ : fair)
    for (int k = 0; k < static_cast<int>(p.triples.size()); ++k) {
      const auto& t = p.triples[k];
      fair += (z[t[0]] - 2 * z[t[1]] + z[t[2]]).squaredNorm();
    }
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads) reduction(+ : close)
    for (int k = 0; k < n; ++k) {
      const int v = p.vertexOf[k];
      zFeet[v] = p.projection.project(z[v], zFeet[v].face);
      close += wClose * zFeet[v].weight * zFeet[v].distance * zFeet[v].distance;
    }
    return wFair * fair + close;
  }
  // The violation measure the acceptance compares: max(edge error /
  // tolerance, shear excess / tolerance).
  double violation(const SolverMetrics& m) const {
    return std::max(m.maxEdgeError / o.edgeTolerance, m.maxShearViolationDeg / o.shearToleranceDeg);
  }
  int markViolatedCorners(const std::vector<Vec3>& z) {
    int added = 0;
    for (int c = 0; c < nc; ++c)
      if (!active[c] && cornerRow(p.corners[c], z, ell, nearLimit).value > 0) active[c] = 1, ++added;
    return added;
  }
  void coupleNearCorners(const std::vector<Vec3>& z) {
    for (int c = 0; c < nc; ++c)
      if (active[c] || cornerRow(p.corners[c], z, ell, coupledLimit).value > 0) coupled[c] = 1;
  }
  // A new pattern for `coupled`, analysed once.
  void rebuildSystem() {
    system = std::make_unique<BlockSystem>(p, coupled);
    solver.analyzePattern(system->pattern());
  }
  GuardVerdict verdictOn(const std::vector<Vec3>& z) const {
    if (crossesItself) return crossesItself(z);
    return refusalAtCells(*p.net, newSelfIntersectionPairs(startPairs, findSelfIntersections(*p.net, z)));
  }
  // The objective's gradient and Hessian at y into `gradient` and `system`:
  // fairness exactly, closeness by Gauss–Newton at the feet.
  void addGradient(int v, const Vec3& g) {
    const int k = p.variableOf[v];
    if (k >= 0) gradient.segment<3>(3 * k) += g;
  }
  void addObjectiveTerms() {
    for (int t = 0; t < static_cast<int>(p.triples.size()); ++t) {
      const auto& tr = p.triples[t];
      const Vec3 r = y[tr[0]] - 2 * y[tr[1]] + y[tr[2]];
      for (int a = 0; a < 3; ++a) {
        addGradient(tr[a], 2 * wFair * coef[a] * r);
        const int ka = p.variableOf[tr[a]];
        if (ka >= 0) system->diagonal(ka) += 2 * wFair * coef[a] * coef[a] * Eigen::Matrix3d::Identity();
      }
      const auto& pr = system->triplePairs(t);
      for (int q = 0; q < 3; ++q)
        system->add(pr[q], p.variableOf[tr[ends[q][0]]], 2 * wFair * coef[ends[q][0]] * coef[ends[q][1]] * Eigen::Matrix3d::Identity());
    }
    for (int k = 0; k < n; ++k) {
      const int v = p.vertexOf[k];
      const GuideFoot& foot = feet[v];
      const double w = wClose * foot.weight;
      gradient.segment<3>(3 * k) += 2 * w * (y[v] - foot.point);
      system->diagonal(k) += 2 * w * p.projection.displacementJacobian(foot);
    }
  }
  // Where the continuation's guard refused a trial: not held (that froze
  // stretched wires), but the result's KKT residual takes them as the
  // guard's, like the held ones.
  std::vector<char> guarded;
  void markGuarded(const std::vector<int>& vertices) {
    if (guarded.empty()) guarded.assign(n, 0);
    auto mark = [&](int v) {
      const int k = v >= 0 && v < nv ? p.variableOf[v] : -1;
      if (k >= 0) guarded[k] = 1;
    };
    for (int v : vertices) {
      mark(v);
      if (v >= 0 && v < nv)
        for (int w : neighbours[v]) mark(w);
    }
  }
  int holdAround(const std::vector<int>& vertices) {
    int added = 0;
    auto hold = [&](int v) {
      const int k = v >= 0 && v < nv ? p.variableOf[v] : -1;
      if (k < 0 || held[k]) return;
      held[k] = 1;
      ++added;
      system->diagonal(k) += rho * Eigen::Matrix3d::Identity();
    };
    for (int v : vertices) {
      hold(v);
      if (v >= 0 && v < nv)
        for (int w : neighbours[v]) hold(w);
    }
    report.heldVertices += added;
    return added;
  }
  // An active corner is an inequality h ≤ 0 held by its linearization
  // h⁺ + JΔx = 0, h⁺ = max(h, 0): one beyond γmax is brought back to it, one
  // still inside keeps its shear (to first order) instead of being pulled
  // out onto γmax. The fandisk's stage had grown its active set by 48 such
  // corners after one trial, and pulling them all onto γmax made every
  // later step fail: 17 of its 21 factorizations; now 12 steps in 13. The
  // merit keeps |h| (counting h⁺ there left the cap's stage on steps that
  // raised it: its result was not kept).
  double heldCornerValue(int c, const std::vector<Vec3>& z) const {
    return std::max(cornerRow(p.corners[c], z, ell, sinLimit).value, 0.0);
  }
  bool outOfTime() const {
    return s.timeLimitSeconds > 0 && std::chrono::duration<double>(Clock::now() - t0).count() > s.timeLimitSeconds;
  }
  static constexpr const char* kNoTimeForAStep = "the time limit ran out before a step was taken";

  // The basin hop's penalty continuation (RefinementSettings::penaltyLevels),
  // before the exact steps. Those stay in the basin they start in: on the
  // camel's 18k net it is 3% above the one the Ceres reference reaches by
  // its own continuation, and Ceres started at its last penalty stays in
  // ours (docs/solvers.md). Φ_μ = f + μ(Σ_E c² + Σ_A h⁺²) is minimized by
  // Levenberg–Marquardt at μ = μ₀, gμ₀, g²μ₀, …: the soft constraints let
  // the wires slide and stretch into a fairer basin, then tighten; the
  // exact steps finish from there with the multipliers 2μc the last level
  // leaves. False when the hop ends here (stopped, or given up): the report
  // says why.
  bool runContinuation() {
    auto penaltyAt = [&](const std::vector<Vec3>& z) {
      double sum = 0;
      for (const auto& e : p.edges) {
        const double c = (z[e[0]] - z[e[1]]).norm() - ell;
        sum += c * c;
      }
      for (const auto& c : p.corners) {
        const double h = std::max(cornerRow(c, z, ell, sinLimit).value, 0.0);
        sum += h * h;
      }
      return sum;
    };
    std::vector<Vec3> trial(y);
    std::vector<GuideFoot> trialFeet(feet);
    double mu = s.firstPenalty * hScale, lastMu = mu;
    double lastViolation = std::numeric_limits<double>::infinity();
    for (int level = 0; level < s.penaltyLevels && !outOfTime(); ++level, mu *= s.penaltyGrowth) {
      lastMu = mu;
      // Corners beyond γmax need their diagonal pair in the pattern; one
      // pushed past it within a level lacks that block of its Gauss–Newton
      // term until the next level (an approximate Hessian, still descent).
      bool missing = false;
      for (int c = 0; c < nc; ++c)
        if (!coupled[c] && cornerRow(p.corners[c], y, ell, coupledLimit).value > 0) coupled[c] = 1, missing = true;
      if (missing) {
        rebuildSystem();
      }
      double phi = objective + mu * penaltyAt(y);
      int flat = 0, pinned = 0;
      for (int st = 0; st < s.levelSteps && !outOfTime(); ++st) {
        system->clear();
        gradient.setZero();
        addObjectiveTerms();
        for (int e = 0; e < ne; ++e) {
          const Row r = edgeRow(p.edges[e], y, ell);
          const double len = r.value + ell;
          const int k0 = p.variableOf[p.edges[e][0]], k1 = p.variableOf[p.edges[e][1]];
          Eigen::Matrix3d k = 2 * mu * r.grad[0] * r.grad[0].transpose();
          if (r.value > 0 && len > 0) k += 2 * mu * r.value / len * (Eigen::Matrix3d::Identity() - r.grad[0] * r.grad[0].transpose());
          addGradient(p.edges[e][0], 2 * mu * r.value * r.grad[0]);
          addGradient(p.edges[e][1], 2 * mu * r.value * r.grad[1]);
          if (k0 >= 0) system->diagonal(k0) += k;
          if (k1 >= 0) system->diagonal(k1) += k;
          if (k0 >= 0 && k1 >= 0) system->add(system->edgePair(e), k0, -k);
        }
        for (int c = 0; c < nc; ++c) {
          const Row r = cornerRow(p.corners[c], y, ell, sinLimit);
          if (r.value <= 0) continue;
          for (int a = 0; a < 3; ++a) {
            addGradient(r.vertex[a], 2 * mu * r.value * r.grad[a]);
            const int ka = p.variableOf[r.vertex[a]];
            if (ka >= 0) system->diagonal(ka) += 2 * mu * r.grad[a] * r.grad[a].transpose();
          }
          const auto& pr = system->cornerPairs(c);
          for (int q = 0; q < 3; ++q)
            system->add(pr[q], p.variableOf[r.vertex[ends[q][0]]], 2 * mu * r.grad[ends[q][0]] * r.grad[ends[q][1]].transpose());
        }
        bool accepted = false;
        double trialObjective = 0, trialPhi = 0;
        for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
          const auto tf = Clock::now();
          solver.factorize(system->assemble(kappa * hScale));
          report.factorSeconds += std::chrono::duration<double>(Clock::now() - tf).count();
          ++report.factorizations;
          if (solver.info() == Eigen::Success) step = solver.solve(-gradient);
          if (solver.info() != Eigen::Success || !step.allFinite()) {
            kappa *= 10;
            continue;
          }
          // Backtracking on the same factor before κ grows (a factorization
          // costs more than 20 evaluations of Φ). A trial the guard refuses
          // is shortened by κ: holding the vertices it names, as the exact
          // steps do, froze the stretched wires there (the blade's net at
          // ℓ = 1.2 stalled at 4% edge error).
          int cut = 0;
          for (double alpha = 1; cut < 3; ++cut, alpha /= 2) {
            for (int k = 0; k < n; ++k) trial[p.vertexOf[k]] = y[p.vertexOf[k]] + alpha * step.segment<3>(3 * k);
            trialObjective = objectiveAt(trial, trialFeet);
            trialPhi = trialObjective + mu * penaltyAt(trial);
            if (!(trialPhi < phi)) continue;
            const GuardVerdict verdict = verdictOn(trial);
            accepted = !verdict.refused;
            if (verdict.refused) markGuarded(verdict.vertices);
            break;
          }
          if (!accepted) kappa *= 4;
          else if (cut == 0) kappa = std::max(1e-6, kappa / 3);
        }
        if (!accepted) break;
        ++report.continuationSteps;
        double maxMove = 0;
        for (int k = 0; k < n; ++k) maxMove = std::max(maxMove, (trial[p.vertexOf[k]] - y[p.vertexOf[k]]).norm());
        const double gain = (phi - trialPhi) / std::max(phi, 1e-300);
        y.swap(trial);
        feet.swap(trialFeet);
        objective = trialObjective;
        phi = trialPhi;
        if (s.proceed && !s.proceed(report.continuationSteps, SolverStage::BasinHop, y)) {
          report.stop = "stopped";
          report.rejected = "stopped during the basin hop";
          report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
          return false;
        }
        flat = gain <= s.objectiveTolerance ? flat + 1 : 0;
        pinned = maxMove <= kPinnedMove * ell ? pinned + 1 : 0;
        if (flat >= 2 || pinned >= kPinnedSteps || maxMove <= s.stepTolerance * ell) break;
      }
      // The multipliers the penalty leaves: λ = 2μc (∇f + 2μc∇c = 0).
      for (int e = 0; e < ne; ++e) tension[e] = 2 * mu * ((y[p.edges[e][0]] - y[p.edges[e][1]]).norm() - ell);
      // Done once within the tolerances. A level that did not halve the
      // violation is stuck (its steps are refused where wires would cross,
      // and the wires there stay stretched): the exact steps take over if it
      // is near enough for them, else the hop is given up. The facade's
      // Phase II start stalls at 0.9% (the exact steps do not finish it
      // either), the cap's at 4%.
      const SolverMetrics lm = measure(p, y, nullptr, threads);
      const double levelViolation = violation(lm);
      if (levelViolation <= 1) break;
      if (level > 0 && levelViolation > 0.5 * lastViolation) {
        if (lm.maxEdgeError <= kExactStepsEdgeError && lm.maxShearViolationDeg <= kExactStepsShearDeg) break;
        report.stop = report.rejected = "the continuation could not take the constraints up again";
        report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        return false;
      }
      lastViolation = levelViolation;
    }
    objective = objectiveAt(y, feet);
    currentViolation = violation(measure(p, y, &feet, threads));
    report.continuationObjective = objective;
    for (int c = 0; c < nc; ++c) {
      const double h = cornerRow(p.corners[c], y, ell, sinLimit).value;
      if (h > 0) {
        active[c] = 1;
        cornerLambda[c] = 2 * lastMu * h;  // λ = 2μh⁺, as the wires' 2μc
      }
    }
    markViolatedCorners(y);
    const std::vector<char> wasCoupled = coupled;
    coupleNearCorners(y);
    if (coupled != wasCoupled) {
      rebuildSystem();
    }
    return true;
  }

  // The exact steps: SQP with Levenberg–Marquardt damping, from y.
  void runExactSteps() {
    int pinnedSteps = 0;
    for (int it = 0; it < s.maxSteps; ++it) {
      if (outOfTime()) {
        report.stop = "time limit";
        if (report.steps == 0 && report.continuationSteps == 0) report.rejected = kNoTimeForAStep;
        break;
      }
      report.stop = "step limit";
      // g and the Hessian of the Lagrangian (Gauss–Newton for the closeness,
      // the wires' curvature where they pull) plus ρJᵀJ.
      system->clear();
      gradient.setZero();
      addObjectiveTerms();
      for (int k = 0; k < n; ++k)
        if (held[k]) system->diagonal(k) += rho * Eigen::Matrix3d::Identity();
      rows.clear();
      std::vector<int> rowPairs;  // three per row (edges: one used)
      for (int e = 0; e < ne; ++e) {
        rows.push_back(edgeRow(p.edges[e], y, ell));
        rowPairs.insert(rowPairs.end(), {system->edgePair(e), -1, -1});
        const double len = (y[p.edges[e][0]] - y[p.edges[e][1]]).norm();
        if (tension[e] > 0 && len > 0) {
          const Vec3 u = rows.back().grad[0];
          const Eigen::Matrix3d k = tension[e] / len * (Eigen::Matrix3d::Identity() - u * u.transpose());
          const int k0 = p.variableOf[p.edges[e][0]], k1 = p.variableOf[p.edges[e][1]];
          if (k0 >= 0) system->diagonal(k0) += k;
          if (k1 >= 0) system->diagonal(k1) += k;
          if (k0 >= 0 && k1 >= 0) system->add(system->edgePair(e), k0, -k);
        }
      }
      std::vector<int> cornerOfRow(rows.size(), -1);
      for (int c = 0; c < nc; ++c)
        if (active[c]) {
          Row r = cornerRow(p.corners[c], y, ell, sinLimit);
          r.value = std::max(r.value, 0.0);  // see heldCornerValue
          rows.push_back(r);
          cornerOfRow.push_back(c);
          const auto& pr = system->cornerPairs(c);
          rowPairs.insert(rowPairs.end(), pr.begin(), pr.end());
        }
      auto lambdaOf = [&](size_t q) { return q < static_cast<size_t>(ne) ? tension[q] : cornerLambda[cornerOfRow[q]]; };
      for (size_t q = 0; q < rows.size(); ++q) {
        const Row& r = rows[q];
        // ∇L_ρ = ∇f + Σ (λ + ρc)∇c: the step solves for λ's change.
        for (int a = 0; a < r.count; ++a) {
          addGradient(r.vertex[a], (lambdaOf(q) + rho * r.value) * r.grad[a]);
          const int ka = p.variableOf[r.vertex[a]];
          if (ka >= 0) system->diagonal(ka) += rho * r.grad[a] * r.grad[a].transpose();
        }
        for (int e = 0; e < (r.count == 2 ? 1 : 3); ++e)
          system->add(rowPairs[3 * q + e], p.variableOf[r.vertex[ends[e][0]]], rho * r.grad[ends[e][0]] * r.grad[ends[e][1]].transpose());
      }
      // The multipliers after the step: λ + ρ(c + JΔx).
      auto multiplier = [&](size_t q) {
        const Row& r = rows[q];
        double lin = r.value;
        for (int a = 0; a < r.count; ++a) {
          const int ka = p.variableOf[r.vertex[a]];
          if (ka >= 0) lin += r.grad[a].dot(step.segment<3>(3 * ka));
        }
        return lambdaOf(q) + rho * lin;
      };
      // The second-order correction: the constraints are curved, so a step
      // leaves them by O(‖Δx‖²/ℓ); the same factor moves the trial back onto
      // their linearization, (H + ρJᵀJ + κI)d = −ρJᵀc(trial) with J at y.
      Eigen::VectorXd correctionRhs(3 * n), correction(3 * n);
      auto correct = [&](std::vector<Vec3>& z) {
        correctionRhs.setZero();
        for (size_t q = 0; q < rows.size(); ++q) {
          const Row& r = rows[q];
          const double c = q < static_cast<size_t>(ne) ? (z[r.vertex[0]] - z[r.vertex[1]]).norm() - ell
                                                       : heldCornerValue(cornerOfRow[q], z);
          for (int a = 0; a < r.count; ++a) {
            const int ka = p.variableOf[r.vertex[a]];
            if (ka >= 0) correctionRhs.segment<3>(3 * ka) -= rho * c * r.grad[a];
          }
        }
        correction = solver.solve(correctionRhs);
        if (!correction.allFinite()) return;
        for (int k = 0; k < n; ++k) z[p.vertexOf[k]] += correction.segment<3>(3 * k);
      };
      // Levenberg–Marquardt: κ (in units of H's scale) shortens the step until
      // the trial lowers the exact ℓ1 merit φ = f + ν·Σ|c| (ν above the step's
      // largest multiplier, so restoring the constraints counts as progress
      // even where f rises) and stays as feasible as y, or within half the
      // tolerances; a step that only fails by pushing corners past γmax
      // makes them active and is taken again with the same κ.
      std::vector<Vec3> trial(y);
      std::vector<GuideFoot> trialFeet(feet);
      double trialObjective = 0, trialViolation = 0;
      bool accepted = false, grew = false, crossed = false;
      auto constraintSum = [&](const std::vector<Vec3>& z) {
        double sum = 0;
        for (size_t q = 0; q < rows.size(); ++q)
          sum += std::abs(q < static_cast<size_t>(ne) ? (z[rows[q].vertex[0]] - z[rows[q].vertex[1]]).norm() - ell
                                                      : cornerRow(p.corners[cornerOfRow[q]], z, ell, sinLimit).value);
        return sum;
      };
      const double startSum = constraintSum(y);
      bool timedOut = false;
      for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
        // Each attempt is a factorization (0.5 s at 20k vertices): the limit
        // holds between them too, not only between steps (the bull's 200-
        // iteration run spent 5.8 s in ten of them against a limit of 1.8 s).
        if (attempt > 0 && outOfTime()) {
          timedOut = true;
          break;
        }
        const auto tf = Clock::now();
        solver.factorize(system->assemble(kappa * hScale));
        report.factorSeconds += std::chrono::duration<double>(Clock::now() - tf).count();
        ++report.factorizations;
        if (solver.info() != Eigen::Success) {
          kappa *= 10;
          continue;
        }
        step = solver.solve(-gradient);
        if (!step.allFinite()) {
          kappa *= 10;
          continue;
        }
        double nu = 0;
        for (size_t q = 0; q < rows.size(); ++q) nu = std::max(nu, std::abs(multiplier(q)));
        nu = 1.5 * nu + 1e-300;  // an exact penalty needs ν above every multiplier
        for (int k = 0; k < n; ++k) trial[p.vertexOf[k]] = y[p.vertexOf[k]] + step.segment<3>(3 * k);
        for (int pass = 0; pass < 2; ++pass) correct(trial);
        trialObjective = objectiveAt(trial, trialFeet);
        trialViolation = violation(measure(p, trial, &trialFeet, threads));
        const bool lower = trialObjective + nu * constraintSum(trial) < objective + nu * startSum;
        bool crossesNow = false;
        if (lower && trialViolation <= std::max(currentViolation, 0.5)) {
          // Wires must not pass through each other: where the guard says which
          // vertices cross, they are held and the step taken again; else the
          // step is shortened like one that does not descend.
          const GuardVerdict verdict = verdictOn(trial);
          if (!verdict.refused) {
            accepted = true;
            break;
          }
          crossed = crossesNow = true;
          const int newlyHeld = holdAround(verdict.vertices);
          if (newlyHeld > 0) continue;
        }
        // A step refused for crossing wires is shortened at once: taking it
        // again with more corners held (a new factorization at the same κ)
        // gave the same crossing trial: six of the bull 20k stage's 35 factorizations.
        if (lower && !crossesNow && markViolatedCorners(trial) > 0) {
          grew = true;
          break;
        }
        kappa *= 4;
      }
      if (grew) {
        bool missing = false;
        for (int c = 0; c < nc; ++c) missing = missing || (active[c] && !coupled[c]);
        if (missing) {
          coupleNearCorners(trial);
          for (int c = 0; c < nc; ++c) coupled[c] = coupled[c] || active[c];
          rebuildSystem();
        }
        continue;
      }
      if (timedOut) {
        report.stop = "time limit";
        if (report.steps == 0 && report.continuationSteps == 0) report.rejected = kNoTimeForAStep;
        break;
      }
      if (!accepted) {
        report.stoppedAtCrossing = crossed;
        report.stop = crossed ? "every shorter step would cross wires too" : "no step lowers the merit";
        if (report.steps == 0 && report.continuationSteps == 0) report.rejected = crossed ? "every step crossed wires" : "no step lowers the objective";
        break;
      }
      kappa = std::max(1e-6, kappa / 3);
      ++report.steps;
      double maxMove = 0;
      for (int k = 0; k < n; ++k) maxMove = std::max(maxMove, (trial[p.vertexOf[k]] - y[p.vertexOf[k]]).norm());
      std::vector<double> next(rows.size());
      for (size_t q = 0; q < rows.size(); ++q) next[q] = multiplier(q);
      for (int e = 0; e < ne; ++e) tension[e] = next[e];
      // A corner whose multiplier is negative wants back inside γmax.
      for (size_t q = ne; q < rows.size(); ++q) {
        cornerLambda[cornerOfRow[q]] = std::max(0.0, next[q]);
        if (next[q] < 0) active[cornerOfRow[q]] = 0;
      }
      const double change = (objective - trialObjective) / std::max(objective, 1e-300);
      y.swap(trial);
      feet.swap(trialFeet);
      objective = trialObjective;
      currentViolation = trialViolation;
      if (s.proceed && !s.proceed(report.continuationSteps + report.steps,
                                   s.penaltyLevels > 0 ? SolverStage::BasinHop : SolverStage::Newton, y)) {
        report.stop = "stopped";
        break;
      }
      // Done when the steps stop mattering, with the constraints well inside
      // the tolerances (a tenth) so the result is not left on their edge.
      gains.push_back(change);
      violations.push_back(currentViolation);
      const bool stalled = stepsStalled(gains, s.objectiveTolerance);
      // Neither rule ends the stage above where it started: that result would
      // not be kept.
      const bool below = objective < report.objectiveBefore;
      // The window rule ends the stage only at a point the KKT residual calls
      // stationary (s.stationarityTolerance), or where a further window no
      // longer brings it down by a tenth: the camel's 18k net gains 0.01% a
      // step at step 136 with 1.8% of its force unbalanced, and its hop then
      // goes 0.56% lower. Checked only when the window would end the stage
      // (one JJᵀ factorization, like a step's); the stall rule is not gated
      // (a stage whose steps gain nothing is not helped by more of them).
      bool windowDone = below && windowDecrease(gains) <= s.windowTolerance;
      if (windowDone && !stalled && s.stationarityTolerance > 0 && currentViolation <= 0.1) {
        // Not measurable (a Numerical error): the window alone decides.
        const Stationarity st = stationarityOrNot(p, y, o.shearToleranceDeg, &held);
        const double kkt = st.measured ? st.relative() : 0;
        ++report.stationarityChecks;
        if (kkt > s.stationarityTolerance && kkt < 0.9 * lastKkt) {
          windowDone = false;
          gains.clear();  // the next full window decides again
        }
        lastKkt = kkt;
      }
      const bool objectiveDone = below && (stalled || windowDone);
      if ((maxMove <= s.stepTolerance * ell || objectiveDone) && currentViolation <= 0.1) {
        report.stop = "converged";
        break;
      }
      // Only where the objective is flat, not merely slow: the camel's
      // stage has windows under windowTolerance between bursts, and ended
      // 0.9% higher when this rule took the first of them.
      const bool objectiveFlat = below && windowDecrease(gains) <= s.objectiveTolerance;
      if (objectiveFlat && currentViolation <= 1 && violationStalled(violations)) {
        report.stop = "converged (within the tolerances; the constraints no longer tighten)";
        break;
      }
      // Not gated by the objective or the tolerances: pinned steps change
      // neither (kPinnedMove); finish() judges, and polishes, the point.
      pinnedSteps = maxMove <= kPinnedMove * ell ? pinnedSteps + 1 : 0;
      if (pinnedSteps >= kPinnedSteps) {
        report.stop = "pinned: three steps in a row moved no vertex more than 10⁻⁴ℓ";
        break;
      }
    }
  }

  // What the steps reached, judged: kept in x only when finite, feasible,
  // lower than the start (when it was feasible) and free of new crossings
  // (the guard has seen every accepted trial).
  void finish(std::vector<Vec3>& x) {
    report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (report.steps == 0 && report.continuationSteps == 0) return;
    for (const Vec3& v : y)
      if (!isFinite(v)) {
        report.rejected = "not finite";
        return;
      }
    SolverMetrics after = measure(p, y, nullptr, threads);
    // The hop's exact steps may end just outside the tolerances (the blade's
    // 15k net: out of time at 0.18% edge error, 29% below the exact steps'
    // end); the constraint polish finishes it, and the guard checks its move.
    if (s.penaltyLevels > 0 && !isFeasible(after, o)) {
      std::vector<Vec3> polished = y;
      if (polishConstraints(p, polished, o).feasible && !verdictOn(polished).refused) {
        y.swap(polished);
        after = measure(p, y, nullptr, threads);
        report.polished = true;
      }
    }
    if (!isFeasible(after, o)) {
      report.rejected = "infeasible (" + infeasibilityText(after, o) + ")";
      return;
    }
    if (isFeasible(before, o) && !(after.objective() < before.objective())) {
      report.rejected = "higher objective";
      return;
    }
    report.accepted = true;
    report.objectiveAfter = after.objective();
    report.heldNetVertices.clear();
    for (int k = 0; k < n; ++k)
      if (held[k] || (!guarded.empty() && guarded[k])) report.heldNetVertices.push_back(p.vertexOf[k]);
    x.swap(y);
    report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return;
  }
};

// Why the stage is skipped for its size, or empty.
std::string tooManyVariables(int n, const RefinementSettings& s) {
  if (n <= s.maxVariables) return {};
  return std::to_string(n) + " vertices, over the " + std::to_string(s.maxVariables) +
         " it refines (option newtonMaxVertices; or the net optimized at 2ℓ, then subdivided)";
}
std::string factorTooLarge(double entries, const RefinementSettings& s) {
  if (entries <= s.maxFactorEntries) return {};
  char text[220];
  std::snprintf(text, sizeof text, "its factor would hold %.3g entries (%.0f MiB), over the %.3g allowed (option newtonMaxFactor, in millions)",
                entries, entries * 8 / (1 << 20), s.maxFactorEntries);
  return text;
}

// The exact steps from x, after the penalty continuation when s.penaltyLevels > 0.
RefinementReport refineFrom(const WireMeshProblem& p, std::vector<Vec3>& x, const SolverOptions& o,
                            const RefinementSettings& s, const CrossingGuard& crossesItself) {
  RefinementReport report;
  const auto t0 = Clock::now();
  const int n = static_cast<int>(p.vertexOf.size());
  const SolverMetrics before = measure(p, x, nullptr, effectiveThreads(s.threads));
  report.objectiveBefore = report.objectiveAfter = before.objective();
  if (n == 0) return report;
  if (!isFeasible(before, o) && (before.maxEdgeError > kExactStepsEdgeError || before.maxShearViolationDeg > kExactStepsShearDeg))
    return report;
  report.skipped = tooManyVariables(n, s);
  if (!report.skipped.empty()) return report;
  NewtonStage stage(p, x, o, s, crossesItself, report, t0, before);
  // The analysis (in the stage's constructor) knows the factor's size before
  // it is made.
  report.skipped = factorTooLarge(stage.solver.predictedEntries(), s);
  if (!report.skipped.empty()) return report;
  stage.measureStart();
  report.attempted = true;
  if (s.penaltyLevels > 0 && !stage.runContinuation()) return report;
  stage.runExactSteps();
  stage.finish(x);
  return report;
}

}  // namespace

std::string refinementSkipReason(const WireMeshProblem& p, const std::vector<Vec3>& x, const SolverOptions& o,
                                 const RefinementSettings& s) {
  const int n = static_cast<int>(p.vertexOf.size());
  std::string why = tooManyVariables(n, s);
  if (!why.empty() || n == 0) return why;
  RefinementReport unused;
  NewtonStage stage(p, x, o, s, {}, unused, Clock::now(), SolverMetrics{});
  return factorTooLarge(stage.solver.predictedEntries(), s);
}

RefinementReport refineToStationaryPoint(const WireMeshProblem& p, std::vector<Vec3>& x, const SolverOptions& o,
                                         const RefinementSettings& s, const CrossingGuard& crossesItself) {
  const auto t0 = Clock::now();
  RefinementSettings exact = s;
  exact.penaltyLevels = 0;
  if (s.totalSeconds > 0) exact.timeLimitSeconds = exact.timeLimitSeconds > 0 ? std::min(exact.timeLimitSeconds, s.totalSeconds) : s.totalSeconds;
  RefinementReport report = refineFrom(p, x, o, exact, crossesItself);
  // The exact steps end in the basin they start in. From their end, a
  // penalty continuation lets the constraints go and takes them up again
  // (a basin hop); its result is kept when it is feasible, crossing-free
  // and lower still.
  if (s.penaltyLevels <= 0 || !report.attempted || report.stop == "stopped") return report;
  RefinementSettings hop = s;
  hop.timeLimitSeconds = s.hopSeconds > 0 ? s.hopSeconds : s.timeLimitSeconds;
  if (s.totalSeconds > 0) {
    const double left = s.totalSeconds - std::chrono::duration<double>(Clock::now() - t0).count();
    if (left <= 0) return report;
    hop.timeLimitSeconds = hop.timeLimitSeconds > 0 ? std::min(hop.timeLimitSeconds, left) : left;
  }
  report.exactObjective = report.accepted ? report.objectiveAfter : report.objectiveBefore;
  const auto tHop = Clock::now();
  const int offset = report.steps;
  if (s.proceed)
    hop.proceed = [&, offset](int step, SolverStage stage, const std::vector<Vec3>& y) { return s.proceed(offset + step, stage, y); };
  std::vector<Vec3> hopped = x;
  const RefinementReport b = refineFrom(p, hopped, o, hop, crossesItself);
  report.hopSeconds = std::chrono::duration<double>(Clock::now() - tHop).count();
  report.steps += b.steps;
  report.factorizations += b.factorizations;
  report.stationarityChecks += b.stationarityChecks;
  report.factorSeconds += b.factorSeconds;
  report.heldVertices += b.heldVertices;
  report.continuationSteps = b.continuationSteps;
  report.continuationObjective = b.continuationObjective;
  report.hopObjective = b.accepted ? b.objectiveAfter : b.objectiveBefore;
  report.hopStop = b.accepted ? b.stop + (b.polished ? ", then polished" : "") : b.rejected;
  if (report.hopStop.empty()) report.hopStop = "no step taken";
  report.polished = b.accepted && b.polished;
  if (b.stop == "stopped") report.stop = "stopped";  // the exact steps' result is kept
  if (b.accepted) {
    x.swap(hopped);
    report.accepted = true;
    report.hopAccepted = true;
    report.heldNetVertices = b.heldNetVertices;
    report.objectiveAfter = b.objectiveAfter;
  }
  report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return report;
}

}  // namespace wm
