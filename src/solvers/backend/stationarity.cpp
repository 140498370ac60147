#include "solvers/backend/stationarity.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstdio>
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
                                 const std::vector<char>* fixed) {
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

  // The rows: every edge with a free end, and the corners at γmax (h > 0 at
  // γmax − band). Rows without a free vertex have no say and are left out.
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
  std::vector<char> held(rows.size(), 1);

  Eigen::VectorXd force = g;  // ∇f + Jᵀλ for the rows held
  // Releasing only (never taking a corner back) ends within as many rounds
  // as there are corners; ten rounds bound the cost,
  // and a corner still negative after them is counted as held.
  for (int round = 0; round < 10; ++round) {
    std::vector<int> rowIndex;  // solved row → rows[]
    for (int q = 0; q < static_cast<int>(rows.size()); ++q)
      if (held[q]) rowIndex.push_back(q);
    const int m = static_cast<int>(rowIndex.size());
    if (m == 0) {
      force = g;
      break;
    }
    std::vector<Eigen::Triplet<double, int>> entries;
    entries.reserve(9 * static_cast<size_t>(m));
    for (int i = 0; i < m; ++i) {
      const ConstraintRow& r = rows[rowIndex[i]];
      for (int a = 0; a < r.count; ++a) {
        const int k = p.variableOf[r.vertex[a]];
        if (k < 0 || (fixed && k < static_cast<int>(fixed->size()) && (*fixed)[k])) continue;
        for (int d = 0; d < 3; ++d)
          if (r.grad[a][d] != 0) entries.emplace_back(i, 3 * k + d, r.grad[a][d]);
      }
    }
    SparseMatrix jac(m, 3 * n);
    jac.setFromTriplets(entries.begin(), entries.end());
    SparseMatrix normal = jac * jac.transpose();
    // Dependent rows (a quad's four wires where its corners are pinned, a
    // row whose gradient vanishes) make JJᵀ singular; a relative ε keeps the
    // minimum-norm-like answer without changing the residual measurably.
    double scale = 0;
    for (int i = 0; i < m; ++i) scale = std::max(scale, normal.coeff(i, i));
    for (int i = 0; i < m; ++i) normal.coeffRef(i, i) += 1e-12 * std::max(scale, 1e-300);
    Eigen::VectorXd lambda;
    {
      const SerialOpenMpScope serial;  // CHOLMOD's own 4 threads on 2 cores (newton_refinement.cpp)
      Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> solver;
      solver.cholmod().print = 0;
      solver.compute(normal);
      if (solver.info() != Eigen::Success)
        throw WireMeshError(ErrorKind::Numerical, "stationarity: the multipliers' system could not be factored");
      lambda = solver.solve(-(jac * g));
      // The ε biases λ where rows are nearly dependent (a quad almost a
      // rhombus at γmax: 3·10⁻⁴ of the residual on the shaken cap); a few
      // steps of iterative refinement on the exact normal equations remove it.
      for (int refine = 0; refine < 3 && lambda.allFinite(); ++refine)
        lambda += solver.solve(-(jac * (g + jac.transpose() * lambda)));
    }
    if (!lambda.allFinite()) throw WireMeshError(ErrorKind::Numerical, "stationarity: the multipliers are not finite");
    force = g + jac.transpose() * lambda;
    // A held corner's reaction pushes inward only: one whose least-squares
    // λ_a is negative pulls the corner outward, which γmax does not do.
    bool released = false;
    out.maxTension = 0;
    for (int i = 0; i < m; ++i) {
      const int q = rowIndex[i];
      if (q < edgeRows) out.maxTension = std::max(out.maxTension, std::abs(lambda[i]));
      else if (lambda[i] < 0) held[q] = 0, released = true;
    }
    if (!released) break;
  }
  out.unbalancedForce = force.norm();
  for (int q = edgeRows; q < static_cast<int>(rows.size()); ++q) (held[q] ? out.heldCorners : out.releasedCorners) += 1;
  return out;
}

Stationarity stationarityOrNot(const WireMeshProblem& p, const std::vector<Vec3>& x, double bandDeg,
                               const std::vector<char>* fixed) {
  try {
    return measureStationarity(p, x, bandDeg, fixed);
  } catch (const WireMeshError& e) {
    if (e.kind() != ErrorKind::Numerical) throw;
    return Stationarity{};
  }
}

std::string stationarityText(const Stationarity& s) {
  if (!s.measured) return "not measured";
  char text[160];
  std::snprintf(text, sizeof text, "unbalanced force %.3g%% of the objective's (KKT residual; %d corner%s held at γmax)",
                100 * s.relative(), s.heldCorners, s.heldCorners == 1 ? "" : "s");
  return text;
}

std::string stationarityPercent(const Stationarity& s) {
  if (!s.measured) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", 100 * s.relative());
  return text;
}

}  // namespace wm
