#pragma once
// The curvature budget (§3.1, §5 Table 1): how much Gaussian curvature the
// guide holds — in all, under the net, in a region the user chose — against
// what a net can take: 2π for an axis-aligned parameter rectangle
// (Hazzidakis' obstruction) and 4·γmax within the shear limit (every corner
// angle in [π/2 − γmax, π/2 + γmax]; π at γmax = π/4).

#include <optional>
#include <vector>

#include "analysis/curvature.h"
#include "core/chebyshev_net.h"

namespace wm {

// The net's own discrete curvature, as Table 1 reports K: the sum of the
// angle defects 2π − Σθ at the vertices with four live cells around.
// For skew rhombi part of the curvature sits in the cells' non-planarity
// instead: each cell's angle deficit D_c = 2π − Σ its angles (docs/analysis.md;
// on the saddle example Σ K_v is near 0 while the guide holds −1.2).
struct NetCurvature {
  double total = 0, positive = 0, negative = 0;
  int interiorVertices = 0;
  double cellDeficit = 0;  // Σ D_c over live cells (≥ 0; 0 for planar cells)
};
NetCurvature netCurvature(const ChebyshevNet& net);

struct CurvatureBudget {
  CurvatureTotals guide;                // the whole guide
  std::optional<CurvatureTotals> covered;  // guide vertices under the net's live cells
  std::optional<CurvatureTotals> region;   // guide vertices in the user's region
  std::optional<NetCurvature> net;
  double shearLimit = 0;
  double hazzidakisBudget = 0;          // 2π
  double shearBudget = 0;               // 4 γmax
  // |∫K| of the covered region (else the whole guide) over each budget.
  double fractionOfHazzidakis = 0, fractionOfShearBudget = 0;
};

// `net` may be null; `region` is a per-guide-vertex mask (empty: none).
// `k` and `nearest` (nearestCells of the net and guide) may be given when the
// caller has them; they are computed otherwise.
CurvatureBudget curvatureBudget(const GuideSurface& guide, const ChebyshevNet* net, double shearLimit,
                                const std::vector<char>& region = {}, const VertexCurvature* k = nullptr,
                                const std::vector<int>* nearest = nullptr);

}  // namespace wm
