#pragma once
// Small value types shared by every module. Coordinates are in the model's
// unit (GuideSurface::unit(), millimetres by default), angles in radians.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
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
};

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

}  // namespace wm
