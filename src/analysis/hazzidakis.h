#pragma once
// The Hazzidakis check (§3.1, Eq. 2): for an axis-aligned rectangle D of the
// net's parameter domain, ∫_D K dA = 2π − Σ αᵢ, with αᵢ the interior angles
// at the four corners of D's image. It bounds what a net whose boundary runs
// along parameter lines can cover: |∫K| < 2π at all, and — since every αᵢ lies
// in [π/2 − γmax, π/2 + γmax] — |∫K| ≤ 4γmax within the shear limit.
//
// The discrete identity (derivation in docs/analysis.md). In a discrete
// Chebyshev net every cell c is a rhombus, possibly skew, whose opposite
// corners have equal angles: A_c at corners 0 and 2, B_c at 1 and 3, and
// D_c = 2π − 2A_c − 2B_c ≥ 0 is its angle deficit (zero when planar). With
// K_v = 2π − Σθ the net's angle defect at a vertex, for an m × n rectangle
//
//   Σ_{v interior} K_v = (2π − Σ αᵢ) + ½ [ Σ_{v interior} (D_SE(v) + D_NW(v)) − D_SE-corner − D_NW-corner ],
//
// where SE(v), NW(v) are the cells south-east and north-west of v and the
// last two are the cells at the rectangle's SE and NW corners. For planar
// rhombi (translation surfaces) the bracket vanishes and Eq. 2 holds exactly.

#include <array>
#include <optional>
#include <string>

#include "analysis/curvature.h"
#include "core/chebyshev_net.h"

