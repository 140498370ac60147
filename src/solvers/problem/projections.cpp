#include "solvers/problem/projections.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace wm {

Vec3 projectToLength(const Vec3& v, double ell, const Vec3& fallback) {
  const double n = v.norm();
  if (n > 1e-300) return v * (ell / n);
  return fallback.normalized() * ell;
}

CornerAngleRange CornerAngleRange::fromShearLimit(double gammaMax) {
  const double lo = kPi / 2 - gammaMax, hi = kPi / 2 + gammaMax;
  return {lo, hi, std::cos(lo), std::cos(hi)};
}

std::pair<Vec3, Vec3> projectCorner(const Vec3& v1, const Vec3& v2, double ell, double thetaMin, double thetaMax) {
  return projectCorner(v1, v2, ell, CornerAngleRange{thetaMin, thetaMax, std::cos(thetaMin), std::cos(thetaMax)});
}

std::pair<Vec3, Vec3> projectCorner(const Vec3& v1, const Vec3& v2, double ell, const CornerAngleRange& range) {
  const double thetaMin = range.thetaMin, thetaMax = range.thetaMax;
  const double a = v1.norm(), b = v2.norm();
  // Fast path (most corners in practice): the angle is already admissible, so
  // only the lengths change. cos is decreasing on [0, π].
  if (a > 1e-300 && b > 1e-300) {
    const double c = v1.dot(v2) / (a * b);
    if (c <= range.cosMin && c >= range.cosMax) return {v1 * (ell / a), v2 * (ell / b)};
  }
  // An orthonormal basis (e1, e2) of the plane of v1, v2, with v1 along e1.
  Vec3 e1 = a > 1e-300 ? Vec3(v1 / a) : (b > 1e-300 ? Vec3(v2 / b) : Vec3::UnitX());
  Vec3 e2 = v2 - v2.dot(e1) * e1;
  if (e2.norm() < 1e-14 * std::max(b, 1e-300)) {
    // Parallel (or zero) vectors: any plane through e1 will do.
    e2 = e1.unitOrthogonal();
  } else {
    e2.normalize();
  }
  const double theta = std::atan2(v2.dot(e2), v2.dot(e1));  // angle of v2 from v1, in [0, π]
  const double target = std::clamp(theta, thetaMin, thetaMax);
  double phi1 = 0;  // rotation of w1 from e1
  if (target != theta) {
    const std::complex<double> s = a + b * std::polar(1.0, target - theta);
    phi1 = std::abs(s) > 0 ? -std::arg(s) : 0.0;
  }
  const double phi2 = phi1 + target;
  const Vec3 w1 = ell * (std::cos(phi1) * e1 + std::sin(phi1) * e2);
  const Vec3 w2 = ell * (std::cos(phi2) * e1 + std::sin(phi2) * e2);
  return {w1, w2};
}

}  // namespace wm
