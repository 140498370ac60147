#pragma once
// GuideProjection: P(x) and W(P(x)) of the closeness term (§4.2.4),
//
//   F_close(x) = Σᵢ W(P(xᵢ))·‖xᵢ − P(xᵢ)‖²,
//
// with P the exact closest point on the guide's triangles. The paper reads P
// from a signed distance field "for speed"; a fixed grid is off by a fraction
// of its cell, which for a fine net on a large guide is several ℓ (a 128³
// grid on a unit-size scan at ℓ = 0.0025 has cells of 5ℓ), so the optimizer
// would fit the net to the wrong surface. Instead every query is an exact BVH
// search warm-started at the vertex's previous foot face: the distance to
// that face bounds the search, and between two iterations a vertex moves a
// fraction of ℓ, so a query visits a handful of nodes (docs/solvers.md).
//
// W is the painted weight interpolated across the foot's face, copied from
// the guide when the projection is made, so a solve never reads weights that
// the user is painting at the same time.
//
// Thread-safe: queries are const; the caller owns the per-vertex hints.
//
// It is also the plugin boundary's one callback (solver_plugin.h): its
// queries are virtual, so a backend loaded as a plugin calls the host's
// implementation through the object's vtable and never its own copy of the
// BVH code, whose layout it cannot know.

#include <array>
#include <limits>
#include <vector>

#include "core/geometry.h"
#include "core/guide_weights.h"
#include "spatial/guide_bvh.h"

namespace wm {

class GuideSurface;

struct GuideFoot {
  Vec3 point = Vec3::Zero();        // P(x)
  int face = -1;                    // guide face of P(x); −1: no guide
  Vec3 barycentric = Vec3::Zero();  // of P(x) in that face
  double distance = 0;              // ‖x − P(x)‖
  double weight = 1;                // W(P(x)) (painted weight, 1 when none is painted)
  Vec3 query = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());  // the x this is the foot of
  // Whether this is the foot of x (a caller's cache: compared bit for bit).
  bool isFootOf(const Vec3& x) const { return face >= 0 && query == x; }
};

// The guide faces that can hold a vertex's foot while it stays near where
// they were gathered (GuideProjection::projectCached): a vertex moves a
// fraction of ℓ per iteration, and testing these few faces instead of
// searching the BVH is what makes the optimizer's per-iteration P(x) cheap.
struct FootCandidates {
  static constexpr int kCapacity = 10;
  std::array<float, 3> anchor{};  // where the faces were gathered (float: the list is valid around it as stored)
  float reach = -1;               // the list holds every possible foot face within this of `anchor`; < 0: no list
  int count = 0;                  // −1: more than kCapacity faces there (exact searches until the vertex moves on)
  std::array<int, kCapacity> faces{};
};

class GuideProjection {
 public:
  GuideProjection() = default;
  virtual ~GuideProjection() = default;
  GuideProjection(const GuideProjection&) = default;
  GuideProjection& operator=(const GuideProjection&) = default;
  // `bvh` must outlive the projection (it also gives the faces' corners for
  // the Jacobian); the painted weights W on `guide`'s vertices are copied per
  // face (`guide` may be null: W = 1).
  GuideProjection(const GuideBvh* bvh, const GuideSurface* guide, const GuideWeights& weights = {});

  virtual bool valid() const;
  virtual bool hasPaintedWeights() const;

  // The exact foot of x. `hintFace` is the foot's face from an earlier call
  // (−1 when there is none); the answer does not depend on it, only the time.
  virtual GuideFoot project(const Vec3& x, int hintFace = -1) const;

  // ∂D/∂x for D(x) = x − P(x) at the foot: the guide is piecewise linear, so
  // D is the normal component nnᵀ(x − p) on a face's interior, the component
  // across an edge (I − ttᵀ) on an edge, and all of x − p at a vertex.
  virtual Eigen::Matrix3d displacementJacobian(const GuideFoot& foot) const;

  virtual double weightAt(int face, const Vec3& barycentric) const;

  // The same exact foot as project(x, previous.face), through the vertex's
  // candidate faces while x stays within `reach` of where they were
  // gathered; otherwise a search, which gathers them anew if x is within a
  // quarter of the reach of `previous.query` (a vertex that moves slowly). Exact: the
  // faces gathered at a, d(a) from the guide, are all those within
  // d(a) + 2·reach of a, and for |x − a| ≤ reach the foot face F* of x has
  // d(a, F*) ≤ d(x, F*) + |x − a| ≤ d(a) + 2|x − a|, so F* is among them.
  // (On a tie between faces the point and distance agree, the face may not.)
  virtual GuideFoot projectCached(const Vec3& x, const GuideFoot& previous, FootCandidates& cache, double reach) const;

 private:
  GuideFoot footOf(const Vec3& x, const SurfacePoint& sp) const;

  const GuideBvh* bvh_ = nullptr;
  std::vector<std::array<double, 3>> faceWeights_;  // per face, its corners' W (empty: all 1)
};

}  // namespace wm
