#include "solvers/admm/admm_solver.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <omp.h>

#include "core/error.h"
#include "core/guide_surface.h"
#include "solvers/admm/anderson.h"
#include "solvers/linear/dissected_cholesky.h"
#include "solvers/problem/projections.h"
#include "solvers/admm/wire_separation.h"
#include "spatial/guide_bvh.h"
#include "spatial/self_intersections.h"

namespace wm {

bool objectiveCrawls(const std::vector<double>& objectives, int window, double rate, double floor) {
  const int k = static_cast<int>(objectives.size()) - 1;
  if (window <= 0 || k < 3 * window) return false;
  const double f = std::max(std::abs(objectives[k]), floor);
  for (int w = 0; w < 3; ++w) {
    const double fell = objectives[k - (w + 1) * window] - objectives[k - w * window];
    if (!(fell >= 0 && fell < rate * f)) return false;
  }
  return true;
}

AdmmSettings AdmmSettings::from(const SolverOptions& o) {
  AdmmSettings s;
  static_cast<SolverOptions&>(s) = o;
  s.dualTolerance = o.option("dualTolerance", s.dualTolerance);
  s.anderson = o.option("anderson", 1) != 0;
  s.andersonMemory = static_cast<int>(o.option("andersonMemory", s.andersonMemory));
  s.penalty = o.option("penalty", 0);
  s.fairnessInMatrix = o.option("fairnessInMatrix", 0) != 0;
  s.clearance = o.option("clearance", s.clearance);
  s.newton = o.option("newton", 1) != 0;
  s.newtonContinuation = static_cast<int>(o.option("newtonContinuation", s.newtonContinuation));
  s.newtonMaxFactorEntries = 1e6 * o.option("newtonMaxFactor", s.newtonMaxFactorEntries / 1e6);
  s.newtonMaxVertices = static_cast<int>(o.option("newtonMaxVertices", s.newtonMaxVertices));
  s.newtonHandOver = o.option("newtonHandOver", 100 * s.newtonHandOver) / 100;  // the option is in percent
  return s;
}
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

using Rows3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

}  // namespace

namespace {
void checkIterationCount(const AdmmSettings& s) {
  if (s.maxIterations < 0) throw WireMeshError(ErrorKind::Usage, "optimize: the iteration count must be ≥ 0");
}
}  // namespace

// The constraint rows of A (r < |E| edges, then two rows per corner) and the
// tables the iteration gathers through: Aᵀ by variable and the fairness
// triples by variable. They depend on the net only, so the constructor builds
// them (on the backend's other thread while coarse levels run: 16 ms of the
// 15k sphere's fine set-up); the iteration only reads them.
struct ConstraintLayout {
  std::vector<std::array<int, 2>> rows;  // (plus, minus) net vertices
  std::vector<int> atOuter, atRow;       // Aᵀ by variable (CSR: the rows each variable is in …
  std::vector<double> atSign;            // … with its sign)
  std::vector<int> fairOuter, fairTriple;  // per variable, the triples it is in …
  std::vector<double> fairCoef;            // … and its coefficient there (linearized fairness)
};

