#include "solvers/backend/constraint_polish.h"

#include <algorithm>
#include <cmath>

#include "solvers/problem/constraint_rows.h"

namespace wm {
namespace {

using Row = ConstraintRow;

struct RowSet {
  std::vector<Row> rows;
};

// The active rows at x: every edge, and every corner beyond γmax, its target
// 0.01° inside (solvers/problem/constraint_rows.h).
RowSet activeRows(const WireMeshProblem& p, const std::vector<Vec3>& x) {
  RowSet s;
  const double ell = p.net->edgeLength();
  s.rows.reserve(p.edges.size());
  for (const auto& e : p.edges) {
    Row r = edgeRow(e, x, ell);
    if (r.grad[0].squaredNorm() > 0) s.rows.push_back(r);
  }
  const double limit = std::sin(std::max(0.0, p.settings.shearLimit - 0.01 * kPi / 180));
  const double violated = ell * (std::sin(p.settings.shearLimit) - limit);  // the row's value at γmax
  for (const auto& c : p.corners) {
    Row r = cornerRow(c, x, ell, limit);
    if (r.value > violated) s.rows.push_back(r);
  }
  return s;
}

}  // namespace

PolishReport polishConstraints(const WireMeshProblem& p, std::vector<Vec3>& x, const SolverOptions& o) {
  PolishReport report;
  const SolverMetrics before = measure(p, x, nullptr, effectiveThreads(o.threads));
  if (isFeasible(before, o) || before.maxEdgeError > 0.02 || before.maxShearViolationDeg > 2) return report;
  report.attempted = true;
  std::vector<Vec3> y = x;
  const int nv = static_cast<int>(x.size());
  auto movable = [&](int v) { return p.variableOf[v] >= 0; };
  SolverMetrics m = before;
  constexpr int kSteps = 8, kCg = 200;
  for (int step = 0; step < kSteps && !isFeasible(m, o); ++step) {
    const RowSet s = activeRows(p, y);
    const int R = static_cast<int>(s.rows.size());
    // Jacobi preconditioner: diag(J Jᵀ) = ‖J_r‖² over movable vertices.
    std::vector<double> diag(R, 0), lambda(R, 0), res(R), z(R), dir(R), q(R);
    for (int r = 0; r < R; ++r)
      for (int k = 0; k < s.rows[r].count; ++k)
        if (movable(s.rows[r].vertex[k])) diag[r] += s.rows[r].grad[k].squaredNorm();
    std::vector<Vec3> jt(nv);
    auto applyJJt = [&](const std::vector<double>& in, std::vector<double>& out) {
      std::fill(jt.begin(), jt.end(), Vec3::Zero());
      for (int r = 0; r < R; ++r)
        for (int k = 0; k < s.rows[r].count; ++k)
          if (movable(s.rows[r].vertex[k])) jt[s.rows[r].vertex[k]] += in[r] * s.rows[r].grad[k];
      for (int r = 0; r < R; ++r) {
        double sum = 0;
        for (int k = 0; k < s.rows[r].count; ++k) sum += s.rows[r].grad[k].dot(jt[s.rows[r].vertex[k]]);
        out[r] = sum;
      }
    };
    // CG on (J Jᵀ) λ = −c from λ = 0.
    double rz = 0, rhsNorm = 0;
    for (int r = 0; r < R; ++r) {
      res[r] = -s.rows[r].value;
      rhsNorm += res[r] * res[r];
      z[r] = diag[r] > 0 ? res[r] / diag[r] : 0;
      dir[r] = z[r];
      rz += res[r] * z[r];
    }
    for (int it = 0; it < kCg && rz > 0; ++it) {
      applyJJt(dir, q);
      double dq = 0;
      for (int r = 0; r < R; ++r) dq += dir[r] * q[r];
      if (!(dq > 0)) break;
      const double alpha = rz / dq;
      double rr = 0, rzNew = 0;
      for (int r = 0; r < R; ++r) {
        lambda[r] += alpha * dir[r];
        res[r] -= alpha * q[r];
        rr += res[r] * res[r];
        z[r] = diag[r] > 0 ? res[r] / diag[r] : 0;
        rzNew += res[r] * z[r];
      }
      if (rr <= 1e-6 * rhsNorm) break;
      const double beta = rzNew / rz;
      rz = rzNew;
      for (int r = 0; r < R; ++r) dir[r] = z[r] + beta * dir[r];
    }
    // Δx = Jᵀλ.
    std::fill(jt.begin(), jt.end(), Vec3::Zero());
    for (int r = 0; r < R; ++r)
      for (int k = 0; k < s.rows[r].count; ++k)
        if (movable(s.rows[r].vertex[k])) jt[s.rows[r].vertex[k]] += lambda[r] * s.rows[r].grad[k];
    for (int v = 0; v < nv; ++v) y[v] += jt[v];
    ++report.steps;
    m = measure(p, y, nullptr, effectiveThreads(o.threads));
  }
  auto merit = [&](const SolverMetrics& mm) {
    return std::max(mm.maxEdgeError / o.edgeTolerance, mm.maxShearViolationDeg / o.shearToleranceDeg);
  };
  for (const Vec3& v : y)
    if (!isFinite(v)) return report;
  if (!(merit(m) < merit(before))) return report;
  for (int v = 0; v < nv; ++v) report.maxMove = std::max(report.maxMove, (y[v] - x[v]).norm());
  report.feasible = isFeasible(m, o);
  x = std::move(y);
  return report;
}

}  // namespace wm
