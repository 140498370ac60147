#pragma once
// The curvature budget (§3.1, §5 Table 1): how much Gaussian curvature the
// guide holds — in all, under the net, in a region the user chose — against
// what a net can take: 2π for an axis-aligned parameter rectangle
// (Hazzidakis' obstruction) and 4·γmax within the shear limit (every corner
// angle in [π/2 − γmax, π/2 + γmax]; π at γmax = π/4).

#include <functional>
#include <optional>
#include <vector>

#include "analysis/curvature.h"
#include "core/chebyshev_net.h"

namespace wm {

class GuideBvh;

// The net's own discrete curvature. Two numbers, because they answer two
// questions (docs/analysis.md, "The net's own curvature"):
//
// - `total`: Table 1's K, the sum of the angle defects K_v = 2π − Σθ at the
//   vertices with four live cells around — the paper's definition. It is not
//   a curvature estimate: skew rhombi keep part of the curvature in their
//   non-planarity, the cell's angle deficit D_c = 2π − Σ its angles ≥ 0, so
//   on a saddle Σ K_v reads ≈ 0 while the guide holds −1.2, and on a noisy
//   scan it grows without bound as ℓ shrinks (every skew cell adds to it).
// - `covered`: the ∫K dA the net covers. By the discrete Gauss–Bonnet theorem
//   Σ K_v − Σ D_c = 2πχ − Σ_boundary (π − Σθ): it depends only on the turning
//   of the net's boundary wires, so scan noise and skew cells inside cancel.
//   The 3D corner angles at the boundary miss the geodesic turning by the
//   wires' dip below the tangent plane (≈ ℓ²κ_n²/2 a vertex, first order in
//   all); given the surface's normal, the boundary angles are measured in the
//   tangent plane instead, and the error falls to second order (tested on the
//   sphere and the saddle against exact integrals).
struct NetCurvature {
  double total = 0, positive = 0, negative = 0;  // Σ K_v (Table 1's K) and its parts
  int interiorVertices = 0;
  double cellDeficit = 0;       // Σ D_c over live cells (≥ 0; 0 for planar cells)
  double covered = 0;           // Σ K_v − Σ D_c: the ∫K the net covers
  double boundaryTurning = 0;   // Σ (π − Σθ) over vertices with 1–3 live cells
  int boundaryVertices = 0;
};
// The unit normal of the surface the net lies on, at (or nearest to) a point.
using SurfaceNormal = std::function<Vec3(const Vec3&)>;
NetCurvature netCurvature(const ChebyshevNet& net, const SurfaceNormal& normal = {});

// The guide's smooth normal at the closest point to x (its vertex normals
// interpolated barycentrically). `bvh` must outlive the function.
SurfaceNormal guideNormalField(const GuideSurface& guide, const GuideBvh& bvh);

struct CurvatureBudget {
  CurvatureTotals guide;                // the whole guide
  std::optional<CurvatureTotals> covered;  // guide vertices under the net's live cells
  std::optional<CurvatureTotals> region;   // guide vertices in the user's region
  std::optional<NetCurvature> net;
  double shearLimit = 0;
  double hazzidakisBudget = 0;          // 2π
  double shearBudget = 0;               // 4 γmax
  // |∫K| of the guide under the net (else the whole guide) over each budget:
  // what one axis-aligned rectangle chart of it would use.
  double fractionOfHazzidakis = 0, fractionOfShearBudget = 0;
  // The bound on the net's own parameter domain (parameterDomainCorners):
  // C·γmax and C·π/2. It is the budget that binds this net; 4γmax and 2π
  // bind it only when its domain is one axis-aligned rectangle (C = 4). Set
  // with a net; `fractionOfDomainBound` is empty when C = 0 (a band round an
  // (n, 0) cylinder, whose bound is ∫K = 0 itself).
  std::optional<long long> domainCorners;
  bool domainIsRectangle = false;
  double domainShearBound = 0, domainHazzidakisBound = 0;
  std::optional<double> fractionOfDomainBound;
  // Whether |∫K| under the net exceeds the bound that binds it (C·γmax):
  // no net on this domain can cover it within the shear limit.
  bool overDomainBound() const { return fractionOfDomainBound && *fractionOfDomainBound > 1; }
};

// `net` may be null; `region` is a per-guide-vertex mask (empty: none).
// `k`, `nearest` (nearestCells of the net and guide) and `bvh` (the guide's,
// for the net's boundary angles in the tangent plane) may be given when the
// caller has them; they are computed otherwise.
CurvatureBudget curvatureBudget(const GuideSurface& guide, const ChebyshevNet* net, double shearLimit,
                                const std::vector<char>& region = {}, const VertexCurvature* k = nullptr,
                                const std::vector<int>* nearest = nullptr, const GuideBvh* bvh = nullptr);

}  // namespace wm
