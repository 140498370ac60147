#pragma once
// Small value types shared by every module. Coordinates are in the model's
// unit (GuideSurface::unit(), millimetres by default), angles in radians.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

namespace wm {

using Vec3 = Eigen::Vector3d;

inline constexpr double kPi = 3.14159265358979323846;

// Axis-aligned bounding box; empty() until a point is added.
struct BoundingBox {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  bool empty() const { return !(min.x() <= max.x()); }
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  Vec3 size() const { return empty() ? Vec3::Zero() : Vec3(max - min); }
  Vec3 center() const { return empty() ? Vec3::Zero() : Vec3(0.5 * (min + max)); }
  double diagonal() const { return size().norm(); }
  // How far p lies outside the box (0 inside; infinite for a NaN point or an empty box).
  double distanceTo(const Vec3& p) const {
    if (empty() || !std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      return std::numeric_limits<double>::infinity();
    return (p - p.cwiseMax(min).cwiseMin(max)).norm();
  }
  // Whether p lies within `diagonals` of the box's diagonal from it: what a
  // point of a design may be (a hostile file's 1e308 is not).
  bool near(const Vec3& p, double diagonals) const { return distanceTo(p) <= diagonals * std::max(diagonal(), 1e-300); }
};

// How far from a guide a design's points may lie, in guide diagonals: a pick,
// a stroke, a net vertex farther away is a mistake or a damaged file.
inline constexpr double kFarFromGuide = 1000;

inline bool isFinite(const Vec3& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

// Unsigned angle between two vectors in [0, π]; atan2 form is accurate near 0 and π.
inline double angleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// An angle for messages: "48.3°", to `digits` significant digits.
inline std::string degreesText(double radians, int digits = 3) {
  std::ostringstream o;
  o.precision(digits);
  o << radians * 180 / kPi << "°";
  return o.str();
}

// Where the line o + t·d meets triangle abc (Möller–Trumbore): t, and the
// barycentric weights u of b and v of c. Picking rays, the BVH's rays and the
// self-intersection test's segments all ask this; each bounds t itself. A
// line (nearly) parallel to the plane misses: |det| must exceed 1e-300, and
// `parallelTolerance` × |d||b − a||c − a| when that is given (the crossing
// test's relative cutoff, so rounding noise between nearly coplanar cells is
// no hit).
struct LineTriangleHit {
  double t, u, v;
};
inline std::optional<LineTriangleHit> intersectLineTriangle(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b,
                                                             const Vec3& c, double parallelTolerance = 0) {
  const Vec3 e1 = b - a, e2 = c - a, p = d.cross(e2);
  const double det = e1.dot(p);
  const double cutoff = parallelTolerance > 0 ? parallelTolerance * d.norm() * e1.norm() * e2.norm() : 0;
  if (!(std::abs(det) >= 1e-300 && std::abs(det) > cutoff)) return std::nullopt;
  const double inv = 1.0 / det;
  const Vec3 s = o - a;
  const double u = s.dot(p) * inv;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0 || u + v > 1) return std::nullopt;
  return LineTriangleHit{e2.dot(q) * inv, u, v};
}

}  // namespace wm