namespace wm {

class GuideBvh;

// Cells (i, j) with i0 ≤ i < i1 and j0 ≤ j < j1 (cell coordinates are those
// of the cell's corner v[0]).
struct ParamRect {
  int i0 = 0, j0 = 0, i1 = 0, j1 = 0;
  int width() const { return i1 - i0; }
  int height() const { return j1 - j0; }
};

// The smallest rectangle holding every live cell (empty when there is none).
std::optional<ParamRect> liveCellBounds(const ChebyshevNet& net);

struct HazzidakisCheck {
  ParamRect rect;
  // Interior angles of the image at the corners (i0, j0), (i1, j0), (i1, j1), (i0, j1).
  std::array<double, 4> cornerAngles{};
  double hazzidakis = 0;        // 2π − Σ αᵢ
  double netCurvature = 0;      // Σ K_v over the rectangle's interior vertices (the net's own)
  double skewTerm = 0;          // the bracket above, ½[…] (0 for planar cells)
  double identityResidual = 0;  // netCurvature − (hazzidakis + skewTerm): rounding for a Chebyshev net
  double maxOppositeAngleGap = 0;  // max |θ₀ − θ₂|, |θ₁ − θ₃| over the cells (0 for rhombi)
  // The guide's angle defects under the rectangle. Eq. 2's discrete corner
  // angles belong to the corner *cells*, and Σ K_v runs over interior
  // vertices, so the region the identity measures is the dual rectangle
  // between the centres of the corner cells: boundary cells count half,
  // corner cells a quarter (guideCurvatureDual). guideCurvatureCells counts
  // every cell of the rectangle fully.
  std::optional<double> guideCurvatureDual, guideCurvatureCells;
  int guideVertices = 0;        // guide vertices under the rectangle's cells
  double guideResidual = 0;     // guideCurvatureDual − hazzidakis (discretization)
  // The two regions' areas (the net's cells, flat; dual: weights ½ on the
  // side cells, ¼ on the corner cells) and the ∫K the net covers over the
  // selected block (netCurvature's `covered` of the block alone: Gauss–Bonnet
  // of its boundary wires, angles in the guide's tangent plane when a guide
  // is given).
  double blockArea = 0, dualArea = 0;
  double blockNetCurvature = 0;
  double shearLimit = 0;        // γmax
  double blockMaxShear = 0;     // max |γ| over the block's cell corners: how the net itself meets γmax there
  // The ∫K the verdict judges: over the block the user selected, the
  // guide's under its cells; without a guide, Eq. 2's 2π − Σα (the dual
  // rectangle: the block's own value is then only first order in ℓ).
  double curvatureUsed = 0;
  bool realizable = false;      // |∫K| < 2π
  bool realizableWithinShearLimit = false;  // |∫K| ≤ 4 γmax
  std::string verdict;          // the two answers in words
  // Whether the verdict says "not within the shear limit" of a block that
  // this net covers with every corner within γmax (+ the optimizer's 0.1°
  // tolerance). The net is then a construction that contradicts the
  // verdict up to discretization: the guide's ∫K under the block counts
  // the half-cell strip outside the dual rectangle Eq. 2's corner angles
  // measure, and the verdict says so.
  bool contradictedByTheNet = false;
};

// Throws WireMeshError(Usage) when the rectangle is empty or not every cell
// of it is present and live ("cell (i, j) is missing / cut").
// `guideCurvature` and `nearest` (nearestCells of this net and guide) may be
// given when the caller has them already; they are computed otherwise.
// `bvh` (the guide's, for the block's boundary angles in the tangent plane)
// likewise; the analysis passes the guide context's instead of building one.
HazzidakisCheck checkHazzidakis(const ChebyshevNet& net, const ParamRect& rect, double shearLimit,
                                const GuideSurface* guide = nullptr, const VertexCurvature* guideCurvature = nullptr,
                                const std::vector<int>* nearest = nullptr, const GuideBvh* bvh = nullptr);

// For every guide vertex, the live net cell nearest to it (distance to the
// cell's two triangles, within ℓ), or −1.
std::vector<int> nearestCells(const ChebyshevNet& net, const GuideSurface& guide);

// The corners of the net's parameter domain, counted as Hazzidakis' formula
// sees them (§3.1). With K dA = γ_uv du dv (Eq. 1), summed over the live
// cells the integral telescopes to the lattice vertices: ∫K dA = Σ_v c(v) γ(v),
// where c(v) is the sum over the live cells at v of +1 (v is the cell's
// corner 0 or 2) or −1 (corner 1 or 3), and γ the shear there (Σ c(v) = 0,
// so a constant in γ cancels). c(v) = 0 inside and
// along straight sides, ±1 at a convex or reflex corner, ±2 where two cells
// touch at a point. So |∫K| ≤ C·γmax within the shear limit and < C·π/2 at
// all, with C = Σ |c(v)|: an axis-aligned rectangle has C = 4 — the paper's
// 4γmax and 2π — a staircase or a diagonal (zig-zag) rim many more, which is
// how the paper's nets exceed 2π (§5), and a whole band round an (n, 0)
// cylinder none (it covers ∫K = 0). A cylinder's vertices are compared
// modulo its period; overlapping cells count with their multiplicity.
struct ParameterDomainCorners {
  long long corners = 0;   // C = Σ |c(v)|
  bool rectangle = false;  // one piece, every cell of its bounds live once, no period: C = 4
};
ParameterDomainCorners parameterDomainCorners(const ChebyshevNet& net);

// The rectangle a check starts from when the user has chosen none: the
// net's whole parameter rectangle when every cell of it is live, else the
// largest all-live rectangle grown around the live cell nearest (0, 0) (the
// seed of a Cauchy or zig-zag net). Empty for a net without live cells.
std::optional<ParamRect> defaultCheckRectangle(const ChebyshevNet& net);

// The largest rectangle (by cell count) containing cell (i, j) whose cells
// are all live and whose |2π − Σα| (Eq. 2 from its corner angles) stays
// within 4 γmax — an automatic scan by growing sides greedily. Empty when the
// cell itself is missing. (Not the vertex-defect sum: on skew cells it reads
// ≈ 0 whatever the curvature, and the scan would run over everything.)
std::optional<ParamRect> largestRealizableRectangle(const ChebyshevNet& net, int i, int j, double shearLimit);

}  // namespace wm
