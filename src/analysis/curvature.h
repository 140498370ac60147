#pragma once
// Discrete Gaussian curvature of a triangle mesh as angle defects (§3.1, §5
// Table 1: "K measures the total discrete Gaussian curvature as the sum of all
// vertex angle defects").
//
// Interior vertex v: K_v = 2π − Σθ (the angles of the faces around v).
// Boundary vertex v: the geodesic turning of the boundary, κ_v = π − Σθ,
// reported separately, so that discrete Gauss–Bonnet reads
//   Σ_interior K_v + Σ_boundary κ_v = 2π χ.

#include <vector>

#include "core/guide_surface.h"

namespace wm {

struct VertexCurvature {
  std::vector<double> angleDefect;    // K_v for interior vertices, 0 on the boundary (radians)
  std::vector<double> boundaryTurn;   // κ_v for boundary vertices, 0 inside (radians)
  std::vector<char> onBoundary;
};

struct CurvatureTotals {
  double total = 0;          // Σ K_v over interior vertices
  double positive = 0;       // Σ max(K_v, 0)
  double negative = 0;       // Σ min(K_v, 0)  (≤ 0)
  double absolute = 0;       // Σ |K_v|
  double boundaryTurning = 0;  // Σ κ_v
  int eulerCharacteristic = 0; // V − E + F
};

VertexCurvature vertexCurvature(const GuideSurface& guide);

// Totals over the vertices where `mask` is non-zero (all vertices when empty).
CurvatureTotals curvatureTotals(const GuideSurface& guide, const VertexCurvature& k,
                                const std::vector<char>& mask = {});

}  // namespace wm