namespace {

// For items (constraint rows, fairness triples) of K net vertices each: per
// variable, in CSR form, the items it is in and its coefficient there (the
// coefficient of the item's k-th vertex is coef(k)).
template <int K, class VertexOf, class Coef>
void byVariable(const WireMeshProblem& p, int variables, int items, VertexOf vertexOf, Coef coef, std::vector<int>& outer,
                std::vector<int>& item, std::vector<double>& coefs) {
  outer.assign(variables + 1, 0);
  for (int t = 0; t < items; ++t)
    for (int k = 0; k < K; ++k)
      if (const int a = p.variableOf[vertexOf(t, k)]; a >= 0) ++outer[a + 1];
  for (int a = 0; a < variables; ++a) outer[a + 1] += outer[a];
  item.resize(outer[variables]);
  coefs.resize(outer[variables]);
  std::vector<int> fill(outer.begin(), outer.end() - 1);
  for (int t = 0; t < items; ++t)
    for (int k = 0; k < K; ++k)
      if (const int a = p.variableOf[vertexOf(t, k)]; a >= 0) {
        item[fill[a]] = t;
        coefs[fill[a]++] = coef(k);
      }
}

ConstraintLayout layOutConstraints(const WireMeshProblem& p, bool fairnessInMatrix, int variables) {
  ConstraintLayout L;
  // Constraint rows: r < |E| edges; then two rows per corner.
  const int ne = static_cast<int>(p.edges.size()), nc = static_cast<int>(p.corners.size());
  const int R = ne + 2 * nc;
  auto& rows = L.rows;
  rows.resize(R);
  for (int k = 0; k < ne; ++k) rows[k] = p.edges[k];
  for (int k = 0; k < nc; ++k) {
    rows[ne + 2 * k] = {p.corners[k][0], p.corners[k][1]};
    rows[ne + 2 * k + 1] = {p.corners[k][2], p.corners[k][1]};
  }
  // Aᵀ by variable (CSR: the rows each variable is in, with its sign), so the
  // right-hand side μ·Aᵀ(z − u) is a gather fused with the closeness and
  // fairness terms in one parallel pass over the variables.
  byVariable<2>(p, variables, R, [&](int r, int k) { return rows[r][k]; }, [](int k) { return k == 0 ? 1.0 : -1.0; },
                L.atOuter, L.atRow, L.atSign);
  // For the linearized fairness term: per variable, the triples it is in and
  // its coefficient there, so the gradient 2w·F_Vᵀ(F x) is a parallel gather.
  if (!fairnessInMatrix && p.settings.fairnessWeight > 0)
    byVariable<3>(p, variables, static_cast<int>(p.triples.size()), [&](int t, int k) { return p.triples[t][k]; },
                  [](int k) { return k == 1 ? -2.0 : 1.0; }, L.fairOuter, L.fairTriple, L.fairCoef);
  else
    L.fairOuter.assign(variables + 1, 0);
  return L;
}

// The right-hand side's constant part per variable for start positions x:
// fairness through the pinned vertices (fairness in the matrix), and −μ ×
// their part of the constraint rows. The pinned vertices' part of A x is a
// constant of each row; in μ·Aᵀ(z − u − pinned) it is a constant per
// variable, so no array over the rows holds it (at 230k vertices one is
// 55 MB, and the solver's peak must stay within 1 GiB there).
Rows3 fixedRightHandSide(const WireMeshProblem& p, const ConstraintLayout& L, bool fairnessInMatrix, int variables, double mu,
                         const std::vector<Vec3>& x) {
  Rows3 pinnedAt = Rows3::Zero(variables, 3);
  for (int a = 0; a < variables; ++a)
    for (int k = L.atOuter[a]; k < L.atOuter[a + 1]; ++k) {
      const auto& row = L.rows[L.atRow[k]];
      Vec3 pinned = Vec3::Zero();
      if (p.variableOf[row[0]] < 0) pinned += x[row[0]];
      if (p.variableOf[row[1]] < 0) pinned -= x[row[1]];
      pinnedAt.row(a) += L.atSign[k] * pinned.transpose();
    }
  Rows3 fairPinned = Rows3::Zero(variables, 3);
  if (fairnessInMatrix)
    for (const auto& f : p.triples) {
      const int v[3] = {f[0], f[1], f[2]};
      const double c[3] = {1, -2, 1};
      Vec3 q = Vec3::Zero();
      for (int k = 0; k < 3; ++k)
        if (p.variableOf[v[k]] < 0) q += c[k] * x[v[k]];
      if (q.isZero()) continue;
      for (int k = 0; k < 3; ++k)
        if (p.variableOf[v[k]] >= 0) fairPinned.row(p.variableOf[v[k]]) -= 2 * p.settings.fairnessWeight * c[k] * q.transpose();
    }
  return fairPinned - mu * pinnedAt;
}

}  // namespace

AdmmSolver::AdmmSolver(const WireMeshProblem& problem, const AdmmSettings& settings) : p_(problem), s_(settings) {
  if (p_.vertexOf.empty() && p_.edges.empty()) throw WireMeshError(ErrorKind::Usage, "optimize: the problem is not built");
  checkIterationCount(s_);
  // γmax and the weights were checked by WireMeshProblem::build().
  if (!(std::isfinite(s_.penalty) && s_.penalty >= 0) || s_.penalty > 1e12)
    throw WireMeshError(ErrorKind::Usage, "optimize: the penalty μ must lie in [0, 1e12] (0: automatic)");
  mu_ = s_.penalty > 0 ? s_.penalty : 10.0 * (p_.settings.closenessWeight + p_.settings.fairnessWeight);
  if (!(mu_ > 0)) mu_ = 1;  // both weights 0: only the constraints remain
  n_ = static_cast<int>(p_.vertexOf.size());
  assemble();
  layout_ = std::make_shared<const ConstraintLayout>(layOutConstraints(p_, s_.fairnessInMatrix, n_));
}

void AdmmSolver::prepareIterationMemory() {
  if (!s_.anderson || n_ >= kPreparedHistoryVariables) return;
  // The state solve() accelerates: [x (every net vertex), u (every constraint row)].
  const Eigen::Index dim = 3 * static_cast<Eigen::Index>(p_.net->vertexCount()) + 3 * static_cast<Eigen::Index>(layout_->rows.size());
  preparedHistory_.emplace(dim, std::clamp(s_.andersonMemory, 1, AndersonAcceleration::kMaxMemory),
                           s_.threads > 0 ? s_.threads : omp_get_max_threads());
}

void AdmmSolver::setRunSettings(const AdmmSettings& settings) {
  if (settings.penalty != s_.penalty || settings.fairnessInMatrix != s_.fairnessInMatrix)
    throw std::logic_error("AdmmSolver::setRunSettings: the settings change the matrix the solver was built with");
  checkIterationCount(settings);
  s_ = settings;
}

