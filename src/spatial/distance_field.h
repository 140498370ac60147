#pragma once
// GuideDistanceField: distance to the guide sampled on a regular grid, for the
// closeness term's projection P(x) (§4.2.4: "approximated using a signed
// distance field … precomputed on a very high resolution grid (with 20%
// padding)").
//
// Guides are often open (a face, a facade), where inside/outside — and so the
// sign — is undefined. We store at every grid node the closest-point
// displacement D = x − P(x), which equals d∇d (the gradient of ½d²) for
// signed and unsigned distance alike and is continuous across the surface.
// Trilinear interpolation of D gives P(x) = x − D(x), exact for a plane and
// accurate to a fraction of a cell near curved surfaces; the unsigned distance
// is |D| and its gradient D/|D|. Interpolating d itself would smear the kink
// of an unsigned distance at the surface.
//
// Grid: cubic cells; `resolution` cells along the padded bounding box's
// longest axis (so 128³ is the bound on the node count at the default).
// Outside the grid, P(x) is P of the nearest grid point.

#include <vector>

#include "core/geometry.h"
#include "core/progress.h"

namespace wm {

class GuideSurface;

struct DistanceFieldOptions {
  int resolution = 128;   // cells along the longest axis, 8 … 512
  double padding = 0.2;   // fraction of the bounding-box size added on every side
};

class GuideDistanceField {
 public:
  // Closest-point transform: exact within two cells of the surface,
  // propagated from neighbours elsewhere (see the .cpp), in parallel.
  // Throws WireMeshError(Usage) for a resolution outside 8…512, (Cancelled).
  explicit GuideDistanceField(const GuideSurface& guide, const DistanceFieldOptions& options = {},
                              const ProgressCallback& progress = {});

  double distance(const Vec3& x) const;    // unsigned d(x)
  Vec3 gradient(const Vec3& x) const;      // ∇d = D/|D| (zero on the surface)
  Vec3 project(const Vec3& x) const;       // P(x) = x − D(x)
  Vec3 displacement(const Vec3& x) const;  // D(x) = d∇d
  // D(x) and, when `jacobian` is given, ∂D/∂x, exact for the trilinear
  // interpolant (for solvers that need derivatives of the closeness term, e.g.
  // Ceres). One implementation serves both.
  Vec3 displacement(const Vec3& x, Eigen::Matrix3d* jacobian) const;

  double cellSize() const { return h_; }
  std::array<int, 3> nodeCounts() const { return {nx_, ny_, nz_}; }
  const Vec3& origin() const { return origin_; }
  size_t memoryBytes() const { return disp_.size() * sizeof(float); }

 private:
  template <bool kWithJacobian>
  Vec3 sample(const Vec3& x, Eigen::Matrix3d* jacobian) const;

  Vec3 origin_;
  double h_ = 1;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<float> disp_;  // 3 floats per node, x fastest
};

}  // namespace wm
