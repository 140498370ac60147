#include "solvers/backend/stationarity.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "core/error.h"
#include "solvers/backend/serial_openmp_scope.h"
#include "solvers/problem/constraint_rows.h"

namespace wm {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// ∇f over the free vertices' coordinates (3 per variable).
Eigen::VectorXd objectiveGradient(const WireMeshProblem& p, const std::vector<Vec3>& x) {
  const int n = static_cast<int>(p.vertexOf.size());
  Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * n);
  const double wFair = p.settings.fairnessWeight, wClose = p.settings.closenessWeight;
  static constexpr double coef[3] = {1, -2, 1};
  for (const auto& t : p.triples) {
    const Vec3 r = x[t[0]] - 2 * x[t[1]] + x[t[2]];
    for (int a = 0; a < 3; ++a) {
      const int k = p.variableOf[t[a]];
      if (k >= 0) g.segment<3>(3 * k) += 2 * wFair * coef[a] * r;
    }
  }
  for (int k = 0; k < n; ++k) {
    const Vec3& xv = x[p.vertexOf[k]];
    const GuideFoot foot = p.projection.project(xv);
    g.segment<3>(3 * k) += 2 * wClose * foot.weight * (xv - foot.point);
  }
  return g;
}

}  // namespace

Stationarity measureStationarity(const WireMeshProblem& p, const std::vector<Vec3>& x, double bandDeg,
                                 const std::vector<char>* fixed, const std::vector<ConstraintRow>* contacts) {
  if (static_cast<int>(x.size()) != p.vertexCount)
    throw WireMeshError(ErrorKind::Usage, "stationarity: " + std::to_string(x.size()) + " positions for a net of " +
                                              std::to_string(p.vertexCount) + " vertices");
  for (int v = 0; v < p.vertexCount; ++v)
    if (!x[v].allFinite())
      throw WireMeshError(ErrorKind::Numerical, "stationarity: the position of vertex " + std::to_string(v) + " is not finite");
  Stationarity out;
  out.measured = true;
  const int n = static_cast<int>(p.vertexOf.size());
  if (n == 0) return out;
  const double ell = p.edgeLength;
  Eigen::VectorXd g = objectiveGradient(p, x);
  if (fixed)
    for (int k = 0; k < n && k < static_cast<int>(fixed->size()); ++k)
      if ((*fixed)[k]) g.segment<3>(3 * k).setZero();
  out.objectiveForce = g.norm();
  out.negligibleForce = 1e-12 * (2 * p.settings.closenessWeight + 12 * p.settings.fairnessWeight) * ell * std::sqrt(3.0 * n);

  // The rows: every edge with a free end, the corners at γmax (h > 0 at
  // γmax − band), then the contacts given. Rows without a free vertex have
  // no say and are left out.
  std::vector<ConstraintRow> rows;
  const int edgeRows = [&] {
    for (const auto& e : p.edges)
      if (p.variableOf[e[0]] >= 0 || p.variableOf[e[1]] >= 0) rows.push_back(edgeRow(e, x, ell));
    return static_cast<int>(rows.size());
  }();
  const double bandSin = std::sin(std::max(0.0, p.settings.shearLimit - bandDeg * kPi / 180));
  for (const auto& c : p.corners) {
    if (p.variableOf[c[0]] < 0 && p.variableOf[c[1]] < 0 && p.variableOf[c[2]] < 0) continue;
    ConstraintRow r = cornerRow(c, x, ell, bandSin);
    if (r.value > 0) rows.push_back(r);
  }
  const int cornerEnd = static_cast<int>(rows.size());
  const auto isFree = [&](int v) {
    const int k = v >= 0 && v < p.vertexCount ? p.variableOf[v] : -1;
    return k >= 0 && !(fixed && k < static_cast<int>(fixed->size()) && (*fixed)[k]);
  };
  if (contacts)
    for (const ConstraintRow& r : *contacts) {
      if (r.count < 1 || r.count > 4)
        throw WireMeshError(ErrorKind::Usage, "stationarity: a contact row of " + std::to_string(r.count) + " vertices");
      bool any = false;
      for (int a = 0; a < r.count; ++a) {
        if (r.vertex[a] < 0 || r.vertex[a] >= p.vertexCount)
          throw WireMeshError(ErrorKind::Usage, "stationarity: a contact row names vertex " + std::to_string(r.vertex[a]) +
                                                    " of a net of " + std::to_string(p.vertexCount));
        any = any || isFree(r.vertex[a]);
      }
      if (any) rows.push_back(r);
    }
  std::vector<char> held(rows.size(), 1);

  Eigen::VectorXd force = g;  // ∇f + Jᵀλ for the rows held
  const int m = static_cast<int>(rows.size());
  if (m > 0) {
    // J over every row, once; a released row's entries are kept as zeros,
    // so JJᵀ has one pattern in every round and CHOLMOD analyses it once
    // (the 230k lifted grid: six rounds of 2.1 s each, the analysis a third
    // of it, when every round was factored anew). A released row is then
    // decoupled, with only the ε below on its diagonal and no right-hand
    // side: its λ is 0.
    std::vector<Eigen::Triplet<double, int>> entries;
    entries.reserve(9 * static_cast<size_t>(m));
    for (int q = 0; q < m; ++q) {
      const ConstraintRow& r = rows[q];
      for (int a = 0; a < r.count; ++a) {
        if (!isFree(r.vertex[a])) continue;
        const int k = p.variableOf[r.vertex[a]];
        for (int d = 0; d < 3; ++d)
          if (r.grad[a][d] != 0) entries.emplace_back(q, 3 * k + d, r.grad[a][d]);
      }
    }
    // Row-major, so a row's entries are contiguous to zero.
    Eigen::SparseMatrix<double, Eigen::RowMajor, int> jac(m, 3 * n);
    jac.setFromTriplets(entries.begin(), entries.end());
    const SerialOpenMpScope serial;  // CHOLMOD's own 4 threads on 2 cores (newton_refinement.cpp)
    Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> solver;
    solver.cholmod().print = 0;
    // JJᵀ once. Dependent rows (a quad's four wires where its corners are
    // pinned, a row whose gradient vanishes) make it singular; a relative ε
    // keeps the minimum-norm-like answer without changing the residual
    // measurably.
    SparseMatrix normal = SparseMatrix(jac * jac.transpose());
    double scale = 0;
    for (int i = 0; i < m; ++i) scale = std::max(scale, normal.coeff(i, i));
    const double eps = 1e-12 * std::max(scale, 1e-300);
    for (int i = 0; i < m; ++i) normal.coeffRef(i, i) += eps;
    solver.analyzePattern(normal);
    // Releasing only (never taking a corner back) ends within as many rounds
    // as there are corners; ten rounds bound the cost, and a corner still
    // negative after them is counted as held.
    std::vector<int> releasedNow;  // in the last round
    for (int round = 0; round < 10; ++round) {
      // The rows released last round, zeroed in place (J's row; JJᵀ's row
      // and column but the diagonal's ε): the pattern stays.
      for (int q : releasedNow) {
        for (Eigen::SparseMatrix<double, Eigen::RowMajor, int>::InnerIterator it(jac, q); it; ++it) it.valueRef() = 0;
        for (SparseMatrix::InnerIterator it(normal, q); it; ++it) {
          if (it.row() == q) {
            it.valueRef() = eps;
          } else {
            normal.coeffRef(q, it.row()) = 0;  // its mirror, present in the symmetric pattern
            it.valueRef() = 0;
          }
        }
      }
      releasedNow.clear();
      solver.factorize(normal);
      if (solver.info() != Eigen::Success)
        throw WireMeshError(ErrorKind::Numerical, "stationarity: the multipliers' system could not be factored");
      Eigen::VectorXd lambda = solver.solve(-(jac * g));
      // The ε biases λ where rows are nearly dependent (a quad almost a
      // rhombus at γmax: 3·10⁻⁴ of the residual on the shaken cap); a few
      // steps of iterative refinement on the exact normal equations remove it.
      for (int refine = 0; refine < 3 && lambda.allFinite(); ++refine)
        lambda += solver.solve(-(jac * (g + jac.transpose() * lambda)));
      if (!lambda.allFinite()) throw WireMeshError(ErrorKind::Numerical, "stationarity: the multipliers are not finite");
      force = g + jac.transpose() * lambda;
      // A held corner's reaction pushes inward only: one whose least-squares
      // λ_a is negative pulls the corner outward, which γmax does not do. So
      // for a contact: its reaction pushes the wires apart, never together.
      out.maxTension = 0;
      for (int q = 0; q < m; ++q) {
        if (!held[q]) continue;
        if (q < edgeRows) out.maxTension = std::max(out.maxTension, std::abs(lambda[q]));
        else if (lambda[q] < 0) held[q] = 0, releasedNow.push_back(q);
      }
      if (releasedNow.empty()) break;
    }
  }
  out.unbalancedForce = force.norm();
  // Where it is: a point short of its optimum everywhere leaves it spread
  // over the net, one held back somewhere leaves it there (the fandisk's
  // 13k net: 99% of it on 1% of the vertices, at corners held at γmax on
  // the boundary). One pass over the vertices' forces (squared), largest first.
  std::vector<std::pair<double, int>> perVertex(n);
  double total = 0;
  for (int k = 0; k < n; ++k) total += (perVertex[k] = {force.segment<3>(3 * k).squaredNorm(), p.vertexOf[k]}).first;
  const int topCount = std::min(n, std::max({1, n / 100, 20}));
  std::partial_sort(perVertex.begin(), perVertex.begin() + topCount, perVertex.end(), std::greater<>());
  if (perVertex[0].first > 0) {
    out.worstForce = std::sqrt(perVertex[0].first);
    out.worstVertex = perVertex[0].second;
    out.worstI = p.net->vertices()[out.worstVertex].i;
    out.worstJ = p.net->vertices()[out.worstVertex].j;
  }
  double top = 0;
  for (int k = 0; k < std::max(1, n / 100); ++k) top += perVertex[k].first;
  out.topPercentShare = total > 0 ? top / total : 0;
  for (int k = 0; k < std::min(n, 20); ++k)
    if (perVertex[k].first > 0 && perVertex[k].first >= 0.01 * perVertex[0].first) out.mostUnbalanced.push_back(perVertex[k].second);
  for (int q = edgeRows; q < cornerEnd; ++q) (held[q] ? out.heldCorners : out.releasedCorners) += 1;
  for (int q = cornerEnd; q < static_cast<int>(rows.size()); ++q) (held[q] ? out.heldContacts : out.releasedContacts) += 1;
  return out;
}