void AdmmSolver::assemble() {
  const auto t0 = Clock::now();
  // W̄_i: the global closeness weight times the painted weight at the start
  // position's foot. The matrix keeps W̄; each iteration moves the
  // difference to the current foot's W into the right-hand side.
  closeW_.assign(n_, p_.settings.closenessWeight);
  startFeet_.assign(p_.net->vertexCount(), GuideFoot{});
  for (int a = 0; a < n_; ++a) {
    const int v = p_.vertexOf[a];
    startFeet_[v] = p_.projection.project(p_.net->position(v));
    closeW_[a] *= startFeet_[v].weight;
  }
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(n_) + 9 * p_.triples.size());
  for (int a = 0; a < n_; ++a) t.emplace_back(a, a, 2 * closeW_[a] + 1e-12 * mu_);
  auto addRow = [&](std::initializer_list<std::pair<int, double>> row, double w) {
    for (auto [va, ca] : row) {
      const int a = p_.variableOf[va];
      if (a < 0) continue;
      for (auto [vb, cb] : row) {
        const int b = p_.variableOf[vb];
        if (b >= 0) t.emplace_back(a, b, w * ca * cb);
      }
    }
  };
  const double wf = 2 * p_.settings.fairnessWeight;
  if (s_.fairnessInMatrix) {
    for (const auto& f : p_.triples) addRow({{f[0], 1.0}, {f[1], -2.0}, {f[2], 1.0}}, wf);
  } else {
    // The linearized fairness term. Per triple, |a − 2b + c|² ≤ 2|a − b|² +
    // 2|b − c|², so 2w·FᵀF ⪯ 2w·L with L a Laplacian on the wire edges: the
    // matrix keeps the wire graph's 5-point stencil instead of FᵀF's reach of
    // two vertices along each wire, which tripled the factor's fill. (A
    // diagonal majorizer was tried too: it over-damps the smooth modes left
    // once the constraints hold and needed 50% more iterations.)
    const size_t before = t.size();
    for (const auto& f : p_.triples) {
      addRow({{f[0], 1.0}, {f[1], -1.0}}, 2 * wf);
      addRow({{f[1], 1.0}, {f[2], -1.0}}, 2 * wf);
    }
    fairMajorizer_.resize(n_, n_);
    fairMajorizer_.setFromTriplets(t.begin() + static_cast<std::ptrdiff_t>(before), t.end());
  }
  t.reserve(t.size() + 4 * (p_.edges.size() + 2 * p_.corners.size()));
  for (const auto& e : p_.edges) addRow({{e[0], 1.0}, {e[1], -1.0}}, mu_);
  for (const auto& c : p_.corners) {
    addRow({{c[0], 1.0}, {c[1], -1.0}}, mu_);
    addRow({{c[2], 1.0}, {c[1], -1.0}}, mu_);
  }
  system_.resize(n_, n_);
  system_.setFromTriplets(t.begin(), t.end());
  {
    // One level of nested dissection along the net's longer parameter
    // direction, so the two halves of each triangular solve run on two threads.
    std::vector<double> key(n_);
    int iMin = INT_MAX, iMax = INT_MIN, jMin = INT_MAX, jMax = INT_MIN;
    for (int v : p_.vertexOf) {
      const NetVertex& nv = p_.net->vertices()[v];
      iMin = std::min(iMin, nv.i), iMax = std::max(iMax, nv.i), jMin = std::min(jMin, nv.j), jMax = std::max(jMax, nv.j);
    }
    const bool alongI = iMax - iMin >= jMax - jMin;
    for (int a = 0; a < n_; ++a) {
      const NetVertex& nv = p_.net->vertices()[p_.vertexOf[a]];
      key[a] = alongI ? nv.i + 1e-6 * nv.j : nv.j + 1e-6 * nv.i;
    }
    factor_ = std::make_unique<DissectedCholesky>(system_, key);
  }
  factorSeconds_ = since(t0);
}

void AdmmSolver::solveInPlace(double* rhs) const {
  factor_->solveInPlace(rhs, std::min(2, s_.threads > 0 ? s_.threads : omp_get_max_threads()));
}

