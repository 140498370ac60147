#pragma once
// Closed-form projections onto the constraint sets of the wire-mesh problem
// (§4.2.4), the local step of the ADMM solver (Bouaziz et al. 2012).

#include <utility>

#include "core/geometry.h"

namespace wm {

// Edge constraint ‖xi − xj‖ = ℓ: the nearest vector of length ℓ to v.
// (A zero vector maps to ℓ along `fallback`.)
Vec3 projectToLength(const Vec3& v, double ell, const Vec3& fallback = Vec3::UnitX());

// Corner constraint: the nearest pair (w1, w2) to (v1, v2) — in the sum of
// squared distances — with |w1| = |w2| = ℓ and ∠(w1, w2) ∈ [θmin, θmax]
// (θmin = π/2 − γmax, θmax = π/2 + γmax). The optimum lies in the plane of
// v1 and v2: with the angle clamped to θ*, maximizing |v1|cos δ + |v2|cos(δ + θ* − θ)
// over the rotation δ of the pair gives δ = −arg(|v1| + |v2|·e^{i(θ*−θ)}).
std::pair<Vec3, Vec3> projectCorner(const Vec3& v1, const Vec3& v2, double ell, double thetaMin, double thetaMax);

// The admissible corner angles [θmin, θmax] with their cosines, computed once
// per solve: the local step projects every corner each iteration, and two
// cosines per call were 7% of a whole optimization's profile.
struct CornerAngleRange {
  double thetaMin, thetaMax;
  double cosMin, cosMax;  // cos θmin ≥ cos θmax
  static CornerAngleRange fromShearLimit(double gammaMax);
};
std::pair<Vec3, Vec3> projectCorner(const Vec3& v1, const Vec3& v2, double ell, const CornerAngleRange& range);

}  // namespace wm
