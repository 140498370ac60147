#pragma once
// Constraint metrics of a Chebyshev net (§4.2.4 problem statement): how far a
// net is from the two hard constraints, edge length ‖xi − xj‖ = ℓ and
// |π/2 − ∠xi xj xk| ≤ γmax. Every solver backend reports these, and the
// analysis panels and the CLI print them.

#include "core/chebyshev_net.h"

namespace wm {

struct NetMetrics {
  int liveCells = 0;
  int liveVertices = 0;
  int wireEdges = 0;
  double maxEdgeError = 0;       // max |(|e| − ℓ)/ℓ| over wire edges (relative)
  double meanEdgeError = 0;      // mean of the same
  double maxAbsShear = 0;        // max |γ| over corners of live cells (radians)
  double meanAbsShear = 0;       // mean |γ| (radians)
  double maxShearViolation = 0;  // max(|γ| − γmax, 0) (radians)
  int cornersOverLimit = 0;      // corners with |γ| > γmax
};

// γmax in radians.
NetMetrics computeNetMetrics(const ChebyshevNet& net, double shearLimit);

}  // namespace wm