Stationarity stationarityOrNot(const WireMeshProblem& p, const std::vector<Vec3>& x, double bandDeg,
                               const std::vector<char>* fixed, const std::vector<ConstraintRow>* contacts) {
  try {
    return measureStationarity(p, x, bandDeg, fixed, contacts);
  } catch (const WireMeshError& e) {
    if (e.kind() != ErrorKind::Numerical) throw;
    return Stationarity{};
  }
}

std::string stationarityText(const Stationarity& s) {
  if (!s.measured) return "not measured";
  char text[200];
  std::snprintf(text, sizeof text, "unbalanced force %.3g%% of the objective's (KKT residual; %d corner%s held at γmax",
                100 * s.relative(), s.heldCorners, s.heldCorners == 1 ? "" : "s");
  std::string out = text;
  if (s.heldContacts > 0)
    out += ", " + std::to_string(s.heldContacts) + (s.heldContacts == 1 ? " wire contact" : " wire contacts") + " at the clearance";
  out += ")";
  // Where, once it is more than rounding: a user looks there first.
  if (s.located()) {
    std::snprintf(text, sizeof text, "; largest at net vertex (%d, %d), %.0f%% of it on the 1%% most unbalanced vertices",
                  s.worstI, s.worstJ, 100 * s.topPercentShare);
    out += text;
  }
  if (s.guardHeld > 0) {
    std::snprintf(text, sizeof text, "; %.3g%% with the %d %s where the crossing guard refused a step taken as pinned", 100 * s.guardPinnedRelative,
                  s.guardHeld, s.guardHeld == 1 ? "vertex" : "vertices");
    out += text;
  }
  return out;
}

std::string stationarityPercent(const Stationarity& s) {
  if (!s.measured) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", 100 * s.relative());
  return text;
}

}  // namespace wm