AdmmResult AdmmSolver::solve(const std::vector<Vec3>& start, const IterationCallback& callback,
                             const std::vector<Vec3>* original) {
  const auto tStart = Clock::now();
  if (static_cast<int>(start.size()) != p_.net->vertexCount() ||
      (original && static_cast<int>(original->size()) != p_.net->vertexCount()))
    throw WireMeshError(ErrorKind::Usage, "optimize: one start position per net vertex is needed");
  for (const Vec3& v : start)
    if (!isFinite(v))
      throw WireMeshError(ErrorKind::Numerical, "optimize: the start positions contain NaN or infinite coordinates; the net is unchanged");
  const int threads = s_.threads > 0 ? s_.threads : omp_get_max_threads();
  const double ell = p_.net->edgeLength();
  const CornerAngleRange angles = CornerAngleRange::fromShearLimit(p_.settings.shearLimit);

  const int ne = static_cast<int>(p_.edges.size()), nc = static_cast<int>(p_.corners.size());
  const int R = ne + 2 * nc;
  std::vector<Vec3> x = start;
  const ConstraintLayout& layout = *layout_;
  const auto& rows = layout.rows;
  const auto& atOuter = layout.atOuter;
  const auto& atRow = layout.atRow;
  const auto& atSign = layout.atSign;
  const Rows3 fixedRhs = fixedRightHandSide(p_, layout, s_.fairnessInMatrix, n_, mu_, x);
  const auto& fairOuter = layout.fairOuter;
  const auto& fairTriple = layout.fairTriple;
  const auto& fairCoef = layout.fairCoef;
  const bool linearizedFairness = !fairTriple.empty();
  const double twoW = 2 * p_.settings.fairnessWeight;
  const double closeness = p_.settings.closenessWeight;

  // The state of the fixed-point iteration, [x (every net vertex), u], kept in
  // one vector so Anderson acceleration works on it in place.
  const Eigen::Index nx = 3 * static_cast<Eigen::Index>(x.size()), nu = 3 * static_cast<Eigen::Index>(R);
  Eigen::VectorXd state = Eigen::VectorXd::Zero(nx + nu);
  Eigen::Map<Rows3> u(state.data() + nx, R, 3);
  auto storeX = [&] { std::copy(x.front().data(), x.front().data() + nx, state.data()); };
  auto loadX = [&] { std::copy(state.data(), state.data() + nx, x.front().data()); };
  Rows3 z(R, 3);
  auto rowValue = [&](const std::vector<Vec3>& xs, int r) -> Vec3 { return xs[rows[r][0]] - xs[rows[r][1]]; };
  // The first z: the projection of A x with u = 0, so that the first dual
  // residual compares like with like.
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int k = 0; k < ne; ++k) z.row(k) = projectToLength(rowValue(x, k), ell).transpose();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int k = 0; k < nc; ++k) {
    const int r1 = ne + 2 * k, r2 = r1 + 1;
    const auto w = projectCorner(rowValue(x, r1), rowValue(x, r2), ell, angles);
    z.row(r1) = w.first.transpose();
    z.row(r2) = w.second.transpose();
  }

  // The feet of the positions last measured: a step reuses the foot of an
  // unchanged position, and every other closest-point query is warm-started
  // at the vertex's last foot face (GuideBvh::closestPointNear). Each
  // iteration measures the state the next step starts from, so each vertex
  // costs one query per iteration, not two.
  std::vector<GuideFoot> feet = startFeet_;
  // And the faces near each vertex that can hold its foot, so that most
  // iterations' queries test a few triangles instead of searching the BVH.
  std::vector<FootCandidates> nearFaces;
  std::vector<FootCandidates>* candidates = &nearFaces;
  AdmmResult result;

  // Wires apart (§4.2.4 Fig. 15): after each global step the contacts of
  // cells that share no vertex are pushed back to the clearance δ, with the
  // sides read at the iterate the step came from.
  std::optional<WireSeparation> separation;
  std::vector<Vec3> separationFrom;
  // The contacts hold a design apart: a start that is a net already (edge
  // error within 1%: every Phase I and Phase II start). A start far from a
  // Chebyshev net (the standard sphere grid) is first crumpled by the
  // iteration into one; holding its cells on the sides they had then made
  // the 230k problem diverge, and switching the contacts on later, once
  // within 1%, left them fighting the folds the first iterations had made
  // (0.52% edge error and 527 crossings after 240 s, against 0.12% without).
  // Such runs go without contacts; their crossings are counted by the
  // callers.
  bool separationActive = false;
  constexpr double kSeparationEdgeError = 0.01;
  auto separate = [&](std::vector<Vec3>& xs, const std::vector<Vec3>& from) {
    const auto t0 = Clock::now();
    const SeparationReport rep = separation->enforce(xs, from);
    result.separationPushes += rep.pushed;
    result.tSeparation += since(t0);
    return rep.pushed > 0;
  };

  // One ADMM step from (x, u). Pass 1 over the constraint rows: z ← Proj(Ax +
  // u), u ← u + Ax − z, with the residuals' sums. Pass 2 over the variables:
  // P(x), W(P(x)) and the whole right-hand side, gathering z − u through Aᵀ
  // (no array of z − u: 55 MB at 230k vertices). Then the solve.
  struct Residuals {
    double primal = 0, dual = 0;  // relative: ‖Ax − z‖ / max(‖Ax‖, ‖z‖), ‖z − z_prev‖ / ‖u‖
    double combined = 0;          // ‖Ax − z‖² + ‖z − z_prev‖² (absolute)
  };
  struct Sums {
    double pr = 0, du = 0, ax = 0, z = 0, u = 0;
  };
  Rows3 rhs(n_, 3);
  auto step = [&](std::vector<Vec3>& xs, Eigen::Map<Rows3>& us) {
    auto tp = Clock::now();
    Sums total;
    auto finishRow = [&](int r, const Vec3& ax, const Vec3& zNew, Sums& sums) {
      const Eigen::RowVector3d axr = ax.transpose(), zr = zNew.transpose();
      us.row(r) += axr - zr;
      sums.pr += (axr - zr).squaredNorm();
      sums.du += (zr - z.row(r)).squaredNorm();
      sums.ax += axr.squaredNorm();
      sums.z += zr.squaredNorm();
      sums.u += us.row(r).squaredNorm();
      z.row(r) = zr;
    };
#pragma omp parallel num_threads(threads)
    {
      Sums local;
#pragma omp for schedule(static) nowait
      for (int k = 0; k < ne; ++k) {
        const Vec3 ax = rowValue(xs, k);
        finishRow(k, ax, projectToLength(ax + us.row(k).transpose(), ell), local);
      }
#pragma omp for schedule(static) nowait
      for (int k = 0; k < nc; ++k) {
        const int r1 = ne + 2 * k, r2 = r1 + 1;
        const Vec3 a1 = rowValue(xs, r1), a2 = rowValue(xs, r2);
        const auto w = projectCorner(a1 + us.row(r1).transpose(), a2 + us.row(r2).transpose(), ell, angles);
        finishRow(r1, a1, w.first, local);
        finishRow(r2, a2, w.second, local);
      }
#pragma omp critical
      {
        total.pr += local.pr, total.du += local.du, total.ax += local.ax, total.z += local.z, total.u += local.u;
      }
    }
    result.tProject += since(tp);
    tp = Clock::now();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (int a = 0; a < n_; ++a) {
      const int v = p_.vertexOf[a];
      const Vec3& xv = xs[v];
      Eigen::RowVector3d g = fixedRhs.row(a);
      for (int k = atOuter[a]; k < atOuter[a + 1]; ++k) g += (mu_ * atSign[k]) * (z.row(atRow[k]) - us.row(atRow[k]));
      if (closeness > 0) {
        if (!feet[v].isFootOf(xv)) feet[v] = p_.projection.project(xv, feet[v].face);
        const GuideFoot& foot = feet[v];
        const double Wi = closeness * foot.weight;
        g += (2 * Wi * foot.point + 2 * (closeW_[a] - Wi) * xv).transpose();
      }
      if (linearizedFairness) {
        // 2w·(L x − F_Vᵀ F x) at the current x: at a fixed point this is
        // the exact fairness term, so the solution is unchanged.
        for (int k = fairOuter[a]; k < fairOuter[a + 1]; ++k) {
          const auto& f = p_.triples[fairTriple[k]];
          g -= (twoW * fairCoef[k]) * (xs[f[0]] - 2 * xs[f[1]] + xs[f[2]]).transpose();
        }
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(fairMajorizer_, a); it; ++it)
          g += it.value() * xs[p_.vertexOf[it.col()]].transpose();
      }
      rhs.row(a) = g;
    }
    result.tTargets += since(tp);
    tp = Clock::now();
    solveInPlace(rhs.data());  // rhs is row-major n × 3
    if (separationActive) separationFrom = xs;
    for (int a = 0; a < n_; ++a) xs[p_.vertexOf[a]] = rhs.row(a).transpose();
    result.tBacksolve += since(tp);
    if (separationActive) separate(xs, separationFrom);
    Residuals res;
    res.primal = std::sqrt(total.pr) / std::max({std::sqrt(total.ax), std::sqrt(total.z), 1e-300});
    res.dual = std::sqrt(total.du) / std::max({std::sqrt(total.u), 1e-6 * std::sqrt(total.z), 1e-300});
    res.combined = total.pr + total.du;
    return res;
  };

  result.factorSeconds = factorSeconds_;
  result.setupSeconds = since(tStart);
  const auto tSolve = Clock::now();

  // The iterate kept: the feasible one with the least objective, else the
  // least infeasible one (merit: violations over their tolerances).
  auto merit = [&](const SolverMetrics& m) {
    return std::max(m.maxEdgeError / s_.edgeTolerance, m.maxShearViolationDeg / s_.shearToleranceDeg);
  };
  auto feasible = [&](const SolverMetrics& m) {
    return m.maxEdgeError <= s_.edgeTolerance && m.maxShearViolationDeg <= s_.shearToleranceDeg;
  };
  std::vector<Vec3> best = x;
  int bestIteration = 0;
  const SolverMetrics startMetrics = measure(p_, x, &feet, threads, candidates);
  // The design's own start owns the crossings and decides the contacts: a
  // warm start made from it is an iterate like any other. Except where the
  // design's start is far from a net (the lifted grid: no contacts, above)
  // and the warm start is a net that crosses nothing the design's start did
  // not: then the contacts hold the warm start's sides, so the fine run of
  // a coarse-to-fine climb keeps its wires apart.
  std::vector<char> movable(x.size(), 0);
  for (int v : p_.vertexOf) movable[v] = 1;
  const std::vector<Vec3>* sides = original ? original : &x;
  const SolverMetrics designMetrics = original ? measure(p_, *original, nullptr, threads) : startMetrics;
  separationActive = s_.clearance > 0 && designMetrics.maxEdgeError <= kSeparationEdgeError;
  // Up to 100k variables: at 230k the contact lists take 215 MB (peak 1441
  // MB against 1226), which the solver's 1 GiB budget there has no room for.
  constexpr size_t kMaxWarmContactVariables = 100000;
  // The warm start's own crossings, found once: asked again below.
  std::optional<std::vector<std::pair<int, int>>> warmCrossings;
  if (s_.clearance > 0 && original && !separationActive && startMetrics.maxEdgeError <= kSeparationEdgeError &&
      p_.vertexOf.size() <= kMaxWarmContactVariables) {
    warmCrossings = findSelfIntersections(*p_.net, x);
    // The design's crossings and overlaps are needed only to tell whether
    // the warm start's crossings are new; a warm start with none (the 15k
    // sphere's) skips making them (66 ms there).
    if (warmCrossings->empty() ||
        WireSeparation(*p_.net, movable, s_.clearance * ell, *original, threads).newCrossings(*warmCrossings) == 0) {
      separationActive = true;
      sides = &x;
      result.contactsFromWarmStart = true;
    }
  }
  if (separationActive)
    separation.emplace(*p_.net, std::move(movable), s_.clearance * ell, *sides, threads,
                       sides == &x && warmCrossings ? &*warmCrossings : nullptr);
  bool bestFeasible = feasible(startMetrics);
  double bestMerit = merit(startMetrics), bestObjective = startMetrics.objective();
  auto consider = [&](const SolverMetrics& m) {
    const bool f = feasible(m);
    const bool better = f ? (!bestFeasible || m.objective() <= bestObjective) : (!bestFeasible && merit(m) <= bestMerit);
    if (!better) return;
    bestFeasible = f;
    bestMerit = merit(m);
    bestObjective = m.objective();
    best = x;
    bestIteration = m.iteration;
  };
  // The guard behind the separation: every kCrossingCheck iterations the
  // kept iterate is tested for self-intersections the start did not have;
  // one that passes becomes `safe`, the fallback if a later kept iterate
  // fails the same test at the end.
  constexpr int kCrossingCheck = 100;
  std::vector<Vec3> safe;
  int safeIteration = 0;
  bool safeFeasible = false;
  if (separation) {
    safe = x;
    safeFeasible = bestFeasible;  // an exact Phase I net is a result
  }
  auto newCrossings = [&](const std::vector<Vec3>& xs) {
    return separation->newCrossings(findSelfIntersections(*p_.net, xs));
  };
  auto crossesItself = [&](const std::vector<Vec3>& xs) { return newCrossings(xs) > 0; };
  if (separation && original && (warmCrossings ? separation->newCrossings(*warmCrossings) > 0 : crossesItself(x))) {
    // A warm start through itself is no fallback; the design's start is.
    safe = *original;
    safeIteration = -1;
    safeFeasible = feasible(designMetrics);
  }

  // Anderson acceleration on the state (x, u) (Zhang et al. 2019, safeguarded).
  std::optional<AndersonAcceleration> aa;
  if (s_.anderson) {
    const int memory = std::clamp(s_.andersonMemory, 1, AndersonAcceleration::kMaxMemory);
    if (preparedHistory_ && preparedHistory_->dimension() == nx + nu && preparedHistory_->memory() == memory &&
        preparedHistory_->threads() == threads) {
      aa.emplace(std::move(*preparedHistory_));
      result.preparedHistoryUsed = true;
    } else
      aa.emplace(nx + nu, memory, threads);
    preparedHistory_.reset();
    storeX();
    aa->restart(state);
  }
  double lastResidual = std::numeric_limits<double>::infinity();
  bool extrapolated = false;
  int rejected = 0;
  std::vector<Vec3> lastReported = x;
  // The stopping rule's memory: the objective per iteration. The window is
  // long because ADMM's iterates oscillate about their slow linear descent
  // (on the facade's Phase II start, ±3 over a descent of 0.5 per
  // iteration): over 10 iterations the noise fooled the estimate into
  // stopping at 2.6× the optimum.
  constexpr int kWindow = 50;
  std::vector<double> objectives, duals;
  // Where the Newton stage will take over: it is on and refines nets of
  // this size, and an iteration costs enough to matter.
  const int variables = static_cast<int>(p_.vertexOf.size());
  bool handOver = s_.newtonHandOver > 0 && s_.newton && !s_.warmStart && variables >= kHandOverVertices &&
                  variables <= s_.newtonMaxVertices;
  const double objectiveFloor = std::max({closeness, p_.settings.fairnessWeight, 1e-300}) * p_.net->vertexCount() *
                                (1e-6 * ell) * (1e-6 * ell);

  for (int it = 1; it <= s_.maxIterations; ++it) {
    Residuals res = step(x, u);
    double residual = res.combined;
    // Extrapolate before measuring: the measured state is the one the next
    // step starts from, so its feet are that step's closeness targets. (A
    // rejected extrapolation was still a real state; its metrics are exact.)
    if (aa) {
      auto tAA = Clock::now();
      storeX();
      // The safeguard: an extrapolated state whose residual ‖G(s) − s‖² is
      // above the last accepted one's is refused, and the run continues from
      // the plain step before it (state holds it then).
      AndersonAcceleration::Step a = aa->step(state, extrapolated ? lastResidual : std::numeric_limits<double>::infinity());
      if (a.refused) {
        ++rejected;
        loadX();
        result.tAnderson += since(tAA);
        res = step(x, u);
        tAA = Clock::now();
        storeX();
        a = aa->step(state);
      }
      residual = a.residual;
      extrapolated = a.extrapolated;
      if (separationActive) separationFrom = x;  // the plain step G(s): the sides' iterate
      loadX();
      result.tAnderson += since(tAA);
      // The extrapolated state is corrected too: it is the one measured and
      // perhaps kept. Anderson learns the corrected state as s_{k+1}.
      if (separationActive && extrapolated && separate(x, separationFrom)) {
        storeX();
        aa->overwriteCurrent(0, state.data(), nx);
      }
    }
    lastResidual = residual;
    for (const Vec3& v : x)
      if (!isFinite(v))
        throw WireMeshError(ErrorKind::Numerical, "optimize: the iteration produced NaN or infinite positions (iteration " +
                                                      std::to_string(it) + "); the net is unchanged");
    const auto tM = Clock::now();
    SolverMetrics m = measure(p_, x, &feet, threads, candidates);
    result.tMeasure += since(tM);
    m.iteration = it;
    m.seconds = since(tSolve);
    m.primalResidual = res.primal;
    m.dualResidual = res.dual;
    m.penalty = mu_;
    result.history.push_back(m);
    result.iterations = it;
    if (m.maxEdgeError > 10)
      throw WireMeshError(ErrorKind::Numerical, "optimize: diverging (edge error " + std::to_string(m.maxEdgeError * 100) +
                                                    "% at iteration " + std::to_string(it) + "); the net is unchanged");
    consider(m);
    if (separation && it % kCrossingCheck == 0 && bestIteration != safeIteration && !crossesItself(best)) {
      safe = best;
      safeIteration = bestIteration;
      safeFeasible = bestFeasible;
    }
    double moved = 0;
    for (size_t v = 0; v < x.size(); ++v) moved = std::max(moved, (x[v] - lastReported[v]).norm());
    lastReported = x;

    // Stationarity: the objective's change over the last window, and its
    // decay from the window before, extrapolate the decrease still to come
    // (a geometric series: Δ₁·ρ/(1 − ρ), ρ = Δ₁/Δ₀). Below objectiveTolerance
    // of the objective, the run is within that fraction of where it would go.
    // The objective alone cannot tell a plateau from the optimum: ADMM's
    // iterates cross long stretches where it barely moves and then descend
    // again (2750 → 2566 → 1070 on the facade). The relative dual residual
    // ‖z − z_prev‖/‖u‖ — how much the constraint forces still change — stays
    // near 0.05 there and falls to 1e-3 near the optimum, so its mean over
    // the window must be below dualTolerance too.
    objectives.push_back(m.objective());
    duals.push_back(res.dual);
    bool stationary = false;
    const int k = static_cast<int>(objectives.size()) - 1;
    if (k >= 2 * kWindow) {
      // Relative to the objective, with a floor: a deviation of 10⁻⁶ ℓ at
      // every vertex is no objective to chase.
      const double f = std::max(std::abs(m.objective()), objectiveFloor);
      const double d1 = std::abs(objectives[k] - objectives[k - kWindow]);
      const double d0 = std::abs(objectives[k - kWindow] - objectives[k - 2 * kWindow]);
      double meanDual = 0;
      for (int j = k - kWindow + 1; j <= k; ++j) meanDual += duals[j] / kWindow;
      if (d1 <= 1e-12 * f || d1 == 0) {
        stationary = true;
      } else if (d0 > 0 && d1 < d0 && meanDual <= s_.dualTolerance) {
        const double rho = d1 / d0;
        stationary = d1 * rho / (1 - rho) <= s_.objectiveTolerance * f;
      }
    }
    // A warm start (the coarse level's solution carried to this one,
    // solvers/admm/coarse_to_fine.h): the iterate starts near the optimum with no
    // constraint forces yet (u = 0), and while they build up the dual
    // residual stays at 0.005–0.02 for hundreds of iterations and the
    // objective drifts up (the 15k sphere: +0.5% at iteration 100, +1.2% at
    // 650). The kept iterate is the best feasible one, so once a window
    // brings no decrease worth the name, the run stops.
    if (s_.warmStart && k >= kWindow && feasible(m)) {
      const double f = std::max(std::abs(m.objective()), objectiveFloor);
      if (objectives[k - kWindow] - objectives[k] <= s_.objectiveTolerance * f) {
        result.converged = true;
        result.stopReason = "converged (no decrease over " + std::to_string(kWindow) + " iterations of a warm start)";
        break;
      }
    }
    if (feasible(m) && stationary && moved <= s_.stepTolerance * ell) {
      result.converged = true;
      result.stopReason = "converged";
      break;
    }
    // A crawl: feasible, and three windows running each lowered the
    // objective by less than newtonHandOver of it. ADMM's tail falls
    // linearly there (ρ ≈ 1: the rule above never extrapolates an end), and
    // the Newton stage goes further from here in a fraction of the time:
    // the camel's 5.7k zig-zag net crawled 0.03–0.1% a window for 9,000
    // iterations (30 s), and the stage from iteration 300, 2,000 or 10,000
    // ends within 3.6% of each other. Not in the first kHandOverIterations:
    // there the iterates still find their basin, and a run that ends by the
    // rule above in that time is short anyway (a hand-over after 151
    // iterations instead of the blade's 283 ended 22% higher, after 320
    // instead of the mushroom's 708 1.2% higher).
    if (handOver && it >= kHandOverIterations && feasible(m) &&
        objectiveCrawls(objectives, kWindow, s_.newtonHandOver, objectiveFloor)) {
      // Only to a stage that will run: one its factor's size skips would
      // leave the run on its crawl, short of where the iterations go on to.
      RefinementSettings fits;
      fits.threads = threads;
      fits.maxVariables = s_.newtonMaxVertices;
      fits.maxFactorEntries = s_.newtonMaxFactorEntries;
      result.handOverRefused = refinementSkipReason(p_, best, s_, fits);
      if (result.handOverRefused.empty()) {
        std::ostringstream why;
        why << "crawling (the objective fell by less than " << 100 * s_.newtonHandOver << "% in each of the last three "
            << kWindow << "-iteration windows), handed to the Newton steps";
        result.stopReason = why.str();
        break;
      }
      handOver = false;
    }
    if (callback && !callback(m, x)) {
      result.stopReason = "cancelled";
      break;
    }
    if (s_.timeLimitSeconds > 0 && m.seconds >= s_.timeLimitSeconds) {
      result.stopReason = "time limit reached";
      break;
    }
  }
  result.andersonRejected = rejected;
  if (result.stopReason.empty()) result.stopReason = s_.maxIterations == 0 ? "no iterations requested" : "iteration budget spent";
  if (separation) {
    result.separationRebuilds = separation->rebuilds() - 1;  // the constructor's marking pass is not a list
    if (bestIteration != safeIteration && crossesItself(best)) {
      // The separation did not hold everywhere. Rather than a net through
      // itself, the last kept iterate that was free of new crossings — if it
      // was a result (feasible); an infeasible one would be worse than the
      // crossings, which the caller counts and reports.
      ++result.crossingsRejected;
      if (safeFeasible) {
        best = safe;
        result.converged = false;
        result.stopReason += "; kept iteration " + std::to_string(safeIteration) + ", the last without new self-intersections";
      } else {
        result.stopReason += "; it has self-intersections the start had not";
      }
    }
    result.newCrossings = bestIteration == safeIteration ? 0 : newCrossings(best);
  }
  if (original && feasible(designMetrics) && (!bestFeasible || designMetrics.objective() < bestObjective)) {
    best = *original;
    bestFeasible = true;
    bestObjective = designMetrics.objective();
    result.newCrossings = 0;  // the design's start is the reference
    result.stopReason += "; the design's own start was better and is kept";
  }
  // The first-order iteration's tail is slow (its objective falls linearly);
  // from its feasible point Newton's method reaches the stationary point in
  // a few steps, and is kept only when it is better and admissible.
  if (s_.newton && s_.maxIterations > 0 && !wasCancelled(result) &&
      result.stopReason.rfind("time limit", 0) != 0) {
    RefinementSettings rs;
    rs.threads = threads;
    rs.penaltyLevels = s_.newtonContinuation;
    rs.maxFactorEntries = s_.newtonMaxFactorEntries;
    rs.maxVariables = s_.newtonMaxVertices;
    // At most twice as long as the iterations took, or a minute if that is
    // more (and never past the run's time limit); its own stopping rule ends
    // it sooner where its gains fade. Half the iterations' time, as until
    // session 15, left the camel's 18k net 7% above its optimum: there ADMM
    // stops on its slow linear descent, and the stage needs 136 steps (twice
    // the iterations' time) to go the rest. On the blade's 15k net ADMM stops
    // after 283 iterations (3.5 s) on a fairness plateau, and the stage goes
    // 26% lower in 35 s.
    rs.timeLimitSeconds = std::max(kMinRefinementSeconds, 2.0 * since(tSolve));
    // The basin hop from the exact steps' end gets as long again
    // (solvers/backend/newton_refinement.h).
    rs.hopSeconds = rs.timeLimitSeconds;
    if (s_.timeLimitSeconds > 0) rs.totalSeconds = std::max(1e-3, s_.timeLimitSeconds - since(tSolve));
    // The stage has no contacts of its own: a step is refused when it crosses
    // wires or brings a watched contact nearer than the clearance by more
    // than ADMM's result does (sides read there; tolerance 5% of δ: the kept
    // iterate may hold a contact a little inside δ, where the overlapping
    // sheets of a start slide over each other).
    // Where no contact ever came within δ during the run (the bull's meeting
    // quadrants slide in the start's overlaps, which are not watched), the
    // crossing test alone guards: the contact test there refused nearly
    // every step.
    // Each refusal says where (the crossing cells' vertices, or those the
    // contacts would push), so the stage can hold them and step elsewhere.
    CrossingGuard guard;
    auto crossingVerdict = [&](const std::vector<Vec3>& xs) {
      return refusalAtCells(*p_.net, separation->newCrossingPairs(findSelfIntersections(*p_.net, xs)));
    };
    if (separation && result.separationPushes == 0) {
      guard = crossingVerdict;
    } else if (separation) {
      std::vector<Vec3> pushed = best;
      const double baseline = separation->enforce(pushed, best).maxPush;
      guard = [&, baseline](const std::vector<Vec3>& xs) {
        GuardVerdict v = crossingVerdict(xs);
        if (v.refused) return v;
        std::vector<Vec3> trialPushed = xs;
        const double allowed = baseline + 0.05 * separation->clearance();
        if (separation->enforce(trialPushed, best).maxPush > allowed) {
          v.refused = true;
          for (int q = 0; q < static_cast<int>(xs.size()); ++q)
            if ((trialPushed[q] - xs[q]).norm() > allowed) v.vertices.push_back(q);
        }
        return v;
      };
    }
    // The steps are in the history, after the iterations (a report's
    // convergence plot against time shows the whole run), and the run's
    // callback sees them: a Stop is honoured and the live plot goes on.
    const int lastIteration = result.history.empty() ? 0 : result.history.back().iteration;
    // Each step moves the net a little: its feet warm-start the next step's
    // closest-point queries (the same exact feet, found sooner).
    std::vector<GuideFoot> stepFeet = feet;
    rs.proceed = [&, lastIteration](int step, SolverStage stage, const std::vector<Vec3>& y) {
      SolverMetrics m = measure(p_, y, &stepFeet, threads);
      m.stage = stage;
      m.iteration = lastIteration + step;
      m.seconds = since(tSolve);
      m.penalty = mu_;
      result.history.push_back(m);
      return !callback || callback(m, y);
    };
    result.refinement = refineToStationaryPoint(p_, best, s_, rs, guard);
    if (result.refinement.accepted)
      result.stopReason += result.refinement.stop == "stopped" ? ", then refined (Newton, stopped)"
                           : result.refinement.hopAccepted    ? ", then refined (Newton and a basin hop)"
                                                              : ", then refined (Newton)";
  }
  result.positions = best;
  // The last entry describes the kept positions, so every run ends on a
  // measurement that compares across backends. With no iteration, it is the
  // start's.
  SolverMetrics last = measure(p_, best, &feet, threads, candidates);
  if (!result.history.empty()) {
    const SolverMetrics& prev = result.history.back();
    last.stage = prev.stage;
    last.iteration = prev.iteration;
    last.seconds = prev.seconds;
    last.primalResidual = prev.primalResidual;
    last.dualResidual = prev.dualResidual;
    last.penalty = prev.penalty;
    result.history.back() = last;
  } else {
    last.penalty = mu_;
    result.history.push_back(last);
  }
  result.solveSeconds = since(tSolve);
  return result;
}

}  // namespace wm
