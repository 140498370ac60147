#pragma once
// A final constraint polish for the problem of §4.2.4: a result that ends
// slightly outside the tolerances (a budget-stopped ADMM run, a Ceres
// penalty stage short of its λ) is moved by the least displacement that
// meets the constraints, by Gauss–Newton projection:
//
//   Δx = argmin ‖Δx‖²  s.t.  J Δx = −c(x),   i.e. Δx = Jᵀλ, (J Jᵀ) λ = −c,
//
// with c the edge-length rows ‖xi − xj‖ − ℓ and, for every corner beyond γmax,
// ℓ·(cos θ − cos θ*) with θ* just inside the limit. J Jᵀ is never formed: a
// Jacobi-preconditioned conjugate-gradient solve applies J and Jᵀ. A few
// steps reach the tolerances from violations of a few percent; larger ones
// are left to the optimizer (and reported as infeasible).

#include <string>
#include <vector>

#include "solvers/backend/solver_backend.h"

namespace wm {

struct PolishReport {
  bool attempted = false;  // the violations were small enough to try
  bool feasible = false;   // the polished positions meet the tolerances
  int steps = 0;           // Gauss–Newton steps taken
  double maxMove = 0;      // largest vertex displacement (model units)
};

// Polishes x in place when the violations are small (edge error ≤ 2%, shear
// ≤ 2° beyond γmax) and the result is infeasible; x is changed only if the
// polished positions are feasible, or at least less infeasible.
PolishReport polishConstraints(const WireMeshProblem& problem, std::vector<Vec3>& x, const SolverOptions& options);

}  // namespace wm
